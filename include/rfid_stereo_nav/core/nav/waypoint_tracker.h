// Follows a polyline of waypoints with pure pursuit: a look-ahead point on the path, the arc
// through it, the speed reduced near the goal and in sharp turns. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/base/diff_drive.h"

#include <mrpt/math/TPose2D.h>

#include <cstddef>
#include <vector>

namespace rfid_stereo_nav::core
{

struct PathPoint
{
  double x_m = 0.0, y_m = 0.0;
};

struct WaypointTrackerParams
{
  double speed_mps = 0.4;             ///< cruising speed [m/s]
  double lookahead_m = 0.6;           ///< distance to the pursued point along the path [m]
  double goal_tolerance_m = 0.15;     ///< done within this of the last waypoint [m]
  double max_angular_radps = 1.0;     ///< [rad/s]
  double slow_down_distance_m = 0.8;  ///< speed falls linearly to 0 over the last metres [m]
  /// Turn in place when the pursued point is further off the heading than this [rad].
  double turn_in_place_rad = 1.2;

  /// Throws ConfigError for non-positive values.
  void validate() const;
};

class WaypointTracker
{
 public:
  /// Throws ConfigError when @p path is empty or @p params are bad.
  WaypointTracker(const WaypointTrackerParams& params, std::vector<PathPoint> path);

  /// The body twist to drive from @p pose (base_link in the path's frame); zero once done.
  BodyTwist command(const mrpt::math::TPose2D& pose);
  /// The last waypoint was reached.
  bool done() const { return done_; }
  /// Index of the segment being followed (segment i runs from waypoint i to i + 1).
  std::size_t segment() const { return segment_; }
  const std::vector<PathPoint>& path() const { return path_; }

 private:
  PathPoint lookaheadPoint(const mrpt::math::TPose2D& pose);

  WaypointTrackerParams params_;
  std::vector<PathPoint> path_;
  std::size_t segment_ = 0;
  bool done_ = false;
};

}  // namespace rfid_stereo_nav::core
