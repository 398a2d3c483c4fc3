#include "rfid_stereo_nav/core/nav/waypoint_tracker.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>

namespace rfid_stereo_nav::core
{

void WaypointTrackerParams::validate() const
{
  for (const double v : {speed_mps, lookahead_m, goal_tolerance_m, max_angular_radps,
                         slow_down_distance_m, turn_in_place_rad}) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw ConfigError("waypoint tracker: speeds, distances and angles must be > 0");
    }
  }
}

WaypointTracker::WaypointTracker(const WaypointTrackerParams& params, std::vector<PathPoint> path)
    : params_(params), path_(std::move(path))
{
  params_.validate();
  if (path_.empty()) throw ConfigError("waypoint tracker: the path has no waypoint");
}

namespace
{

/// Parameter in [0, 1] of the point of segment a-b nearest to p.
double project(const PathPoint& a, const PathPoint& b, double px, double py)
{
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double len2 = dx * dx + dy * dy;
  if (len2 < 1e-12) return 1.0;
  return std::clamp(((px - a.x_m) * dx + (py - a.y_m) * dy) / len2, 0.0, 1.0);
}

}  // namespace

PathPoint WaypointTracker::lookaheadPoint(const mrpt::math::TPose2D& pose)
{
  if (path_.size() == 1) return path_.front();
  // Move on to the next segment once the robot is past the end of the current one.
  while (segment_ + 2 < path_.size() &&
         project(path_[segment_], path_[segment_ + 1], pose.x, pose.y) >= 1.0) {
    ++segment_;
  }
  const PathPoint& a = path_[segment_];
  const PathPoint& b = path_[segment_ + 1];
  const double u = project(a, b, pose.x, pose.y);
  // Walk lookahead_m along the path from the projection.
  double remaining = params_.lookahead_m;
  PathPoint from{a.x_m + u * (b.x_m - a.x_m), a.y_m + u * (b.y_m - a.y_m)};
  for (std::size_t i = segment_ + 1; i < path_.size(); ++i) {
    const double len = std::hypot(path_[i].x_m - from.x_m, path_[i].y_m - from.y_m);
    if (len >= remaining) {
      const double f = remaining / len;
      return PathPoint{from.x_m + f * (path_[i].x_m - from.x_m),
                       from.y_m + f * (path_[i].y_m - from.y_m)};
    }
    remaining -= len;
    from = path_[i];
  }
  return path_.back();
}

BodyTwist WaypointTracker::command(const mrpt::math::TPose2D& pose)
{
  if (done_) return {};
  const PathPoint& goal = path_.back();
  const double to_goal = std::hypot(goal.x_m - pose.x, goal.y_m - pose.y);
  if (to_goal <= params_.goal_tolerance_m) {
    done_ = true;
    return {};
  }
  const PathPoint target = lookaheadPoint(pose);
  // The pursued point in base_link.
  const double dx = target.x_m - pose.x, dy = target.y_m - pose.y;
  const double c = std::cos(pose.phi), s = std::sin(pose.phi);
  const double xl = c * dx + s * dy, yl = -s * dx + c * dy;
  const double bearing = std::atan2(yl, xl);
  BodyTwist twist;
  if (std::abs(bearing) > params_.turn_in_place_rad) {
    twist.angular_radps = std::copysign(params_.max_angular_radps, bearing);
    return twist;
  }
  const double l2 = std::max(1e-6, xl * xl + yl * yl);
  const double curvature = 2.0 * yl / l2;
  double v = params_.speed_mps * std::min(1.0, to_goal / params_.slow_down_distance_m);
  v = std::max(v, 0.05);
  // Keep the turn rate within its limit by slowing down, so the arc is kept.
  if (std::abs(v * curvature) > params_.max_angular_radps) {
    v = params_.max_angular_radps / std::abs(curvature);
  }
  twist.linear_mps = v;
  twist.angular_radps = v * curvature;
  return twist;
}

}  // namespace rfid_stereo_nav::core
