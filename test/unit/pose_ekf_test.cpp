// The pose EKF: odometry increments composed in the body frame, landmark fixes behind a gate,
// the yaw wrap, and map -> odom. The simulated odometry errs systematically (a scale error and
// a heading drift per metre), not with the filter's white noise.
#include "rfid_stereo_nav/core/nav/pose_ekf.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/nav/pose2d_ops.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;

namespace
{

constexpr double kDeg = M_PI / 180.0;

Eigen::Matrix3d diag(double sx, double sy, double syaw)
{
  return Eigen::Vector3d(sx * sx, sy * sy, syaw * syaw).asDiagonal();
}

double positionError(const TPose2D& a, const TPose2D& b)
{
  return std::hypot(a.x - b.x, a.y - b.y);
}

TEST(PoseEkf, PredictComposesTheIncrementInTheBodyFrame)
{
  PoseEkf ekf;
  ekf.initialise({1.0, 2.0, M_PI / 2}, diag(0.01, 0.01, 0.01));
  // Odometry moved 1 m forward from a pose that is itself turned and offset in odom.
  ekf.predict({5.0, 5.0, M_PI}, {4.0, 5.0, M_PI});
  EXPECT_NEAR(ekf.pose().x, 1.0, 1e-12);
  EXPECT_NEAR(ekf.pose().y, 3.0, 1e-12);
  EXPECT_NEAR(ekf.pose().phi, M_PI / 2, 1e-12);
  // The uncertainty grew, more across the path than along it (the yaw's lever arm).
  EXPECT_GT(ekf.covariance()(0, 0), ekf.covariance()(1, 1));
  EXPECT_GT(ekf.covariance()(1, 1), 0.01 * 0.01);
}

TEST(PoseEkf, BoundedErrorWithLandmarkFixesOverASimulatedDrive)
{
  PoseEkfParams params;
  params.trans_noise_m2_per_m = 1e-3;
  params.rot_noise_rad2_per_m = 1e-4;
  std::vector<double> ekf_worst, ekf_mean, odo_mean;
  int accepted = 0, fixes = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> bias(-1.0, 1.0);
    const double scale_error = 0.03 * bias(rng);         // wheel radius off by up to 3 %
    const double drift_rad_per_m = 0.004 * bias(rng);    // uneven wheels
    TPose2D truth{0.0, 0.0, 0.0}, odom{0.0, 0.0, 0.0}, odom_only{0.0, 0.0, 0.0};
    PoseEkf ekf(params);
    ekf.initialise(truth, diag(0.05, 0.05, 1 * kDeg));
    const double step_m = 0.05;
    double since_fix = 0.0, worst = 0.0, sum_ekf = 0.0, sum_odo = 0.0;
    const int steps = 1200;  // 60 m
    for (int k = 0; k < steps; ++k) {
      const double turn = 0.3 * std::sin(k * step_m / 5.0) * step_m;  // gentle S-curves
      truth = composePose(truth, {step_m, 0.0, turn});
      const TPose2D odom_before = odom;
      odom = composePose(odom,
                         {step_m * (1.0 + scale_error), 0.0, turn + drift_rad_per_m * step_m});
      odom_only = composePose(odom_only, composePose(inversePose(odom_before), odom));
      ekf.predict(odom_before, odom);
      since_fix += step_m;
      if (since_fix >= 3.0) {
        since_fix = 0.0;
        const TPose2D fix{truth.x + 0.02 * gauss(rng), truth.y + 0.02 * gauss(rng),
                          truth.phi + 0.3 * kDeg * gauss(rng)};
        ++fixes;
        accepted += ekf.update(fix, diag(0.02, 0.02, 0.3 * kDeg)).accepted ? 1 : 0;
      }
      const double e = positionError(ekf.pose(), truth);
      worst = std::max(worst, e);
      sum_ekf += e;
      sum_odo += positionError(odom_only, truth);
    }
    ekf_worst.push_back(worst);
    ekf_mean.push_back(sum_ekf / steps);
    odo_mean.push_back(sum_odo / steps);
  }
  const double worst = *std::max_element(ekf_worst.begin(), ekf_worst.end());
  double mean_ekf = 0.0, mean_odo = 0.0;
  for (std::size_t i = 0; i < ekf_mean.size(); ++i) {
    mean_ekf += ekf_mean[i] / ekf_mean.size();
    mean_odo += odo_mean[i] / odo_mean.size();
    EXPECT_LT(ekf_mean[i], odo_mean[i]) << "seed " << i + 1;
  }
  std::cout << "EKF over 20 drives of 60 m: mean error " << mean_ekf << " m (odometry alone "
            << mean_odo << " m), worst " << worst << " m, " << accepted << " of " << fixes
            << " fixes accepted\n";
  // Between fixes 3 m apart the odometry errs by at most 3 % x 3 m = 0.09 m along and
  // 0.004 rad/m x 3 m^2 / 2 = 0.02 m across the path, on top of the fixes' few centimetres.
  EXPECT_LT(worst, 0.2);
  // A fix is refused only when its innovation exceeds the 99 % gate: rarely.
  EXPECT_GT(accepted, 0.95 * fixes);
}

TEST(PoseEkf, OutlierIsRejected)
{
  PoseEkf ekf;
  ekf.initialise({2.0, 0.0, 0.1}, diag(0.05, 0.05, 0.02));
  const TPose2D before = ekf.pose();
  const Eigen::Matrix3d p_before = ekf.covariance();
  const EkfUpdateResult r = ekf.update({3.5, 0.8, 0.1}, diag(0.03, 0.03, 0.01));
  EXPECT_FALSE(r.accepted);
  EXPECT_GT(r.mahalanobis2, PoseEkfParams{}.gate_chi2);
  EXPECT_EQ(ekf.pose().x, before.x);
  EXPECT_EQ(ekf.pose().y, before.y);
  EXPECT_TRUE(ekf.covariance().isApprox(p_before));
  // A consistent fix right after is accepted and shrinks the uncertainty.
  const EkfUpdateResult ok = ekf.update({2.03, -0.02, 0.11}, diag(0.03, 0.03, 0.01));
  EXPECT_TRUE(ok.accepted);
  EXPECT_LT(ekf.covariance()(0, 0), p_before(0, 0));
}

TEST(PoseEkf, YawInnovationWrapsAcrossPi)
{
  PoseEkf ekf;
  ekf.initialise({0.0, 0.0, 179 * kDeg}, diag(0.05, 0.05, 2 * kDeg));
  const EkfUpdateResult r = ekf.update({0.0, 0.0, -179 * kDeg}, diag(0.05, 0.05, 2 * kDeg));
  ASSERT_TRUE(r.accepted);  // 2 deg apart, not 358
  // Equal weights: the mean is at 180 deg, not near 0.
  EXPECT_NEAR(std::abs(wrapAngle(ekf.pose().phi - M_PI)), 0.0, 1e-6);
  EXPECT_GT(ekf.pose().phi, -M_PI);
  EXPECT_LE(ekf.pose().phi, M_PI);
}

TEST(PoseEkf, MapToOdomFollowsRep105)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5.0, 5.0), a(-M_PI, M_PI);
  for (int i = 0; i < 100; ++i) {
    const TPose2D map_to_odom{u(rng), u(rng), a(rng)};
    const TPose2D odom_to_base{u(rng), u(rng), a(rng)};
    const TPose2D map_to_base = composePose(map_to_odom, odom_to_base);
    const TPose2D got = mapToOdom(map_to_base, odom_to_base);
    EXPECT_NEAR(got.x, map_to_odom.x, 1e-9);
    EXPECT_NEAR(got.y, map_to_odom.y, 1e-9);
    EXPECT_NEAR(wrapAngle(got.phi - map_to_odom.phi), 0.0, 1e-9);
  }
}

TEST(PoseEkf, BadUse)
{
  PoseEkf ekf;
  EXPECT_THROW(ekf.predict({0, 0, 0}, {1, 0, 0}), std::logic_error);
  EXPECT_THROW(ekf.update({0, 0, 0}, diag(0.1, 0.1, 0.1)), std::logic_error);
  Eigen::Matrix3d not_spd = diag(0.1, 0.1, 0.1);
  not_spd(2, 2) = -1.0;
  EXPECT_THROW(ekf.initialise({0, 0, 0}, not_spd), std::invalid_argument);
  ekf.initialise({0, 0, 0}, diag(0.1, 0.1, 0.1));
  EXPECT_THROW(ekf.update({0, 0, 0}, not_spd), std::invalid_argument);
  PoseEkfParams bad;
  bad.gate_chi2 = 0.0;
  EXPECT_THROW(PoseEkf{bad}, ConfigError);
}

}  // namespace
