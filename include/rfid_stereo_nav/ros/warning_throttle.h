// Warnings that repeat with every frame (a missing transform, a bad image), logged once per
// period for each distinct message rather than at every frame or once for all messages.
#pragma once

#include <ros/time.h>

#include <map>
#include <string>

namespace rfid_stereo_nav
{

class WarningThrottle
{
 public:
  /// @p period_s: how long the same message stays quiet after it was logged [s, wall time].
  explicit WarningThrottle(double period_s) : period_s_(period_s) {}

  /// True when @p message is to be logged now (and it then stays quiet for the period).
  bool due(const std::string& message)
  {
    const ros::WallTime now = ros::WallTime::now();
    auto it = last_.find(message);
    if (it != last_.end() && (now - it->second).toSec() < period_s_) return false;
    last_[message] = now;
    return true;
  }

 private:
  double period_s_;
  std::map<std::string, ros::WallTime> last_;
};

}  // namespace rfid_stereo_nav
