#include "rfid_stereo_nav/core/nav/pose_ekf.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/nav/pose2d_ops.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <stdexcept>

namespace rfid_stereo_nav::core
{

void PoseEkfParams::validate() const
{
  if (!(trans_noise_m2_per_m >= 0.0)) throw ConfigError("trans_noise_m2_per_m must be >= 0");
  if (!(rot_noise_rad2_per_rad >= 0.0)) throw ConfigError("rot_noise_rad2_per_rad must be >= 0");
  if (!(rot_noise_rad2_per_m >= 0.0)) throw ConfigError("rot_noise_rad2_per_m must be >= 0");
  if (!(gate_chi2 > 0.0)) throw ConfigError("gate_chi2 must be > 0");
}

namespace
{

void requireSpd(const Eigen::Matrix3d& m, const char* what)
{
  if (!m.allFinite() || !m.isApprox(m.transpose(), 1e-9) ||
      Eigen::LLT<Eigen::Matrix3d>(m).info() != Eigen::Success)
    throw std::invalid_argument(std::string("PoseEkf: ") + what +
                                " is not a symmetric positive definite 3x3 covariance");
}

}  // namespace

PoseEkf::PoseEkf(const PoseEkfParams& params) : params_(params) { params_.validate(); }

void PoseEkf::initialise(const mrpt::math::TPose2D& pose, const Eigen::Matrix3d& covariance)
{
  requireSpd(covariance, "the initial covariance");
  pose_ = {pose.x, pose.y, wrapAngle(pose.phi)};
  covariance_ = covariance;
  initialised_ = true;
}

void PoseEkf::predict(const mrpt::math::TPose2D& odom_before, const mrpt::math::TPose2D& odom_after)
{
  predictIncrement(composePose(inversePose(odom_before), odom_after));
}

void PoseEkf::predictIncrement(const mrpt::math::TPose2D& d)
{
  if (!initialised_) throw std::logic_error("PoseEkf::predict before initialise");
  const double c = std::cos(pose_.phi), s = std::sin(pose_.phi);
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 2) = -s * d.x - c * d.y;
  F(1, 2) = c * d.x - s * d.y;
  Eigen::Matrix3d G = Eigen::Matrix3d::Identity();
  G.topLeftCorner<2, 2>() << c, -s, s, c;
  const double distance = std::hypot(d.x, d.y);
  const Eigen::Vector3d q(params_.trans_noise_m2_per_m * distance,
                          params_.trans_noise_m2_per_m * distance,
                          params_.rot_noise_rad2_per_rad * std::abs(d.phi) +
                              params_.rot_noise_rad2_per_m * distance);
  pose_ = composePose(pose_, d);
  covariance_ = F * covariance_ * F.transpose() + G * q.asDiagonal() * G.transpose();
}

EkfUpdateResult PoseEkf::update(const mrpt::math::TPose2D& z, const Eigen::Matrix3d& R)
{
  if (!initialised_) throw std::logic_error("PoseEkf::update before initialise");
  requireSpd(R, "the measurement covariance");
  const Eigen::Vector3d innovation(z.x - pose_.x, z.y - pose_.y, wrapAngle(z.phi - pose_.phi));
  const Eigen::Matrix3d S = covariance_ + R;
  const Eigen::LDLT<Eigen::Matrix3d> s_ldlt(S);
  EkfUpdateResult result;
  result.mahalanobis2 = innovation.dot(s_ldlt.solve(innovation));
  if (!(result.mahalanobis2 <= params_.gate_chi2)) return result;
  // K = P S^-1 (S symmetric); Joseph form keeps P symmetric positive definite.
  const Eigen::Matrix3d K = s_ldlt.solve(covariance_).transpose();
  const Eigen::Vector3d dx = K * innovation;
  pose_ = {pose_.x + dx(0), pose_.y + dx(1), wrapAngle(pose_.phi + dx(2))};
  const Eigen::Matrix3d I_K = Eigen::Matrix3d::Identity() - K;
  covariance_ = I_K * covariance_ * I_K.transpose() + K * R * K.transpose();
  covariance_ = 0.5 * (covariance_ + covariance_.transpose());
  result.accepted = true;
  return result;
}

mrpt::math::TPose2D mapToOdom(const mrpt::math::TPose2D& map_to_base,
                              const mrpt::math::TPose2D& odom_to_base)
{
  return composePose(map_to_base, inversePose(odom_to_base));
}

}  // namespace rfid_stereo_nav::core
