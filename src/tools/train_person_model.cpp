// train_person_model: the mean and threshold of the human pattern (the Hu invariants of the
// head-shoulder part) from labelled samples rendered by the simulator, stored as YAML.
//
//   train_person_model --world maps/corridor.world.yaml --out config/person_model.yaml
//                      [--samples 300] [--first-seed 100000] [--downscale 2] [--verbose 1]
//                      [--dump-dir D: the person segments as PNG]
//
// Each sample is a rendered corridor scene (core/sim/perception_scenes.h): a person of random
// height, build, clothes and facing 2.6-4.5 m away, alone, beside a decoy (coat rack, boxes,
// poster) or a decoy alone. The segments the detector examines (stereo depth in the region
// of interest, depth histogram, size tests, head-shoulder part) are labelled by the
// renderer's object labels: the person's are positives, all others negatives. The mean and
// spread come from the positives; the threshold keeps nearly all training positives.
// The seeds are far from the evaluation's (1-N), so the evaluation sees other scenes.

#include "rfid_stereo_nav/core/perception/person_detector.h"
#include "rfid_stereo_nav/core/perception/roi_depth.h"
#include "rfid_stereo_nav/core/sim/perception_scenes.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

int usage()
{
  std::cerr << "usage: train_person_model --world W --out model.yaml [--samples N] "
               "[--first-seed S] [--downscale 1|2|4] [--verbose 1] [--dump-dir D]\n";
  return 2;
}

struct Options
{
  std::string world_path, out_path;
  int samples = 300;
  long first_seed = 100000;
  bool verbose = false;
  std::string dump_dir;  ///< empty: no segment pictures
  PersonDetectorParams params;
};

/// The options of the command line, or nothing when an argument is unknown or a required one
/// is missing (the caller prints the usage). Arguments come in flag-value pairs; a last flag
/// without a value is ignored.
std::optional<Options> parseArgs(int argc, char** argv)
{
  Options o;
  PersonDetectorParams& params = o.params;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--world")
      o.world_path = v;
    else if (a == "--out")
      o.out_path = v;
    else if (a == "--samples")
      o.samples = std::atoi(v.c_str());
    else if (a == "--first-seed")
      o.first_seed = std::atol(v.c_str());
    else if (a == "--downscale")
      params.downscale = std::atoi(v.c_str());
    else if (a == "--verbose")
      o.verbose = v == "1";
    else if (a == "--dump-dir")
      o.dump_dir = v;
    else if (a == "--max-head-m")
      params.max_head_width_m = std::atof(v.c_str());
    else if (a == "--head-band-m")
      params.head_band_m = std::atof(v.c_str());
    else if (a == "--max-slope")
      params.max_depth_slope = std::atof(v.c_str());
    else if (a == "--max-width-m")
      params.max_width_m = std::atof(v.c_str());
    else if (a == "--body-widths")
      params.max_body_head_widths = std::atof(v.c_str());
    else if (a == "--uniqueness")
      params.stereo.uniqueness_ratio = std::atoi(v.c_str());
    else if (a == "--fill-px")
      params.stereo.fill_holes_max_px = std::atoi(v.c_str());
    else if (a == "--open-px")
      params.open_px = std::atoi(v.c_str());
    else if (a == "--min-head-m")
      params.min_head_width_m = std::atof(v.c_str());
    else if (a == "--shoulder-ratio")
      params.min_shoulder_head_ratio = std::atof(v.c_str());
    else if (a == "--half-depth-m")
      params.segment_half_depth_m = std::atof(v.c_str());
    else
      return std::nullopt;
  }
  if (o.world_path.empty() || o.out_path.empty() || o.samples < 10) return std::nullopt;
  return o;
}

/// The Hu invariants of the segments that passed the size and head-shoulder tests, split by
/// the renderer's labels, with the sample index each came from.
struct Training
{
  std::vector<std::array<double, 7>> positives, negatives;
  std::vector<int> positive_sample, negative_sample;
  int persons_seen = 0;     ///< samples whose person is in the rendered scene
  int person_segments = 0;  ///< segments labelled as the person, before the shape tests
};

/// Writes, for --dump-dir, the left image at the detector's resolution with @p seg over it,
/// and beside it the depth (0-6 m in false colour, black without an estimate).
void dumpSegment(const Options& o, std::uint64_t seed, const StereoFrame& frame,
                 const RoiDepth& depth, const DepthSegment& seg, bool is_person)
{
  cv::Mat view;
  cv::resize(frame.left, view, depth.depth_m.size(), 0, 0, cv::INTER_AREA);
  view(seg.bbox).setTo(cv::Scalar(0, 255, 0), seg.mask);
  cv::rectangle(view, depth.roi, cv::Scalar(0, 255, 255), 1);
  cv::hconcat(view, falseColourDepth(depth.depth_m, 6.0), view);
  cv::imwrite(o.dump_dir + (is_person ? "/person_" : "/other_") + std::to_string(seed) + ".png",
              view);
}

/// Renders training sample @p i, runs the detector's segmentation and head-shoulder analysis
/// on it and adds what passed to @p t. With --verbose, prints why the person's segments
/// failed and which negatives passed, as they are met.
void collectSample(const World& corridor, const Options& o, int i, Training& t)
{
  const PersonDetectorParams& params = o.params;
  const StereoCameraModel cam;
  const PinholeCamera pinhole{cam.fx(), cam.fy(), cam.cx(), cam.cy()};
  const std::uint64_t seed = static_cast<std::uint64_t>(o.first_seed + i);
  const PeopleSampleKind kind = peopleSampleKind(i);
  const PerceptionSample s = makePeopleSample(corridor, seed, kind);
  const Scene scene = buildScene(s.world, 0.0);
  StereoRenderer renderer(cam, RenderOptions{2.0, 0.05, static_cast<std::uint32_t>(seed)});
  StereoFrame frame;
  renderer.render(scene, s.optical, frame);
  const double top = s.description.height_m + 0.15;
  const cv::Rect roi = regionOfInterest(s.region, s.description.radius_m, top, s.optical, pinhole,
                                        cv::Size(cam.width, cam.height), 10);
  const DisparityRange range = disparityRangeFor(s.region, s.description.radius_m, top, s.optical,
                                                 cam.fx(), cam.baseline_m, 4, 128);
  const RoiDepth depth = depthInRoi(frame.left, frame.right, roi, pinhole, cam.baseline_m, range,
                                    params.stereo, params.downscale);
  const int person = sceneObjectIndex(scene, s.subject_id);
  if (person >= 0) ++t.persons_seen;
  for (const DepthSegment& seg :
       depthSegments(depth.depth_m, depth.roi, depth.camera, s.optical, params)) {
    const bool is_person =
        person >= 0 && majorityLabel(frame.labels, seg.mask, seg.bbox, params.downscale) == person;
    if (!o.dump_dir.empty() && (is_person || seg.reject_reason.empty()))
      dumpSegment(o, seed, frame, depth, seg, is_person);
    t.person_segments += is_person;
    // A segment the image cuts has no head to learn from.
    if (!seg.reject_reason.empty() || seg.head_cut) {
      if (o.verbose && is_person)
        std::printf("seed %lu: person segment: %s\n", static_cast<unsigned long>(seed),
                    seg.head_cut ? "head above the image" : seg.reject_reason.c_str());
      continue;
    }
    const HeadShoulder hs =
        analyseHeadShoulder(seg.mask, seg.bbox, seg.depth_m, depth.camera, params);
    if (!hs.valid) {
      if (o.verbose && is_person)
        std::printf("seed %lu: person head-shoulder: %s\n", static_cast<unsigned long>(seed),
                    hs.reject_reason.c_str());
      continue;
    }
    (is_person ? t.positives : t.negatives).push_back(hs.hu);
    (is_person ? t.positive_sample : t.negative_sample).push_back(i);
    if (o.verbose && !is_person) {
      const int label = majorityLabel(frame.labels, seg.mask, seg.bbox, params.downscale);
      std::printf(
          "seed %lu: negative passed the shape tests: %s (top %.2f m, width %.2f m, "
          "head %d px)\n",
          static_cast<unsigned long>(seed),
          label >= 0 ? scene.objects[static_cast<std::size_t>(label)].id.c_str() : "building",
          seg.top_m, seg.width_m, hs.head_width_px);
    }
  }
}

/// The trained model with what the report says about it.
struct Result
{
  Training training;
  PersonModel model;
  /// Hu distances to the model of the training positives and negatives, ascending.
  std::vector<double> positive_distances, negative_distances;
  /// Per sample, as the evaluation counts: the person found, a false detection.
  std::vector<bool> found, false_hit;
};

/// The mean and spread of the positives' invariants.
PersonModel fitModel(const std::vector<std::array<double, 7>>& positives)
{
  PersonModel model;
  model.samples = static_cast<int>(positives.size());
  for (std::size_t k = 0; k < 7; ++k) {
    double sum = 0, sq = 0;
    for (const auto& h : positives) sum += h[k];
    const double mean = sum / static_cast<double>(positives.size());
    for (const auto& h : positives) sq += (h[k] - mean) * (h[k] - mean);
    model.hu_mean[k] = mean;
    // A floor on the spread: an invariant that barely varies in training must not make
    // every small rendering difference look foreign.
    model.hu_stddev[k] = std::max(0.05, std::sqrt(sq / static_cast<double>(positives.size() - 1)));
  }
  return model;
}

/// Sets the model's threshold from @p r's training set and scores the samples with it.
void setThreshold(int samples, Result& r)
{
  const Training& t = r.training;
  for (const auto& h : t.positives) r.positive_distances.push_back(huDistance(h, r.model));
  for (const auto& h : t.negatives) r.negative_distances.push_back(huDistance(h, r.model));
  std::vector<double>& dp = r.positive_distances;
  std::sort(dp.begin(), dp.end());
  std::sort(r.negative_distances.begin(), r.negative_distances.end());
  // The threshold: 10 % beyond the distance that keeps 97.5 % of the training positives.
  // Recall is what the robot needs (a person missed is a person run into); the decoys the
  // threshold then admits are counted below and in the evaluation.
  const double best =
      1.1 * dp[std::min(dp.size() - 1, static_cast<std::size_t>(0.975 * (dp.size() - 1) + 0.5))];
  r.model.distance_threshold = best;
  r.found.assign(static_cast<std::size_t>(samples), false);
  r.false_hit.assign(static_cast<std::size_t>(samples), false);
  for (std::size_t k = 0; k < t.positives.size(); ++k) {
    if (huDistance(t.positives[k], r.model) <= best)
      r.found[static_cast<std::size_t>(t.positive_sample[k])] = true;
  }
  for (std::size_t k = 0; k < t.negatives.size(); ++k) {
    if (huDistance(t.negatives[k], r.model) <= best)
      r.false_hit[static_cast<std::size_t>(t.negative_sample[k])] = true;
  }
}

/// Renders and examines the training samples and fits the model. Throws on a bad parameter or
/// world, and when fewer than 10 positives pass the tests.
Result run(const Options& o)
{
  o.params.validate();
  const World corridor = loadWorld(o.world_path);
  Result r;
  for (int i = 0; i < o.samples; ++i) collectSample(corridor, o, i, r.training);
  if (r.training.positives.size() < 10) {
    throw std::runtime_error("only " + std::to_string(r.training.positives.size()) +
                             " positive samples passed the size and head-shoulder tests");
  }
  r.model = fitModel(r.training.positives);
  setThreshold(o.samples, r);
  return r;
}

/// With --verbose the samples the model gets wrong; then writes the model to --out and prints
/// its summary. Throws when the model cannot be written.
void report(const Result& r, const Options& o)
{
  for (int k = 0; k < o.samples && o.verbose; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    if (peopleSampleKind(k) != PeopleSampleKind::kDecoyAlone && !r.found[i])
      std::printf("missed the person of seed %ld\n", o.first_seed + k);
    if (r.false_hit[i]) std::printf("false detection in seed %ld\n", o.first_seed + k);
  }
  const auto count = [](const std::vector<bool>& v) {
    return static_cast<int>(std::count(v.begin(), v.end(), true));
  };
  const auto below = [](const std::vector<double>& v, double t) {
    return v.empty() ? 0.0
                     : static_cast<double>(std::upper_bound(v.begin(), v.end(), t) - v.begin()) /
                           static_cast<double>(v.size());
  };
  const double threshold = r.model.distance_threshold;
  char comment[400];
  std::snprintf(comment, sizeof comment,
                "Person model from train_person_model: %d samples from seed %ld, downscale %d; "
                "%zu positives, %zu negatives; threshold keeps %.3f of positives, %.3f of "
                "negatives.",
                o.samples, o.first_seed, o.params.downscale, r.training.positives.size(),
                r.training.negatives.size(), below(r.positive_distances, threshold),
                below(r.negative_distances, threshold));
  savePersonModel(o.out_path, r.model, comment);
  std::printf("%s\n", comment);
  std::printf(
      "persons in %d samples, %d person segments; found %d of the persons; %d "
      "samples with a false detection; wrote %s\n",
      r.training.persons_seen, r.training.person_segments, count(r.found), count(r.false_hit),
      o.out_path.c_str());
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
    std::cerr << "train_person_model: " << e.what() << "\n";
    return 1;
  }
}
