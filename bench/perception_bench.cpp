// Benchmarks of the stereo perception (scripts/bench perception), on one rendered frame of the
// corridor with the red chair 2 m or 3 m ahead and its region of interest: a 0.6 m square
// credible region around an estimate 0.11 m off, grown by the chair's radius, up to its height.
//
// BM_ColourBlobs/0     the paper's pipeline (HSV, thresholds, opening, closing, labelling) on
//                      the full 640 x 480 frame
// BM_ColourBlobs/R     the same on the region of interest only, the chair R m ahead
// BM_PerceptionStep/R  the whole step for one tracked obstacle: stereo in the ROI over the
//                      disparities the object can have, blobs, size check, pose

#include "rfid_stereo_nav/core/perception/colour_blobs.h"
#include "rfid_stereo_nav/core/perception/obstacle_pose.h"
#include "rfid_stereo_nav/core/perception/region_of_interest.h"
#include "rfid_stereo_nav/core/perception/stereo_matcher.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <benchmark/benchmark.h>

using namespace rfid_stereo_nav::core;

namespace
{

struct Fixture
{
  World world;
  std::size_t chair = 0;
  Eigen::Isometry3d optical;
  StereoFrame frame;
  cv::Rect roi;
  std::vector<Eigen::Vector2d> region;  ///< the credible region's corners, map frame
};

/// The chair @p range_m ahead of the camera.
Fixture makeFixture(double range_m)
{
  Fixture x;
  x.world = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  for (std::size_t i = 0; i < x.world.obstacles.size(); ++i) {
    if (x.world.obstacles[i].id == "red_chair") x.chair = i;
  }
  const WorldObstacle& c = x.world.obstacles[x.chair];
  x.optical = Eigen::Isometry3d::Identity();
  x.optical.translation() = Eigen::Vector3d(c.x_m - range_m, c.y_m - 0.3, 1.0);
  Eigen::Matrix3d look;
  look << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  x.optical.linear() = Eigen::AngleAxisd(0.14, Eigen::Vector3d::UnitY()).toRotationMatrix() * look;
  StereoRenderer(StereoCameraModel{}, RenderOptions{})
      .render(buildScene(x.world, 0.0), x.optical, x.frame);
  // The posterior's region: 0.6 m square around an estimate 0.1 m off the chair.
  const StereoCameraModel cam;
  const Eigen::Vector2d centre(c.x_m + 0.1, c.y_m - 0.05);
  for (const double sx : {-0.3, 0.3}) {
    for (const double sy : {-0.3, 0.3}) x.region.push_back(centre + Eigen::Vector2d(sx, sy));
  }
  x.roi = regionOfInterest(x.region, c.description.radius_m, c.description.height_m + 0.1,
                           x.optical, PinholeCamera{cam.fx(), cam.fy(), cam.cx(), cam.cy()},
                           cv::Size(cam.width, cam.height), 10);
  return x;
}

const Fixture& fixture(int range_m)
{
  static const Fixture at2 = makeFixture(2.0), at3 = makeFixture(3.0);
  return range_m == 3 ? at3 : at2;
}

void BM_ColourBlobs(benchmark::State& state)
{
  const Fixture& f = fixture(state.range(0) == 3 ? 3 : 2);
  const TagDescription& d = f.world.obstacles[f.chair].description;
  const cv::Rect roi =
      state.range(0) ? f.roi : cv::Rect(0, 0, f.frame.left.cols, f.frame.left.rows);
  for (auto _ : state) benchmark::DoNotOptimize(findColourBlobs(f.frame.left, roi, d));
  state.counters["roi_pixels"] = static_cast<double>(roi.area());
}

void BM_PerceptionStep(benchmark::State& state)
{
  const Fixture& f = fixture(static_cast<int>(state.range(0)));
  const TagDescription& d = f.world.obstacles[f.chair].description;
  const StereoCameraModel cam;
  const PinholeCamera pinhole{cam.fx(), cam.fy(), cam.cx(), cam.cy()};
  int found = 0;
  for (auto _ : state) {
    // Only the disparities the object can have.
    const DisparityRange range = disparityRangeFor(f.region, d.radius_m, d.height_m + 0.1,
                                                   f.optical, cam.fx(), cam.baseline_m, 4, 128);
    StereoMatcherParams sp;
    sp.min_disparity = range.min_disparity;
    sp.num_disparities = range.num_disparities;
    const cv::Mat disparity = StereoMatcher(sp).computeInRoi(f.frame.left, f.frame.right, f.roi);
    const cv::Mat depth = depthFromDisparity(disparity, cam.fx(), cam.baseline_m);
    const auto blobs = findColourBlobs(f.frame.left, f.roi, d);
    const auto pick = pickBlobBySize(blobs, depth, pinhole, d);
    if (pick) found += estimateObstaclePose(blobs[*pick], depth, pinhole, f.optical, d).has_value();
  }
  state.counters["found"] = found > 0 ? 1.0 : 0.0;
  state.counters["roi_pixels"] = static_cast<double>(f.roi.area());
}

}  // namespace

BENCHMARK(BM_ColourBlobs)->Arg(0)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PerceptionStep)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
