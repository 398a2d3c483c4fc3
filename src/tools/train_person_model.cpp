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

}  // namespace

int main(int argc, char** argv)
{
  std::string world_path, out_path;
  int samples = 300;
  bool verbose = false;
  std::string dump_dir;
  PersonDetectorParams params;
  long first_seed = 100000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--world")
      world_path = v;
    else if (a == "--out")
      out_path = v;
    else if (a == "--samples")
      samples = std::atoi(v.c_str());
    else if (a == "--first-seed")
      first_seed = std::atol(v.c_str());
    else if (a == "--downscale")
      params.downscale = std::atoi(v.c_str());
    else if (a == "--verbose")
      verbose = v == "1";
    else if (a == "--dump-dir")
      dump_dir = v;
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
      return usage();
  }
  if (world_path.empty() || out_path.empty() || samples < 10) return usage();
  try {
    params.validate();
    const World corridor = loadWorld(world_path);
    const StereoCameraModel cam;
    const PinholeCamera pinhole{cam.fx(), cam.fy(), cam.cx(), cam.cy()};
    std::vector<std::array<double, 7>> positives, negatives;
    std::vector<int> positive_sample, negative_sample;  // which sample each came from
    int persons_seen = 0, person_segments = 0;
    for (int i = 0; i < samples; ++i) {
      const std::uint64_t seed = static_cast<std::uint64_t>(first_seed + i);
      const PeopleSampleKind kind = peopleSampleKind(i);
      const PerceptionSample s = makePeopleSample(corridor, seed, kind);
      const Scene scene = buildScene(s.world, 0.0);
      StereoRenderer renderer(cam, RenderOptions{2.0, 0.05, static_cast<std::uint32_t>(seed)});
      StereoFrame frame;
      renderer.render(scene, s.optical, frame);
      const double top = s.description.height_m + 0.15;
      const cv::Rect roi = regionOfInterest(s.region, s.description.radius_m, top, s.optical,
                                            pinhole, cv::Size(cam.width, cam.height), 10);
      const DisparityRange range = disparityRangeFor(s.region, s.description.radius_m, top,
                                                     s.optical, cam.fx(), cam.baseline_m, 4, 128);
      const RoiDepth depth = depthInRoi(frame.left, frame.right, roi, pinhole, cam.baseline_m,
                                        range, params.stereo, params.downscale);
      const int person = sceneObjectIndex(scene, s.subject_id);
      if (person >= 0) ++persons_seen;
      for (const DepthSegment& seg :
           depthSegments(depth.depth_m, depth.roi, depth.camera, s.optical, params)) {
        const bool is_person = person >= 0 && majorityLabel(frame.labels, seg.mask, seg.bbox,
                                                            params.downscale) == person;
        if (!dump_dir.empty() && (is_person || seg.reject_reason.empty())) {
          // The left image at the detector's resolution with the segment over it.
          cv::Mat view;
          cv::resize(frame.left, view, depth.depth_m.size(), 0, 0, cv::INTER_AREA);
          view(seg.bbox).setTo(cv::Scalar(0, 255, 0), seg.mask);
          cv::rectangle(view, depth.roi, cv::Scalar(0, 255, 255), 1);
          // Beside it the depth, 0-6 m in false colour, black without an estimate.
          cv::hconcat(view, falseColourDepth(depth.depth_m, 6.0), view);
          cv::imwrite(
              dump_dir + (is_person ? "/person_" : "/other_") + std::to_string(seed) + ".png",
              view);
        }
        person_segments += is_person;
        // A segment the image cuts has no head to learn from.
        if (!seg.reject_reason.empty() || seg.head_cut) {
          if (verbose && is_person)
            std::printf("seed %lu: person segment: %s\n", static_cast<unsigned long>(seed),
                        seg.head_cut ? "head above the image" : seg.reject_reason.c_str());
          continue;
        }
        const HeadShoulder hs =
            analyseHeadShoulder(seg.mask, seg.bbox, seg.depth_m, depth.camera, params);
        if (!hs.valid) {
          if (verbose && is_person)
            std::printf("seed %lu: person head-shoulder: %s\n", static_cast<unsigned long>(seed),
                        hs.reject_reason.c_str());
          continue;
        }
        (is_person ? positives : negatives).push_back(hs.hu);
        (is_person ? positive_sample : negative_sample).push_back(i);
        if (verbose && !is_person) {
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
    if (positives.size() < 10) {
      std::cerr << "train_person_model: only " << positives.size()
                << " positive samples passed the size and head-shoulder tests\n";
      return 1;
    }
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
      model.hu_stddev[k] =
          std::max(0.05, std::sqrt(sq / static_cast<double>(positives.size() - 1)));
    }
    std::vector<double> dp, dn;
    for (const auto& h : positives) dp.push_back(huDistance(h, model));
    for (const auto& h : negatives) dn.push_back(huDistance(h, model));
    std::sort(dp.begin(), dp.end());
    std::sort(dn.begin(), dn.end());
    // The threshold: 10 % beyond the distance that keeps 97.5 % of the training positives.
    // Recall is what the robot needs (a person missed is a person run into); the decoys the
    // threshold then admits are counted below and in the evaluation.
    const double best =
        1.1 * dp[std::min(dp.size() - 1, static_cast<std::size_t>(0.975 * (dp.size() - 1) + 0.5))];
    model.distance_threshold = best;
    // Per sample, as the evaluation counts: persons found, and samples with a false detection.
    std::vector<bool> found(static_cast<std::size_t>(samples), false),
        false_hit(static_cast<std::size_t>(samples), false);
    for (std::size_t k = 0; k < positives.size(); ++k) {
      if (huDistance(positives[k], model) <= best)
        found[static_cast<std::size_t>(positive_sample[k])] = true;
    }
    for (std::size_t k = 0; k < negatives.size(); ++k) {
      if (huDistance(negatives[k], model) <= best)
        false_hit[static_cast<std::size_t>(negative_sample[k])] = true;
    }
    for (int k = 0; k < samples && verbose; ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      if (peopleSampleKind(k) != PeopleSampleKind::kDecoyAlone && !found[i])
        std::printf("missed the person of seed %ld\n", first_seed + k);
      if (false_hit[i]) std::printf("false detection in seed %ld\n", first_seed + k);
    }
    const auto count = [](const std::vector<bool>& v) {
      return static_cast<int>(std::count(v.begin(), v.end(), true));
    };
    const auto below = [](const std::vector<double>& v, double t) {
      return v.empty() ? 0.0
                       : static_cast<double>(std::upper_bound(v.begin(), v.end(), t) - v.begin()) /
                             static_cast<double>(v.size());
    };
    char comment[400];
    std::snprintf(comment, sizeof comment,
                  "Person model from train_person_model: %d samples from seed %ld, downscale %d; "
                  "%zu positives, %zu negatives; threshold keeps %.3f of positives, %.3f of "
                  "negatives.",
                  samples, first_seed, params.downscale, positives.size(), negatives.size(),
                  below(dp, best), below(dn, best));
    savePersonModel(out_path, model, comment);
    std::printf("%s\n", comment);
    std::printf(
        "persons in %d samples, %d person segments; found %d of the persons; %d "
        "samples with a false detection; wrote %s\n",
        persons_seen, person_segments, count(found), count(false_hit), out_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "train_person_model: " << e.what() << "\n";
    return 1;
  }
}
