// The worlds scripts/eval stack runs, each with its topological map: the map's nodes are the
// world's (numbers, tags, positions), its corridors are the free space between the world's
// walls (no wall inside them, the start and the route A -> F well inside), and every piece of
// furniture stands in them leaving the robot's disc and margins a way past at its true
// footprint, which its circumscribed circle does not always leave.
#include "rfid_stereo_nav/core/nav/topological_map.h"
#include "rfid_stereo_nav/core/planning/footprint_box.h"
#include "rfid_stereo_nav/core/planning/local_planner.h"
#include "rfid_stereo_nav/core/planning/navigator_config.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace rfid_stereo_nav::core;

namespace
{

const std::string kMaps = std::string(RSN_SOURCE_DIR) + "/maps/";
/// The navigator's robot_radius_m + clearance_margin_m [m].
double requiredM()
{
  const NavigatorConfig c =
      loadNavigatorConfig(std::string(RSN_SOURCE_DIR) + "/launch/config/navigator.yaml");
  return c.planner.robot_radius_m + c.planner.clearance_margin_m;
}
const double kRequiredM = requiredM();

class ShippedMap : public ::testing::TestWithParam<std::string>
{
 protected:
  void SetUp() override
  {
    world = loadWorld(kMaps + GetParam() + ".world.yaml");
    map = std::make_unique<TopologicalMap>(loadTopologicalMap(kMaps + GetParam() + ".topo.yaml"));
    strips = stripsOf(*map);
  }
  World world;
  std::unique_ptr<TopologicalMap> map;
  std::vector<CorridorStrip> strips;
};

}  // namespace

TEST_P(ShippedMap, ItsNodesAreTheWorldsNodes)
{
  ASSERT_EQ(map->nodes().size(), world.nodes.size());
  for (const WorldNode& n : world.nodes) {
    const TopoNode* t = map->node(n.id);
    ASSERT_NE(t, nullptr) << n.id;
    EXPECT_EQ(t->number, n.number) << n.id;
    EXPECT_NEAR(t->x_m, n.x_m, 0.01) << n.id;
    EXPECT_NEAR(t->y_m, n.y_m, 0.01) << n.id;
    for (const WorldLandmarkTag& l : world.landmarks) {
      if (l.node == n.id) {
        EXPECT_EQ(t->tag_ids[l.index - 1], l.tag_id) << n.id << l.index;
      }
    }
  }
}

TEST_P(ShippedMap, ItsCorridorsAreTheFreeSpaceBetweenTheWalls)
{
  for (const WorldWall& w : world.walls) {
    for (int k = 0; k <= 100; ++k) {
      const double f = k / 100.0;
      const double x = w.from.x_m + f * (w.to.x_m - w.from.x_m);
      const double y = w.from.y_m + f * (w.to.y_m - w.from.y_m);
      EXPECT_LE(wallClearance(x, y, strips), 0.01)
          << "a wall inside a corridor at " << x << ", " << y;
    }
  }
  EXPECT_GE(wallClearance(world.start_x_m, world.start_y_m, strips), kRequiredM);
  const std::optional<std::vector<int>> route =
      map->shortestRoute(map->node("A")->number, map->node("F")->number);
  ASSERT_TRUE(route);
  const std::vector<PathPoint> path = map->routePath(*route);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (int k = 0; k <= 50; ++k) {
      const double f = k / 50.0;
      const double x = path[i].x_m + f * (path[i + 1].x_m - path[i].x_m);
      const double y = path[i].y_m + f * (path[i + 1].y_m - path[i].y_m);
      EXPECT_GE(wallClearance(x, y, strips), kRequiredM) << "the route at " << x << ", " << y;
    }
  }
}

TEST_P(ShippedMap, EveryPieceOfFurnitureLeavesTheRobotAWayPast)
{
  for (const WorldObstacle& o : world.obstacles) {
    const double l = 0.5 * o.description.footprint_length_m;
    const double w = 0.5 * o.description.footprint_width_m;
    CircularObstacle truth;
    truth.id = o.id;
    truth.x_m = o.x_m;
    truth.y_m = o.y_m;
    truth.radius_m = o.description.radius_m;
    truth.box = FootprintBox{l, w, o.yaw_rad};
    EXPECT_GE(passageWidthBeside(truth, strips, {truth}), 2.0 * kRequiredM) << o.id;
    EXPECT_GE(o.description.radius_m, std::hypot(l, w) - 1e-3) << o.id << ": r circumscribes";
    const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
    for (const double su : {-1.0, 1.0})
      for (const double sv : {-1.0, 1.0})
        EXPECT_GE(
            wallClearance(o.x_m + su * l * c - sv * w * s, o.y_m + su * l * s + sv * w * c, strips),
            0.0)
            << o.id << " stands outside the corridors";
  }
}

INSTANTIATE_TEST_SUITE_P(Worlds, ShippedMap,
                         ::testing::Values("corridor", "turn", "junction", "passage"));

TEST(ShippedMaps, InThePassageTheFurnituresCirclesWouldCloseItTheirFootprintsDoNot)
{
  // Localized to +-0.15 m (r_err of a posterior after driving past), each piece's circle
  // R = r + r_err leaves less than the robot's disc and margins beside it; the box its
  // footprint can stand in between the walls, grown by the same error, leaves more.
  constexpr double kErrorM = 0.15;
  const World world = loadWorld(kMaps + "passage.world.yaml");
  const std::vector<CorridorStrip> strips =
      stripsOf(loadTopologicalMap(kMaps + "passage.topo.yaml"));
  ASSERT_FALSE(world.obstacles.empty());
  for (const WorldObstacle& o : world.obstacles) {
    CircularObstacle estimate;
    estimate.id = o.id;
    estimate.x_m = o.x_m;
    estimate.y_m = o.y_m;
    estimate.radius_m = o.description.radius_m;
    estimate.position_error_m = kErrorM;
    EXPECT_LT(passageWidthBeside(estimate, strips, {estimate}), 2.0 * kRequiredM) << o.id;
    const double sigma_m = 0.5 * kErrorM;
    estimate.box = footprintBetweenWalls(
        0.5 * o.description.footprint_length_m, 0.5 * o.description.footprint_width_m,
        PositionEstimate{o.x_m, o.y_m, sigma_m * sigma_m, 0.0, sigma_m * sigma_m}, strips);
    EXPECT_GT(passageWidthBeside(estimate, strips, {estimate}), 2.0 * kRequiredM) << o.id;
  }
}
