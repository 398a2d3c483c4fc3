// What the landmark localization measures and returns (paper section 6.2): per landmark tag its
// map position and the bearing (and optionally the stereo range) the camera measured, the
// camera's mount on the robot, and the status of a pose computation. The closed form is in
// closed_form_pose.h, the least-squares pose in least_squares_pose.h; the geometry is in
// docs/landmark_localization.md.
//
// Frames: map (REP 103, x forward along the corridor, y left), base_link, and the camera's
// horizontal frame: origin at the optical centre, x along the optical axis, y to the left. A
// bearing is the angle from the optical axis to the tag in that plane, CCW positive (a tag to
// the left of the axis has a positive bearing). The camera is level, so the tag's height does
// not change its bearing; ranges are horizontal.
#pragma once

#include <mrpt/math/TPose2D.h>

#include <cmath>
#include <limits>
#include <string>

namespace rfid_stereo_nav::core
{

/// One landmark tag as measured by the camera.
struct LandmarkObservation
{
  std::string tag_id;
  double x_m = 0.0, y_m = 0.0;  ///< the tag's position in the map frame [m]
  double bearing_rad = 0.0;     ///< from the optical axis, CCW positive [rad]
  /// Horizontal distance from the optical centre [m]; NaN when there is no stereo range.
  double range_m = std::numeric_limits<double>::quiet_NaN();
  double sigma_bearing_rad = 0.003;  ///< one standard deviation of the bearing [rad]
  double sigma_range_m = 0.05;       ///< one standard deviation of the range [m]
  /// The tag's place in its node in the paper's order (1-2 on one wall, 3 opposite 1, 4
  /// opposite 2), or 0 when not known; lets localizeFromLandmarks() try the closed form.
  int node_index = 0;
  bool hasRange() const { return !std::isnan(range_m); }
};

/// The camera's optical centre and axis in base_link (horizontal plane).
struct CameraMount2D
{
  double x_m = 0.2;  ///< ahead of base_link [m] (core/sim/camera_mount.h)
  double y_m = 0.0;  ///< to the left of base_link [m]
  double yaw_rad = 0.0;  ///< optical axis from base_link's x axis, CCW [rad]
  mrpt::math::TPose2D pose() const { return {x_m, y_m, yaw_rad}; }
};

enum class PoseStatus
{
  kOk,
  kTooFewLandmarks,   ///< not enough measurements to fix three unknowns
  kBehindCamera,      ///< a tag's bearing beyond +-90 deg or a non-positive range
  kWrongOrder,        ///< the bearings' left-right order contradicts the node's geometry
  kDegenerate,        ///< closed form: a subtended angle too small, or the circles concentric;
                      ///< least squares: the normal equations ill-conditioned
  kNoIntersection,    ///< closed form: the two inscribed-angle circles do not meet
  kBadGeometry,       ///< the four tags do not form the node's rectangle
  kNotConverged,      ///< least squares: no convergence within the iteration limit
};

/// "ok", "too_few_landmarks", ...: for logs and diagnostics.
const char* toString(PoseStatus status);

/**
 * The bearing [rad, wrapped to (-pi, pi]] at which a camera mounted by @p mount on a robot at
 * @p base (base_link in the map) sees the map point (@p x_m, @p y_m).
 */
double predictBearing(const mrpt::math::TPose2D& base, const CameraMount2D& mount, double x_m,
                      double y_m);
/// The horizontal range [m] from the camera's optical centre to the map point.
double predictRange(const mrpt::math::TPose2D& base, const CameraMount2D& mount, double x_m,
                    double y_m);

}  // namespace rfid_stereo_nav::core
