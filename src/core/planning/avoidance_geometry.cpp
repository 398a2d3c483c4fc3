#include "rfid_stereo_nav/core/planning/avoidance_geometry.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace rfid_stereo_nav::core
{

namespace
{

double segmentDistance(double px, double py, const PathPoint& a, const PathPoint& b)
{
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double len2 = dx * dx + dy * dy;
  const double u =
      len2 < 1e-18 ? 0.0 : std::clamp(((px - a.x_m) * dx + (py - a.y_m) * dy) / len2, 0.0, 1.0);
  return std::hypot(px - a.x_m - u * dx, py - a.y_m - u * dy);
}

bool finite(std::initializer_list<double> values)
{
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

std::vector<CircularObstacle> withErrorFraction(std::vector<CircularObstacle> obstacles,
                                                double fraction)
{
  for (CircularObstacle& o : obstacles) {
    if (o.moving()) continue;
    o.position_error_m *= fraction;
    o.box.error_length_m *= fraction;
    o.box.error_width_m *= fraction;
  }
  return obstacles;
}

std::vector<CorridorStrip> stripsOf(const TopologicalMap& map)
{
  std::vector<CorridorStrip> strips;
  for (const TopoCorridor& c : map.corridors())
    strips.push_back(CorridorStrip{c.from, c.to, c.half_width_m});
  return strips;
}

std::string checkFreeSpace(const std::vector<CorridorStrip>& strips,
                           const std::vector<CircularObstacle>& obstacles)
{
  if (strips.empty()) return "no corridor strip: the free space is empty";
  for (std::size_t i = 0; i < strips.size(); ++i) {
    const CorridorStrip& s = strips[i];
    if (!finite({s.from.x_m, s.from.y_m, s.to.x_m, s.to.y_m, s.half_width_m}) ||
        !(s.half_width_m > 0.0) ||
        std::hypot(s.to.x_m - s.from.x_m, s.to.y_m - s.from.y_m) < 1e-6) {
      return "strip " + std::to_string(i) +
             ": coordinates must be finite, from and to distinct, half_width_m > 0";
    }
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const CircularObstacle& o = obstacles[i];
    if (!finite({o.x_m, o.y_m, o.radius_m, o.position_error_m, o.vx_mps, o.vy_mps}) ||
        o.radius_m < 0.0 || o.position_error_m < 0.0) {
      return "obstacle " + std::to_string(i) + " ('" + o.id +
             "'): values must be finite, radius_m and position_error_m >= 0";
    }
  }
  return {};
}

double stripClearance(double x_m, double y_m, const CorridorStrip& s)
{
  const double dx = s.to.x_m - s.from.x_m, dy = s.to.y_m - s.from.y_m;
  const double len = std::hypot(dx, dy);
  const double along = ((x_m - s.from.x_m) * dx + (y_m - s.from.y_m) * dy) / len;
  const double across = std::abs((y_m - s.from.y_m) * dx - (x_m - s.from.x_m) * dy) / len;
  return std::min({s.half_width_m - across, along, len - along});
}

double wallClearance(double x_m, double y_m, const std::vector<CorridorStrip>& strips)
{
  double best = -std::numeric_limits<double>::infinity();
  for (const CorridorStrip& s : strips) best = std::max(best, stripClearance(x_m, y_m, s));
  return best;
}

std::size_t deepestStrip(double x_m, double y_m, const std::vector<CorridorStrip>& strips)
{
  std::size_t deepest = 0;
  for (std::size_t i = 1; i < strips.size(); ++i)
    if (stripClearance(x_m, y_m, strips[i]) > stripClearance(x_m, y_m, strips[deepest]))
      deepest = i;
  return deepest;
}

std::function<bool(double, double)> insideStrips(std::vector<CorridorStrip> strips)
{
  return [strips = std::move(strips)](double x_m, double y_m) {
    return wallClearance(x_m, y_m, strips) >= 0.0;
  };
}

PathPoint nearestFreePoint(double x_m, double y_m, const std::vector<CorridorStrip>& strips,
                           double inset_m)
{
  PathPoint best{x_m, y_m};
  double best_m = std::numeric_limits<double>::infinity();
  for (const CorridorStrip& s : strips) {
    const double dx = s.to.x_m - s.from.x_m, dy = s.to.y_m - s.from.y_m;
    const double len = std::hypot(dx, dy);
    const double ux = dx / len, uy = dy / len;
    const double rx = x_m - s.from.x_m, ry = y_m - s.from.y_m;
    const double end = std::min(inset_m, 0.5 * len), side = std::max(0.0, s.half_width_m - inset_m);
    const double along = std::clamp(rx * ux + ry * uy, end, len - end);
    const double across = std::clamp(-rx * uy + ry * ux, -side, side);
    const PathPoint q{s.from.x_m + along * ux - across * uy, s.from.y_m + along * uy + across * ux};
    const double d = std::hypot(q.x_m - x_m, q.y_m - y_m);
    if (d < best_m) {
      best_m = d;
      best = q;
    }
  }
  return best;
}

namespace
{

/// Signed distance from (x, y) to @p obstacle's box, its half sides grown by @p grow_length_m
/// and @p grow_width_m, centred where the obstacle is at @p time_s [m].
double boxDistance(double x_m, double y_m, const CircularObstacle& obstacle, double time_s,
                   double grow_length_m, double grow_width_m)
{
  const PathPoint c = obstacle.centreAt(time_s);
  const FootprintBox& b = obstacle.box;
  const double cy = std::cos(b.yaw_rad), sy = std::sin(b.yaw_rad);
  const double u =
      std::abs((x_m - c.x_m) * cy + (y_m - c.y_m) * sy) - b.half_length_m - grow_length_m;
  const double v =
      std::abs(-(x_m - c.x_m) * sy + (y_m - c.y_m) * cy) - b.half_width_m - grow_width_m;
  return u > 0.0 || v > 0.0 ? std::hypot(std::max(u, 0.0), std::max(v, 0.0)) : std::max(u, v);
}

}  // namespace

double footprintDistance(double x_m, double y_m, const CircularObstacle& obstacle, double time_s)
{
  const PathPoint c = obstacle.centreAt(time_s);
  const double circle = std::hypot(x_m - c.x_m, y_m - c.y_m) - obstacle.radius_m;
  if (obstacle.moving() || !obstacle.box.known()) return circle;
  return std::max(circle, boxDistance(x_m, y_m, obstacle, time_s, 0.0, 0.0));
}

double obstacleClearance(double x_m, double y_m, const CircularObstacle& obstacle, double time_s)
{
  const PathPoint c = obstacle.centreAt(time_s);
  const double circle = std::hypot(x_m - c.x_m, y_m - c.y_m) - obstacle.avoidanceRadius();
  if (obstacle.moving() || !obstacle.box.known()) return circle;
  const FootprintBox& b = obstacle.box;
  return std::max(circle,
                  boxDistance(x_m, y_m, obstacle, time_s, b.error_length_m, b.error_width_m));
}

double sweptObstacleClearance(double x_m, double y_m, const CircularObstacle& obstacle,
                              double from_s, double to_s)
{
  if (!obstacle.moving()) return obstacleClearance(x_m, y_m, obstacle, from_s);
  return segmentDistance(x_m, y_m, obstacle.centreAt(from_s), obstacle.centreAt(to_s)) -
         obstacle.avoidanceRadius();
}

double clearance(double x_m, double y_m, const std::vector<CorridorStrip>& strips,
                 const std::vector<CircularObstacle>& obstacles, double time_s)
{
  double best = wallClearance(x_m, y_m, strips);
  for (const CircularObstacle& o : obstacles) {
    best = std::min(best, obstacleClearance(x_m, y_m, o, time_s));
  }
  return best;
}

void SweepParams::validate() const
{
  if (!(robot_radius_m > 0.0) || !std::isfinite(robot_radius_m)) {
    throw ConfigError("sweep: robot_radius_m must be > 0");
  }
  if (!(clearance_margin_m >= 0.0) || !std::isfinite(clearance_margin_m)) {
    throw ConfigError("sweep: clearance_margin_m must be >= 0");
  }
  if (!(step_m > 0.0) || !std::isfinite(step_m)) throw ConfigError("sweep: step_m must be > 0");
  if (!(nominal_speed_mps > 0.0) || !std::isfinite(nominal_speed_mps)) {
    throw ConfigError("sweep: nominal_speed_mps must be > 0");
  }
  if (!std::isfinite(start_time_s)) throw ConfigError("sweep: start_time_s must be finite");
  if (!(time_slack_s >= 0.0) || !std::isfinite(time_slack_s))
    throw ConfigError("sweep: time_slack_s must be >= 0");
}

PathCheck checkPath(const std::vector<PathPoint>& path, const std::vector<CorridorStrip>& strips,
                    const std::vector<CircularObstacle>& obstacles, const SweepParams& sweep)
{
  sweep.validate();
  PathCheck check;
  check.min_clearance_m = std::numeric_limits<double>::infinity();
  const double required = sweep.required();
  const auto sample = [&](double x, double y, double arc_m) {
    const double t = sweep.start_time_s + arc_m / sweep.nominal_speed_mps;
    const double wall = wallClearance(x, y, strips);
    double worst = wall;
    bool violated = wall < required;
    check.too_close_to_wall = check.too_close_to_wall || violated;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const double c =
          sweep.time_slack_s > 0.0
              ? sweptObstacleClearance(x, y, obstacles[i],
                                       std::max(sweep.start_time_s, t - sweep.time_slack_s),
                                       t + sweep.time_slack_s)
              : obstacleClearance(x, y, obstacles[i], t);
      worst = std::min(worst, c);
      if (c < required) {
        violated = true;
        if (!check.blocking_obstacle) check.blocking_obstacle = i;
      }
    }
    check.min_clearance_m = std::min(check.min_clearance_m, worst);
    if (violated && check.passes) {
      check.passes = false;
      check.first_violation_arc_m = arc_m;
    }
  };
  if (path.empty()) return check;
  double arc = 0.0;
  sample(path.front().x_m, path.front().y_m, 0.0);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const PathPoint& a = path[i];
    const PathPoint& b = path[i + 1];
    const double len = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    const int n = std::max(1, static_cast<int>(std::ceil(len / sweep.step_m)));
    for (int k = 1; k <= n; ++k) {
      const double f = static_cast<double>(k) / n;
      sample(a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m), arc + f * len);
    }
    arc += len;
  }
  return check;
}

std::optional<std::size_t> firstBlockingObstacle(const std::vector<PathPoint>& path,
                                                 const std::vector<CorridorStrip>& strips,
                                                 const std::vector<CircularObstacle>& obstacles,
                                                 const SweepParams& sweep)
{
  return checkPath(path, strips, obstacles, sweep).blocking_obstacle;
}

bool pathPassesDirectly(const std::vector<PathPoint>& path,
                        const std::vector<CorridorStrip>& strips,
                        const std::vector<CircularObstacle>& obstacles, const SweepParams& sweep)
{
  return checkPath(path, strips, obstacles, sweep).passes;
}

}  // namespace rfid_stereo_nav::core
