#include "rfid_stereo_nav/core/localization/landmark_localizer.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/nav/pose2d_ops.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfid_stereo_nav::core
{

void LandmarkLocalizerParams::validate() const
{
  markers.validate();
  least_squares.validate();
  ekf.validate();
  if (!(noise.corner_sigma_px > 0.0)) throw ConfigError("noise.corner_sigma_px must be > 0");
  if (!(noise.disparity_sigma_px > 0.0)) throw ConfigError("noise.disparity_sigma_px must be > 0");
  if (!(landmark_timeout_s > 0.0)) throw ConfigError("landmark_timeout_s must be > 0");
  if (min_markers < 2) throw ConfigError("min_markers must be >= 2");
  if (!(max_fix_sigma_m > 0.0)) throw ConfigError("max_fix_sigma_m must be > 0");
  if (!(closed_form_memory_s >= 0.0))
    throw ConfigError("closed_form_memory_s must be >= 0 (0: this frame's markers only)");
}

const char* toString(FixUnused reason)
{
  switch (reason) {
    case FixUnused::kNone:
      return "used";
    case FixUnused::kNoLandmarkRead:
      return "no landmark read lately";
    case FixUnused::kTooFewMarkers:
      return "too few markers found";
    case FixUnused::kNoLeastSquares:
      return "no least squares pose";
    case FixUnused::kTooUncertain:
      return "too uncertain";
    case FixUnused::kGated:
      return "rejected by the EKF's gate";
  }
  return "unknown";
}

LandmarkLocalizer::LandmarkLocalizer(const LandmarkLocalizerParams& params,
                                     const mrpt::math::TPose2D& pose,
                                     const Eigen::Matrix3d& covariance)
    : params_(params), ekf_(params.ekf), odom_stamp_s_(std::numeric_limits<double>::quiet_NaN())
{
  params_.validate();
  ekf_.initialise(pose, covariance);
}

void LandmarkLocalizer::reset(const mrpt::math::TPose2D& pose, const Eigen::Matrix3d& covariance)
{
  ekf_.initialise(pose, covariance);
}

bool LandmarkLocalizer::onTagRead(const std::string& tag_id, const TagDescription& description,
                                  double stamp_s)
{
  if (description.kind != TagKind::kLandmark || description.marker_id < 0) return false;
  Remembered& r = landmarks_[tag_id];
  r.description = description;
  r.last_read_s = std::max(r.last_read_s, stamp_s);
  return true;
}

bool LandmarkLocalizer::onTagSeen(const std::string& tag_id, double stamp_s)
{
  const auto it = landmarks_.find(tag_id);
  if (it == landmarks_.end()) return false;
  it->second.last_read_s = std::max(it->second.last_read_s, stamp_s);
  return true;
}

std::vector<int> LandmarkLocalizer::expectedMarkers(double now_s) const
{
  std::vector<int> ids;
  for (const auto& [id, r] : landmarks_) {
    if (now_s - r.last_read_s <= params_.landmark_timeout_s) ids.push_back(r.description.marker_id);
  }
  return ids;
}

bool LandmarkLocalizer::onOdometry(const mrpt::math::TPose2D& odom_to_base, double stamp_s)
{
  if (odom_ && !(stamp_s > odom_stamp_s_)) return false;
  if (odom_) ekf_.predict(*odom_, odom_to_base);
  odom_ = odom_to_base;
  odom_stamp_s_ = stamp_s;
  return true;
}

mrpt::math::TPose2D LandmarkLocalizer::mapToOdom() const
{
  return core::mapToOdom(ekf_.pose(), odom_.value_or(mrpt::math::TPose2D(0, 0, 0)));
}

bool LandmarkFrameCounts::onFix(const LandmarkFix& fix)
{
  ++frames;
  if (fix.used) {
    ++fixes_used;
  } else if (!fix.measured.observations.empty()) {
    ++unused[toString(fix.unused)];
  }
  return fix.used;
}

LandmarkFix LandmarkLocalizer::onStereo(const cv::Mat& left, const cv::Mat* right,
                                        const PinholeIntrinsics& intrinsics,
                                        const CameraMount2D& mount,
                                        const mrpt::math::TPose2D& odom_at_image, double stamp_s)
{
  const std::vector<int> expected = expectedMarkers(stamp_s);
  MarkerDetections found;
  if (!expected.empty()) found = detectMarkers(left, right, intrinsics, params_.markers, &expected);
  return onMarkers(std::move(found), expected, intrinsics, mount, odom_at_image, stamp_s);
}

LandmarkFix LandmarkLocalizer::onMarkers(MarkerDetections found, const std::vector<int>& expected,
                                         const PinholeIntrinsics& intrinsics,
                                         const CameraMount2D& mount,
                                         const mrpt::math::TPose2D& odom_at_image, double stamp_s)
{
  LandmarkFix fix;
  fix.stamp_s = stamp_s;
  if (expected.empty()) {
    fix.unused = FixUnused::kNoLandmarkRead;
    fix.why_unused = "no landmark with a marker read in the last " +
                     std::to_string(params_.landmark_timeout_s) + " s";
    return fix;
  }
  fix.found = std::move(found);
  std::vector<KnownLandmark> known;
  for (const auto& [id, r] : landmarks_) known.push_back(KnownLandmark{id, r.description});
  fix.measured = landmarkObservations(fix.found, known, params_.noise, intrinsics);
  const std::vector<LandmarkObservation>& obs = fix.measured.observations;
  closedForm(fix.measured, mount, odom_at_image, stamp_s, fix);
  if (static_cast<int>(obs.size()) < params_.min_markers) {
    fix.unused = FixUnused::kTooFewMarkers;
    fix.why_unused = std::to_string(obs.size()) + " of " + std::to_string(expected.size()) +
                     " expected markers found, fewer than min_markers " +
                     std::to_string(params_.min_markers);
    return fix;
  }
  // The image is older than the estimate: compare them at the image's stamp, through the
  // odometry between the two.
  const mrpt::math::TPose2D image_to_now =
      odom_ ? composePose(inversePose(odom_at_image), *odom_) : mrpt::math::TPose2D(0, 0, 0);
  const mrpt::math::TPose2D prior = composePose(ekf_.pose(), inversePose(image_to_now));
  fix.least_squares =
      localizeFromLandmarks(obs, mount, prior, params_.least_squares, params_.closed_form);
  const PoseEstimate& ls = fix.least_squares;
  if (ls.status != PoseStatus::kOk) {
    fix.unused = FixUnused::kNoLeastSquares;
    fix.why_unused = std::string("least squares: ") + toString(ls.status) +
                     (ls.detail.empty() ? "" : " (" + ls.detail + ")");
    return fix;
  }
  const double sigma_m = std::sqrt(std::max(
      0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(ls.covariance.topLeftCorner<2, 2>())
               .eigenvalues()
               .maxCoeff()));
  if (!(sigma_m <= params_.max_fix_sigma_m)) {
    fix.unused = FixUnused::kTooUncertain;
    fix.why_unused = "position sigma " + std::to_string(sigma_m) + " m above max_fix_sigma_m";
    return fix;
  }
  fix.ekf = ekf_.update(composePose(ls.pose, image_to_now), ls.covariance);
  fix.used = fix.ekf.accepted;
  if (!fix.used) {
    fix.unused = FixUnused::kGated;
    fix.why_unused =
        "rejected by the EKF's gate (Mahalanobis^2 " + std::to_string(fix.ekf.mahalanobis2) + ")";
  }
  return fix;
}

void LandmarkLocalizer::closedForm(const LandmarkMeasurements& measured, const CameraMount2D& mount,
                                   const mrpt::math::TPose2D& odom_at_image, double stamp_s,
                                   LandmarkFix& fix)
{
  LandmarkMeasurements all = measured;
  std::vector<bool> carried(all.observations.size(), false);
  for (auto it = seen_.begin(); it != seen_.end();) {
    const bool in_this_frame =
        std::any_of(measured.observations.begin(), measured.observations.end(),
                    [&](const LandmarkObservation& o) { return o.tag_id == it->first; });
    const double age = stamp_s - it->second.stamp_s;
    if (!(age >= 0.0 && age <= params_.closed_form_memory_s)) {
      it = seen_.erase(it);  // too old (or from a clock that went back)
      continue;
    }
    if (!in_this_frame) {
      all.observations.push_back(carriedForward(it->second, odom_at_image, mount));
      all.node_ids.push_back(it->second.node_id);
      carried.push_back(true);
    }
    ++it;
  }
  for (std::size_t i = 0; i < measured.observations.size(); ++i) {
    if (measured.observations[i].hasRange())
      seen_[measured.observations[i].tag_id] = RememberedObservation{
          measured.observations[i], measured.node_ids[i], odom_at_image, stamp_s};
  }
  const auto quad = nodeQuad(all);
  if (!quad) return;
  fix.closed_form = closedFormPose(*quad, mount, params_.closed_form);
  for (const LandmarkObservation& o : *quad) {
    for (std::size_t i = 0; i < all.observations.size(); ++i)
      fix.closed_form_carried += carried[i] && all.observations[i].tag_id == o.tag_id;
  }
}

}  // namespace rfid_stereo_nav::core
