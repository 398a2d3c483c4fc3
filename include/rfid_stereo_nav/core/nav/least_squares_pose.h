// The robot's pose from all landmark bearings and stereo ranges by Levenberg-Marquardt, with
// its covariance: the unknowns are base_link's (x, y, yaw) in the map; each tag contributes a
// bearing residual and, when it has one, a range residual, each divided by its sigma. Unlike
// the closed form (closed_form_pose.h) it uses every tag seen, of any node, and the ranges,
// weighs each measurement by its sigma and says how certain the result is. Geometry and
// comparison: docs/landmark_localization.md.
#pragma once

#include "rfid_stereo_nav/core/nav/closed_form_pose.h"
#include "rfid_stereo_nav/core/nav/landmark_pose.h"

#include <Eigen/Core>
#include <mrpt/math/TPose2D.h>

#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

struct LeastSquaresParams
{
  int max_iterations = 30;
  /// Converged when an accepted step moves less than this (metres and radians alike).
  double step_tolerance = 1e-9;
  double initial_damping = 1e-3;  ///< Levenberg-Marquardt lambda at the start (dimensionless)
  /// The information matrix J^T W J more ill-conditioned than this (largest over smallest
  /// eigenvalue, in m and rad): the pose is not determined (e.g. tags in one line).
  double max_condition = 1e9;
  /// Huber threshold on the normalised residual (in sigmas); 0 = plain least squares.
  double huber_threshold = 0.0;

  /// Throws ConfigError for out-of-range values.
  void validate() const;
};

struct PoseEstimate
{
  PoseStatus status = PoseStatus::kTooFewLandmarks;
  mrpt::math::TPose2D pose;  ///< base_link in the map [m, rad]
  /// Covariance of (x [m], y [m], yaw [rad]): (J^T W J)^-1 at the solution.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double chi2 = 0.0;            ///< sum of squared normalised residuals at the solution
  double rms_normalised = 0.0;  ///< sqrt(chi2 / number of residuals)
  int residuals = 0;            ///< number of scalar measurements used
  int iterations = 0;
  double condition_number = 0.0;    ///< of J^T W J at the solution
  bool initial_from_closed_form = false;  ///< localizeFromLandmarks(): which start was used
  std::string detail;  ///< what went wrong, in words (empty when ok)
};

/**
 * Minimises the normalised bearing and range residuals over base_link's pose, starting from
 * @p initial_guess. Needs at least 3 bearings, or at least 2 tags with both bearing and range
 * (kTooFewLandmarks otherwise). A measured bearing beyond +-90 deg, a non-positive range, or a
 * solution that puts a tag behind the camera give kBehindCamera. Throws std::invalid_argument
 * for a non-finite position or bearing or a non-positive sigma, ConfigError for bad @p params.
 */
PoseEstimate leastSquaresPose(const std::vector<LandmarkObservation>& observations,
                              const CameraMount2D& mount,
                              const mrpt::math::TPose2D& initial_guess,
                              const LeastSquaresParams& params = {});

/**
 * The least-squares pose started from the closed form when the observations hold the four
 * tags of a node (node_index 1-4, each once) and it succeeds, else from @p prior (e.g. the
 * odometry's). Without a prior and without a valid closed form the closed form's status (or
 * kTooFewLandmarks) is returned.
 */
PoseEstimate localizeFromLandmarks(const std::vector<LandmarkObservation>& observations,
                                   const CameraMount2D& mount,
                                   const std::optional<mrpt::math::TPose2D>& prior,
                                   const LeastSquaresParams& params = {},
                                   const ClosedFormParams& closed_form_params = {});

}  // namespace rfid_stereo_nav::core
