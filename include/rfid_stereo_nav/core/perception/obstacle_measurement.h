// How precise one stereo measurement of an obstacle's position is, and how it combines with
// the tag's RFID posterior. The posterior says roughly where (tens of cm), stereo says
// precisely where along the image but less precisely in depth (the error grows with z^2);
// both are Gaussians in the map's floor plane, so the fused estimate is their product and
// r_err, the margin the planner adds to the object's radius, comes from it. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/common/covariance.h"
#include "rfid_stereo_nav/core/perception/obstacle_pose.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace rfid_stereo_nav::core
{

/// The error sources of a stereo position measurement.
struct StereoNoiseParams
{
  /// Standard deviation of a matched disparity [px] (subpixel SGBM on textured surfaces).
  double disparity_sigma_px = 0.3;
  /// Standard deviation of where the blob's centre falls in the image [px], across the
  /// viewing ray (segmentation edges, partial occlusion by the region's border).
  double pixel_sigma_px = 2.0;
  /// Standard deviation of the shape fit itself, isotropic on the floor [m]: the footprint's
  /// centre is inferred from visible faces (a chair's back plank), not seen directly.
  double model_sigma_m = 0.02;
  /// Standard deviation of the measured yaw [rad].
  double theta_sigma_rad = 0.09;

  /// Throws ConfigError naming a field that is not finite and positive.
  void validate() const;
};

/// A position on the floor with its uncertainty, map frame.
struct PlanarGaussian
{
  Eigen::Vector2d mean_m = Eigen::Vector2d::Zero();      ///< (x, y) [m]
  Eigen::Matrix2d cov_m2 = Eigen::Matrix2d::Identity();  ///< covariance of (x, y) [m^2]
};

/**
 * The 3x3 covariance [m^2] of a point measured by stereo at @p point_in_optical (left optical
 * frame, z forward [m], z > 0): along the viewing ray sigma_z = z^2 / (f * b) * sigma_d,
 * scaled from depth to range by |p| / z; across the ray |p| * sigma_px / f in both directions.
 * Left optical frame. Throws std::invalid_argument for z <= 0, f <= 0 or b <= 0.
 */
Eigen::Matrix3d stereoPointCovariance(const Eigen::Vector3d& point_in_optical, double focal_px,
                                      double baseline_m, const StereoNoiseParams& noise);

/**
 * The stereo measurement of an obstacle at floor point @p position_map (map frame [m]),
 * measured at @p range_point_in_optical (a representative 3-D point of it, left optical frame
 * [m]): the point covariance rotated into the map by @p optical_in_map, its x/y block, plus
 * the shape fit's isotropic model_sigma_m^2.
 */
PlanarGaussian stereoPositionMeasurement(const Eigen::Vector2d& position_map,
                                         const Eigen::Vector3d& range_point_in_optical,
                                         const Eigen::Isometry3d& optical_in_map, double focal_px,
                                         double baseline_m, const StereoNoiseParams& noise);

/**
 * The product of two Gaussians in information form: P = (A^-1 + B^-1)^-1, mean = P (A^-1 a +
 * B^-1 b). Either may be nearly singular (a converged posterior): it is regularised by
 * @p min_variance_m2 on the diagonal first. Throws std::invalid_argument for non-finite
 * values or a covariance that is not positive semi-definite.
 */
PlanarGaussian fuseGaussians(const PlanarGaussian& a, const PlanarGaussian& b,
                             double min_variance_m2 = 1e-6);

/// The Mahalanobis radius k of a 2-D Gaussian's @p mass credible ellipse, P(d <= k) = mass:
/// k^2 = -2 ln(1 - mass) (90%: k = 2.146). Throws std::invalid_argument outside (0, 1).
double mahalanobisRadius2d(double mass);

/**
 * @p points points [m] on the boundary of the @p mass credible ellipse of @p g (map frame):
 * a region for regionOfInterest() when only the posterior's Gaussian is known.
 */
std::vector<Eigen::Vector2d> credibleEllipse(const PlanarGaussian& g, double mass, int points = 16);

/// The area of that ellipse [m^2]: pi k^2 sqrt(det cov).
double credibleEllipseArea(const PlanarGaussian& g, double mass);

}  // namespace rfid_stereo_nav::core
