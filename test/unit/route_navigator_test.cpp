// The route navigator on the corridor's topological map, driving an ideal unicycle: it reaches
// the goal through the nodes of the shortest route, reports them passed in that order, follows
// a detour and rejoins the route, and refuses goals it cannot serve with the reason.
#include "rfid_stereo_nav/core/nav/route_navigator.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

const std::string kMap = std::string(RSN_SOURCE_DIR) + "/maps/corridor.topo.yaml";

struct RouteRun
{
  bool arrived = false;
  std::vector<std::string> nodes_passed;  // currentNode() each time it changed
  double max_abs_y_m = 0.0;
  double max_distance_increase_m = 0.0;  // the remaining distance should only shrink
  mrpt::math::TPose2D final_pose;
  std::vector<mrpt::math::TPose2D> poses;
};

RouteRun drive(RouteNavigator& nav, mrpt::math::TPose2D pose, double max_time_s = 200.0)
{
  RouteRun run;
  run.nodes_passed.push_back(nav.currentNode());
  double last_remaining = nav.distanceRemaining(pose);
  const double dt = 0.05;
  for (double t = 0.0; t < max_time_s && nav.active(); t += dt) {
    const BodyTwist twist = nav.step(pose);
    pose.phi += twist.angular_radps * dt;
    pose.x += twist.linear_mps * std::cos(pose.phi) * dt;
    pose.y += twist.linear_mps * std::sin(pose.phi) * dt;
    if (nav.currentNode() != run.nodes_passed.back()) run.nodes_passed.push_back(nav.currentNode());
    run.max_abs_y_m = std::max(run.max_abs_y_m, std::abs(pose.y));
    run.poses.push_back(pose);
    const double remaining = nav.distanceRemaining(pose);
    run.max_distance_increase_m = std::max(run.max_distance_increase_m, remaining - last_remaining);
    last_remaining = remaining;
  }
  run.arrived = nav.arrived();
  run.final_pose = pose;
  return run;
}

}  // namespace

TEST(RouteNavigator, DrivesTheCorridorFromAToFThroughTheShortestRoute)
{
  RouteNavigator nav(loadTopologicalMap(kMap), RouteNavigatorParams{});
  const mrpt::math::TPose2D start(0.3, 0.0, 0.0);
  std::string detail;
  ASSERT_EQ(nav.start("F", start, &detail), RouteStatus::kOk) << detail;
  // The paper's example (its Fig. 18): A -> B -> C -> D -> F.
  EXPECT_EQ(nav.remainingNodes(), (std::vector<std::string>{"B", "C", "D", "F"}));
  EXPECT_NEAR(nav.distanceRemaining(start), 14.8 - 0.3, 1e-9);
  const RouteRun run = drive(nav, start);
  ASSERT_TRUE(run.arrived);
  EXPECT_EQ(run.nodes_passed, (std::vector<std::string>{"A", "B", "C", "D", "F"}));
  EXPECT_TRUE(nav.remainingNodes().empty());
  EXPECT_LT(std::hypot(run.final_pose.x - 14.8, run.final_pose.y), 0.2);
  EXPECT_LT(run.max_abs_y_m, 0.05);  // a straight corridor: no reason to leave its centre
  EXPECT_LT(run.max_distance_increase_m, 0.01);
  EXPECT_NEAR(nav.step(run.final_pose).linear_mps, 0.0, 1e-12);  // arrived: it stays
}

TEST(RouteNavigator, TurnsIntoTheBranchAndBack)
{
  RouteNavigator nav(loadTopologicalMap(kMap), RouteNavigatorParams{});
  ASSERT_EQ(nav.start("E", mrpt::math::TPose2D(4.0, 0.0, 0.0)), RouteStatus::kOk);
  EXPECT_EQ(nav.remainingNodes(), (std::vector<std::string>{"E"}));
  RouteRun run = drive(nav, mrpt::math::TPose2D(4.0, 0.0, 0.0));
  ASSERT_TRUE(run.arrived);
  EXPECT_LT(std::hypot(run.final_pose.x - 7.0, run.final_pose.y - 4.0), 0.2);
  // Inside the corridor or inside the branch (x 6-8) all the way, 0.25 m from the walls.
  for (const mrpt::math::TPose2D& p : run.poses) {
    EXPECT_TRUE(std::abs(p.y) < 1.165 - 0.25 || (p.x > 6.25 && p.x < 7.75)) << p.x << ", " << p.y;
  }
  ASSERT_EQ(nav.start("A", run.final_pose), RouteStatus::kOk);
  EXPECT_EQ(nav.remainingNodes(), (std::vector<std::string>{"B", "A"}));
  run = drive(nav, run.final_pose);
  ASSERT_TRUE(run.arrived);
  EXPECT_EQ(run.nodes_passed, (std::vector<std::string>{"E", "B", "A"}));
}

TEST(RouteNavigator, FollowsADetourAndRejoinsTheRoute)
{
  RouteNavigator nav(loadTopologicalMap(kMap), RouteNavigatorParams{});
  mrpt::math::TPose2D pose(4.0, 0.0, 0.0);
  ASSERT_EQ(nav.start("D", pose), RouteStatus::kOk);
  // Drive to x = 5, then step aside around something at (6.5, 0) and back onto the route.
  for (int i = 0; i < 400 && pose.x < 5.0; ++i) {
    const BodyTwist twist = nav.step(pose);
    pose.phi += twist.angular_radps * 0.05;
    pose.x += twist.linear_mps * std::cos(pose.phi) * 0.05;
    pose.y += twist.linear_mps * std::sin(pose.phi) * 0.05;
  }
  ASSERT_GE(pose.x, 5.0);
  nav.followDetour({{pose.x, pose.y}, {6.0, -0.7}, {7.0, -0.7}, {8.0, 0.0}});
  EXPECT_TRUE(nav.onDetour());
  EXPECT_EQ(nav.remainingNodes(), (std::vector<std::string>{"C", "D"}));
  // The tracker's path is the detour, then the nodes after it.
  ASSERT_EQ(nav.path().size(), 6u);
  EXPECT_NEAR(nav.path()[4].x_m, 9.3, 1e-9);
  const RouteRun run = drive(nav, pose);
  ASSERT_TRUE(run.arrived);
  EXPECT_GT(run.max_abs_y_m, 0.5);  // it did go round
  EXPECT_EQ(run.nodes_passed, (std::vector<std::string>{"B", "C", "D"}));
}

// Off the route, it rejoins rejoin_distance_m ahead along it, past a node where the corridor
// runs straight on: heading for the next node (C, 1.9 m ahead) would turn the robot 24 deg
// and more across the corridor, with the corridor ahead out of its camera's view.
TEST(RouteNavigator, RejoinsTheRouteFurtherAheadPastStraightNodesNotPastABend)
{
  RouteNavigator nav(loadTopologicalMap(kMap), RouteNavigatorParams{});
  mrpt::math::TPose2D pose(4.0, 0.0, 0.0);
  ASSERT_EQ(nav.start("F", pose), RouteStatus::kOk);
  pose = mrpt::math::TPose2D(5.0, 0.0, 0.0);
  nav.followDetour({{5.0, 0.0}, {6.5, -0.84}, {7.4, -0.84}, {9.3, 0.0}});
  ASSERT_TRUE(nav.onDetour());
  pose = mrpt::math::TPose2D(7.4, -0.84, 0.0);
  nav.followRoute(pose);
  EXPECT_FALSE(nav.onDetour());
  const double rejoin_m = RouteNavigatorParams{}.rejoin_distance_m;
  ASSERT_EQ(nav.path().size(), 4u);  // the robot, the rejoin point, D, F: past C
  EXPECT_NEAR(nav.path()[1].x_m, 7.4 + rejoin_m, 1e-9);
  EXPECT_NEAR(nav.path()[1].y_m, 0.0, 1e-9);
  EXPECT_NEAR(nav.path()[2].x_m, 12.0, 1e-9);
  const RouteRun run = drive(nav, pose);
  ASSERT_TRUE(run.arrived);
  EXPECT_EQ(run.nodes_passed, (std::vector<std::string>{"B", "C", "D", "F"}));
  double max_heading_rad = 0.0;
  for (const mrpt::math::TPose2D& p : run.poses) {
    if (p.x < 7.4 + rejoin_m) max_heading_rad = std::max(max_heading_rad, std::abs(p.phi));
  }
  // The slope to the rejoin point, and what pure pursuit overshoots it by turning onto it;
  // heading for C would be atan2(0.84, 1.9) = 0.42 rad and more.
  EXPECT_LT(max_heading_rad, std::atan2(0.84, rejoin_m) + 0.1);

  // Towards E the route turns 90 deg at (7, 0), 2 m ahead: the rejoin point stops there.
  ASSERT_EQ(nav.start("E", mrpt::math::TPose2D(4.0, 0.0, 0.0)), RouteStatus::kOk);
  const std::vector<PathPoint> rest = nav.remainingRoute(mrpt::math::TPose2D(5.0, -0.5, 0.0));
  ASSERT_EQ(rest.size(), 3u);  // the robot, the bend, E
  EXPECT_NEAR(rest[1].x_m, 7.0, 1e-9);
  EXPECT_NEAR(rest[1].y_m, 0.0, 1e-9);
  EXPECT_NEAR(rest[2].y_m, 4.0, 1e-9);
  // Nearer the goal than rejoin_distance_m: the goal itself.
  const std::vector<PathPoint> last = nav.remainingRoute(mrpt::math::TPose2D(7.1, 3.0, 1.57));
  ASSERT_EQ(last.size(), 2u);
  EXPECT_NEAR(last[1].y_m, 4.0, 1e-9);
}

TEST(RouteNavigator, RefusesWhatItCannotServeAndSaysWhy)
{
  RouteNavigator nav(loadTopologicalMap(kMap), RouteNavigatorParams{});
  std::string detail;
  EXPECT_EQ(nav.start("Z", mrpt::math::TPose2D(1, 0, 0), &detail), RouteStatus::kUnknownGoal);
  EXPECT_NE(detail.find("'Z'"), std::string::npos) << detail;
  EXPECT_FALSE(nav.active());
  EXPECT_NEAR(nav.step(mrpt::math::TPose2D(1, 0, 0)).linear_mps, 0.0, 1e-12);
  // Lost: far from every node, it does not guess a start.
  EXPECT_EQ(nav.start("F", mrpt::math::TPose2D(30, 30, 0), &detail), RouteStatus::kNoNearbyNode);
  EXPECT_FALSE(nav.active());

  // One-way edges: from B nothing leads back to A.
  const std::string path = rfid_stereo_nav::test::writeTemp(
      "one_way.topo.yaml",
      "nodes:\n"
      "  - {id: A, number: 1, x_m: 0, y_m: 0, tags: [a1, a2, a3, a4]}\n"
      "  - {id: B, number: 2, x_m: 3, y_m: 0, tags: [b1, b2, b3, b4]}\n"
      "edges: [\"010200\"]\n");
  RouteNavigator one_way(loadTopologicalMap(path), RouteNavigatorParams{});
  EXPECT_EQ(one_way.start("A", mrpt::math::TPose2D(3, 0, 0), &detail), RouteStatus::kUnreachable);
  EXPECT_NE(detail.find("from node B to node A"), std::string::npos) << detail;
  EXPECT_EQ(one_way.start("B", mrpt::math::TPose2D(0, 0, 0)), RouteStatus::kOk);
}

TEST(RouteNavigator, CancelStopsTheRobot)
{
  RouteNavigator nav(loadTopologicalMap(kMap), RouteNavigatorParams{});
  const mrpt::math::TPose2D pose(1.0, 0.0, 0.0);
  ASSERT_EQ(nav.start("F", pose), RouteStatus::kOk);
  EXPECT_GT(nav.step(pose).linear_mps, 0.0);
  nav.cancel();
  EXPECT_FALSE(nav.active());
  EXPECT_NEAR(nav.step(pose).linear_mps, 0.0, 1e-12);
  EXPECT_TRUE(nav.remainingNodes().empty());
}

TEST(RouteNavigator, RejectsBadParameters)
{
  RouteNavigatorParams p;
  p.max_start_distance_m = 0.0;
  EXPECT_THROW(RouteNavigator(loadTopologicalMap(kMap), p), ConfigError);
  p = RouteNavigatorParams{};
  p.rejoin_distance_m = 0.0;
  EXPECT_THROW(RouteNavigator(loadTopologicalMap(kMap), p), ConfigError);
  p = RouteNavigatorParams{};
  p.tracker.speed_mps = -1.0;
  EXPECT_THROW(RouteNavigator(loadTopologicalMap(kMap), p), ConfigError);
}
