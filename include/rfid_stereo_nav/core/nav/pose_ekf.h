// A small extended Kalman filter over base_link's planar pose (x, y, yaw) in the map: predicted
// with the odometry's increments, corrected with landmark pose fixes (least_squares_pose.h)
// behind a Mahalanobis gate, and turned into the map -> odom transform of REP 105. ROS-free.
#pragma once

#include <Eigen/Core>
#include <mrpt/math/TPose2D.h>

namespace rfid_stereo_nav::core
{

struct PoseEkfParams
{
  /// Odometry noise added per metre travelled: variance of the along- and across-track
  /// position error [m^2 per m], so that it does not depend on how often predict() is called.
  double trans_noise_m2_per_m = 4e-4;
  /// Heading noise per radian turned [rad^2 per rad].
  double rot_noise_rad2_per_rad = 1e-3;
  /// Heading noise per metre travelled (wheel slip, uneven wheel radii) [rad^2 per m].
  double rot_noise_rad2_per_m = 2e-4;
  /// Mahalanobis distance squared above which a fix is rejected (chi-square, 3 degrees of
  /// freedom: 11.34 = 99 %, 16.27 = 99.9 %).
  double gate_chi2 = 11.34;

  /// Throws ConfigError for negative noise or a non-positive gate.
  void validate() const;
};

/// The outcome of one pose fix.
struct EkfUpdateResult
{
  bool accepted = false;
  double mahalanobis2 = 0.0;  ///< innovation' S^-1 innovation
};

class PoseEkf
{
 public:
  /// Throws ConfigError for bad @p params.
  explicit PoseEkf(const PoseEkfParams& params = {});

  /// Starts the filter at @p pose (base_link in the map) with covariance @p covariance
  /// (x [m], y [m], yaw [rad]). Throws std::invalid_argument unless it is symmetric positive
  /// definite.
  void initialise(const mrpt::math::TPose2D& pose, const Eigen::Matrix3d& covariance);
  bool initialised() const { return initialised_; }

  /**
   * Moves the estimate by the odometry's motion between two stamps: @p odom_before and
   * @p odom_after are odom -> base_link at those stamps; the increment is composed in the body
   * frame. Throws std::logic_error before initialise().
   */
  void predict(const mrpt::math::TPose2D& odom_before, const mrpt::math::TPose2D& odom_after);
  /// The same with the increment in base_link's frame at the earlier stamp [m, m, rad].
  void predictIncrement(const mrpt::math::TPose2D& body_increment);

  /**
   * Corrects with a measured pose of base_link in the map and its covariance. The yaw
   * innovation is wrapped to (-pi, pi]. A fix whose Mahalanobis distance squared exceeds the
   * gate is rejected: the state is unchanged and the result says so. Throws
   * std::invalid_argument for a covariance that is not symmetric positive definite,
   * std::logic_error before initialise().
   */
  EkfUpdateResult update(const mrpt::math::TPose2D& measured, const Eigen::Matrix3d& covariance);

  const mrpt::math::TPose2D& pose() const { return pose_; }
  const Eigen::Matrix3d& covariance() const { return covariance_; }

 private:
  PoseEkfParams params_;
  bool initialised_ = false;
  mrpt::math::TPose2D pose_;
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
};

/**
 * map -> odom as REP 105 wants it published: map_T_odom = map_T_base * inverse(odom_T_base),
 * from base_link in the map (@p map_to_base) and in odom (@p odom_to_base) at the same stamp.
 */
mrpt::math::TPose2D mapToOdom(const mrpt::math::TPose2D& map_to_base,
                              const mrpt::math::TPose2D& odom_to_base);

}  // namespace rfid_stereo_nav::core
