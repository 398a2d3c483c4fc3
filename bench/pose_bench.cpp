// The robot's pose from one landmark node (scripts/bench navigation: pose_ms, closed_form_ms):
// the four tags of node A of maps/corridor.world.yaml seen from 3 m before them, 0.3 m off the
// centre line, turned 5 deg, with exact bearings and ranges.
//   BM_ClosedFormPose    the paper's closed form (closed_form_pose.h)
//   BM_LeastSquaresPose  Levenberg-Marquardt over the four bearings and four stereo ranges,
//                        started from a guess 0.2 m and 3 deg off (least_squares_pose.h)

#include "rfid_stereo_nav/core/nav/closed_form_pose.h"
#include "rfid_stereo_nav/core/nav/least_squares_pose.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <stdexcept>

using namespace rfid_stereo_nav::core;

namespace
{

std::array<LandmarkObservation, 4> nodeA(const mrpt::math::TPose2D& robot,
                                         const CameraMount2D& mount)
{
  const double xs[4] = {0.415, 1.585, 0.415, 1.585}, ys[4] = {1.165, 1.165, -1.165, -1.165};
  std::array<LandmarkObservation, 4> tags;
  for (std::size_t i = 0; i < 4; ++i) {
    tags[i].tag_id = "1000010" + std::to_string(i + 1);
    tags[i].x_m = xs[i];
    tags[i].y_m = ys[i];
    tags[i].bearing_rad = predictBearing(robot, mount, xs[i], ys[i]);
    tags[i].range_m = predictRange(robot, mount, xs[i], ys[i]);
    tags[i].node_index = static_cast<int>(i + 1);
  }
  return tags;
}

const mrpt::math::TPose2D kRobot{-2.6, 0.3, 5.0 * M_PI / 180};

void BM_ClosedFormPose(benchmark::State& state)
{
  const CameraMount2D mount;
  const auto tags = nodeA(kRobot, mount);
  for (auto _ : state) {
    const ClosedFormResult r = closedFormPose(tags, mount);
    if (r.status != PoseStatus::kOk) throw std::runtime_error(r.detail);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ClosedFormPose)->Unit(benchmark::kMicrosecond);

void BM_LeastSquaresPose(benchmark::State& state)
{
  const CameraMount2D mount;
  const auto tags = nodeA(kRobot, mount);
  const std::vector<LandmarkObservation> obs(tags.begin(), tags.end());
  const mrpt::math::TPose2D guess{kRobot.x + 0.2, kRobot.y - 0.1, kRobot.phi + 0.05};
  for (auto _ : state) {
    const PoseEstimate e = leastSquaresPose(obs, mount, guess);
    if (e.status != PoseStatus::kOk) throw std::runtime_error(e.detail);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_LeastSquaresPose)->Unit(benchmark::kMicrosecond);

}  // namespace
