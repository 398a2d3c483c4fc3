// Benchmarks of the stereo perception (scripts/bench perception), on rendered frames of the
// corridor seen by the robot's level camera (core/sim/camera_mount.h).
//
// Obstacles: the red chair 2 m or 3 m ahead; its region of interest from a 0.6 m square
// credible region around an estimate 0.11 m off, grown by the chair's radius, up to its height.
//   BM_ColourBlobs/0     the paper's pipeline (HSV, thresholds, opening, closing, labelling) on
//                        the full 640 x 480 frame
//   BM_ColourBlobs/R     the same on the region of interest only, the chair R m ahead
//   BM_PerceptionStep/R/D  the whole perception step for one tracked obstacle
//                        (PerceptionPipeline::process: region, stereo in it over the
//                        disparities the object can have, blobs, size, pose, fusion), the
//                        obstacles' stereo at 1/D of the resolution
// People: three frames of a person 2.6-4.5 m ahead (core/sim/perception_scenes.h, seeds 1-3).
//   BM_PeopleStep/i      ours: PerceptionPipeline::process for the person's tag (stereo at half
//                        resolution in its region, depth segments, head-shoulder, Hu moments)
//   BM_HogFullFrame/i    OpenCV's HOG people detector (getDefaultPeopleDetector) on the full
//                        frame (core/perception/hog_people.h, as eval_perception)

#include "rfid_stereo_nav/core/perception/colour_blobs.h"
#include "rfid_stereo_nav/core/perception/hog_people.h"
#include "rfid_stereo_nav/core/perception/perception_pipeline.h"
#include "rfid_stereo_nav/core/perception/region_of_interest.h"
#include "rfid_stereo_nav/core/sim/perception_scenes.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <benchmark/benchmark.h>

using namespace rfid_stereo_nav::core;

namespace
{

const StereoCameraModel kCamera;
const PinholeCamera kPinhole{kCamera.fx(), kCamera.fy(), kCamera.cx(), kCamera.cy()};

struct ChairFixture
{
  WorldObstacle chair;
  StereoInput input;
  TrackedTag tag;
  cv::Rect roi;
};

/// The red chair @p range_m ahead of the camera.
ChairFixture makeChairFixture(double range_m)
{
  ChairFixture x;
  const World world = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  for (const WorldObstacle& o : world.obstacles) {
    if (o.id == "red_chair") x.chair = o;
  }
  const CameraMount mount;
  x.input.optical_in_map =
      leftOpticalInMap(x.chair.x_m - range_m - mount.x_m, x.chair.y_m - 0.3, 0.0, mount);
  StereoFrame frame;
  World empty = world;
  empty.people.clear();
  StereoRenderer(kCamera, RenderOptions{})
      .render(buildScene(empty, 0.0), x.input.optical_in_map, frame);
  x.input.left_bgr = frame.left;
  x.input.right_bgr = frame.right;
  x.input.camera = kPinhole;
  x.input.baseline_m = kCamera.baseline_m;
  // The posterior: a 0.6 m square around an estimate 0.11 m off the chair.
  x.tag.tag_id = x.chair.tag_id;
  x.tag.description = x.chair.description;
  x.tag.posterior.mean_m = Eigen::Vector2d(x.chair.x_m + 0.1, x.chair.y_m - 0.05);
  x.tag.posterior.cov_m2 = Eigen::Vector2d(0.03, 0.03).asDiagonal();
  for (const double sx : {-0.3, 0.3}) {
    for (const double sy : {-0.3, 0.3})
      x.tag.region_map.push_back(x.tag.posterior.mean_m + Eigen::Vector2d(sx, sy));
  }
  x.tag.region_area_m2 = 0.36;
  x.roi = regionOfInterest(x.tag.region_map, x.chair.description.radius_m,
                           x.chair.description.height_m + 0.1, x.input.optical_in_map, kPinhole,
                           cv::Size(kCamera.width, kCamera.height), 10);
  return x;
}

const ChairFixture& chairFixture(int range_m)
{
  static const ChairFixture at2 = makeChairFixture(2.0), at3 = makeChairFixture(3.0);
  return range_m == 3 ? at3 : at2;
}

struct PeopleFixture
{
  StereoInput input;
  TrackedTag tag;
};

const PeopleFixture& peopleFixture(int i)
{
  static const std::vector<PeopleFixture> fixtures = [] {
    const World corridor = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
    std::vector<PeopleFixture> out;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const PerceptionSample s = makePeopleSample(corridor, seed, PeopleSampleKind::kPersonAlone);
      StereoFrame frame;
      StereoRenderer(kCamera, RenderOptions{2.0, 0.05, static_cast<std::uint32_t>(seed)})
          .render(buildScene(s.world, 0.0), s.optical, frame);
      PeopleFixture f;
      f.input = StereoInput{frame.left, frame.right, kPinhole, kCamera.baseline_m, s.optical};
      f.tag.tag_id = s.tag_id;
      f.tag.description = s.description;
      f.tag.posterior.mean_m = s.posterior_mean;
      f.tag.posterior.cov_m2 = Eigen::Vector2d(0.04, 0.04).asDiagonal();
      f.tag.region_map = s.region;
      f.tag.region_area_m2 = 0.64;
      out.push_back(f);
    }
    return out;
  }();
  return fixtures[static_cast<std::size_t>(i)];
}

void BM_ColourBlobs(benchmark::State& state)
{
  const ChairFixture& f = chairFixture(state.range(0) == 3 ? 3 : 2);
  const cv::Rect roi =
      state.range(0) ? f.roi : cv::Rect(0, 0, f.input.left_bgr.cols, f.input.left_bgr.rows);
  for (auto _ : state)
    benchmark::DoNotOptimize(findColourBlobs(f.input.left_bgr, roi, f.chair.description));
  state.counters["roi_pixels"] = static_cast<double>(roi.area());
}

void BM_PerceptionStep(benchmark::State& state)
{
  const ChairFixture& f = chairFixture(static_cast<int>(state.range(0)));
  PerceptionParams params;
  params.obstacle_downscale = static_cast<int>(state.range(1));
  const PerceptionPipeline pipeline{params};
  std::size_t found = 0;
  for (auto _ : state) found = pipeline.process(f.input, {f.tag}).obstacles.size();
  state.counters["found"] = static_cast<double>(found);
  state.counters["roi_pixels"] = static_cast<double>(f.roi.area());
}

void BM_PeopleStep(benchmark::State& state)
{
  const PeopleFixture& f = peopleFixture(static_cast<int>(state.range(0)));
  const PerceptionPipeline pipeline(
      PerceptionParams{},
      loadPersonModel(std::string(RSN_SOURCE_DIR) + "/launch/config/person_model.yaml"));
  std::size_t found = 0;
  for (auto _ : state) found = pipeline.process(f.input, {f.tag}).people.size();
  state.counters["found"] = static_cast<double>(found);
}

void BM_HogFullFrame(benchmark::State& state)
{
  const PeopleFixture& f = peopleFixture(static_cast<int>(state.range(0)));
  const HogPeopleDetector hog;
  std::vector<cv::Rect> found;
  for (auto _ : state) found = hog.detect(f.input.left_bgr);
  state.counters["found"] = static_cast<double>(found.size());
}

}  // namespace

BENCHMARK(BM_ColourBlobs)->Arg(0)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PerceptionStep)
    ->Args({2, 1})
    ->Args({3, 1})
    ->Args({2, 2})
    ->Args({3, 2})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PeopleStep)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HogFullFrame)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
