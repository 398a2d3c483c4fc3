// The robot localization of the paper's section 6 as one object: the reader says which landmark
// tags are near (their memory holds their map position, node and printed marker), the camera
// then looks for those markers only, the pose follows by least squares over their bearings and
// stereo ranges (the paper's closed form beside it when a node's four tags are seen), and an
// EKF fuses the fixes with odometry into base_link's pose in the map and the map -> odom
// transform of REP 105. ROS-free; the landmark_localizer nodelet and the navigation trial use
// it alike.
#pragma once

#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/localization/landmark_observations.h"
#include "rfid_stereo_nav/core/nav/closed_form_pose.h"
#include "rfid_stereo_nav/core/nav/least_squares_pose.h"
#include "rfid_stereo_nav/core/nav/pose_ekf.h"
#include "rfid_stereo_nav/core/perception/landmark_detector.h"

#include <mrpt/math/TPose2D.h>
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

struct LandmarkLocalizerParams
{
  LandmarkDetectorParams markers;
  LandmarkNoise noise;
  LeastSquaresParams least_squares;
  ClosedFormParams closed_form;
  PoseEkfParams ekf;
  /// A landmark read this long ago is still looked for in the images [s].
  double landmark_timeout_s = 2.0;
  /// Fewer markers than this give no fix (two with stereo ranges fix the pose) [-].
  int min_markers = 2;
  /// A fix whose covariance says the position is worse than this (1 sigma) is not used [m].
  double max_fix_sigma_m = 0.25;
  /**
   * The paper's closed form needs a node's four tags at once, and the 43 degree camera sees
   * all four only from far off, where the markers are too small to find. Markers measured
   * (with a stereo range) in frames this recent are carried forward by odometry to complete
   * the four (LandmarkFix::closed_form_carried counts them) [s]; 0: this frame's only. The
   * least squares fix uses this frame's markers alone.
   */
  double closed_form_memory_s = 3.0;

  /// Throws ConfigError naming the bad field.
  void validate() const;
};

/// Why a frame's fix was not given to the EKF (a count per reason goes to the diagnostics).
enum class FixUnused
{
  kNone,            ///< it was used
  kNoLandmarkRead,  ///< no landmark with a marker read within landmark_timeout_s
  kTooFewMarkers,   ///< fewer than min_markers of the expected markers found
  kNoLeastSquares,  ///< the least squares pose failed (degenerate, ill-conditioned, ...)
  kTooUncertain,    ///< its position sigma is above max_fix_sigma_m
  kGated,           ///< the EKF's gate rejected it
};
const char* toString(FixUnused reason);

/// What one stereo frame gave.
struct LandmarkFix
{
  double stamp_s = 0.0;
  MarkerDetections found;
  LandmarkMeasurements measured;
  PoseEstimate least_squares;  ///< base_link in the map at the image's stamp
  /// The paper's closed form, when the four tags of one node were measured (in this frame,
  /// or closed_form_carried of them within closed_form_memory_s before it).
  std::optional<ClosedFormResult> closed_form;
  int closed_form_carried = 0;
  bool used = false;    ///< the EKF was updated with it
  EkfUpdateResult ekf;  ///< the gate's verdict when it was offered to the EKF
  FixUnused unused = FixUnused::kNone;
  std::string why_unused;  ///< the reason with its figures; empty when used
};

/// What became of the frames offered to a localizer, for its diagnostics.
struct LandmarkFrameCounts
{
  std::uint64_t frames = 0, fixes_used = 0;
  /// Fixes with markers that were not used, by FixUnused; frames skipped, by the text of the
  /// reason before its first ':'.
  std::map<std::string, std::uint64_t> unused, skipped;

  /// Counts one processed frame's @p fix; returns whether it was used.
  bool onFix(const LandmarkFix& fix);
  void onSkipped(const std::string& why) { ++skipped[why.substr(0, why.find(':'))]; }
};

class LandmarkLocalizer
{
 public:
  /// Starts at @p pose (base_link in the map) with @p covariance (x, y [m], yaw [rad]).
  /// Throws ConfigError for bad @p params, std::invalid_argument for a bad covariance.
  LandmarkLocalizer(const LandmarkLocalizerParams& params, const mrpt::math::TPose2D& pose,
                    const Eigen::Matrix3d& covariance);

  /// Forgets the estimate and starts again at @p pose (e.g. rviz's "2D Pose Estimate").
  void reset(const mrpt::math::TPose2D& pose, const Eigen::Matrix3d& covariance);

  /// A tag the reader read at @p stamp_s [s] with its decoded memory. Landmarks with a marker
  /// are remembered; other tags are ignored (returns false).
  bool onTagRead(const std::string& tag_id, const TagDescription& description, double stamp_s);
  /// A tag read at @p stamp_s [s] without its memory: the driver attaches the memory only
  /// every few seconds, and the tag is as near in the reads between. Refreshes a landmark read
  /// with its memory before; returns false for a tag never described (it cannot be placed).
  bool onTagSeen(const std::string& tag_id, double stamp_s);
  /// The marker ids of the landmarks read within landmark_timeout_s before @p now_s: while
  /// this is empty the camera need not be looked at.
  std::vector<int> expectedMarkers(double now_s) const;

  /**
   * Odometry: odom -> base_link at @p stamp_s. The first call only sets the reference; later
   * ones move the estimate by the increment. Stamps going back are ignored (returns false).
   */
  bool onOdometry(const mrpt::math::TPose2D& odom_to_base, double stamp_s);

  /**
   * One rectified stereo pair taken at @p stamp_s, with odom -> base_link at that stamp
   * (@p odom_at_image), the left camera's intrinsics and baseline, and its mount in
   * base_link. Looks for the expected markers, computes the pose and offers it to the EKF
   * (moved forward to the latest odometry). Throws std::invalid_argument for bad images or
   * intrinsics (detectMarkers()).
   */
  LandmarkFix onStereo(const cv::Mat& left, const cv::Mat* right,
                       const PinholeIntrinsics& intrinsics, const CameraMount2D& mount,
                       const mrpt::math::TPose2D& odom_at_image, double stamp_s);

  /**
   * onStereo in two steps, so that a caller can run the costly detection without holding the
   * estimate (the nodelet keeps fusing odometry and broadcasting map -> odom meanwhile):
   * detectMarkers() on the pair with @p expected = expectedMarkers(stamp_s), then this with
   * what it found. @p expected empty: no fix (kNoLandmarkRead), nothing looked at.
   */
  LandmarkFix onMarkers(MarkerDetections found, const std::vector<int>& expected,
                        const PinholeIntrinsics& intrinsics, const CameraMount2D& mount,
                        const mrpt::math::TPose2D& odom_at_image, double stamp_s);
  /// The marker detection parameters (detectMarkers()).
  const LandmarkDetectorParams& markerParams() const { return params_.markers; }

  /// base_link in the map at the latest odometry stamp, and its covariance.
  const mrpt::math::TPose2D& pose() const { return ekf_.pose(); }
  const Eigen::Matrix3d& covariance() const { return ekf_.covariance(); }
  /// map -> odom (REP 105) at the latest odometry stamp.
  mrpt::math::TPose2D mapToOdom() const;
  /// The latest odometry stamp [s] (NaN before any).
  double odometryStamp() const { return odom_stamp_s_; }

 private:
  struct Remembered
  {
    TagDescription description;
    double last_read_s = 0.0;
  };

  /// The closed form over this frame's markers and the recent ones carried forward.
  void closedForm(const LandmarkMeasurements& measured, const CameraMount2D& mount,
                  const mrpt::math::TPose2D& odom_at_image, double stamp_s, LandmarkFix& fix);

  LandmarkLocalizerParams params_;
  PoseEkf ekf_;
  std::map<std::string, Remembered> landmarks_;
  std::map<std::string, RememberedObservation> seen_;  // each tag's latest ranged measurement
  std::optional<mrpt::math::TPose2D> odom_;            // the latest odom -> base_link
  double odom_stamp_s_;
};

}  // namespace rfid_stereo_nav::core
