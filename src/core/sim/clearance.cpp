#include "rfid_stereo_nav/core/sim/clearance.h"

#include <algorithm>
#include <cmath>

namespace rfid_stereo_nav::core
{

double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b)
{
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0.0 ? std::clamp(((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x_m - (a.x_m + t * dx), p.y_m - (a.y_m + t * dy));
}

double pointCircleDistance(const Point2& p, const Point2& centre, double radius_m)
{
  return std::hypot(p.x_m - centre.x_m, p.y_m - centre.y_m) - radius_m;
}

double pointRectangleDistance(const Point2& p, const Point2& centre, double yaw_rad,
                              double length_m, double width_m)
{
  // In the rectangle's own frame the problem is axis-aligned and symmetric: fold into the
  // first quadrant and compare with the half sides.
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double dx = p.x_m - centre.x_m, dy = p.y_m - centre.y_m;
  const double u = std::abs(c * dx + s * dy) - 0.5 * length_m;
  const double v = std::abs(-s * dx + c * dy) - 0.5 * width_m;
  if (u <= 0.0 && v <= 0.0) return std::max(u, v);
  return std::hypot(std::max(u, 0.0), std::max(v, 0.0));
}

double obstacleDistance(const Point2& p, const WorldObstacle& obstacle)
{
  const TagDescription& d = obstacle.description;
  const Point2 centre{obstacle.x_m, obstacle.y_m};
  if (d.footprint_length_m > 0.0 && d.footprint_width_m > 0.0) {
    return pointRectangleDistance(p, centre, obstacle.yaw_rad, d.footprint_length_m,
                                  d.footprint_width_m);
  }
  return pointCircleDistance(p, centre, d.radius_m);
}

const char* toString(ClearanceTarget target)
{
  switch (target) {
    case ClearanceTarget::kWall:
      return "wall";
    case ClearanceTarget::kObstacle:
      return "obstacle";
    case ClearanceTarget::kPerson:
      return "person";
    case ClearanceTarget::kNone:
      break;
  }
  return "none";
}

NearestThing nearestStatic(const World& world, const Point2& p)
{
  NearestThing best;
  // The id string is built once, for the winner: this runs for every ground-truth pose.
  std::size_t wall = world.walls.size();
  const WorldObstacle* obstacle = nullptr;
  for (std::size_t i = 0; i < world.walls.size(); ++i) {
    const double d = pointSegmentDistance(p, world.walls[i].from, world.walls[i].to);
    if (d < best.distance_m) {
      best.distance_m = d;
      wall = i;
    }
  }
  for (const WorldObstacle& o : world.obstacles) {
    const double d = obstacleDistance(p, o);
    if (d < best.distance_m) {
      best.distance_m = d;
      obstacle = &o;
    }
  }
  if (obstacle) {
    best.target = ClearanceTarget::kObstacle;
    best.id = obstacle->id;
  } else if (wall < world.walls.size()) {
    best.target = ClearanceTarget::kWall;
    best.id = "walls[" + std::to_string(wall) + "]";
  }
  return best;
}

}  // namespace rfid_stereo_nav::core
