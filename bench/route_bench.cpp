// Shortest routes on a large topological map (scripts/bench navigation: route_ms_10k).
//   BM_ShortestRoute10k  TopologicalMap::shortestRoute from one corner of a 100 x 100 grid of
//                        nodes 1 m apart (edges between 4-neighbours, both ways) to the opposite
//                        corner, with 500 random long edges (fixed seed) that Dijkstra must
//                        weigh too
//   BM_BuildMap10k       building that map (the constructor's checks and adjacency)
// navigation_bench is built from several files (CMakeLists.txt); BENCHMARK_MAIN comes from
// benchmark::benchmark_main, or from here when that target does not exist.

#include "rfid_stereo_nav/core/nav/topological_map.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace rfid_stereo_nav::core;

namespace
{

constexpr int kSide = 100;

struct Graph
{
  std::vector<TopoNode> nodes;
  std::vector<TopoEdge> edges;
};

Graph makeGrid()
{
  Graph g;
  for (int r = 0; r < kSide; ++r) {
    for (int c = 0; c < kSide; ++c) {
      TopoNode n;
      n.number = r * kSide + c;
      n.id = std::to_string(n.number);
      n.x_m = c;
      n.y_m = r;
      g.nodes.push_back(n);
    }
  }
  const auto join = [&](int a, int b) {
    const TopoNode& na = g.nodes[static_cast<std::size_t>(a)];
    const TopoNode& nb = g.nodes[static_cast<std::size_t>(b)];
    for (const auto& [from, to] : {std::pair{&na, &nb}, std::pair{&nb, &na}}) {
      TopoEdge e;
      e.from = from->number;
      e.to = to->number;
      e.heading_rad = std::atan2(to->y_m - from->y_m, to->x_m - from->x_m);
      e.length_m = std::hypot(to->x_m - from->x_m, to->y_m - from->y_m);
      g.edges.push_back(e);
    }
  };
  for (int r = 0; r < kSide; ++r) {
    for (int c = 0; c < kSide; ++c) {
      if (c + 1 < kSide) join(r * kSide + c, r * kSide + c + 1);
      if (r + 1 < kSide) join(r * kSide + c, (r + 1) * kSide + c);
    }
  }
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> any(0, kSide * kSide - 1);
  for (int k = 0; k < 500; ++k) {
    const int a = any(rng), b = any(rng);
    if (a != b) join(a, b);
  }
  return g;
}

void BM_ShortestRoute10k(benchmark::State& state)
{
  Graph g = makeGrid();
  const TopologicalMap map(std::move(g.nodes), std::move(g.edges));
  const int goal = kSide * kSide - 1;
  for (auto _ : state) {
    auto route = map.shortestRoute(0, goal);
    if (!route || route->back() != goal) throw std::runtime_error("no route corner to corner");
    benchmark::DoNotOptimize(route);
  }
}
BENCHMARK(BM_ShortestRoute10k)->Unit(benchmark::kMillisecond);

void BM_BuildMap10k(benchmark::State& state)
{
  const Graph g = makeGrid();
  for (auto _ : state) {
    TopologicalMap map(g.nodes, g.edges);
    benchmark::DoNotOptimize(map);
  }
}
BENCHMARK(BM_BuildMap10k)->Unit(benchmark::kMillisecond);

}  // namespace

#ifdef RSN_BENCHMARK_OWN_MAIN
BENCHMARK_MAIN();
#endif
