// eval_perception: the stereo perception on rendered frames of the corridor, against the
// renderer's truth (its own geometry, textures, shading and noise; the detectors see only the
// two images and the tag's description). Scenes: core/sim/perception_scenes.h.
//
//   eval_perception --world maps/corridor.world.yaml --person-model config/person_model.yaml
//                   [--seeds N] [--frames-dir D] [--verbose 1: why a person was missed]
//
// Chairs, one frame per seed: the region of interest from a posterior 0.15 m off, stereo in it,
// colour blobs, the pose; error against the true pose.
// People, five frames per seed: a person alone (twice), a person with a decoy beside them
// (twice: coat rack, boxes or a poster), a decoy alone where a person's posterior points. Ours:
// stereo in the person's region at half resolution, depth segments, head-shoulder, Hu
// moments. The baseline: OpenCV's HOG people detector (getDefaultPeopleDetector) on the full
// frame. A detection counts when its box's centre lies in the person's true (labelled) box
// and they overlap by at least 0.3 (intersection over union); every other detection is false.
// Prints a line per frame and, last, one JSON object of figures. --frames-dir writes the
// annotated left image of every frame there (chair_N.png, people_N.png), and its depth.

#include "rfid_stereo_nav/core/common/angles.h"
#include "rfid_stereo_nav/core/perception/colour_blobs.h"
#include "rfid_stereo_nav/core/perception/hog_people.h"
#include "rfid_stereo_nav/core/perception/obstacle_pose.h"
#include "rfid_stereo_nav/core/perception/perception_pipeline.h"
#include "rfid_stereo_nav/core/perception/person_detector.h"
#include "rfid_stereo_nav/core/perception/region_of_interest.h"
#include "rfid_stereo_nav/core/perception/roi_depth.h"
#include "rfid_stereo_nav/core/perception/stereo_matcher.h"
#include "rfid_stereo_nav/core/sim/perception_scenes.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

double median(std::vector<double> v)
{
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

double msSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

const StereoCameraModel kCamera;
const PinholeCamera kPinhole{kCamera.fx(), kCamera.fy(), kCamera.cx(), kCamera.cy()};

StereoFrame render(const PerceptionSample& s, std::uint32_t seed, Scene* scene_out = nullptr)
{
  const Scene scene = buildScene(s.world, 0.0);
  StereoRenderer renderer(kCamera, RenderOptions{2.0, 0.05, seed});
  StereoFrame frame;
  renderer.render(scene, s.optical, frame);
  if (scene_out) *scene_out = scene;
  return frame;
}

struct ChairFigures
{
  std::vector<double> errors, thetas, times;
  int detected = 0;
};

/// The tag of @p s as the tag localizer would report it: the posterior's mean, an isotropic
/// standard deviation of @p sigma_m, and its region.
TrackedTag trackedTagOf(const PerceptionSample& s, double sigma_m)
{
  TrackedTag t;
  t.tag_id = s.tag_id;
  t.description = s.description;
  t.posterior.mean_m = s.posterior_mean;
  t.posterior.cov_m2 = Eigen::Vector2d(sigma_m * sigma_m, sigma_m * sigma_m).asDiagonal();
  t.region_map = s.region;
  t.region_area_m2 = (s.region[3] - s.region[0]).cwiseAbs().prod();
  return t;
}

StereoInput inputOf(const StereoFrame& frame, const PerceptionSample& s)
{
  return StereoInput{frame.left, frame.right, kPinhole, kCamera.baseline_m, s.optical};
}

/// @p left with its depth beside it (0-6 m in false colour, black: none), for --frames-dir.
cv::Mat withDepth(const cv::Mat& left, const cv::Mat& depth_m)
{
  cv::Mat depth_view, out;
  cv::resize(falseColourDepth(depth_m, 6.0), depth_view, left.size(), 0, 0, cv::INTER_NEAREST);
  cv::hconcat(left, depth_view, out);
  return out;
}

void evaluateChair(const World& corridor, int seed, const PerceptionPipeline& pipeline,
                   const std::string& frames_dir, ChairFigures& out)
{
  const PerceptionSample s = makeChairSample(corridor, static_cast<std::uint64_t>(seed));
  const StereoFrame frame = render(s, static_cast<std::uint32_t>(seed));
  const auto start = std::chrono::steady_clock::now();
  const PerceptionResult r = pipeline.process(inputOf(frame, s), {trackedTagOf(s, 0.15)});
  out.times.push_back(msSince(start));
  if (!frames_dir.empty()) {
    cv::Mat view = frame.left.clone();
    cv::rectangle(view, r.tags[0].roi, cv::Scalar(0, 255, 255), 1);
    if (!r.tags[0].blob_bbox.empty())
      cv::rectangle(view, r.tags[0].blob_bbox, cv::Scalar(0, 255, 0), 2);
    cv::imwrite(frames_dir + "/chair_" + std::to_string(seed) + ".png",
                withDepth(view, r.depth_m.empty()
                                    ? cv::Mat(view.size(), CV_32FC1, cv::Scalar(std::nanf("")))
                                    : r.depth_m));
  }
  if (r.obstacles.empty()) {
    std::printf("chair  seed %2d %-10s not found: %s\n", seed, s.subject_id.c_str(),
                toString(r.tags[0].outcome));
    return;
  }
  const ObstaclePose& pose = r.obstacles.front().pose;
  ++out.detected;
  const double err = std::hypot(pose.x_m - s.true_x_m, pose.y_m - s.true_y_m);
  const double dtheta = std::abs(wrapAngle(pose.theta_rad - s.true_yaw_rad)) * 180.0 / M_PI;
  out.errors.push_back(err);
  out.thetas.push_back(dtheta);
  std::printf(
      "chair  seed %2d %-10s range %.2f m: error %.3f m, theta error %.1f deg, r_err "
      "%.3f m, %.1f ms\n",
      seed, s.subject_id.c_str(), pose.range_m, err, dtheta, r.obstacles.front().radius_err_m,
      out.times.back());
}

struct DetectorFigures
{
  int persons = 0, found = 0, false_detections = 0, frames = 0;
  std::vector<double> times, position_errors;
};

/// Scores @p boxes (full-image pixels) against the person's true box @p truth (empty: no
/// person); returns whether the person was found.
bool score(const std::vector<cv::Rect>& boxes, const cv::Rect& truth, DetectorFigures& f)
{
  ++f.frames;
  bool found = false;
  for (const cv::Rect& b : boxes) {
    if (!found && matchesTruth(b, truth)) {
      found = true;
    } else {
      ++f.false_detections;
    }
  }
  if (!truth.empty()) {
    ++f.persons;
    f.found += found;
  }
  return found;
}

const char* kindName(PeopleSampleKind k)
{
  switch (k) {
    case PeopleSampleKind::kPersonAlone:
      return "person";
    case PeopleSampleKind::kPersonWithDecoy:
      return "person+decoy";
    case PeopleSampleKind::kDecoyAlone:
      return "decoy";
  }
  return "?";
}

/// One people frame as both detectors saw it.
struct PeopleFrame
{
  PerceptionSample sample;
  Scene scene;
  StereoFrame frame;
  int person = -1;  ///< the person's index among the scene's objects; -1: no person
  cv::Rect truth;   ///< the person's labelled box [px]; empty: no person
  cv::Rect roi;     ///< the region of interest of the person's tag [px]
  std::vector<cv::Rect> our_boxes, hog_boxes;
  bool ours_found = false, hog_found = false;
};

/// Renders people frame @p seed of @p kind and runs both detectors on it, scoring them into
/// @p ours and @p baseline.
PeopleFrame detectPeople(const World& corridor, std::uint64_t seed, PeopleSampleKind kind,
                         const PerceptionPipeline& pipeline, const HogPeopleDetector& hog,
                         DetectorFigures& ours, DetectorFigures& baseline)
{
  PeopleFrame f;
  f.sample = makePeopleSample(corridor, seed, kind);
  const PerceptionSample& s = f.sample;
  f.frame = render(s, static_cast<std::uint32_t>(seed), &f.scene);
  f.person = sceneObjectIndex(f.scene, s.subject_id);
  f.truth = f.person >= 0 ? labelBox(f.frame.labels, f.person) : cv::Rect();

  // Ours as the perception nodelet runs it: the person's tag, its region, stereo inside it at
  // the detector's resolution, the person nearest the posterior.
  auto start = std::chrono::steady_clock::now();
  const PerceptionResult r = pipeline.process(inputOf(f.frame, s), {trackedTagOf(s, 0.2)});
  ours.times.push_back(msSince(start));
  for (const ObstacleDetection& p : r.people) f.our_boxes.push_back(p.bbox);
  f.ours_found = score(f.our_boxes, f.truth, ours);
  if (f.ours_found) {
    const ObstacleDetection& p = r.people.front();
    ours.position_errors.push_back(std::hypot(p.pose.x_m - s.true_x_m, p.pose.y_m - s.true_y_m));
  }
  f.roi = r.tags[0].roi;
  // The baseline on the full frame.
  start = std::chrono::steady_clock::now();
  f.hog_boxes = hog.detect(f.frame.left);
  baseline.times.push_back(msSince(start));
  f.hog_found = score(f.hog_boxes, f.truth, baseline);
  return f;
}

/// The line of people frame @p seed; the times are the last of @p ours and @p baseline.
void printPeopleFrame(std::uint64_t seed, PeopleSampleKind kind, const PeopleFrame& f,
                      const DetectorFigures& ours, const DetectorFigures& baseline)
{
  const PerceptionSample& s = f.sample;
  const double range_m = std::hypot(s.true_x_m - s.robot_x_m, s.true_y_m - s.robot_y_m);
  std::printf(
      "people seed %3lu %-12s %-9s %.2f m: ours %s (%zu boxes, %.1f ms), hog %s (%zu "
      "boxes, %.0f ms)\n",
      static_cast<unsigned long>(seed), kindName(kind),
      s.decoy_id.empty() ? "" : toString(s.world.decoys.front().kind), range_m,
      f.ours_found ? "found" : (f.truth.empty() ? "-" : "MISSED"), f.our_boxes.size(),
      ours.times.back(), f.hog_found ? "found" : (f.truth.empty() ? "-" : "missed"),
      f.hog_boxes.size(), baseline.times.back());
}

/// The depth the person detector saw in the tag's region, computed again.
RoiDepth detectorDepth(const PeopleFrame& f, const PerceptionPipeline& pipeline)
{
  const PerceptionSample& s = f.sample;
  const PersonDetectorParams& params = pipeline.params().people;
  const double top = s.description.height_m + pipeline.params().height_margin_m;
  return depthInRoi(f.frame.left, f.frame.right, f.roi, kPinhole, kCamera.baseline_m,
                    disparityRangeFor(s.region, s.description.radius_m, top, s.optical,
                                      kCamera.fx(), kCamera.baseline_m, 4, 128),
                    params.stereo, params.downscale);
}

/// Why the person was missed: every segment, what it shows and the test it failed.
void explainMiss(const PeopleFrame& f, const RoiDepth& depth, const PersonDetectorParams& params,
                 const PersonModel& model)
{
  const auto segments =
      depthSegments(depth.depth_m, depth.roi, depth.camera, f.sample.optical, params);
  std::printf(
      "    %zu segments in the region %dx%d (at the detector's resolution), %d pixels "
      "with depth\n",
      segments.size(), depth.roi.width, depth.roi.height,
      cv::countNonZero(depth.depth_m == depth.depth_m));
  for (const DepthSegment& seg : segments) {
    const int label = majorityLabel(f.frame.labels, seg.mask, seg.bbox, depth.downscale);
    std::string why = seg.reject_reason;
    if (why.empty() && seg.head_cut) {
      why = "taken by depth and size (head above the image)";
    } else if (why.empty()) {
      const HeadShoulder hs =
          analyseHeadShoulder(seg.mask, seg.bbox, seg.depth_m, depth.camera, params);
      why = hs.valid ? "Hu distance " + std::to_string(huDistance(hs.hu, model)) : hs.reject_reason;
    }
    std::printf("    segment of %s at %.2f m (%d x %d px): %s\n",
                label == f.person ? "the person"
                : label >= 0      ? "another object"
                                  : "the building",
                seg.depth_m, seg.bbox.width, seg.bbox.height, why.c_str());
  }
}

/// The annotated left image of people frame @p seed and its depth, for --frames-dir.
void writePeopleFrame(const PeopleFrame& f, const RoiDepth& depth, const std::string& frames_dir,
                      std::uint64_t seed)
{
  cv::Mat view = f.frame.left.clone();
  cv::rectangle(view, f.roi, cv::Scalar(0, 255, 255), 1);
  if (!f.truth.empty()) cv::rectangle(view, f.truth, cv::Scalar(255, 255, 255), 1);
  for (const cv::Rect& b : f.hog_boxes) cv::rectangle(view, b, cv::Scalar(255, 0, 0), 2);
  for (const cv::Rect& b : f.our_boxes) cv::rectangle(view, b, cv::Scalar(0, 255, 0), 2);
  view = withDepth(view, depth.depth_m);
  cv::imwrite(frames_dir + "/people_" + std::to_string(seed) + ".png", view);
}

void evaluatePeopleFrame(const World& corridor, std::uint64_t seed, PeopleSampleKind kind,
                         const PerceptionPipeline& pipeline, const PersonModel& model,
                         const HogPeopleDetector& hog, const std::string& frames_dir, bool verbose,
                         DetectorFigures& ours, DetectorFigures& baseline)
{
  const PeopleFrame f = detectPeople(corridor, seed, kind, pipeline, hog, ours, baseline);
  printPeopleFrame(seed, kind, f, ours, baseline);
  // For the diagnosis and the pictures: the depth the detector saw.
  const RoiDepth depth = verbose || !frames_dir.empty() ? detectorDepth(f, pipeline) : RoiDepth{};
  if (!f.ours_found && !f.truth.empty() && verbose)
    explainMiss(f, depth, pipeline.params().people, model);
  if (!frames_dir.empty()) writePeopleFrame(f, depth, frames_dir, seed);
}

double rate(int n, int d)
{
  return d > 0 ? static_cast<double>(n) / d : std::nan("");
}

int usage()
{
  std::cerr << "usage: eval_perception --world W --person-model M [--seeds N] [--frames-dir D] "
               "[--verbose 1]\n";
  return 2;
}

struct Options
{
  std::string world_path, model_path;
  std::string frames_dir;  ///< empty: no pictures
  int seeds = 20;
  bool verbose = false;
  PerceptionParams pipeline;
};

/// The options of the command line, or nothing when an argument is unknown or a required one
/// is missing (the caller prints the usage). Arguments come in flag-value pairs; a last flag
/// without a value is ignored. An unknown --obstacle-stereo throws ConfigError.
std::optional<Options> parseArgs(int argc, char** argv)
{
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--world")
      o.world_path = v;
    else if (a == "--person-model")
      o.model_path = v;
    else if (a == "--seeds")
      o.seeds = std::atoi(v.c_str());
    else if (a == "--frames-dir")
      o.frames_dir = v;
    else if (a == "--verbose")
      o.verbose = v == "1";
    else if (a == "--obstacle-stereo")
      o.pipeline.stereo.algorithm = stereoAlgorithmFromString(v);
    else if (a == "--obstacle-downscale")
      o.pipeline.obstacle_downscale = std::atoi(v.c_str());
    else if (a == "--obstacle-block")
      o.pipeline.stereo.block_size = std::atoi(v.c_str());
    else
      return std::nullopt;
  }
  if (o.world_path.empty() || o.model_path.empty() || o.seeds < 1) return std::nullopt;
  return o;
}

struct Result
{
  ChairFigures chairs;
  DetectorFigures ours, baseline;  ///< people: our detector, OpenCV's HOG
};

/// Evaluates the chair frames, then the people frames, printing a line per frame as it is
/// done. Throws for a world, person model or pipeline parameter that does not load.
Result run(const Options& o)
{
  const World corridor = loadWorld(o.world_path);
  const PersonModel model = loadPersonModel(o.model_path);
  const PerceptionPipeline pipeline(o.pipeline, model);
  Result r;
  for (int seed = 1; seed <= o.seeds; ++seed)
    evaluateChair(corridor, seed, pipeline, o.frames_dir, r.chairs);

  const HogPeopleDetector hog;
  for (int seed = 1; seed <= o.seeds; ++seed) {
    for (int k = 0; k < 5; ++k) {
      evaluatePeopleFrame(corridor, static_cast<std::uint64_t>(seed * 10 + k), peopleSampleKind(k),
                          pipeline, model, hog, o.frames_dir, o.verbose, r.ours, r.baseline);
    }
  }
  return r;
}

/// The last line: one JSON object of figures.
void report(const Result& r, const Options& o)
{
  const ChairFigures& chairs = r.chairs;
  const DetectorFigures& ours = r.ours;
  const DetectorFigures& baseline = r.baseline;
  std::printf(
      "{\"chairs\": %d, \"chair_detected\": %.3f, \"chair_median_error_m\": %.4f, "
      "\"chair_median_theta_deg\": %.2f, \"chair_ms\": %.1f, \"people_frames\": %d, "
      "\"persons\": %d, \"people_recall\": %.4f, \"people_fp_rate\": %.4f, "
      "\"people_median_error_m\": %.3f, \"people_ms\": %.1f, \"hog_recall\": %.4f, "
      "\"hog_fp_rate\": %.4f, \"hog_ms\": %.1f}\n",
      o.seeds, rate(chairs.detected, o.seeds), median(chairs.errors), median(chairs.thetas),
      median(chairs.times), ours.frames, ours.persons, rate(ours.found, ours.persons),
      rate(ours.false_detections, ours.frames), median(ours.position_errors), median(ours.times),
      rate(baseline.found, baseline.persons), rate(baseline.false_detections, baseline.frames),
      median(baseline.times));
}

}  // namespace

int main(int argc, char** argv)
{
  const std::optional<Options> options = parseArgs(argc, argv);
  if (!options) return usage();
  try {
    report(run(*options), *options);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "eval_perception: " << e.what() << "\n";
    return 1;
  }
}
