// Making way for a walker: in the paper's corridor a person walking head-on along one side
// sends the robot to the other side, the spot keeps the most room from where the person will
// walk (checked with the test's own geometry), the way there keeps its clearance, a robot that
// stands too close leaves without coming closer, one boxed in gets no spot; bad parameters
// are errors.
#include "rfid_stereo_nav/core/planning/yield_planner.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;
using rfid_stereo_nav::test::expectRejected;

namespace
{

constexpr double kHalfWidth_m = 1.165;  // maps/corridor.world.yaml
const std::vector<CorridorStrip> kCorridor{
    {PathPoint{-1.0, 0.0}, PathPoint{16.0, 0.0}, kHalfWidth_m}};
const std::vector<PathPoint> kRoute{{0.0, 0.0}, {10.0, 0.0}};

CircularObstacle walker(double x, double y, double vx)
{
  CircularObstacle w;
  w.id = "walker";
  w.x_m = x;
  w.y_m = y;
  w.radius_m = 0.3;
  w.position_error_m = 0.1;
  w.vx_mps = vx;
  return w;
}

/// Distance from (x, y) to the walker's circle at any time in [from_s, until_s], sampled [m].
double roomFrom(double x, double y, const CircularObstacle& w, double from_s, double until_s)
{
  double best = 1e9;
  for (double t = from_s; t <= until_s; t += 0.01)
    best = std::min(best, std::hypot(x - w.x_m - w.vx_mps * t, y - w.y_m - w.vy_mps * t) -
                              w.radius_m - w.position_error_m);
  return best;
}

}  // namespace

TEST(YieldPlanner, AWalkerComingHeadOnSendsTheRobotToTheOtherSide)
{
  const LocalPlannerParams params;
  for (const double side : {-1.0, 1.0}) {
    // 4 m ahead, 0.35 m to one side of the centre line, walking towards the robot.
    const CircularObstacle w = walker(4.0, 0.35 * side, -0.6);
    const YieldPlan y = planYield(TPose2D(0, 0, 0), kRoute, kCorridor, {w}, params);
    ASSERT_TRUE(y.found) << side;
    ASSERT_GE(y.path.size(), 2u);
    const TPose2D spot = y.path.back();
    EXPECT_LT(spot.y * side, -0.5) << "the spot lies on the side the walker is not: " << spot.y;
    // Not nearer the wall than the robot's disc and margin.
    EXPECT_LE(std::abs(spot.y),
              kHalfWidth_m - params.robot_radius_m - params.clearance_margin_m + 1e-6);
    // The walker passes the spot with room to spare once the robot is there (they walk 2 m
    // past its start within 10 s), and that is what it reports.
    double length = 0.0;
    for (std::size_t i = 1; i < y.path.size(); ++i)
      length += std::hypot(y.path[i].x - y.path[i - 1].x, y.path[i].y - y.path[i - 1].y);
    const double room = roomFrom(spot.x, spot.y, w, length / params.nominal_speed_mps, 10.0);
    EXPECT_GE(room, params.robot_radius_m + params.clearance_margin_m);
    EXPECT_NEAR(y.clearance_m, room, 0.05);
    // Every pose on the way keeps the clearance from the walls and from the walker where
    // they are when the robot gets there.
    double arc = 0.0;
    for (std::size_t i = 0; i < y.path.size(); ++i) {
      if (i > 0) arc += std::hypot(y.path[i].x - y.path[i - 1].x, y.path[i].y - y.path[i - 1].y);
      const double t = arc / params.nominal_speed_mps;
      EXPECT_GE(kHalfWidth_m - std::abs(y.path[i].y), params.sweep().required() - 1e-6) << i;
      EXPECT_GE(std::hypot(y.path[i].x - w.x_m - w.vx_mps * t, y.path[i].y - w.y_m) - 0.4,
                params.sweep().required() - 0.02)
          << i;
    }
  }
}

TEST(YieldPlanner, ChoosesTheSpotWithMostRoomAmongAllItTries)
{
  const LocalPlannerParams params;
  const YieldParams yield;
  const CircularObstacle w = walker(3.0, -0.2, -0.5);
  const YieldPlan y = planYield(TPose2D(0, 0, 0), kRoute, kCorridor, {w}, params, yield);
  ASSERT_TRUE(y.found);
  // No spot of a fine grid over the same area (ahead 0.3-1.2 m, across the corridor) leaves
  // the walker's whole path (until 2 m past the robot, 10 s) more room than the one chosen,
  // by more than the grid's step.
  const double chosen = roomFrom(y.path.back().x, y.path.back().y, w, 0.0, 10.0);
  const double inner = kHalfWidth_m - params.robot_radius_m - params.clearance_margin_m;
  for (double x = 0.3; x <= 1.2; x += 0.3)
    for (double yy = -inner; yy <= inner; yy += 0.01)
      EXPECT_LE(roomFrom(x, yy, w, 0.0, 10.0), chosen + yield.lateral_step_m + 0.01)
          << x << " " << yy;
}

TEST(YieldPlanner, BoxedInTheRobotComesNoNearerAndTouchingAWallItHasNoSpot)
{
  const LocalPlannerParams params;
  // Cupboards across the corridor just ahead and just behind (0.1 m from the robot), the
  // walker beyond the one ahead: the robot may move within its box, never nearer either.
  CircularObstacle ahead = walker(1.3, 0.0, 0.0), behind = walker(-1.3, 0.0, 0.0);
  ahead.radius_m = behind.radius_m = 1.1;
  const YieldPlan y = planYield(TPose2D(0, 0, 0), kRoute, kCorridor,
                                {ahead, behind, walker(4.0, 0.0, -0.5)}, params);
  ASSERT_TRUE(y.found);
  for (const TPose2D& p : y.path) {
    EXPECT_GE(std::hypot(p.x - 1.3, p.y) - 1.2, 0.1 - 1e-6) << p.x << " " << p.y;
    EXPECT_GE(std::hypot(p.x + 1.3, p.y) - 1.2, 0.1 - 1e-6) << p.x << " " << p.y;
  }
  // Without the walls' room either (the robot touches a wall), nothing at all.
  const std::vector<CorridorStrip> tight{{PathPoint{-1.0, 0.0}, PathPoint{16.0, 0.0}, 0.2}};
  EXPECT_FALSE(planYield(TPose2D(0, 0, 0), kRoute, tight, {walker(4.0, 0.0, -0.5)}, params).found);
}

TEST(YieldPlanner, ARobotAlreadyTooCloseLeavesWithoutComingCloser)
{
  const LocalPlannerParams params;
  // A chair beside the robot, 7 cm nearer than the required clearance.
  CircularObstacle chair = walker(0.0, -0.55, 0.0);
  chair.radius_m = 0.32;
  chair.position_error_m = 0.0;
  const double at_start = 0.55 - 0.32;
  ASSERT_LT(at_start, params.sweep().required());
  const YieldPlan y =
      planYield(TPose2D(0, 0, 0), kRoute, kCorridor, {chair, walker(4.0, -0.3, -0.5)}, params);
  ASSERT_TRUE(y.found);
  for (const TPose2D& p : y.path)
    EXPECT_GE(std::hypot(p.x - chair.x_m, p.y - chair.y_m) - 0.32, at_start - 0.01) << p.x;
  EXPECT_GT(y.path.back().y, 0.3) << "away from the walker's side";
}

TEST(YieldPlanner, AWalkerAtTheRobotNeverSendsItNearerAWall)
{
  const LocalPlannerParams params;
  // The walker (R 0.4) is 0.1 m from the robot's centre: its clearance is far below zero.
  // The robot may leave closer to them than required, never closer to the walls.
  const YieldPlan y =
      planYield(TPose2D(3.0, 0.2, 0), kRoute, kCorridor, {walker(3.1, 0.2, -0.5)}, params);
  ASSERT_TRUE(y.found);
  for (const TPose2D& p : y.path)
    EXPECT_GE(kHalfWidth_m - std::abs(p.y), params.sweep().required() - 1e-6) << p.x << " " << p.y;
}

TEST(YieldPlanner, ASpotBehindIsBackedToFacingTheWalker)
{
  // Only spots behind the robot: turning round to drive there would turn the camera away from
  // the walker for seconds; backing keeps them within 90 deg of the heading all the way.
  const LocalPlannerParams params;
  YieldParams yield;
  yield.ahead_m = {-0.6};
  const CircularObstacle w = walker(4.0, 0.35, -0.6);
  const YieldPlan backed = planYield(TPose2D(0, 0, 0), kRoute, kCorridor, {w}, params, yield);
  ASSERT_TRUE(backed.found);
  EXPECT_TRUE(backed.reverse);
  EXPECT_LT(backed.path.back().x, -0.5) << "the spot is behind";
  for (const TPose2D& p : backed.path) EXPECT_LT(std::abs(p.phi), M_PI / 2) << p.phi;
  yield.reverse_speed_mps = 0.0;
  const YieldPlan turned = planYield(TPose2D(0, 0, 0), kRoute, kCorridor, {w}, params, yield);
  ASSERT_TRUE(turned.found);
  EXPECT_FALSE(turned.reverse);
  EXPECT_GT(std::abs(turned.path.back().phi), M_PI / 2) << "turned round";
  // A spot ahead is driven to forwards whatever the reverse speed.
  yield.reverse_speed_mps = 0.2;
  yield.ahead_m = {0.6};
  const YieldPlan ahead = planYield(TPose2D(0, 0, 0), kRoute, kCorridor, {w}, params, yield);
  ASSERT_TRUE(ahead.found);
  EXPECT_FALSE(ahead.reverse);
}

TEST(YieldPlanner, BadParametersAreErrors)
{
  expectRejected<YieldParams>("max_horizon_s", [](YieldParams& y) { y.max_horizon_s = 0.0; });
  expectRejected<YieldParams>("pass_distance_m", [](YieldParams& y) { y.pass_distance_m = -1.0; });
  expectRejected<YieldParams>("lateral_step_m", [](YieldParams& y) { y.lateral_step_m = -0.1; });
  YieldParams y;
  y.ahead_m.clear();
  EXPECT_THROW(planYield(TPose2D(0, 0, 0), kRoute, kCorridor, {}, LocalPlannerParams{}, y),
               ConfigError);
}
