// The topological map: the edge code, the corridor's map file, shortest routes against routes
// counted by hand, and broken files that name the file and the entry.
#include "rfid_stereo_nav/core/nav/topological_map.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

const std::string kMap = std::string(RSN_SOURCE_DIR) + "/maps/corridor.topo.yaml";

std::string errorOf(const std::string& text)
{
  const std::string path = rfid_stereo_nav::test::writeTemp("broken.topo.yaml", text);
  return rfid_stereo_nav::test::configErrorOf([&] { loadTopologicalMap(path); });
}

const std::string kNodes =
    "nodes:\n"
    "  - {id: A, number: 1, x_m: 0, y_m: 0, tags: [a1, a2, a3, a4]}\n"
    "  - {id: B, number: 2, x_m: 3, y_m: 0, tags: [b1, b2, b3, b4]}\n"
    "  - {id: C, number: 3, x_m: 3, y_m: 4, tags: [c1, c2, c3, c4]}\n";

void expectSameNodes(const TopologicalMap& map, const World& world)
{
  ASSERT_EQ(map.nodes().size(), world.nodes.size());
  for (const WorldNode& w : world.nodes) {
    const TopoNode* n = map.node(w.id);
    ASSERT_NE(n, nullptr) << w.id;
    EXPECT_EQ(n->number, w.number) << w.id;
    EXPECT_NEAR(n->x_m, w.x_m, 1e-9) << w.id;
    EXPECT_NEAR(n->y_m, w.y_m, 1e-9) << w.id;
    // Its four tags are the world's tags of that node, in their index order.
    for (const WorldLandmarkTag& t : world.landmarks) {
      if (t.node == w.id) {
        EXPECT_EQ(n->tag_ids[static_cast<std::size_t>(t.index - 1)], t.tag_id);
      }
    }
  }
}

}  // namespace

TEST(EdgeCode, ReadsFromToAndDirection)
{
  const EdgeCode e = parseEdgeCode("010209");  // the protocol's example: 1 to 2 at 90 deg
  EXPECT_EQ(e.from, 1);
  EXPECT_EQ(e.to, 2);
  EXPECT_EQ(e.direction_tens_deg, 9);
  EXPECT_EQ(parseEdgeCode("993500").direction_tens_deg, 0);
  EXPECT_THROW(parseEdgeCode("010236"), std::invalid_argument);  // AA > 35
  EXPECT_THROW(parseEdgeCode("01020"), std::invalid_argument);
  EXPECT_THROW(parseEdgeCode("01x209"), std::invalid_argument);
  EXPECT_THROW(parseEdgeCode("020209"), std::invalid_argument);  // to itself
}

TEST(TopologicalMap, EachWorldsMapAgreesWithItsWorld)
{
  for (const std::string name : {"corridor", "office"}) {
    SCOPED_TRACE(name);
    const std::string maps = std::string(RSN_SOURCE_DIR) + "/maps/";
    const TopologicalMap map = loadTopologicalMap(maps + name + ".topo.yaml");
    const World world = loadWorld(maps + name + ".world.yaml");
    expectSameNodes(map, world);
  }
}

TEST(TopologicalMap, ShortestRoutesAreTheShortest)
{
  const TopologicalMap map = loadTopologicalMap(kMap);
  // A to F along the corridor: 1 2 3 4 6 (13.8 m).
  EXPECT_EQ(map.shortestRoute(1, 6), (std::vector<int>{1, 2, 3, 4, 6}));
  // A to E: via B (3 + 5 = 8 m) rather than via C (8.3 + 4.6 m).
  EXPECT_EQ(map.shortestRoute(1, 5), (std::vector<int>{1, 2, 5}));
  // D to E: via C (2.7 + 4.62 m) rather than B (8 + 5 m).
  EXPECT_EQ(map.shortestRoute(4, 5), (std::vector<int>{4, 3, 5}));
  EXPECT_EQ(map.shortestRoute(3, 3), (std::vector<int>{3}));
  EXPECT_FALSE(map.shortestRoute(1, 42));  // no such node
  EXPECT_FALSE(map.shortestRoute(-1, 2));
  // As the navigator logs them: node ids, numbers it does not know marked.
  EXPECT_EQ(routeText(map, *map.shortestRoute(1, 5)), "A -> B -> E");
  EXPECT_EQ(routeText(map, {3, 42}), "C -> ?42");
  EXPECT_EQ(routeText(map, {}), "");
}

TEST(TopologicalMap, OneWayEdgesAndUnreachableNodes)
{
  const std::string path = rfid_stereo_nav::test::writeTemp(
      "oneway.topo.yaml", kNodes + "edges: [\"010200\", \"020309\"]\n");
  const TopologicalMap map = loadTopologicalMap(path);
  EXPECT_EQ(map.shortestRoute(1, 3), (std::vector<int>{1, 2, 3}));
  EXPECT_FALSE(map.shortestRoute(3, 1));  // the edges lead one way only
  EXPECT_NEAR(map.edges()[1].length_m, 4.0, 1e-12);
  EXPECT_NEAR(map.edges()[1].heading_rad, M_PI / 2, 1e-12);
}

TEST(TopologicalMap, BrokenFilesNameTheFileAndTheEntry)
{
  EXPECT_EQ(errorOf(kNodes + "edges: [\"010200\"]\n"), "");
  auto expectError = [](const std::string& text, const std::string& entry) {
    const std::string e = errorOf(text);
    EXPECT_NE(e.find("broken.topo.yaml"), std::string::npos) << e;
    EXPECT_NE(e.find(entry), std::string::npos) << "expected '" << entry << "' in: " << e;
  };
  expectError(kNodes + "edges: [\"010200\", \"010700\"]\n", "'edges[1]'");  // unknown node 7
  expectError(kNodes + "edges: [\"010236\"]\n", "beyond 35");
  // B lies at 0 deg from A, not at 90.
  expectError(kNodes + "edges: [\"010209\"]\n", "says 90 deg");
  expectError(kNodes + "edges: [\"010200\", \"010200\"]\n", "given twice");
  expectError(kNodes +
                  "  - {id: A, number: 4, x_m: 0, y_m: 0, tags: [d1, d2, d3, d4]}\n"
                  "edges: []\n",
              "'nodes[3].id'");
  expectError(kNodes +
                  "  - {id: D, number: 2, x_m: 0, y_m: 0, tags: [d1, d2, d3, d4]}\n"
                  "edges: []\n",
              "'nodes[3].number'");
  expectError(kNodes +
                  "  - {id: D, number: 4, x_m: 0, y_m: 0, tags: [d1, d2]}\n"
                  "edges: []\n",
              "'nodes[3].tags'");
  expectError(kNodes + "edges: [\"0102\"]\n", "six decimal digits");
}

TEST(TopologicalMap, GeneratedGraphsMayNumberBeyond99)
{
  // Map files are limited to two digits by the edge code; graphs built in code are not.
  std::vector<TopoNode> nodes(3);
  const int numbers[3] = {7, 150, 9999};
  for (int i = 0; i < 3; ++i) {
    nodes[static_cast<std::size_t>(i)].number = numbers[i];
    nodes[static_cast<std::size_t>(i)].id = "n" + std::to_string(numbers[i]);
    nodes[static_cast<std::size_t>(i)].x_m = i;
  }
  const auto edge = [](int from, int to, double length_m) {
    TopoEdge e;
    e.from = from;
    e.to = to;
    e.length_m = length_m;
    return e;
  };
  const TopologicalMap map(nodes, {edge(7, 150, 1.0), edge(150, 9999, 1.0), edge(7, 9999, 5.0)});
  EXPECT_EQ(map.shortestRoute(7, 9999), (std::vector<int>{7, 150, 9999}));
  EXPECT_EQ(map.node(9999)->id, "n9999");
  EXPECT_EQ(map.node(10000), nullptr);
  EXPECT_EQ(map.node(8), nullptr);
  EXPECT_FALSE(map.shortestRoute(9999, 7).has_value());  // edges are directed
  nodes[0].number = -1;
  EXPECT_THROW(TopologicalMap(nodes, {}), std::invalid_argument);
  nodes[0].number = 150;
  EXPECT_THROW(TopologicalMap(nodes, {}), std::invalid_argument);  // used twice
  nodes[0].number = 7;
  EXPECT_THROW(TopologicalMap(nodes, {edge(7, 8, 1.0)}), std::invalid_argument);
}

TEST(TopologicalMap, EdgesTurnAtTheirViaPoints)
{
  const TopologicalMap map = loadTopologicalMap(kMap);
  const TopoEdge* b_to_e = map.edge(2, 5);
  ASSERT_NE(b_to_e, nullptr);
  ASSERT_EQ(b_to_e->via.size(), 1u);
  // B (4, 0) -> (7, 0) -> E (7, 4): 3 + 4 m, not the 5 m straight through the wall.
  EXPECT_NEAR(b_to_e->length_m, 7.0, 1e-9);
  EXPECT_EQ(map.edge(1, 3), nullptr);
  const std::vector<PathPoint> path = map.routePath({1, 2, 5});
  ASSERT_EQ(path.size(), 4u);
  EXPECT_NEAR(path[2].x_m, 7.0, 1e-9);
  EXPECT_NEAR(path[3].y_m, 4.0, 1e-9);
  EXPECT_THROW(map.routePath({1, 3}), std::invalid_argument);
  EXPECT_EQ(map.corridors().size(), 2u);
}

TEST(TopologicalMap, ViaPointsAndCorridorsAreChecked)
{
  const std::string edges = "edges: [\"010200\", \"020100\"]\n";
  EXPECT_NE(errorOf(kNodes + edges + "via: [{edge: \"010300\", points: [[1, 0]]}]\n")
                .find("'010300' is not one of the edges"),
            std::string::npos);
  EXPECT_NE(errorOf(kNodes + edges + "via: [{edge: \"010200\", points: [[1, 0, 2]]}]\n")
                .find("each point is [x, y]"),
            std::string::npos);
  const std::string corridor = "corridors: [{from: [-1, 0], to: [4, 0], half_width_m: 1}]\n";
  // Node C (3, 4) lies 4 m off the only corridor.
  EXPECT_NE(errorOf(kNodes + edges + corridor).find("node C lies outside every corridor"),
            std::string::npos);
  const std::string two =
      "corridors: [{from: [-1, 0], to: [4, 0], half_width_m: 1},"
      " {from: [3, -1], to: [3, 5], half_width_m: 1}]\n";
  EXPECT_NE(errorOf(kNodes + edges + "via: [{edge: \"010200\", points: [[1, 3]]}]\n" + two)
                .find("a via point lies outside every corridor"),
            std::string::npos);
  EXPECT_NE(errorOf(kNodes + edges + "corridors: [{from: [-1, 0], to: [4, 0], half_width_m: 0}]\n")
                .find("half_width_m"),
            std::string::npos);
}
