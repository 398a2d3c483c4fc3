// Benchmarks of the simulator (scripts/bench sim).
//
// BM_RenderStereoPair  one stereo pair, 640 x 480, of the corridor world (maps/), the robot's
//                      camera 4 m along the corridor looking down it, with depth and labels
// BM_BuildScene        the corridor's triangles at a time (people move)

#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <benchmark/benchmark.h>

using namespace rfid_stereo_nav::core;

namespace
{

Eigen::Isometry3d leftCameraAt(double x, double y, double yaw)
{
  Eigen::Matrix3d base_to_optical;
  base_to_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * base_to_optical;
  t.translation() = Eigen::Vector3d(x + 0.2, y + 0.06, 1.0);
  return t;
}

void BM_RenderStereoPair(benchmark::State& state)
{
  const World world = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  const Scene scene = buildScene(world, 0.0);
  StereoRenderer renderer(StereoCameraModel{}, RenderOptions{});
  StereoFrame frame;
  for (auto _ : state) {
    renderer.render(scene, leftCameraAt(4.0, 0.0, 0.0), frame);
    benchmark::DoNotOptimize(frame.left.data);
  }
  state.counters["triangles"] = static_cast<double>(scene.triangles.size());
}

void BM_BuildScene(benchmark::State& state)
{
  const World world = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(buildScene(world, t += 0.1));
  }
}

}  // namespace

BENCHMARK(BM_RenderStereoPair)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildScene)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
