// Walkers who give way: they pass a robot on their line with the gap, stop short of it where
// there is no room, go back to where there is, and never walk into it.
#include "rfid_stereo_nav/core/sim/giving_way_walkers.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/sim/clearance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

constexpr double kRobotRadiusM = 0.3;
constexpr double kDtS = 0.05;

WorldWall wall(double x0, double y0, double x1, double y1)
{
  WorldWall w;
  w.from = Point2{x0, y0};
  w.to = Point2{x1, y1};
  return w;
}

/// A corridor along x, 3 m wide, with a walker from x 2 to x 18 on its axis at 0.6 m/s; with
/// @p narrow, 1.2 m wide between x 8 and 12.
World corridor(bool narrow)
{
  World w;
  for (const double side : {1.0, -1.0}) {
    if (narrow) {
      w.walls.push_back(wall(0, 1.5 * side, 8, 1.5 * side));
      w.walls.push_back(wall(8, 1.5 * side, 8, 0.6 * side));
      w.walls.push_back(wall(8, 0.6 * side, 12, 0.6 * side));
      w.walls.push_back(wall(12, 0.6 * side, 12, 1.5 * side));
      w.walls.push_back(wall(12, 1.5 * side, 20, 1.5 * side));
    } else {
      w.walls.push_back(wall(0, 1.5 * side, 20, 1.5 * side));
    }
  }
  WorldPerson p;
  p.id = "visitor";
  p.tag_id = "0f01";
  p.path = {Point2{2, 0}, Point2{18, 0}};
  p.speed_mps = 0.6;
  w.people.push_back(p);
  return w;
}

/// The most a walker can move in one step: along their way and sideways at once.
double mostStepM(const GivingWayParams& p, double speed_mps)
{
  return std::hypot(speed_mps, p.side_speed_mps) * kDtS + 1e-9;
}

double gapToRobot(const Point2& walker, const mrpt::math::TPose2D& robot, double person_m)
{
  return std::hypot(walker.x_m - robot.x, walker.y_m - robot.y) - kRobotRadiusM - person_m;
}

}  // namespace

TEST(GivingWayWalkers, PassARobotStandingOnTheirLineWithTheGapAndComeBackToTheirLine)
{
  World world = corridor(false);
  const GivingWayParams params;
  GivingWayWalkers walkers(world, params);
  const mrpt::math::TPose2D robot(8.0, 0.05, 0.0);
  double least_gap = 1e9, widest_m = 0.0, far_m = 0.0, y_when_far = 1e9, largest_step = 0.0;
  Point2 last = world.people[0].path.front();
  for (double t = 0.0; t < 30.0; t += kDtS) {
    walkers.step(world, kDtS, robot, kRobotRadiusM);
    ASSERT_TRUE(world.people[0].placed.has_value());
    const Point2 at = world.people[0].placed->at;
    largest_step = std::max(largest_step, std::hypot(at.x_m - last.x_m, at.y_m - last.y_m));
    last = at;
    least_gap = std::min(least_gap, gapToRobot(at, robot, params.person_radius_m));
    widest_m = std::max(widest_m, std::abs(at.y_m));
    if (at.x_m > far_m) {
      far_m = at.x_m;
      y_when_far = at.y_m;
    }
  }
  // A blind walker would go through the robot (a gap of -0.55 m).
  EXPECT_GE(least_gap, params.pass_gap_m - 0.01);
  EXPECT_LE(widest_m, 1.5 - params.person_radius_m - params.wall_gap_m + 1e-6);
  EXPECT_GT(far_m, 17.5) << "they went on past the robot to the end of their walk";
  EXPECT_LT(std::abs(y_when_far), 0.05) << "back on their line";
  EXPECT_EQ(walkers.turnbacks(), 0);
  EXPECT_LE(largest_step, mostStepM(params, 0.6));
}

TEST(GivingWayWalkers, StopShortOfARobotInANarrowPassageThenMakeRoomWhereItIsWide)
{
  World world = corridor(true);
  const GivingWayParams params;
  GivingWayWalkers walkers(world, params);
  mrpt::math::TPose2D robot(10.0, 0.0, M_PI);
  double least_gap = 1e9, far_m = 0.0, stood_at_x = 0.0, stood_at_y = 0.0, largest_step = 0.0;
  Point2 last = world.people[0].path.front();
  for (double t = 0.0; t < 60.0; t += kDtS) {
    // The robot stands in the passage for 20 s, then drives out of it towards x 2.
    if (t > 20.0) robot.x = std::max(2.0, robot.x - 0.4 * kDtS);
    if (t < 20.0) {
      stood_at_x = world.people[0].placed ? world.people[0].placed->at.x_m : 0.0;
      stood_at_y = world.people[0].placed ? world.people[0].placed->at.y_m : 0.0;
    }
    walkers.step(world, kDtS, robot, kRobotRadiusM);
    const Point2 at = world.people[0].placed->at;
    largest_step = std::max(largest_step, std::hypot(at.x_m - last.x_m, at.y_m - last.y_m));
    last = at;
    least_gap = std::min(least_gap, gapToRobot(at, robot, params.person_radius_m));
    far_m = std::max(far_m, at.x_m);
    for (const WorldWall& w : world.walls) {
      ASSERT_GE(pointSegmentDistance(at, w.from, w.to), params.person_radius_m)
          << "the walker went into a wall at t " << t;
    }
  }
  EXPECT_GE(least_gap, params.squeeze_gap_m - 0.01) << "they never walked into the robot";
  EXPECT_GE(walkers.stops(), 1);
  EXPECT_EQ(walkers.turnbacks(), 1);
  // Before the robot moved they stood aside in the wide part, out of its way.
  EXPECT_LT(stood_at_x, 8.0);
  EXPECT_GE(std::abs(stood_at_y), kRobotRadiusM + params.person_radius_m);
  EXPECT_GT(far_m, 15.0) << "once it had passed they went on through the passage";
  EXPECT_LE(largest_step, mostStepM(params, 0.6));
}

TEST(GivingWayWalkers, TurnBackAtTheEndOfTheirWalkWithoutJumpingToTheOtherSide)
{
  // The robot stands just short of the walk's end: the walker reaches the end stepped aside
  // from it, and turns back there.
  World world = corridor(false);
  const GivingWayParams params;
  GivingWayWalkers walkers(world, params);
  const mrpt::math::TPose2D robot(17.6, 0.0, 0.0);
  Point2 last = world.people[0].path.front();
  double largest_step = 0.0, least_gap = 1e9, widest_at_end = 0.0;
  for (double t = 0.0; t < 45.0; t += kDtS) {
    walkers.step(world, kDtS, robot, kRobotRadiusM);
    const Point2 at = world.people[0].placed->at;
    largest_step = std::max(largest_step, std::hypot(at.x_m - last.x_m, at.y_m - last.y_m));
    least_gap = std::min(least_gap, gapToRobot(at, robot, params.person_radius_m));
    if (at.x_m > 17.0) widest_at_end = std::max(widest_at_end, std::abs(at.y_m));
    last = at;
  }
  EXPECT_GT(widest_at_end, kRobotRadiusM + params.person_radius_m)
      << "they were aside of the robot as they turned";
  EXPECT_LE(largest_step, mostStepM(params, 0.6)) << "they jumped";
  EXPECT_GE(least_gap, params.squeeze_gap_m - 0.01);
  EXPECT_LT(last.x_m, 10.0) << "they walked back";
}

TEST(GivingWayWalkers, LeaveStandingPeopleWhereTheyAreAndRefuseBadParameters)
{
  World world = corridor(false);
  WorldPerson standing;
  standing.id = "guard";
  standing.path = {Point2{5, 1}};
  world.people.push_back(standing);
  GivingWayWalkers walkers(world, GivingWayParams{});
  walkers.step(world, kDtS, mrpt::math::TPose2D(5, 0.5, 0), kRobotRadiusM);
  EXPECT_FALSE(world.people[1].placed.has_value());
  EXPECT_TRUE(world.people[0].placed.has_value());

  GivingWayParams bad;
  bad.squeeze_gap_m = 0.5;  // more than pass_gap_m
  EXPECT_THROW(GivingWayWalkers(world, bad), ConfigError);
  World other = corridor(false);
  other.people.clear();
  EXPECT_THROW(walkers.step(other, kDtS, mrpt::math::TPose2D(), kRobotRadiusM), ConfigError);
}
