// Free-space geometry of the local planner: clearance to walls (corridor strips) and to
// avoidance circles R = r + r_err, moving obstacles predicted with their velocity, and whether
// a route passes a chair directly (paper Fig. 21: off the path it passes, on it it blocks).
#include "rfid_stereo_nav/core/planning/avoidance_geometry.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

// maps/corridor.world.yaml: the corridor along x from -1 to 16, walls at y = +-1.165.
const std::vector<CorridorStrip> kCorridor{{PathPoint{-1.0, 0.0}, PathPoint{16.0, 0.0}, 1.165}};
const std::vector<PathPoint> kRoute{{0.0, 0.0}, {10.0, 0.0}};

CircularObstacle chair(double x, double y, double r_err, std::string id = "chair")
{
  CircularObstacle c;
  c.id = std::move(id);
  c.x_m = x;
  c.y_m = y;
  c.radius_m = 0.32;
  c.position_error_m = r_err;
  return c;
}

}  // namespace

TEST(AvoidanceGeometry, AvoidanceRadiusIsRadiusPlusPositionError)
{
  EXPECT_DOUBLE_EQ(chair(0, 0, 0.07).avoidanceRadius(), 0.39);
}

TEST(AvoidanceGeometry, WallClearanceInsideAndOutsideTheCorridor)
{
  EXPECT_NEAR(wallClearance(3.0, 0.0, kCorridor), 1.165, 1e-12);
  EXPECT_NEAR(wallClearance(3.0, 1.0, kCorridor), 0.165, 1e-12);
  EXPECT_NEAR(wallClearance(3.0, -1.065, kCorridor), 0.1, 1e-12);
  EXPECT_LT(wallClearance(3.0, 1.3, kCorridor), 0.0);
  // The corridor's ends are walls.
  EXPECT_NEAR(wallClearance(-0.5, 0.0, kCorridor), 0.5, 1e-12);
  EXPECT_NEAR(wallClearance(15.9, -1.0, kCorridor), 0.1, 1e-12);
  EXPECT_LT(wallClearance(-1.1, 0.0, kCorridor), 0.0);
  // A side branch as a second strip: its points count as free, the corridor's do not change.
  std::vector<CorridorStrip> with_branch = kCorridor;
  with_branch.push_back({PathPoint{7.0, 0.0}, PathPoint{7.0, 6.0}, 1.0});
  EXPECT_LT(wallClearance(7.0, 3.0, kCorridor), 0.0);
  EXPECT_NEAR(wallClearance(7.0, 3.0, with_branch), 1.0, 1e-12);
  EXPECT_NEAR(wallClearance(3.0, 1.0, with_branch), 0.165, 1e-12);
}

TEST(AvoidanceGeometry, StripsOfAMapAreItsCorridors)
{
  const std::vector<CorridorStrip> strips =
      stripsOf(loadTopologicalMap(std::string(RSN_SOURCE_DIR) + "/maps/corridor.topo.yaml"));
  ASSERT_EQ(strips.size(), 2u);
  EXPECT_DOUBLE_EQ(strips[0].from.x_m, -1.0);
  EXPECT_DOUBLE_EQ(strips[0].to.x_m, 16.0);
  EXPECT_DOUBLE_EQ(strips[0].half_width_m, 1.165);
  EXPECT_DOUBLE_EQ(strips[1].to.y_m, 6.0) << "the branch to E";
  EXPECT_DOUBLE_EQ(strips[1].half_width_m, 1.0);
  EXPECT_TRUE(stripsOf(TopologicalMap({}, {})).empty());
}

TEST(AvoidanceGeometry, InsideStripsIsTheFreeSpaceWallsIncluded)
{
  const auto inside = insideStrips(kCorridor);
  EXPECT_TRUE(inside(3.0, 0.0));
  EXPECT_TRUE(inside(3.0, 1.165));  // on the wall: a landmark tag's place
  EXPECT_FALSE(inside(3.0, 1.2));
  EXPECT_FALSE(inside(3.0, -1.8));
  EXPECT_FALSE(inside(-1.1, 0.0));
}

TEST(AvoidanceGeometry, NearestFreePointIsItselfInsideElseOnTheInsetBoundary)
{
  const auto near = [](double x, double y, double inset) {
    return nearestFreePoint(x, y, kCorridor, inset);
  };
  EXPECT_NEAR(near(3.0, 0.5, 0.0).y_m, 0.5, 1e-12) << "inside: itself";
  EXPECT_NEAR(near(3.0, 0.5, 0.3).y_m, 0.5, 1e-12) << "0.665 m from the wall: itself";
  EXPECT_NEAR(near(3.0, -1.5, 0.0).y_m, -1.165, 1e-12) << "beyond: onto the wall";
  EXPECT_NEAR(near(3.0, -1.0, 0.3).y_m, -0.865, 1e-12) << "0.3 m from the wall";
  EXPECT_NEAR(near(3.0, -1.0, 0.3).x_m, 3.0, 1e-12);
  const PathPoint end = near(16.5, 1.1, 0.3);
  EXPECT_NEAR(end.x_m, 15.7, 1e-12) << "the end is a wall too";
  EXPECT_NEAR(end.y_m, 0.865, 1e-12);
  EXPECT_NEAR(wallClearance(end.x_m, end.y_m, kCorridor), 0.3, 1e-12);
  EXPECT_NEAR(near(3.0, 0.7, 2.0).y_m, 0.0, 1e-12) << "narrower than the inset: its centre";
  // In the branch of a T, the nearest of the strips' points.
  const std::vector<CorridorStrip> with_branch{kCorridor[0],
                                               {PathPoint{7.0, 0.0}, PathPoint{7.0, 6.0}, 1.0}};
  const PathPoint b = nearestFreePoint(8.2, 4.0, with_branch, 0.3);
  EXPECT_NEAR(b.x_m, 7.7, 1e-12);
  EXPECT_NEAR(b.y_m, 4.0, 1e-12);
}

TEST(AvoidanceGeometry, ClearanceIsTheNearestOfWallsAndCircles)
{
  const std::vector<CircularObstacle> obstacles{chair(5.0, 0.0, 0.08)};
  // 1.0 from the centre: 0.6 from the circle, but the wall is 0.165 away.
  EXPECT_NEAR(clearance(5.0, 1.0, kCorridor, obstacles), 0.165, 1e-12);
  EXPECT_NEAR(clearance(4.0, 0.0, kCorridor, obstacles), 0.6, 1e-12);
  EXPECT_NEAR(clearance(5.0, 0.1, kCorridor, obstacles), -0.3, 1e-12);
}

TEST(AvoidanceGeometry, MovingObstaclesArePredictedWithTheirVelocity)
{
  CircularObstacle person = chair(5.0, -1.0, 0.0, "person");
  person.radius_m = 0.25;
  person.vy_mps = 0.5;
  // At t = 2 s the person is at (5, 0).
  EXPECT_NEAR(obstacleClearance(5.0, 0.0, person, 2.0), -0.25, 1e-12);
  EXPECT_NEAR(obstacleClearance(5.0, 0.0, person, 0.0), 0.75, 1e-12);
  // Over [0, 4] s it sweeps x = 5 from y = -1 to 1: (6, 0.5) is 1 from that segment.
  EXPECT_NEAR(sweptObstacleClearance(6.0, 0.5, person, 0.0, 4.0), 0.75, 1e-12);
  EXPECT_NEAR(sweptObstacleClearance(5.0, 2.0, person, 0.0, 4.0), 0.75, 1e-12);
}

TEST(AvoidanceGeometry, ChairWellOffThePathPassesDirectly)
{
  SweepParams sweep;  // robot radius 0.25, margin 0.05
  for (const double r_err : {0.02, 0.05, 0.1, 0.15}) {
    const std::vector<CircularObstacle> obstacles{chair(5.0, 0.9, r_err)};
    EXPECT_TRUE(pathPassesDirectly(kRoute, kCorridor, obstacles, sweep)) << r_err;
    EXPECT_FALSE(firstBlockingObstacle(kRoute, kCorridor, obstacles, sweep).has_value());
    const PathCheck check = checkPath(kRoute, kCorridor, obstacles, sweep);
    EXPECT_NEAR(check.min_clearance_m, 0.9 - 0.32 - r_err, 1e-9);
  }
}

TEST(AvoidanceGeometry, ChairOnOrNearThePathBlocks)
{
  SweepParams sweep;
  for (const double y : {0.0, 0.3, -0.3}) {
    for (const double r_err : {0.02, 0.15}) {
      const std::vector<CircularObstacle> obstacles{chair(5.0, y, r_err)};
      EXPECT_FALSE(pathPassesDirectly(kRoute, kCorridor, obstacles, sweep)) << y;
      const PathCheck check = checkPath(kRoute, kCorridor, obstacles, sweep);
      ASSERT_TRUE(check.blocking_obstacle.has_value());
      EXPECT_EQ(*check.blocking_obstacle, 0u);
      EXPECT_FALSE(check.too_close_to_wall);
      // The disc first touches the margin where the route enters R + 0.30 around the chair.
      const double reach = 0.32 + r_err + sweep.required();
      const double expected_arc = 5.0 - std::sqrt(reach * reach - y * y);
      EXPECT_NEAR(check.first_violation_arc_m, expected_arc, sweep.step_m + 1e-9);
    }
  }
}

TEST(AvoidanceGeometry, DecisionFlipsAtRobotRadiusPlusMargin)
{
  SweepParams sweep;
  const double edge = 0.32 + 0.05 + sweep.required();  // chair centre this far off passes just
  EXPECT_TRUE(pathPassesDirectly(kRoute, kCorridor, {chair(5.0, edge + 0.005, 0.05)}, sweep));
  EXPECT_FALSE(pathPassesDirectly(kRoute, kCorridor, {chair(5.0, edge - 0.005, 0.05)}, sweep));
  sweep.clearance_margin_m = 0.0;
  EXPECT_TRUE(pathPassesDirectly(kRoute, kCorridor, {chair(5.0, edge - 0.045, 0.05)}, sweep));
}

TEST(AvoidanceGeometry, FirstBlockingIsTheFirstAlongThePath)
{
  const std::vector<CircularObstacle> obstacles{
      chair(7.0, 0.0, 0.05, "far"), chair(3.0, 0.1, 0.05, "near"), chair(5.0, 1.0, 0.02, "off")};
  const auto first = firstBlockingObstacle(kRoute, kCorridor, obstacles, SweepParams{});
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(obstacles[*first].id, "near");
  // Driving the other way the far one comes first.
  const std::vector<PathPoint> back{{10.0, 0.0}, {0.0, 0.0}};
  const auto first_back = firstBlockingObstacle(back, kCorridor, obstacles, SweepParams{});
  ASSERT_TRUE(first_back.has_value());
  EXPECT_EQ(obstacles[*first_back].id, "far");
}

TEST(AvoidanceGeometry, PeopleBlockOnlyWhereTheRobotMeetsThem)
{
  // A person crossing at x = 5 reaches the route at t = 2 s, the robot (0.4 m/s) only at 12.5 s.
  CircularObstacle person = chair(5.0, -1.0, 0.05, "person");
  person.radius_m = 0.25;
  person.vy_mps = 0.5;
  SweepParams sweep;
  EXPECT_TRUE(pathPassesDirectly(kRoute, kCorridor, {person}, sweep));
  // Slower, it is on the route (y = 0 at 12.5 s) when the robot gets there.
  person.vy_mps = 0.08;
  EXPECT_FALSE(pathPassesDirectly(kRoute, kCorridor, {person}, sweep));
  // ... but not if the robot started earlier: at t = -10 s it passes x = 5 at 2.5 s.
  sweep.start_time_s = -10.0;
  EXPECT_TRUE(pathPassesDirectly(kRoute, kCorridor, {person}, sweep));
}

TEST(AvoidanceGeometry, PathLeavingTheCorridorTouchesAWall)
{
  const std::vector<PathPoint> into_wall{{0.0, 0.0}, {3.0, 0.0}, {3.0, 1.0}};
  const PathCheck check = checkPath(into_wall, kCorridor, {}, SweepParams{});
  EXPECT_FALSE(check.passes);
  EXPECT_TRUE(check.too_close_to_wall);
  EXPECT_FALSE(check.blocking_obstacle.has_value());
  EXPECT_NEAR(check.first_violation_arc_m, 3.0 + (1.165 - 0.30), 0.011);
}

TEST(AvoidanceGeometry, BadInputIsNamed)
{
  EXPECT_EQ(checkFreeSpace(kCorridor, {chair(5, 0, 0.05)}), "");
  EXPECT_NE(checkFreeSpace({}, {}).find("no corridor strip"), std::string::npos);
  EXPECT_NE(checkFreeSpace({{PathPoint{0, 0}, PathPoint{1, 0}, 0.0}}, {}).find("strip 0"),
            std::string::npos);
  EXPECT_NE(
      checkFreeSpace({kCorridor[0], {PathPoint{2, 0}, PathPoint{2, 0}, 1.0}}, {}).find("strip 1"),
      std::string::npos);
  CircularObstacle bad = chair(5, 0, -0.1, "broken");
  EXPECT_NE(checkFreeSpace(kCorridor, {chair(1, 0, 0.0), bad}).find("obstacle 1 ('broken')"),
            std::string::npos);
  bad = chair(5, 0, 0.1, "nan");
  bad.vx_mps = std::nan("");
  EXPECT_NE(checkFreeSpace(kCorridor, {bad}).find("'nan'"), std::string::npos);

  SweepParams sweep;
  sweep.robot_radius_m = 0.0;
  EXPECT_THROW(sweep.validate(), ConfigError);
  sweep = SweepParams{};
  sweep.step_m = -1.0;
  EXPECT_THROW(checkPath(kRoute, kCorridor, {}, sweep), ConfigError);
  sweep = SweepParams{};
  sweep.clearance_margin_m = std::nan("");
  EXPECT_THROW(sweep.validate(), ConfigError);
}
