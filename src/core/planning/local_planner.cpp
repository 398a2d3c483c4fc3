#include "rfid_stereo_nav/core/planning/local_planner.h"

#include "rfid_stereo_nav/core/common/angles.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/planning/dubins_segment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

namespace rfid_stereo_nav::core
{

void LocalPlannerParams::validate() const
{
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw ConfigError(std::string("local planner: ") + name + " must be > 0");
    }
  };
  positive(robot_radius_m, "robot_radius_m");
  positive(turning_radius_m, "turning_radius_m");
  positive(planning_time_s, "planning_time_s");
  positive(rejoin_distance_m, "rejoin_distance_m");
  positive(interpolation_step_m, "interpolation_step_m");
  positive(nominal_speed_mps, "nominal_speed_mps");
  if (!(clearance_margin_m >= 0.0) || !std::isfinite(clearance_margin_m)) {
    throw ConfigError("local planner: clearance_margin_m must be >= 0");
  }
  if (!(prediction_slack_s >= 0.0) || !std::isfinite(prediction_slack_s)) {
    throw ConfigError("local planner: prediction_slack_s must be >= 0");
  }
  if (!(timing_slack_s >= 0.0) || !std::isfinite(timing_slack_s)) {
    throw ConfigError("local planner: timing_slack_s must be >= 0");
  }
}

SweepParams LocalPlannerParams::sweep(double step_m) const
{
  SweepParams s;
  s.robot_radius_m = robot_radius_m;
  s.clearance_margin_m = clearance_margin_m;
  s.step_m = step_m;
  s.nominal_speed_mps = nominal_speed_mps;
  s.time_slack_s = timing_slack_s;
  return s;
}

const char* toString(LocalPlanResult::Status status)
{
  switch (status) {
    case LocalPlanResult::kDirect:
      return "direct";
    case LocalPlanResult::kPlanned:
      return "planned";
    case LocalPlanResult::kNoRoute:
      return "no_route";
    case LocalPlanResult::kStartInCollision:
      return "start_in_collision";
    case LocalPlanResult::kGoalInCollision:
      return "goal_in_collision";
    case LocalPlanResult::kBadInput:
      return "bad_input";
  }
  return "unknown";
}

std::vector<PathPoint> toPathPoints(const std::vector<mrpt::math::TPose2D>& poses)
{
  std::vector<PathPoint> points;
  points.reserve(poses.size());
  for (const auto& p : poses) points.push_back(PathPoint{p.x, p.y});
  return points;
}

namespace
{

/// A first detour segment that turns more than this in all [rad] loops round: the base could
/// have turned on the spot instead.
constexpr double kLoopTurnRad = 0.75 * M_PI;

/// The heading change summed along @p poses [rad].
double totalTurnRad(const std::vector<mrpt::math::TPose2D>& poses)
{
  double turn = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i)
    turn += std::abs(wrapAngle(poses[i].phi - poses[i - 1].phi));
  return turn;
}

/// A polyline with the arc length at each vertex.
class Polyline
{
 public:
  explicit Polyline(std::vector<PathPoint> points) : points_(std::move(points))
  {
    arc_.assign(points_.size(), 0.0);
    for (std::size_t i = 1; i < points_.size(); ++i) {
      arc_[i] = arc_[i - 1] + std::hypot(points_[i].x_m - points_[i - 1].x_m,
                                         points_[i].y_m - points_[i - 1].y_m);
    }
  }

  const std::vector<PathPoint>& points() const { return points_; }
  double arc(std::size_t i) const { return arc_[i]; }
  double length() const { return arc_.empty() ? 0.0 : arc_.back(); }

  /// The pose at arc length @p s (clamped), heading along the segment it lies on.
  mrpt::math::TPose2D poseAt(double s) const
  {
    s = std::clamp(s, 0.0, length());
    std::size_t i = 0;
    while (i + 2 < points_.size() && arc_[i + 1] <= s) ++i;
    const PathPoint& a = points_[i];
    const PathPoint& b = points_[std::min(i + 1, points_.size() - 1)];
    const double len = arc_[std::min(i + 1, points_.size() - 1)] - arc_[i];
    const double f = len > 0.0 ? (s - arc_[i]) / len : 0.0;
    return {a.x_m + f * (b.x_m - a.x_m), a.y_m + f * (b.y_m - a.y_m),
            std::atan2(b.y_m - a.y_m, b.x_m - a.x_m)};
  }

  /// Arc length of the point of the polyline nearest to (x, y).
  double project(double x, double y) const
  {
    double best_d = std::numeric_limits<double>::infinity(), best_s = 0.0;
    for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
      const PathPoint& a = points_[i];
      const PathPoint& b = points_[i + 1];
      const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
      const double len2 = dx * dx + dy * dy;
      const double u =
          len2 > 0.0 ? std::clamp(((x - a.x_m) * dx + (y - a.y_m) * dy) / len2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(x - a.x_m - u * dx, y - a.y_m - u * dy);
      if (d < best_d) {
        best_d = d;
        best_s = arc_[i] + u * (arc_[i + 1] - arc_[i]);
      }
    }
    return best_s;
  }

  /// The polyline from arc length @p s on: the point there, then the later vertices.
  std::vector<PathPoint> tail(double s) const
  {
    const mrpt::math::TPose2D p = poseAt(s);
    std::vector<PathPoint> out{PathPoint{p.x, p.y}};
    for (std::size_t i = 0; i < points_.size(); ++i) {
      if (arc_[i] > s + 1e-9) out.push_back(points_[i]);
    }
    return out;
  }

 private:
  std::vector<PathPoint> points_;
  std::vector<double> arc_;
};

bool finitePose(const mrpt::math::TPose2D& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.phi);
}

/// Appends the vertices of @p points after the first as poses heading along their segments.
void appendVertices(const std::vector<PathPoint>& points, std::vector<mrpt::math::TPose2D>& out)
{
  for (std::size_t i = 1; i < points.size(); ++i) {
    const PathPoint& from = points[i - 1];
    const PathPoint& at = points[i];
    double heading = std::atan2(at.y_m - from.y_m, at.x_m - from.x_m);
    if (i + 1 < points.size()) {
      heading = std::atan2(points[i + 1].y_m - at.y_m, points[i + 1].x_m - at.x_m);
    }
    out.emplace_back(at.x_m, at.y_m, heading);
  }
}

double polylineLength(const std::vector<mrpt::math::TPose2D>& poses)
{
  double len = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    len += std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y);
  }
  return len;
}

/// The strips' bounding box cut down to the route up to @p rejoin_s and some room around it:
/// the search need not sample the whole corridor.
PlanningBox searchBox(const Polyline& line, double rejoin_s,
                      const std::vector<CorridorStrip>& strips)
{
  constexpr double kRoom_m = 1.5;
  PlanningBox route{
      std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const auto add = [&route](double x, double y) {
    route.min_x_m = std::min(route.min_x_m, x - kRoom_m);
    route.min_y_m = std::min(route.min_y_m, y - kRoom_m);
    route.max_x_m = std::max(route.max_x_m, x + kRoom_m);
    route.max_y_m = std::max(route.max_y_m, y + kRoom_m);
  };
  for (std::size_t i = 0; i < line.points().size() && line.arc(i) < rejoin_s; ++i) {
    add(line.points()[i].x_m, line.points()[i].y_m);
  }
  const mrpt::math::TPose2D end = line.poseAt(rejoin_s);
  add(end.x, end.y);
  PlanningBox free = route;
  free.min_x_m = free.min_y_m = std::numeric_limits<double>::infinity();
  free.max_x_m = free.max_y_m = -std::numeric_limits<double>::infinity();
  for (const CorridorStrip& s : strips) {
    for (const PathPoint& p : {s.from, s.to}) {
      free.min_x_m = std::min(free.min_x_m, p.x_m - s.half_width_m);
      free.min_y_m = std::min(free.min_y_m, p.y_m - s.half_width_m);
      free.max_x_m = std::max(free.max_x_m, p.x_m + s.half_width_m);
      free.max_y_m = std::max(free.max_y_m, p.y_m + s.half_width_m);
    }
  }
  return PlanningBox{std::max(route.min_x_m, free.min_x_m), std::max(route.min_y_m, free.min_y_m),
                     std::min(route.max_x_m, free.max_x_m), std::min(route.max_y_m, free.max_y_m)};
}

LocalPlanResult fail(LocalPlanResult r, LocalPlanResult::Status status, std::string detail)
{
  r.status = status;
  r.path.clear();
  r.detail = std::move(detail);
  return r;
}

/// Why a plan cannot be made at all: its status and the detail.
struct Refusal
{
  LocalPlanResult::Status status;
  std::string detail;
};

/// kBadInput when @p start, @p route or the free space cannot be planned in.
std::optional<Refusal> checkInput(const mrpt::math::TPose2D& start,
                                  const std::vector<PathPoint>& route,
                                  const std::vector<CorridorStrip>& strips,
                                  const std::vector<CircularObstacle>& obstacles)
{
  if (route.empty()) return Refusal{LocalPlanResult::kBadInput, "the route is empty"};
  if (!finitePose(start))
    return Refusal{LocalPlanResult::kBadInput, "the start pose is not finite"};
  for (std::size_t i = 0; i < route.size(); ++i) {
    if (!std::isfinite(route[i].x_m) || !std::isfinite(route[i].y_m)) {
      return Refusal{LocalPlanResult::kBadInput,
                     "route point " + std::to_string(i) + " is not finite"};
    }
  }
  if (const std::string bad = checkFreeSpace(strips, obstacles); !bad.empty())
    return Refusal{LocalPlanResult::kBadInput, bad};
  return std::nullopt;
}

/// kStartInCollision or kGoalInCollision when the start, or the route's end, lacks the
/// clearance @p required [m].
std::optional<Refusal> checkEnds(const mrpt::math::TPose2D& start,
                                 const std::vector<PathPoint>& route,
                                 const std::vector<CorridorStrip>& strips,
                                 const std::vector<CircularObstacle>& obstacles, double required)
{
  // The search's own start check (dubins_segment.h) asks for the pad as well.
  if (clearance(start.x, start.y, strips, obstacles, 0.0) < required + kDubinsClearancePadM) {
    return Refusal{LocalPlanResult::kStartInCollision,
                   "the start pose is closer than robot_radius_m + clearance_margin_m to a wall "
                   "or an obstacle"};
  }
  std::vector<CircularObstacle> standing;
  std::copy_if(obstacles.begin(), obstacles.end(), std::back_inserter(standing),
               [](const CircularObstacle& o) { return !o.moving(); });
  if (clearance(route.back().x_m, route.back().y_m, strips, standing, 0.0) < required) {
    return Refusal{LocalPlanResult::kGoalInCollision,
                   "the route's end is closer than robot_radius_m + clearance_margin_m to a wall "
                   "or a standing obstacle"};
  }
  return std::nullopt;
}

/// The drive ahead: from @p start to the route's first point (unless there already), on.
std::vector<PathPoint> driveAhead(const mrpt::math::TPose2D& start,
                                  const std::vector<PathPoint>& route)
{
  std::vector<PathPoint> ahead{PathPoint{start.x, start.y}};
  for (const PathPoint& p : route) {
    if (std::hypot(p.x_m - ahead.back().x_m, p.y_m - ahead.back().y_m) > 1e-6) ahead.push_back(p);
  }
  return ahead;
}

/// Where a detour around what @p check found on @p line (the drive ahead, its first point
/// reached at @p here_time_s) rejoins it: its arc length [m], and what it passes, in words.
struct Rejoin
{
  double arc_m = 0.0;
  std::string what;
};

/**
 * Past the blocking obstacle's circle (where it is predicted when the robot gets there) or the
 * wall the line runs too close to, plus rejoin_distance_m, moved on by interpolation_step_m
 * while that point lacks the clearance @p required, at most to the line's end.
 */
Rejoin rejoinPast(const Polyline& line, const PathCheck& check, double here_time_s,
                  const std::vector<CorridorStrip>& strips,
                  const std::vector<CircularObstacle>& obstacles, const LocalPlannerParams& params,
                  double required)
{
  const std::vector<PathPoint>& ahead = line.points();
  double past_s = check.first_violation_arc_m;
  std::string what = "a wall";
  if (check.blocking_obstacle) {
    const CircularObstacle& o = obstacles[*check.blocking_obstacle];
    const PathPoint c =
        o.centreAt(here_time_s + check.first_violation_arc_m / params.nominal_speed_mps);
    past_s = std::max(past_s, line.project(c.x_m, c.y_m) + o.avoidanceRadius());
    what = "obstacle '" + o.id + "'";
  } else if (ahead.size() > 1 &&
             past_s < std::hypot(ahead[1].x_m - ahead[0].x_m, ahead[1].y_m - ahead[0].y_m)) {
    // A wall across the way from the robot to the route (it stands off the route, in a side
    // branch after making way): that straight line is no route, so rejoin on the route
    // itself rather than on the line past the wall's corner.
    past_s = std::hypot(ahead[1].x_m - ahead[0].x_m, ahead[1].y_m - ahead[0].y_m);
  }
  double rejoin_s = past_s + params.rejoin_distance_m;
  while (rejoin_s < line.length()) {
    const mrpt::math::TPose2D p = line.poseAt(rejoin_s);
    const double t = here_time_s + rejoin_s / params.nominal_speed_mps;
    if (clearance(p.x, p.y, strips, obstacles, t) >= required) break;
    rejoin_s += params.interpolation_step_m;
  }
  return Rejoin{std::min(rejoin_s, line.length()), what};
}

}  // namespace

LocalPlanResult planAroundObstacles(const mrpt::math::TPose2D& start,
                                    const std::vector<PathPoint>& route,
                                    const std::vector<CorridorStrip>& strips,
                                    const std::vector<CircularObstacle>& obstacles,
                                    const LocalPlannerParams& params)
{
  params.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed_s = [&t0] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  LocalPlanResult result;
  const auto finish = [&](LocalPlanResult::Status status, std::string detail) {
    result.planning_time_s = elapsed_s();
    return fail(result, status, std::move(detail));
  };
  if (std::optional<Refusal> bad = checkInput(start, route, strips, obstacles))
    return finish(bad->status, std::move(bad->detail));
  const SweepParams sweep = params.sweep();
  const double required = sweep.required();
  if (std::optional<Refusal> bad = checkEnds(start, route, strips, obstacles, required))
    return finish(bad->status, std::move(bad->detail));

  std::vector<PathPoint> ahead = driveAhead(start, route);
  std::vector<mrpt::math::TPose2D> path{start};
  mrpt::math::TPose2D here = start;
  double here_time_s = 0.0;
  bool planned = false;
  bool reached_end = false;
  // One round per obstacle, one for a wall across the way to the route, and the last check.
  for (std::size_t round = 0; round <= obstacles.size() + 1 && !reached_end; ++round) {
    SweepParams timed = sweep;
    timed.start_time_s = here_time_s;
    const PathCheck check = checkPath(ahead, strips, obstacles, timed);
    if (check.passes) {
      appendVertices(ahead, path);
      reached_end = true;
      break;
    }
    const Polyline line(ahead);
    const Rejoin rejoin = rejoinPast(line, check, here_time_s, strips, obstacles, params, required);
    const mrpt::math::TPose2D rejoin_pose = line.poseAt(rejoin.arc_m);
    const double budget_s = params.planning_time_s - elapsed_s();
    if (budget_s <= 0.0) {
      return finish(LocalPlanResult::kNoRoute,
                    "planning_time_s used up before passing " + rejoin.what);
    }
    const PlanningBox box = searchBox(line, rejoin.arc_m, strips);
    DubinsSegment segment =
        planDubinsSegment(here, rejoin_pose, here_time_s, budget_s, box, strips, obstacles, params);
    if (round == 0 && (!segment.found || totalTurnRad(segment.poses) > kLoopTurnRad)) {
      // The base turns on the spot (a disc sweeps nothing new doing so): from a heading the
      // detour would loop round from (the robot turned to look at something, or backed away),
      // it first turns to the way it rejoins the route. The path's first point stays the
      // robot's; the tracker turns in place when the path leaves it far off the heading.
      const mrpt::math::TPose2D turned{here.x, here.y, rejoin_pose.phi};
      const double left_s = params.planning_time_s - elapsed_s();
      if (left_s > 0.0) {
        DubinsSegment straight = planDubinsSegment(turned, rejoin_pose, here_time_s, left_s, box,
                                                   strips, obstacles, params);
        // Turning on the spot sweeps nothing: only the driven turns are compared.
        if (straight.found &&
            (!segment.found || totalTurnRad(straight.poses) < totalTurnRad(segment.poses)))
          segment = std::move(straight);
      }
    }
    if (!segment.found) {
      return finish(LocalPlanResult::kNoRoute,
                    "no route around " + rejoin.what + ": " + segment.detail);
    }
    path.insert(path.end(), segment.poses.begin() + 1, segment.poses.end());
    here_time_s += polylineLength(segment.poses) / params.nominal_speed_mps;
    here = rejoin_pose;
    planned = true;
    ahead = line.tail(rejoin.arc_m);
    if (rejoin.arc_m >= line.length()) reached_end = true;
  }
  if (!reached_end) return finish(LocalPlanResult::kNoRoute, "more blockings than obstacles");

  // Never hand out a path that collides: every returned pose and the chords between them.
  const PathCheck verified = checkPath(toPathPoints(path), strips, obstacles, sweep);
  if (!verified.passes) {
    return finish(LocalPlanResult::kNoRoute, "the planned path failed verification at arc length " +
                                                 std::to_string(verified.first_violation_arc_m) +
                                                 " m");
  }
  result.status = planned ? LocalPlanResult::kPlanned : LocalPlanResult::kDirect;
  result.path = std::move(path);
  result.min_clearance_m = verified.min_clearance_m;
  result.planning_time_s = elapsed_s();
  return result;
}

double passageWidthBeside(const CircularObstacle& obstacle,
                          const std::vector<CorridorStrip>& strips,
                          const std::vector<CircularObstacle>& obstacles)
{
  if (strips.empty()) return 0.0;
  const CorridorStrip* deepest = &strips[deepestStrip(obstacle.x_m, obstacle.y_m, strips)];
  const double dx = deepest->to.x_m - deepest->from.x_m, dy = deepest->to.y_m - deepest->from.y_m;
  const double len = std::hypot(dx, dy);
  const double ux = dx / len, uy = dy / len;  // along the strip; across it is (-uy, ux)
  const double along =
      (obstacle.x_m - deepest->from.x_m) * ux + (obstacle.y_m - deepest->from.y_m) * uy;
  const double cx = deepest->from.x_m + along * ux, cy = deepest->from.y_m + along * uy;
  constexpr int kSamples = 400;
  double widest_m = 0.0;
  for (int k = 0; k <= kSamples; ++k) {
    const double a = deepest->half_width_m * (2.0 * k / kSamples - 1.0);
    widest_m =
        std::max(widest_m, 2.0 * clearance(cx - a * uy, cy + a * ux, strips, obstacles, 0.0));
  }
  return widest_m;
}

namespace
{

/// When no route passes even at r alone: the standing obstacle the route meets first and the
/// widest gap beside it, if that is narrower than the robot's disc and margins; else empty.
std::string tooNarrow(const mrpt::math::TPose2D& start, const std::vector<PathPoint>& route,
                      const std::vector<CorridorStrip>& strips,
                      const std::vector<CircularObstacle>& obstacles,
                      const LocalPlannerParams& params)
{
  std::vector<CircularObstacle> standing;
  for (const CircularObstacle& o : withErrorFraction(obstacles, 0.0))
    if (!o.moving()) standing.push_back(o);
  const std::optional<std::size_t> first =
      firstBlockingObstacle(driveAhead(start, route), strips, standing, params.sweep());
  if (!first) return {};
  const double width_m = passageWidthBeside(standing[*first], strips, standing);
  const double needed_m = 2.0 * params.sweep().required();
  if (width_m >= needed_m) return {};
  char text[200];
  std::snprintf(text, sizeof text,
                "too narrow: the widest gap beside '%s' is %.2f m, the robot needs %.2f m",
                standing[*first].id.c_str(), width_m, needed_m);
  return text;
}

}  // namespace

MarginPlanResult planWithLargestMargin(const mrpt::math::TPose2D& start,
                                       const std::vector<PathPoint>& route,
                                       const std::vector<CorridorStrip>& strips,
                                       const std::vector<CircularObstacle>& obstacles,
                                       const LocalPlannerParams& params,
                                       const std::vector<double>& fractions)
{
  MarginPlanResult r;
  r.plan = planAroundObstacles(start, route, strips, obstacles, params);
  for (const double f : fractions) {
    if (r.plan.status != LocalPlanResult::kNoRoute &&
        r.plan.status != LocalPlanResult::kGoalInCollision &&
        r.plan.status != LocalPlanResult::kStartInCollision)
      break;
    // Only standing obstacles' posteriors: a walker's error is where they may really be.
    r.plan = planAroundObstacles(start, route, strips, withErrorFraction(obstacles, f), params);
    r.error_fraction = f;
  }
  const double wall = wallClearance(start.x, start.y, strips);
  const double start_required = params.sweep().required() + kDubinsClearancePadM;
  // What a start keeps below the clearance it has, so that the search takes it [m].
  constexpr double kStartSlackM = 0.002;
  if (r.plan.status == LocalPlanResult::kStartInCollision && wall < start_required &&
      wall > params.robot_radius_m + kDubinsClearancePadM + kStartSlackM) {
    // A detour or the pose's error left the robot nearer a wall than the margin, not touching
    // it: it may leave with the margin it has (every later point keeps the full one only as
    // far as the plan's check allows), rather than stand there for good. Only millimetres are
    // kept back: a robot 1.5 cm off the wall must still find that margin.
    LocalPlannerParams closer = params;
    closer.clearance_margin_m = wall - params.robot_radius_m - kDubinsClearancePadM - kStartSlackM;
    MarginPlanResult out =
        planWithLargestMargin(start, route, strips, obstacles, closer, fractions);
    out.reduced_wall_margin = true;
    return out;
  }
  if (r.plan.status == LocalPlanResult::kStartInCollision && wall >= start_required) {
    // The robot stands where it is, so no obstacle can be there: an estimate that says so is
    // off. Each circle around the start shrinks until the start just has its clearance.
    std::vector<CircularObstacle> shrunk = obstacles;
    for (CircularObstacle& o : shrunk) {
      // A walker can be there: they walked up to the robot (it makes way instead).
      if (o.moving()) continue;
      o.position_error_m = 0.0;
      const double d = std::hypot(start.x - o.x_m, start.y - o.y_m);
      const double room = d - start_required - 0.02;
      if (footprintDistance(start.x, start.y, o, 0.0) < start_required + 0.02) {
        // The circle alone, shrunk: the box it was cut by holds the start too.
        o.box = {};
        o.radius_m = std::max(0.0, std::min(o.radius_m, room));
        r.shrunk_at_start.push_back(o.id);
      }
    }
    r.plan = planAroundObstacles(start, route, strips, shrunk, params);
    r.error_fraction = 0.0;
  }
  if (r.plan.status == LocalPlanResult::kNoRoute) {
    r.too_narrow = tooNarrow(start, route, strips, obstacles, params);
    if (!r.too_narrow.empty()) r.plan.detail = r.too_narrow + " (" + r.plan.detail + ")";
  }
  return r;
}

bool stillValid(const std::vector<mrpt::math::TPose2D>& remaining_path,
                const std::vector<CircularObstacle>& obstacles,
                const std::vector<CorridorStrip>& strips, const LocalPlannerParams& params)
{
  params.validate();
  return checkPath(toPathPoints(remaining_path), strips, obstacles, params.sweep()).passes;
}

}  // namespace rfid_stereo_nav::core
