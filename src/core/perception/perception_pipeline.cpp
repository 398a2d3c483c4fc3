#include "rfid_stereo_nav/core/perception/perception_pipeline.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/perception/roi_depth.h"

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace rfid_stereo_nav::core
{

void PerceptionParams::validate() const
{
  auto bad = [](const std::string& what) { throw ConfigError("perception: " + what); };
  if (roi_margin_px < 0) bad("roi_margin_px must be >= 0");
  if (!(height_margin_m >= 0.0)) bad("height_margin_m must be >= 0");
  if (disparity_margin_px < 0) bad("disparity_margin_px must be >= 0");
  if (max_num_disparities < 16 || max_num_disparities % 16 != 0) {
    bad("max_num_disparities must be a positive multiple of 16");
  }
  if (!(credible_mass > 0.0 && credible_mass < 1.0)) bad("credible_mass must be in (0, 1)");
  if (!(max_region_area_m2 > 0.0)) bad("max_region_area_m2 must be > 0");
  if (!(min_depth_fraction >= 0.0 && min_depth_fraction <= 1.0)) {
    bad("min_depth_fraction must be in [0, 1]");
  }
  if (!(min_texture_grey >= 0.0)) bad("min_texture_grey must be >= 0");
  stereo.validate();
  blobs.validate();
  noise.validate();
  people.validate();
  if (!(person_gate_m >= 0.0)) bad("person_gate_m must be >= 0");
  if (!(obstacle_gate_m >= 0.0)) bad("obstacle_gate_m must be >= 0");
  if (obstacle_downscale != 1 && obstacle_downscale != 2 && obstacle_downscale != 4)
    bad("obstacle_downscale must be 1, 2 or 4");
}

const char* toString(TagOutcome outcome)
{
  switch (outcome) {
    case TagOutcome::kDetected:
      return "detected";
    case TagOutcome::kNotAnObstacle:
      return "not an obstacle";
    case TagOutcome::kNoPersonModel:
      return "person (no person model)";
    case TagOutcome::kNoPerson:
      return "nobody in the region passed the human model";
    case TagOutcome::kRegionTooLarge:
      return "credible region too large";
    case TagOutcome::kBadPosterior:
      return "posterior not finite";
    case TagOutcome::kRoiOffImage:
      return "region of interest off the image";
    case TagOutcome::kNoDepth:
      return "no depth in the region";
    case TagOutcome::kNoBlob:
      return "no blob of the tag's colour and size";
    case TagOutcome::kNoPose:
      return "blob did not fit the object's shape";
    case TagOutcome::kOutsidePosterior:
      return "found far from the tag's posterior (something else)";
    case TagOutcome::kCutByImageSide:
      return "the blob touches the image's side (partly out of view)";
  }
  return "?";
}

PerceptionPipeline::PerceptionPipeline(const PerceptionParams& params,
                                       std::optional<PersonModel> person_model)
    : params_(params), person_model_(std::move(person_model))
{
  params_.validate();
  if (person_model_) person_model_->validate();
}

namespace
{

bool isPerson(const TagDescription& d)
{
  return d.kind == TagKind::kPerson || d.object_class == ObjectClass::kPerson;
}

bool isObstacle(const TagDescription& d)
{
  return d.kind == TagKind::kObstacle || d.object_class == ObjectClass::kChair ||
         d.object_class == ObjectClass::kTable || d.object_class == ObjectClass::kBox;
}

double finiteFraction(const cv::Mat& image, const cv::Rect& roi)
{
  if (roi.area() <= 0) return 0.0;
  const cv::Mat part = image(roi);
  int finite = 0;
  for (int v = 0; v < part.rows; ++v) {
    const float* row = part.ptr<float>(v);
    for (int u = 0; u < part.cols; ++u) finite += std::isfinite(row[u]) ? 1 : 0;
  }
  return static_cast<double>(finite) / roi.area();
}

void checkInput(const StereoInput& in)
{
  if (in.left_bgr.empty() || in.left_bgr.type() != CV_8UC3 || in.right_bgr.type() != CV_8UC3 ||
      in.left_bgr.size() != in.right_bgr.size()) {
    throw std::invalid_argument("perception: needs two 8-bit BGR images of the same size");
  }
  if (!(in.camera.fx > 0.0 && in.camera.fy > 0.0) || !std::isfinite(in.camera.cx) ||
      !std::isfinite(in.camera.cy)) {
    throw std::invalid_argument("perception: camera needs fx, fy > 0 and a finite centre");
  }
  if (!(in.baseline_m > 0.0 && std::isfinite(in.baseline_m))) {
    throw std::invalid_argument("perception: baseline must be finite and > 0");
  }
  if (!in.optical_in_map.matrix().allFinite()) {
    throw std::invalid_argument("perception: the camera pose is not finite");
  }
}

double greyStdDev(const cv::Mat& grey, const cv::Rect& roi)
{
  cv::Scalar mean, sd;
  cv::meanStdDev(grey(roi), mean, sd);
  return sd[0];
}

/// Whether @p at lies within @p gate_m plus twice the largest standard deviation of
/// @p posterior from its mean.
bool withinGate(const Eigen::Vector2d& at, const PlanarGaussian& posterior, double gate_m)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(posterior.cov_m2);
  const double sigma = std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
  return (at - posterior.mean_m).norm() <= gate_m + 2.0 * sigma;
}

struct Candidate
{
  std::size_t index;
  cv::Rect roi;
  DisparityRange range;
};

struct PersonCandidate
{
  std::size_t index;
  cv::Rect roi;
  std::vector<Eigen::Vector2d> region;
};

/// Checks @p tag and sets its region of interest in @p report; @p region (map frame) and
/// @p height_m are those of the object's search. False, with the report's outcome, when the
/// tag needs no stereo.
bool tagRegion(const StereoInput& input, const TrackedTag& tag, const PerceptionParams& params,
               TagReport& report, std::vector<Eigen::Vector2d>& region, double& height_m)
{
  const TagDescription& d = tag.description;
  if (!isPerson(d) && !isObstacle(d)) {
    report.outcome = TagOutcome::kNotAnObstacle;
    return false;
  }
  if (!tag.posterior.mean_m.allFinite() || !tag.posterior.cov_m2.allFinite()) {
    report.outcome = TagOutcome::kBadPosterior;
    return false;
  }
  const double area = tag.region_area_m2 > 0.0
                          ? tag.region_area_m2
                          : credibleEllipseArea(tag.posterior, params.credible_mass);
  if (!tag.search_region && area > params.max_region_area_m2) {
    report.outcome = TagOutcome::kRegionTooLarge;
    return false;
  }
  region = tag.region_map;
  if (region.empty()) region = credibleEllipse(tag.posterior, params.credible_mass);
  height_m = d.height_m + params.height_margin_m;
  report.roi = regionOfInterest(region, d.radius_m, height_m, input.optical_in_map, input.camera,
                                input.left_bgr.size(), params.roi_margin_px);
  if (report.roi.area() <= 0) {
    report.outcome = TagOutcome::kRoiOffImage;
    return false;
  }
  return true;
}

/// The stereo work of every tag, in the order of @p tags: obstacles to @p candidates, people
/// to @p person_candidates (with @p person_model; without, they are skipped and counted).
/// The other tags get their outcome in @p result.
void planStereo(const StereoInput& input, const std::vector<TrackedTag>& tags,
                const PerceptionParams& params, bool person_model, PerceptionResult& result,
                std::vector<Candidate>& candidates, std::vector<PersonCandidate>& person_candidates)
{
  for (std::size_t i = 0; i < tags.size(); ++i) {
    const TrackedTag& tag = tags[i];
    TagReport& report = result.tags[i];
    report.tag_id = tag.tag_id;
    std::vector<Eigen::Vector2d> region;
    double height = 0.0;
    if (!tagRegion(input, tag, params, report, region, height)) continue;
    if (isPerson(tag.description)) {
      // People have their own stereo step, at the detector's resolution and settings.
      if (person_model) {
        person_candidates.push_back(PersonCandidate{i, report.roi, region});
      } else {
        report.outcome = TagOutcome::kNoPersonModel;
        ++result.people_skipped;
      }
      continue;
    }
    const DisparityRange r = disparityRangeFor(
        region, tag.description.radius_m, height, input.optical_in_map, input.camera.fx,
        input.baseline_m, params.disparity_margin_px, params.max_num_disparities);
    candidates.push_back(Candidate{i, report.roi, r});
  }
}

/// Whether @p person is within @p gate_m of one of @p people: two person tags read at once
/// search the same stretch ahead and find the same person.
bool foundBefore(const std::vector<ObstacleDetection>& people, const ObstacleDetection& person,
                 double gate_m)
{
  return std::any_of(people.begin(), people.end(), [&](const ObstacleDetection& o) {
    return (o.stereo.mean_m - person.stereo.mean_m).norm() < gate_m;
  });
}

/// The candidates whose region has texture enough for stereo; the others are "no depth".
std::vector<Candidate> textured(std::vector<Candidate> candidates, const cv::Mat& grey,
                                double min_texture_grey, PerceptionResult& result)
{
  std::vector<Candidate> kept;
  for (Candidate& c : candidates) {
    if (greyStdDev(grey, c.roi) < min_texture_grey) {
      result.tags[c.index].outcome = TagOutcome::kNoDepth;
    } else {
      kept.push_back(std::move(c));
    }
  }
  return kept;
}

/// One stereo run for all tags: the union of their regions, the union of their disparity
/// ranges (the matcher's setup and the rows above the regions cost more than extra columns).
void setStereoRegion(const std::vector<Candidate>& candidates, int max_num_disparities,
                     PerceptionResult& result)
{
  int d_lo = std::numeric_limits<int>::max(), d_hi = 0;
  for (const Candidate& c : candidates) {
    d_lo = std::min(d_lo, c.range.min_disparity);
    d_hi = std::max(d_hi, c.range.min_disparity + c.range.num_disparities);
    result.stereo_roi = result.stereo_roi.area() > 0 ? (result.stereo_roi | c.roi) : c.roi;
  }
  result.disparity_range.min_disparity = d_lo;
  result.disparity_range.num_disparities =
      std::clamp((d_hi - d_lo + 15) / 16 * 16, 16, max_num_disparities);
}

/// Stereo in result.stereo_roi over result.disparity_range: result.disparity_px and
/// result.depth_m. False (nothing computed) when the image is too narrow for 16 disparities.
bool obstacleDepth(const StereoInput& input, const PerceptionParams& params,
                   PerceptionResult& result)
{
  const cv::Size size = input.left_bgr.size();
  if (params.obstacle_downscale == 1) {
    StereoMatcherParams sp = params.stereo;
    sp.min_disparity = result.disparity_range.min_disparity;
    // A region reaching very near the camera: search what the image's width allows (as
    // depthInRoi() does); nearer points get no depth.
    const int room = size.width - sp.block_size - 1 - sp.min_disparity;
    if (room < 16) return false;
    sp.num_disparities = std::min(result.disparity_range.num_disparities, room / 16 * 16);
    result.disparity_px =
        StereoMatcher(sp).computeInRoi(input.left_bgr, input.right_bgr, result.stereo_roi);
    result.depth_m = depthFromDisparity(result.disparity_px, input.camera.fx, input.baseline_m);
  } else {
    // Stereo on the shrunk pair, its depth brought back to the full image (each pixel the
    // depth of the shrunk pixel it lies in); the blobs stay at full resolution.
    const RoiDepth small = depthInRoi(input.left_bgr, input.right_bgr, result.stereo_roi,
                                      input.camera, input.baseline_m, result.disparity_range,
                                      params.stereo, params.obstacle_downscale);
    cv::resize(small.depth_m, result.depth_m, size, 0, 0, cv::INTER_NEAREST);
    cv::Mat outside(size, CV_8UC1, cv::Scalar(255));
    outside(result.stereo_roi).setTo(0);
    result.depth_m.setTo(cv::Scalar(std::nanf("")), outside);
    result.disparity_px = input.camera.fx * input.baseline_m / result.depth_m;
  }
  return true;
}

}  // namespace

PerceptionResult PerceptionPipeline::process(const StereoInput& input,
                                             const std::vector<TrackedTag>& tags) const
{
  checkInput(input);
  PerceptionResult result;
  result.tags.resize(tags.size());
  std::vector<Candidate> candidates;
  std::vector<PersonCandidate> person_candidates;
  planStereo(input, tags, params_, person_model_.has_value(), result, candidates,
             person_candidates);
  if (candidates.empty() && person_candidates.empty()) return result;
  cv::Mat grey;
  cv::cvtColor(input.left_bgr, grey, cv::COLOR_BGR2GRAY);
  for (const PersonCandidate& c : person_candidates) {
    TagReport& report = result.tags[c.index];
    if (greyStdDev(grey, c.roi) < params_.min_texture_grey) {
      report.outcome = TagOutcome::kNoDepth;
      continue;
    }
    auto person = detectPerson(input, tags[c.index], c.region, c.roi, report);
    if (!person) continue;
    // The same person found for two tags is reported once, for the first tag.
    if (foundBefore(result.people, *person, params_.person_gate_m)) {
      report.outcome = TagOutcome::kNoPerson;
      continue;
    }
    result.people.push_back(std::move(*person));
  }
  candidates = textured(std::move(candidates), grey, params_.min_texture_grey, result);
  if (candidates.empty()) return result;
  setStereoRegion(candidates, params_.max_num_disparities, result);
  if (!obstacleDepth(input, params_, result)) {
    for (const Candidate& c : candidates) result.tags[c.index].outcome = TagOutcome::kNoDepth;
    return result;
  }
  result.depth_fraction = finiteFraction(result.disparity_px, result.stereo_roi);
  for (const Candidate& c : candidates) {
    TagReport& report = result.tags[c.index];
    if (finiteFraction(result.disparity_px, c.roi) < params_.min_depth_fraction) {
      report.outcome = TagOutcome::kNoDepth;
      continue;
    }
    auto detection = detectObstacle(input, tags[c.index], c.roi, result.depth_m, report);
    if (detection) result.obstacles.push_back(std::move(*detection));
  }
  return result;
}

std::optional<ObstacleDetection> PerceptionPipeline::detectObstacle(const StereoInput& input,
                                                                    const TrackedTag& tag,
                                                                    const cv::Rect& roi,
                                                                    const cv::Mat& depth_m,
                                                                    TagReport& report) const
{
  const TagDescription& d = tag.description;
  const std::vector<ColourBlob> blobs = findColourBlobs(input.left_bgr, roi, d, params_.blobs);
  const auto pick = pickBlobBySize(blobs, depth_m, input.camera, d);
  if (!pick) {
    report.outcome = TagOutcome::kNoBlob;
    return std::nullopt;
  }
  const ColourBlob& blob = blobs[*pick];
  report.blob_bbox = blob.bbox;
  if (blob.bbox.x <= 0 || blob.bbox.x + blob.bbox.width >= input.left_bgr.cols) {
    report.outcome = TagOutcome::kCutByImageSide;
    return std::nullopt;
  }
  const auto pose = estimateObstaclePose(blob, depth_m, input.camera, input.optical_in_map, d);
  // The object's centre at half its height stands for where its points were measured.
  const Eigen::Vector3d centre_in_optical =
      pose ? Eigen::Vector3d(input.optical_in_map.inverse() *
                             Eigen::Vector3d(pose->x_m, pose->y_m, 0.5 * d.height_m))
           : Eigen::Vector3d::Zero();
  if (!pose || !(centre_in_optical.z() > 0.1)) {
    report.outcome = TagOutcome::kNoPose;
    return std::nullopt;
  }
  // A blob of the right colour and size far from where the tag's posterior says the object
  // is, is something else (a wall of the same colour behind the region): taking it would
  // also pull the posterior there.
  if (!withinGate(Eigen::Vector2d(pose->x_m, pose->y_m), tag.posterior, params_.obstacle_gate_m)) {
    report.outcome = TagOutcome::kOutsidePosterior;
    return std::nullopt;
  }
  ObstacleDetection det;
  det.tag_id = tag.tag_id;
  det.object_class = d.object_class;
  det.pose = *pose;
  det.stereo = stereoPositionMeasurement(Eigen::Vector2d(pose->x_m, pose->y_m), centre_in_optical,
                                         input.optical_in_map, input.camera.fx, input.baseline_m,
                                         params_.noise);
  det.fused = fuseGaussians(tag.posterior, det.stereo);
  det.theta_sigma_rad = params_.noise.theta_sigma_rad;
  det.radius_m = d.radius_m;
  det.radius_err_m = radiusError(det.fused.cov_m2);
  det.posterior_radius_err_m = radiusError(tag.posterior.cov_m2);
  det.width_m = blob.bbox.width * pose->range_m / input.camera.fx;
  det.height_m = blob.bbox.height * pose->range_m / input.camera.fy;
  det.bbox = blob.bbox;
  report.outcome = TagOutcome::kDetected;
  return det;
}

std::optional<ObstacleDetection> PerceptionPipeline::detectPerson(
    const StereoInput& input, const TrackedTag& tag, const std::vector<Eigen::Vector2d>& region,
    const cv::Rect& roi, TagReport& report) const
{
  const TagDescription& d = tag.description;
  const PersonDetectorParams& pp = params_.people;
  const double height = d.height_m + params_.height_margin_m;
  const DisparityRange range =
      disparityRangeFor(region, d.radius_m, height, input.optical_in_map, input.camera.fx,
                        input.baseline_m, params_.disparity_margin_px, params_.max_num_disparities);
  const RoiDepth depth = depthInRoi(input.left_bgr, input.right_bgr, roi, input.camera,
                                    input.baseline_m, range, pp.stereo, pp.downscale);
  if (finiteFraction(depth.depth_m, depth.roi) < params_.min_depth_fraction) {
    report.outcome = TagOutcome::kNoDepth;
    return std::nullopt;
  }
  // Of the people in the region, the one nearest the tag's posterior, if near enough.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(tag.posterior.cov_m2);
  const double gate =
      params_.person_gate_m + 2.0 * std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
  const PersonDetection* best = nullptr;
  double best_distance = gate;
  const std::vector<PersonDetection> found = detectPeople(depth.depth_m, depth.roi, depth.camera,
                                                          input.optical_in_map, *person_model_, pp);
  for (const PersonDetection& p : found) {
    const double dist = (Eigen::Vector2d(p.x_m, p.y_m) - tag.posterior.mean_m).norm();
    if (dist <= best_distance) best = &p, best_distance = dist;
  }
  if (!best) {
    report.outcome = TagOutcome::kNoPerson;
    return std::nullopt;
  }
  const int k = depth.downscale;
  ObstacleDetection det;
  det.tag_id = tag.tag_id;
  det.object_class = ObjectClass::kPerson;
  det.pose.x_m = best->x_m;
  det.pose.y_m = best->y_m;
  det.pose.range_m = best->range_m;
  const Eigen::Vector3d centre_in_optical =
      input.optical_in_map.inverse() * Eigen::Vector3d(best->x_m, best->y_m, 0.5 * best->height_m);
  det.stereo = stereoPositionMeasurement(Eigen::Vector2d(best->x_m, best->y_m), centre_in_optical,
                                         input.optical_in_map, input.camera.fx / k,
                                         input.baseline_m, params_.noise);
  det.fused = fuseGaussians(tag.posterior, det.stereo);
  det.theta_sigma_rad = M_PI;  // a person's facing is not measured
  det.radius_m = d.radius_m;
  det.radius_err_m = radiusError(det.fused.cov_m2);
  det.posterior_radius_err_m = radiusError(tag.posterior.cov_m2);
  det.height_m = best->height_m;
  det.width_m = best->width_m;
  det.bbox =
      cv::Rect(best->bbox.x * k, best->bbox.y * k, best->bbox.width * k, best->bbox.height * k);
  report.blob_bbox = det.bbox;
  report.outcome = TagOutcome::kDetected;
  return det;
}

bool agreesWithPosterior(const ObstacleDetection& detection, const std::vector<TrackedTag>& tags,
                         double chi2)
{
  for (const TrackedTag& tag : tags) {
    if (tag.tag_id != detection.tag_id) continue;
    const Eigen::Vector2d e = detection.stereo.mean_m - tag.posterior.mean_m;
    const Eigen::Matrix2d s = tag.posterior.cov_m2 + detection.stereo.cov_m2;
    return e.dot(s.ldlt().solve(e)) <= chi2;
  }
  return false;
}

}  // namespace rfid_stereo_nav::core
