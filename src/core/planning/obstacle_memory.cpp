#include "rfid_stereo_nav/core/planning/obstacle_memory.h"

#include <algorithm>

namespace rfid_stereo_nav::core
{

ObstacleMemory::ObstacleMemory(const NavigatorConfig& config, std::vector<CorridorStrip> strips)
    : timeout_s_(config.obstacle_timeout_s),
      max_area_m2_(config.max_obstacle_area_m2),
      max_error_m_(config.max_obstacle_error_m),
      strips_(std::move(strips))
{
  config.validate();
}

namespace
{

/// The smaller of two boxes by area; an unknown box is the largest.
FootprintBox tighter(const FootprintBox& a, const FootprintBox& b)
{
  if (!a.known()) return b;
  if (!b.known()) return a;
  const auto area = [](const FootprintBox& x) {
    return (x.half_length_m + x.error_length_m) * (x.half_width_m + x.error_width_m);
  };
  return area(a) <= area(b) ? a : b;
}

}  // namespace

ObstacleSize sizeFromMemory(const TagDescription& memory)
{
  return ObstacleSize{memory.radius_m, 0.5 * memory.footprint_length_m,
                      0.5 * memory.footprint_width_m};
}

void ObstacleMemory::onPosterior(const std::string& tag_id, const PositionEstimate& e,
                                 double area90_m2, const ObstacleSize& size, double time_s)
{
  auto it = known_.find(tag_id);
  // Stereo measured it more precisely: the posterior only refreshes it.
  if (it != known_.end() && it->second.by_stereo) {
    it->second.seen_s = std::max(it->second.seen_s, time_s);
    return;
  }
  // A wide posterior (first reads, or reads that contradict it) says that the tag is near,
  // not yet where to avoid.
  if (!(area90_m2 <= max_area_m2_) || !(radiusError(e) <= max_error_m_)) {
    known_.erase(tag_id);
    return;
  }
  // Obstacles stand in the corridors: the footprint's centre is at least half its narrower
  // side from a wall. The circle keeps its r_err (moved r inside, a wide circle closes the
  // corridor).
  PathPoint at{e.x_m, e.y_m};
  const double inset_m = std::max(0.0, size.halfNarrowerSideM());
  if (!strips_.empty() && wallClearance(e.x_m, e.y_m, strips_) < inset_m)
    at = nearestFreePoint(e.x_m, e.y_m, strips_, inset_m);
  CircularObstacle o{tag_id, at.x_m, at.y_m, size.radius_m, radiusError(e), 0, 0, {}};
  PositionEstimate moved = e;
  moved.x_m = at.x_m;
  moved.y_m = at.y_m;
  o.box = footprintBetweenWalls(size.half_length_m, size.half_width_m, moved, strips_);
  known_[tag_id] = Known{o, time_s, false};
}

void ObstacleMemory::onObstacleSeen(const std::string& tag_id, const PositionEstimate& e,
                                    const ObstacleSize& size, double yaw_rad, double yaw_sigma_rad,
                                    double time_s)
{
  CircularObstacle o{tag_id, e.x_m, e.y_m, size.radius_m, radiusError(e), 0, 0, {}};
  o.box = tighter(
      withPositionError(
          footprintWithin(size.half_length_m, size.half_width_m, yaw_rad, 2.0 * yaw_sigma_rad), e),
      footprintBetweenWalls(size.half_length_m, size.half_width_m, e, strips_));
  known_[tag_id] = Known{o, time_s, true};
}

std::vector<CircularObstacle> ObstacleMemory::obstacles(double time_s) const
{
  std::vector<CircularObstacle> out;
  for (const auto& [id, k] : known_)
    if (time_s - k.seen_s <= timeout_s_) out.push_back(k.circle);
  return out;
}

}  // namespace rfid_stereo_nav::core
