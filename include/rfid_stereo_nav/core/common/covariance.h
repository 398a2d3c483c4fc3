// The spread of a planar position estimate as one radius: the r_err of the paper's
// R = r + r_err, for the perception's measurements and the avoidance's circles alike. ROS-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace rfid_stereo_nav::core
{

/// r_err [m]: @p sigmas (2 by default) times the standard deviation along the major axis of
/// @p cov_m2 [m^2] (the square root of its largest eigenvalue).
inline double radiusError(const Eigen::Matrix2d& cov_m2, double sigmas = 2.0)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov_m2);
  return sigmas * std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
}

}  // namespace rfid_stereo_nav::core
