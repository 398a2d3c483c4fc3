// The monotonic wall clock the drivers' loops and watchdogs run on.
#pragma once

#include <chrono>

namespace rfid_stereo_nav::core
{

/// Seconds on the steady (monotonic) clock: for durations, not for stamps [s].
inline double steadyNowSeconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace rfid_stereo_nav::core
