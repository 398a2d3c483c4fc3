// Local avoidance in the paper's corridor: around a chair on the route (paper Fig. 21) for many
// seeds, with clearance, curvature and the rejoin checked from the returned poses by the
// test's own geometry; a blocked corridor, a start or goal inside an obstacle, bad parameters;
// a walking person, and stillValid once the person steps onto the plan.
#include "rfid_stereo_nav/core/planning/local_planner.h"

#include "rfid_stereo_nav/core/planning/obstacle_memory.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/eval/navigation_trial.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;

namespace
{

constexpr double kHalfWidth_m = 1.165;  // maps/corridor.world.yaml
const std::vector<CorridorStrip> kCorridor{
    {PathPoint{-1.0, 0.0}, PathPoint{16.0, 0.0}, kHalfWidth_m}};
const std::vector<PathPoint> kRoute{{0.0, 0.0}, {10.0, 0.0}};
const TPose2D kStart(0.0, 0.0, 0.0);

CircularObstacle chair(double x, double y, double r_err)
{
  CircularObstacle c;
  c.id = "chair";
  c.x_m = x;
  c.y_m = y;
  c.radius_m = 0.32;
  c.position_error_m = r_err;
  return c;
}

/// The default parameters with a generous wall-clock budget: whether a plan is found must not
/// depend on how busy the machine is (the budget's speed is bench/avoidance_bench.cpp's).
LocalPlannerParams testParams()
{
  LocalPlannerParams p;
  p.planning_time_s = 1.0;
  return p;
}

double wrap(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}

/**
 * Smallest clearance along the polyline through @p path, sampled every 5 mm: to the corridor's
 * long walls (its ends are far from the route) and to each obstacle where it is when the robot
 * gets there at @p speed_mps. Written independently of the library's geometry.
 */
double sampledClearance(const std::vector<TPose2D>& path,
                        const std::vector<CircularObstacle>& obstacles, double speed_mps)
{
  double best = 1e9, arc = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y;
    const double len = std::hypot(dx, dy);
    const int n = std::max(1, static_cast<int>(std::ceil(len / 0.005)));
    for (int k = 0; k <= n; ++k) {
      const double f = static_cast<double>(k) / n;
      const double x = path[i].x + f * dx, y = path[i].y + f * dy;
      const double t = (arc + f * len) / speed_mps;
      best = std::min(best, kHalfWidth_m - std::abs(y));
      if (x < -1.0 || x > 16.0) best = -1.0;
      for (const CircularObstacle& o : obstacles) {
        const double ox = o.x_m + o.vx_mps * t, oy = o.y_m + o.vy_mps * t;
        best = std::min(best, std::hypot(x - ox, y - oy) - o.radius_m - o.position_error_m);
      }
    }
    arc += len;
  }
  return best;
}

/// Largest |dphi / ds| between consecutive poses [1/m], and the largest angle between a pose's
/// heading and the direction to the next pose [rad] (forward driving, no jumps).
struct Shape
{
  double max_curvature = 0.0;
  double max_heading_offset_rad = 0.0;
};

Shape shapeOf(const std::vector<TPose2D>& path)
{
  Shape s;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y;
    const double ds = std::hypot(dx, dy);
    if (ds < 1e-9) continue;
    s.max_curvature = std::max(s.max_curvature, std::abs(wrap(path[i + 1].phi - path[i].phi)) / ds);
    s.max_heading_offset_rad =
        std::max(s.max_heading_offset_rad, std::abs(wrap(std::atan2(dy, dx) - path[i].phi)));
  }
  return s;
}

/// Index of the first pose from which the path stays on the route (y = 0) to its end.
std::size_t rejoinIndex(const std::vector<TPose2D>& path)
{
  std::size_t i = path.size();
  while (i > 0 && std::abs(path[i - 1].y) < 1e-6) --i;
  return i;
}

double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

TEST(LocalPlanner, ChairWellOffTheRoutePassesDirectly)
{
  const LocalPlannerParams params = testParams();
  const LocalPlanResult r =
      planAroundObstacles(kStart, kRoute, kCorridor, {chair(5.0, 0.9, 0.02)}, params);
  ASSERT_EQ(r.status, LocalPlanResult::kDirect) << r.detail;
  ASSERT_EQ(r.path.size(), 2u);
  EXPECT_DOUBLE_EQ(r.path.back().x, 10.0);
  EXPECT_GE(sampledClearance(r.path, {chair(5.0, 0.9, 0.02)}, params.nominal_speed_mps), 0.3);
}

TEST(LocalPlanner, PlansAroundAChairOnTheRouteForEverySeed)
{
  LocalPlannerParams params = testParams();
  const double required = params.robot_radius_m + params.clearance_margin_m;
  const double max_curvature = 1.0 / params.turning_radius_m;
  std::vector<double> times_ms;
  double worst_clearance = 1e9, worst_curvature = 0.0;
  for (const double y_c : {0.0, 0.3, -0.3}) {
    for (const double r_err : {0.02, 0.08, 0.15}) {
      const std::vector<CircularObstacle> obstacles{chair(5.0, y_c, r_err)};
      const double R = 0.32 + r_err;
      for (unsigned seed = 1; seed <= 20; ++seed) {
        params.seed = seed;
        const LocalPlanResult r = planAroundObstacles(kStart, kRoute, kCorridor, obstacles, params);
        SCOPED_TRACE("y_c " + std::to_string(y_c) + " r_err " + std::to_string(r_err) + " seed " +
                     std::to_string(seed));
        ASSERT_EQ(r.status, LocalPlanResult::kPlanned) << toString(r.status) << ": " << r.detail;
        times_ms.push_back(1e3 * r.planning_time_s);
        ASSERT_GE(r.path.size(), 3u);
        EXPECT_NEAR(r.path.front().x, 0.0, 1e-9);
        EXPECT_NEAR(r.path.back().x, 10.0, 1e-9);
        EXPECT_NEAR(r.path.back().y, 0.0, 1e-9);
        const double c = sampledClearance(r.path, obstacles, params.nominal_speed_mps);
        EXPECT_GE(c, required);
        worst_clearance = std::min(worst_clearance, c);
        const Shape shape = shapeOf(r.path);
        // Chords of 5 cm on a 0.3 m arc: finite differences overestimate by < 1 %.
        EXPECT_LE(shape.max_curvature, 1.02 * max_curvature);
        EXPECT_LT(shape.max_heading_offset_rad, 0.15);
        worst_curvature = std::max(worst_curvature, shape.max_curvature);
        // Back on the route past the chair's circle, and it leaves the route before it.
        const std::size_t rejoin = rejoinIndex(r.path);
        ASSERT_LT(rejoin, r.path.size());
        EXPECT_GT(r.path[rejoin].x, 5.0 + R);
        EXPECT_GT(rejoin, 1u);
      }
    }
  }
  std::cout << "[ local plans ] " << times_ms.size() << " plans, median planning time "
            << median(times_ms) << " ms, worst clearance " << worst_clearance
            << " m, worst curvature " << worst_curvature << " 1/m\n";
}

TEST(LocalPlanner, AWorkBudgetBoundsTheSearchWhateverTheClockAllows)
{
  // The rejoin point lies 6 m ahead and a tree extension is at most 1 m long: one iteration
  // cannot reach it, however long the clock allows.
  LocalPlannerParams params = testParams();
  params.planning_time_s = 10.0;
  params.planning_iterations = 1;
  const std::vector<CircularObstacle> obstacles{chair(5.0, 0.0, 0.08)};
  const LocalPlanResult starved = planAroundObstacles(kStart, kRoute, kCorridor, obstacles, params);
  EXPECT_EQ(starved.status, LocalPlanResult::kNoRoute) << toString(starved.status);
  EXPECT_NE(starved.detail.find("OMPL found no exact solution"), std::string::npos)
      << starved.detail;
  EXPECT_LT(starved.planning_time_s, 1.0);
  // The evaluation's budget (eval_navigation --planning-iterations) plans the chair's detour
  // for every seed.
  params.planning_iterations = kEvaluationPlanningIterations;
  for (unsigned seed = 1; seed <= 10; ++seed) {
    params.seed = seed;
    const LocalPlanResult r = planAroundObstacles(kStart, kRoute, kCorridor, obstacles, params);
    EXPECT_EQ(r.status, LocalPlanResult::kPlanned) << seed << ": " << r.detail;
    EXPECT_GE(sampledClearance(r.path, obstacles, params.nominal_speed_mps),
              params.robot_radius_m + params.clearance_margin_m)
        << seed;
  }
}

TEST(LocalPlanner, ARobotTurnedAwayTurnsOnTheSpotRatherThanLoopingRound)
{
  // The robot stands on the route turned away from the way on (as after looking at something
  // beside it, or backing away), a chair on the route ahead. A detour from that heading drives
  // a loop round as often as not; the base can turn on the spot instead, and then its path
  // drives no loop: at most a tenth of the plans turn more than a turn and a quarter in all
  // (without the turn on the spot, 60 of these 120 did).
  LocalPlannerParams params = testParams();
  params.planning_iterations = kEvaluationPlanningIterations;
  const std::vector<CircularObstacle> obstacles{chair(3.0, -0.1, 0.15)};
  int plans = 0, loops = 0;
  for (const double heading : {-2.2, -1.6, -1.0, 1.0, 1.6, 2.2}) {
    for (unsigned seed = 1; seed <= 20; ++seed) {
      params.seed = seed;
      const LocalPlanResult r =
          planAroundObstacles(TPose2D(1.0, 0.0, heading), kRoute, kCorridor, obstacles, params);
      ASSERT_EQ(r.status, LocalPlanResult::kPlanned) << heading << " " << seed << ": " << r.detail;
      ++plans;
      double turn = 0.0;
      for (std::size_t i = 2; i < r.path.size(); ++i)
        turn += std::abs(wrap(r.path[i].phi - r.path[i - 1].phi));
      loops += turn > 1.25 * M_PI;
      EXPECT_GE(sampledClearance(r.path, obstacles, params.nominal_speed_mps),
                params.robot_radius_m + params.clearance_margin_m - 1e-6)
          << heading << " " << seed;
    }
  }
  EXPECT_LE(loops, plans / 10) << loops << " of " << plans << " plans loop round";
}

TEST(LocalPlanner, ASeedsPlanRepeatsWhateverPlansRanBefore)
{
  // Under a work budget a plan is a function of its input and seed alone: the evaluation's
  // trials must not depend on which trials ran before them in the process.
  LocalPlannerParams params = testParams();
  params.planning_time_s = 10.0;
  params.planning_iterations = kEvaluationPlanningIterations;
  params.seed = 7;
  const std::vector<CircularObstacle> obstacles{chair(5.0, 0.0, 0.08)};
  const LocalPlanResult first = planAroundObstacles(kStart, kRoute, kCorridor, obstacles, params);
  ASSERT_EQ(first.status, LocalPlanResult::kPlanned) << first.detail;
  for (unsigned other = 1; other <= 3; ++other) {
    LocalPlannerParams p = params;
    p.seed = other;
    planAroundObstacles(kStart, kRoute, kCorridor, {chair(4.0, 0.3, 0.05)}, p);
  }
  const LocalPlanResult again = planAroundObstacles(kStart, kRoute, kCorridor, obstacles, params);
  ASSERT_EQ(again.path.size(), first.path.size());
  for (std::size_t i = 0; i < first.path.size(); ++i) {
    EXPECT_EQ(again.path[i].x, first.path[i].x) << i;
    EXPECT_EQ(again.path[i].y, first.path[i].y) << i;
  }
}

TEST(LocalPlanner, TwoChairsOnTheRoute)
{
  LocalPlannerParams params = testParams();
  const std::vector<CircularObstacle> obstacles{chair(3.0, 0.3, 0.05), chair(7.0, -0.3, 0.05)};
  for (unsigned seed = 1; seed <= 5; ++seed) {
    params.seed = seed;
    const LocalPlanResult r = planAroundObstacles(kStart, kRoute, kCorridor, obstacles, params);
    ASSERT_EQ(r.status, LocalPlanResult::kPlanned) << r.detail;
    EXPECT_GE(sampledClearance(r.path, obstacles, params.nominal_speed_mps), 0.3);
    EXPECT_NEAR(r.path.back().x, 10.0, 1e-9);
  }
}

TEST(LocalPlanner, BlockedCorridorStopsWithoutAPath)
{
  // R = 1.0 + 0.1 leaves 0.065 m at either wall: no room for a 0.25 m robot.
  CircularObstacle wide = chair(5.0, 0.0, 0.1);
  wide.radius_m = 1.0;
  const LocalPlanResult r = planAroundObstacles(kStart, kRoute, kCorridor, {wide}, testParams());
  EXPECT_EQ(r.status, LocalPlanResult::kNoRoute);
  EXPECT_TRUE(r.path.empty());
  EXPECT_NE(r.detail.find("chair"), std::string::npos) << r.detail;
}

TEST(LocalPlanner, StartOrGoalInsideAnObstacle)
{
  const LocalPlannerParams params = testParams();
  LocalPlanResult r =
      planAroundObstacles(kStart, kRoute, kCorridor, {chair(0.1, 0.0, 0.05)}, params);
  EXPECT_EQ(r.status, LocalPlanResult::kStartInCollision);
  EXPECT_TRUE(r.path.empty());
  r = planAroundObstacles(kStart, kRoute, kCorridor, {chair(10.2, 0.0, 0.05)}, params);
  EXPECT_EQ(r.status, LocalPlanResult::kGoalInCollision);
  EXPECT_TRUE(r.path.empty());
  // Outside the corridor is a collision with the wall.
  r = planAroundObstacles(TPose2D(3.0, 1.1, 0.0), kRoute, kCorridor, {}, params);
  EXPECT_EQ(r.status, LocalPlanResult::kStartInCollision);
}

TEST(LocalPlanner, BadParametersAndInput)
{
  LocalPlannerParams params;
  params.robot_radius_m = 0.0;
  EXPECT_THROW(params.validate(), ConfigError);
  params = LocalPlannerParams{};
  params.turning_radius_m = std::nan("");
  EXPECT_THROW(planAroundObstacles(kStart, kRoute, kCorridor, {}, params), ConfigError);
  params = LocalPlannerParams{};
  params.planning_time_s = -0.1;
  EXPECT_THROW(planAroundObstacles(kStart, kRoute, kCorridor, {}, params), ConfigError);
  params = LocalPlannerParams{};
  params.clearance_margin_m = -0.01;
  EXPECT_THROW(stillValid({kStart}, {}, kCorridor, params), ConfigError);

  params = LocalPlannerParams{};
  EXPECT_EQ(planAroundObstacles(kStart, {}, kCorridor, {}, params).status,
            LocalPlanResult::kBadInput);
  EXPECT_EQ(planAroundObstacles(kStart, kRoute, {}, {}, params).status, LocalPlanResult::kBadInput);
  EXPECT_EQ(planAroundObstacles(kStart, kRoute, kCorridor, {chair(5, 0, -1.0)}, params).status,
            LocalPlanResult::kBadInput);
  const LocalPlanResult r =
      planAroundObstacles(kStart, {{1.0, 0.0}, {std::nan(""), 0.0}}, kCorridor, {}, params);
  EXPECT_EQ(r.status, LocalPlanResult::kBadInput);
  EXPECT_NE(r.detail.find("route point 1"), std::string::npos);
}

TEST(LocalPlanner, WalkingPersonCrossingTheRoute)
{
  // The person crosses at x = 4 and is on the route (y = 0) at 10 s, just when the robot
  // (0.4 m/s) would get there.
  CircularObstacle person;
  person.id = "person";
  person.x_m = 4.0;
  person.y_m = -1.0;
  person.vy_mps = 0.1;
  person.radius_m = 0.25;
  person.position_error_m = 0.05;
  LocalPlannerParams params = testParams();
  ASSERT_FALSE(pathPassesDirectly(kRoute, kCorridor, {person}, params.sweep()));

  for (unsigned seed = 1; seed <= 20; ++seed) {
    params.seed = seed;
    const LocalPlanResult r = planAroundObstacles(kStart, kRoute, kCorridor, {person}, params);
    ASSERT_EQ(r.status, LocalPlanResult::kPlanned) << "seed " << seed << ": " << r.detail;
    EXPECT_GE(sampledClearance(r.path, {person}, params.nominal_speed_mps), 0.3) << seed;
    ASSERT_TRUE(stillValid(r.path, {person}, kCorridor, params));

    // Later the person is seen standing on the local route ahead of the robot: replan.
    const std::size_t here = r.path.size() / 8;
    const std::vector<TPose2D> remaining(r.path.begin() + here, r.path.end());
    const std::size_t ahead = rejoinIndex(r.path) / 2;
    ASSERT_GT(ahead, here);
    CircularObstacle on_path = person;
    on_path.x_m = r.path[ahead].x;
    on_path.y_m = r.path[ahead].y;
    on_path.vy_mps = 0.0;
    EXPECT_FALSE(stillValid(remaining, {on_path}, kCorridor, params)) << seed;
    // ... or still walking, so that it gets there just when the robot does.
    double arc_m = 0.0;
    for (std::size_t i = here + 1; i <= ahead; ++i) {
      arc_m += std::hypot(r.path[i].x - r.path[i - 1].x, r.path[i].y - r.path[i - 1].y);
    }
    CircularObstacle walking = on_path;
    walking.vx_mps = -0.3;
    walking.x_m = on_path.x_m + 0.3 * arc_m / params.nominal_speed_mps;
    EXPECT_FALSE(stillValid(remaining, {walking}, kCorridor, params)) << seed;
  }
}

TEST(LocalPlanner, ARobotLeftNearAWallStillGetsARoute)
{
  // 0.37 m from the wall: closer than robot radius + margin (0.40 m), not touching it.
  const TPose2D near_wall(2.0, -kHalfWidth_m + 0.37, 0.0);
  LocalPlannerParams params = testParams();
  params.robot_radius_m = 0.30;
  params.clearance_margin_m = 0.10;
  const std::vector<PathPoint> route{{2.0, 0.0}, {10.0, 0.0}};
  const std::vector<CircularObstacle> chairs{chair(5.0, 0.0, 0.05)};
  EXPECT_EQ(planAroundObstacles(near_wall, route, kCorridor, chairs, params).status,
            LocalPlanResult::kStartInCollision);
  const MarginPlanResult m = planWithLargestMargin(near_wall, route, kCorridor, chairs, params);
  ASSERT_EQ(m.plan.status, LocalPlanResult::kPlanned) << m.plan.detail;
  EXPECT_TRUE(m.reduced_wall_margin);
  // 1.5 cm from touching it (it leaves with a margin of millimetres), and at just the
  // required clearance, which OMPL's own check does not take as a start.
  for (const double off_m : {0.315, 0.40}) {
    const TPose2D close(2.0, -kHalfWidth_m + off_m, 0.0);
    EXPECT_EQ(planWithLargestMargin(close, route, kCorridor, chairs, params).plan.status,
              LocalPlanResult::kPlanned)
        << off_m << " m from the wall";
  }
  // Touching the wall (0.29 m < the robot's radius): no route, it must not be made up.
  const TPose2D touching(2.0, -kHalfWidth_m + 0.29, 0.0);
  EXPECT_NE(planWithLargestMargin(touching, route, kCorridor, chairs, params).plan.status,
            LocalPlanResult::kPlanned);
}

namespace
{

/// Distance from (x, y) to a 1.2 x 0.6 m table centred at (cx, cy) along the x axis [m],
/// written apart from the library's boxes.
double tableDistance(double x, double y, double cx, double cy)
{
  const double u = std::max(0.0, std::abs(x - cx) - 0.6), v = std::max(0.0, std::abs(y - cy) - 0.3);
  return std::hypot(u, v);
}

}  // namespace

TEST(LocalPlanner, ATableAlongTheWallOfANarrowCorridorIsPassedWithItsWholeError)
{
  // A 1.7 m corridor, a 1.2 x 0.6 m table 1 cm off its right wall, localized to +-0.15 m. Its
  // circle R = 0.67 + 0.15 leaves 0.57 m beside it, less than the robot's 0.6 m disc; its
  // footprint, which can only stand nearly along the wall, leaves 0.77 m.
  const std::vector<CorridorStrip> corridor{{PathPoint{-1.0, 0.0}, PathPoint{12.0, 0.0}, 0.85}};
  const double table_x = 5.0, table_y = -0.85 + 0.31;
  NavigatorConfig config;
  ObstacleMemory memory(config, corridor);
  memory.onPosterior("table", PositionEstimate{table_x, table_y, 0.075 * 0.075, 0.0, 0.004}, 0.1,
                     ObstacleSize{std::hypot(0.6, 0.3), 0.6, 0.3}, 0.0);
  const std::vector<CircularObstacle> boxed = memory.obstacles(0.0);
  ASSERT_EQ(boxed.size(), 1u);
  ASSERT_TRUE(boxed[0].box.known());
  ASSERT_NEAR(boxed[0].position_error_m, 0.15, 0.01);

  const std::vector<double> fractions{0.75, 0.5, 0.25, 0.0};
  const MarginPlanResult r =
      planWithLargestMargin(kStart, kRoute, corridor, boxed, testParams(), fractions);
  ASSERT_EQ(r.plan.status, LocalPlanResult::kPlanned) << r.plan.detail;
  EXPECT_EQ(r.error_fraction, 1.0);
  EXPECT_TRUE(r.too_narrow.empty());
  // The disc keeps off the table wherever within its error the table really is (here: the
  // estimate itself, and 0.15 m nearer the middle).
  for (const TPose2D& p : r.plan.path) {
    EXPECT_GE(tableDistance(p.x, p.y, table_x, table_y + 0.15), 0.25) << p.x << ", " << p.y;
    EXPECT_LE(std::abs(p.y), 0.85 - 0.25);
  }
  // As its circle alone, the table leaves room only by giving up part of its error.
  std::vector<CircularObstacle> circle = boxed;
  circle[0].box = {};
  const MarginPlanResult c =
      planWithLargestMargin(kStart, kRoute, corridor, circle, testParams(), fractions);
  EXPECT_LT(c.error_fraction, 1.0);
}

TEST(LocalPlanner, APassageTooNarrowForTheRobotIsReportedAsSuch)
{
  // A 1.1 m corridor with a 0.6 m wide table along its wall leaves 0.5 m: the robot needs 0.6.
  const std::vector<CorridorStrip> corridor{{PathPoint{-1.0, 0.0}, PathPoint{12.0, 0.0}, 0.55}};
  CircularObstacle table;
  table.id = "table";
  table.x_m = 5.0;
  table.y_m = -0.55 + 0.3;
  table.radius_m = std::hypot(0.6, 0.3);
  table.position_error_m = 0.05;
  table.box = FootprintBox{0.6, 0.3, 0.0};
  const MarginPlanResult r =
      planWithLargestMargin(kStart, kRoute, corridor, {table}, testParams(), {0.5, 0.0});
  EXPECT_EQ(r.plan.status, LocalPlanResult::kNoRoute);
  EXPECT_NE(r.too_narrow.find("too narrow"), std::string::npos) << r.too_narrow;
  EXPECT_NE(r.too_narrow.find("'table'"), std::string::npos) << r.too_narrow;
  EXPECT_NE(r.too_narrow.find("0.50 m"), std::string::npos) << r.too_narrow;
  EXPECT_EQ(r.plan.detail.rfind("too narrow", 0), 0u) << r.plan.detail;
  // Blocked by its error alone (a wide posterior) is no narrow passage: nothing is said.
  const std::vector<CorridorStrip> wider{{PathPoint{-1.0, 0.0}, PathPoint{12.0, 0.0}, 0.85}};
  table.y_m = -0.85 + 0.3;
  table.position_error_m = 0.6;
  table.box = {};
  const MarginPlanResult wide =
      planWithLargestMargin(kStart, kRoute, wider, {table}, testParams(), std::vector<double>{});
  EXPECT_EQ(wide.plan.status, LocalPlanResult::kNoRoute);
  EXPECT_TRUE(wide.too_narrow.empty()) << wide.too_narrow;
}
