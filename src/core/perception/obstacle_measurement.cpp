#include "rfid_stereo_nav/core/perception/obstacle_measurement.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>
#include <string>

namespace rfid_stereo_nav::core
{

void StereoNoiseParams::validate() const
{
  auto check = [](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0)) {
      throw ConfigError(std::string("stereo noise: ") + name + " must be finite and > 0");
    }
  };
  check(disparity_sigma_px, "disparity_sigma_px");
  check(pixel_sigma_px, "pixel_sigma_px");
  check(model_sigma_m, "model_sigma_m");
  check(theta_sigma_rad, "theta_sigma_rad");
}

Eigen::Matrix3d stereoPointCovariance(const Eigen::Vector3d& p, double focal_px, double baseline_m,
                                      const StereoNoiseParams& noise)
{
  if (!(p.z() > 0.0) || !(focal_px > 0.0) || !(baseline_m > 0.0)) {
    throw std::invalid_argument("stereoPointCovariance: needs z > 0, focal and baseline > 0");
  }
  const double z = p.z(), range = p.norm();
  const double sigma_depth = z * z / (focal_px * baseline_m) * noise.disparity_sigma_px;
  // A disparity error moves the point along its own ray: depth error scaled to range.
  const double sigma_ray = sigma_depth * range / z;
  const double sigma_lateral = range * noise.pixel_sigma_px / focal_px;
  const Eigen::Vector3d u = p / range;
  const Eigen::Matrix3d along = u * u.transpose();
  return sigma_ray * sigma_ray * along +
         sigma_lateral * sigma_lateral * (Eigen::Matrix3d::Identity() - along);
}

PlanarGaussian stereoPositionMeasurement(const Eigen::Vector2d& position_map,
                                         const Eigen::Vector3d& range_point_in_optical,
                                         const Eigen::Isometry3d& optical_in_map, double focal_px,
                                         double baseline_m, const StereoNoiseParams& noise)
{
  const Eigen::Matrix3d c_optical =
      stereoPointCovariance(range_point_in_optical, focal_px, baseline_m, noise);
  const Eigen::Matrix3d r = optical_in_map.linear();
  const Eigen::Matrix3d c_map = r * c_optical * r.transpose();
  PlanarGaussian g;
  g.mean_m = position_map;
  g.cov_m2 = c_map.topLeftCorner<2, 2>() +
             noise.model_sigma_m * noise.model_sigma_m * Eigen::Matrix2d::Identity();
  return g;
}

namespace
{

void checkGaussian(const PlanarGaussian& g, const char* which)
{
  const bool finite = g.mean_m.allFinite() && g.cov_m2.allFinite();
  const double det = g.cov_m2.determinant();
  if (!finite || g.cov_m2(0, 0) < 0.0 || g.cov_m2(1, 1) < 0.0 || det < -1e-12 ||
      std::abs(g.cov_m2(0, 1) - g.cov_m2(1, 0)) > 1e-9) {
    throw std::invalid_argument(std::string("fuseGaussians: ") + which +
                                " is not finite or its covariance not symmetric PSD");
  }
}

}  // namespace

PlanarGaussian fuseGaussians(const PlanarGaussian& a, const PlanarGaussian& b,
                             double min_variance_m2)
{
  checkGaussian(a, "the first Gaussian");
  checkGaussian(b, "the second Gaussian");
  const Eigen::Matrix2d floor = min_variance_m2 * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d info_a = (a.cov_m2 + floor).inverse();
  const Eigen::Matrix2d info_b = (b.cov_m2 + floor).inverse();
  PlanarGaussian f;
  f.cov_m2 = (info_a + info_b).inverse();
  f.cov_m2 = 0.5 * (f.cov_m2 + f.cov_m2.transpose());  // exact symmetry for consumers
  f.mean_m = f.cov_m2 * (info_a * a.mean_m + info_b * b.mean_m);
  return f;
}

double mahalanobisRadius2d(double mass)
{
  if (!(mass > 0.0 && mass < 1.0)) throw std::invalid_argument("mass must be in (0, 1)");
  return std::sqrt(-2.0 * std::log(1.0 - mass));
}

std::vector<Eigen::Vector2d> credibleEllipse(const PlanarGaussian& g, double mass, int points)
{
  const double k = mahalanobisRadius2d(mass);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(g.cov_m2);
  const Eigen::Vector2d sd = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(std::max(points, 0)));
  for (int i = 0; i < points; ++i) {
    const double a = 2.0 * M_PI * i / points;
    const Eigen::Vector2d unit(k * sd.x() * std::cos(a), k * sd.y() * std::sin(a));
    out.push_back(g.mean_m + eig.eigenvectors() * unit);
  }
  return out;
}

double credibleEllipseArea(const PlanarGaussian& g, double mass)
{
  const double k = mahalanobisRadius2d(mass);
  return M_PI * k * k * std::sqrt(std::max(0.0, g.cov_m2.determinant()));
}

}  // namespace rfid_stereo_nav::core
