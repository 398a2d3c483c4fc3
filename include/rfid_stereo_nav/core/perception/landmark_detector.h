// Printed fiducial markers (OpenCV aruco, AprilTag 36h11) beside the landmark tags: their ids,
// sub-pixel corners, bearings, single-marker poses and, from a rectified stereo pair, their
// ranges. The RFID reader says which markers are near (their ids are in the tags' memory), so
// the caller can ask for those only. ROS-free.
#pragma once

#include <opencv2/core.hpp>

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// A rectified pinhole camera (no distortion) and, for a stereo pair, its baseline.
struct PinholeIntrinsics
{
  double fx = 0.0, fy = 0.0;  ///< focal lengths [px]
  double cx = 0.0, cy = 0.0;  ///< principal point [px]
  /// Right optical centre this far along the left camera's x axis [m]; only for stereo.
  double baseline_m = 0.0;
};

struct LandmarkDetectorParams
{
  /// apriltag_36h11 (the project's markers), apriltag_25h9, apriltag_16h5 or apriltag_36h10.
  std::string dictionary = "apriltag_36h11";
  /// Side of the black square [m]: 8 of the 10 cells of the 15 cm printed square.
  double marker_size_m = 0.15 * 0.8;
  /// Stereo: the same marker's corners in the two rectified images lie on rows at most this
  /// far apart [px]; farther, the pair is not the same marker.
  double max_row_difference_px = 2.0;
  /// Stereo: disparities below this are too far to range [px].
  double min_disparity_px = 0.5;

  /// Throws ConfigError naming the bad field (unknown dictionary, non-positive sizes).
  void validate() const;
};

struct MarkerDetection
{
  int id = -1;
  /// Outer corners of the black square in the left image [px], sub-pixel, in aruco's order:
  /// top-left, top-right, bottom-right, bottom-left of the marker as printed.
  std::array<cv::Point2d, 4> corners_px;
  /// Horizontal angle of the marker centre from the optical axis, CCW positive (to the left),
  /// as seen from above: atan2(-X, Z) in the optical frame [rad].
  double bearing_rad = 0.0;
  /// Angle of the marker centre above the optical axis's horizontal plane: atan2(-Y,
  /// hypot(X, Z)) [rad].
  double elevation_rad = 0.0;
  /// Marker centre in the left optical frame (x right, y down, z forward) from the
  /// single-marker PnP [m].
  cv::Vec3d position_m;
  /// Marker frame (x to the right of the print, y up it, z out of it towards the viewer) in the
  /// left optical frame, as a unit quaternion (x, y, z, w).
  cv::Vec4d orientation_xyzw;
  /// Horizontal distance from the left optical centre to the marker centre, hypot(X, Z), from
  /// the disparity of the four corners between the left and right images [m]; NaN without a
  /// right image or when the marker was not found in it.
  double stereo_range_m = std::numeric_limits<double>::quiet_NaN();
};

/// What detectMarkers found, and what it refused (nothing is dropped silently).
struct MarkerDetections
{
  std::vector<MarkerDetection> markers;  ///< ordered by id
  int rejected_behind_camera = 0;        ///< PnP put the marker at z <= 0
  int rejected_not_expected = 0;         ///< found, but not among the expected ids
  /// A right image was given but the marker was not found in it (or not on the same rows, or
  /// at a disparity below min_disparity_px): no stereo range.
  int without_stereo_match = 0;
};

/**
 * Finds the markers of params.dictionary in the rectified @p left image (CV_8UC1 or CV_8UC3
 * BGR) and, when @p right is not null (same size and type, right camera of the rectified
 * pair), ranges them by stereo. With @p expected_ids not null, reports only those ids (the
 * ones the RFID reader says are near). Throws std::invalid_argument for fx or fy <= 0, an
 * empty image or one of another type, a right image of another size or type, a baseline <= 0
 * with a right image; ConfigError for bad @p params.
 */
MarkerDetections detectMarkers(const cv::Mat& left, const cv::Mat* right,
                               const PinholeIntrinsics& intrinsics,
                               const LandmarkDetectorParams& params,
                               const std::vector<int>* expected_ids = nullptr);

/// Where the diagonals of the quadrilateral @p corners cross: the image of a planar square's
/// centre under any perspective [px].
cv::Point2d markerCentre(const std::array<cv::Point2d, 4>& corners);

}  // namespace rfid_stereo_nav::core
