// The stereo measurement's covariance (depth error growing as z^2 along the ray, lateral
// error from pixels), the information-form fusion with the posterior, and r_err.
#include "rfid_stereo_nav/core/perception/obstacle_measurement.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

constexpr double kFocal = 810.0, kBaseline = 0.12;

/// A camera at the map origin looking along +x, level (optical z = map x).
Eigen::Isometry3d levelCamera()
{
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return t;
}

}  // namespace

TEST(StereoPointCovariance, DepthErrorGrowsWithTheSquareOfDepthAlongTheRay)
{
  StereoNoiseParams noise;
  for (const double z : {1.0, 2.0, 4.0}) {
    const Eigen::Matrix3d c =
        stereoPointCovariance(Eigen::Vector3d(0, 0, z), kFocal, kBaseline, noise);
    const double sigma_z = z * z / (kFocal * kBaseline) * noise.disparity_sigma_px;
    EXPECT_NEAR(std::sqrt(c(2, 2)), sigma_z, 1e-12) << z;
    EXPECT_NEAR(std::sqrt(c(0, 0)), z * noise.pixel_sigma_px / kFocal, 1e-12) << z;
    EXPECT_NEAR(c(0, 2), 0.0, 1e-15);
  }
  // Off the axis, the long axis of the error follows the viewing ray.
  const Eigen::Vector3d p(1.0, 0.0, 3.0);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(
      stereoPointCovariance(p, kFocal, kBaseline, noise));
  EXPECT_NEAR(std::abs(eig.eigenvectors().col(2).dot(p.normalized())), 1.0, 1e-9);
  EXPECT_THROW(stereoPointCovariance(Eigen::Vector3d(0, 0, -1), kFocal, kBaseline, noise),
               std::invalid_argument);
}

TEST(StereoPositionMeasurement, IsLongAlongTheViewingDirectionOnTheFloor)
{
  StereoNoiseParams noise;
  const PlanarGaussian g =
      stereoPositionMeasurement(Eigen::Vector2d(3.0, 0.0), Eigen::Vector3d(0, 0, 3.0),
                                levelCamera(), kFocal, kBaseline, noise);
  EXPECT_EQ(g.mean_m, Eigen::Vector2d(3.0, 0.0));
  EXPECT_GT(g.cov_m2(0, 0), g.cov_m2(1, 1));  // map x is the camera's depth
  EXPECT_NEAR(g.cov_m2(0, 1), 0.0, 1e-12);
  EXPECT_GE(g.cov_m2(1, 1), noise.model_sigma_m * noise.model_sigma_m);
}

TEST(FuseGaussians, InformationFormProduct)
{
  PlanarGaussian a, b;
  a.mean_m = Eigen::Vector2d(0.0, 0.0);
  a.cov_m2 = Eigen::Vector2d(0.04, 0.04).asDiagonal();
  b.mean_m = Eigen::Vector2d(1.0, 1.0);
  b.cov_m2 = Eigen::Vector2d(0.04, 0.01).asDiagonal();
  const PlanarGaussian f = fuseGaussians(a, b, 0.0);
  EXPECT_NEAR(f.cov_m2(0, 0), 0.02, 1e-12);
  EXPECT_NEAR(f.cov_m2(1, 1), 0.008, 1e-12);
  EXPECT_NEAR(f.mean_m.x(), 0.5, 1e-12);
  EXPECT_NEAR(f.mean_m.y(), 0.8, 1e-12);
  // Never less certain than either input.
  EXPECT_LT(radiusError(f.cov_m2), radiusError(a.cov_m2));
  EXPECT_LT(radiusError(f.cov_m2), radiusError(b.cov_m2));
  // A converged posterior (zero covariance) is regularised, not inverted.
  a.cov_m2.setZero();
  const PlanarGaussian g = fuseGaussians(a, b);
  EXPECT_TRUE(g.mean_m.allFinite());
  EXPECT_LT(g.mean_m.norm(), 0.01);
  b.mean_m.x() = std::nan("");
  EXPECT_THROW(fuseGaussians(a, b), std::invalid_argument);
  b.mean_m.x() = 0.0;
  b.cov_m2(0, 0) = -1.0;
  EXPECT_THROW(fuseGaussians(a, b), std::invalid_argument);
}

TEST(RadiusError, TwoSigmaOfTheMajorAxis)
{
  Eigen::Matrix2d c;
  c << 0.05, 0.03, 0.03, 0.05;  // eigenvalues 0.08 and 0.02
  EXPECT_NEAR(radiusError(c), 2.0 * std::sqrt(0.08), 1e-12);
  EXPECT_NEAR(radiusError(c, 1.0), std::sqrt(0.08), 1e-12);
}

TEST(CredibleEllipse, HoldsTheMassAndHasTheArea)
{
  EXPECT_NEAR(mahalanobisRadius2d(0.9), 2.1460, 1e-4);
  PlanarGaussian g;
  g.mean_m = Eigen::Vector2d(1.0, -2.0);
  g.cov_m2 << 0.09, 0.0, 0.0, 0.01;
  const auto ring = credibleEllipse(g, 0.9, 8);
  ASSERT_EQ(ring.size(), 8u);
  for (const auto& p : ring) {
    const Eigen::Vector2d d = p - g.mean_m;
    EXPECT_NEAR(std::sqrt(d.dot(g.cov_m2.inverse() * d)), mahalanobisRadius2d(0.9), 1e-9);
  }
  EXPECT_NEAR(credibleEllipseArea(g, 0.9), M_PI * 4.60517 * 0.03, 1e-4);
  EXPECT_THROW(mahalanobisRadius2d(1.0), std::invalid_argument);
}

TEST(StereoNoiseParams, RejectsNonPositive)
{
  StereoNoiseParams p;
  p.validate();
  p.disparity_sigma_px = 0.0;
  EXPECT_THROW(p.validate(), ConfigError);
}
