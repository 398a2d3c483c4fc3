// The simulator's camera runs beside its physics: a worker thread draws one frame at a time,
// and a frame asked for while the last one is still being drawn makes the asker wait, so the
// camera's rate holds in simulated time however slow the machine (only the real-time factor
// suffers). Also the simulator's periodic outputs. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/sim/world.h"

#include <mrpt/math/TPose2D.h>

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

namespace rfid_stereo_nav::core
{

/// Something due every period_s of simulated time: at(t) is true once per period.
struct PeriodicDue
{
  double period_s = 0.0;  ///< 0 or less: never due
  double next_s = 0.0;
  /// True when @p t_s has reached the next time; a stall never makes a burst of them.
  bool at(double t_s);
};

/// What a frame is drawn for: the simulated time [s], the robot's true pose (map frame), and
/// the world as it was then, its walkers where they had gone (RobotSimulator::world).
struct FrameJob
{
  double time_s = 0.0;
  mrpt::math::TPose2D pose;
  World world;
};

class FrameWorker
{
 public:
  /// Starts the thread; @p draw is called in it for each job.
  explicit FrameWorker(std::function<void(const FrameJob&)> draw);
  /// Stops: a frame being drawn is finished, one not yet started is dropped.
  ~FrameWorker();
  FrameWorker(const FrameWorker&) = delete;
  FrameWorker& operator=(const FrameWorker&) = delete;

  /// Hands @p job over, first waiting for the previous one to be drawn. Returns true when it
  /// had to wait.
  bool submit(const FrameJob& job);

  std::uint64_t framesDrawn() const;
  /// Mean wall time of draw() [ms] (0 before the first frame).
  double meanDrawMs() const;

 private:
  void run();

  std::function<void(const FrameJob&)> draw_;
  mutable std::mutex mutex_;  // guards everything below
  std::condition_variable cv_;
  bool running_ = true;
  bool pending_ = false;
  FrameJob job_;
  std::uint64_t drawn_ = 0;
  double draw_ms_sum_ = 0.0;
  std::thread thread_;  // last: it starts once the rest is built
};

}  // namespace rfid_stereo_nav::core
