#include "rfid_stereo_nav/core/base/odometry.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace rfid_stereo_nav::core;

namespace
{

// Counts per metre of wheel travel: 10 * 1000 / (0.2 pi).
constexpr double kCountsPerM = 10000.0 / (0.2 * M_PI);

}  // namespace

TEST(Odometry, StraightLine)
{
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());
  Odometry o(d, OdometryParams{});
  o.update(0, 0, 0.0);
  const auto c = static_cast<std::int32_t>(std::lround(kCountsPerM));
  o.update(c, -c, 1.0);  // the right motor is mounted mirrored
  EXPECT_NEAR(o.pose().x_m, 1.0, 1e-4);
  EXPECT_NEAR(o.pose().y_m, 0.0, 1e-9);
  EXPECT_NEAR(o.twist().linear_mps, 1.0, 1e-4);
  EXPECT_NEAR(o.twist().angular_radps, 0.0, 1e-9);
}

TEST(Odometry, QuarterCircleIsExactWhateverTheStepCount)
{
  // Left wheel on radius 0.75 m, right on 1.25 m around a centre 1 m to the left: a quarter
  // circle ends at (1, 1) heading +90 deg.
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());
  for (const int steps : {1, 7, 100}) {
    Odometry o(d, OdometryParams{});
    o.update(0, 0, 0.0);
    const double left_m = 0.75 * M_PI / 2, right_m = 1.25 * M_PI / 2;
    for (int k = 1; k <= steps; ++k) {
      const double f = static_cast<double>(k) / steps;
      o.update(static_cast<std::int32_t>(std::lround(f * left_m * kCountsPerM)),
               static_cast<std::int32_t>(std::lround(-f * right_m * kCountsPerM)), k * 0.1);
    }
    EXPECT_NEAR(o.pose().x_m, 1.0, 2e-4) << steps << " steps";
    EXPECT_NEAR(o.pose().y_m, 1.0, 2e-4) << steps << " steps";
    EXPECT_NEAR(o.pose().yaw_rad, M_PI / 2, 1e-3) << steps << " steps";
  }
}

TEST(Odometry, CountersWrapAroundAt32Bits)
{
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());
  Odometry o(d, OdometryParams{});
  const std::int32_t near_max = std::numeric_limits<std::int32_t>::max() - 100;
  const std::int32_t near_min = std::numeric_limits<std::int32_t>::min() + 100;
  o.update(near_max, near_min, 0.0);
  // +1000 counts left (past the maximum), -1000 right (past the minimum): 1000 forward each.
  o.update(static_cast<std::int32_t>(static_cast<std::uint32_t>(near_max) + 1000u),
           static_cast<std::int32_t>(static_cast<std::uint32_t>(near_min) - 1000u), 0.1);
  EXPECT_NEAR(o.pose().x_m, 1000.0 / kCountsPerM, 1e-9);
  EXPECT_NEAR(o.pose().yaw_rad, 0.0, 1e-12);
}

TEST(Odometry, StaleStampsChangeNothing)
{
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());
  Odometry o(d, OdometryParams{});
  o.update(0, 0, 1.0);
  EXPECT_FALSE(o.update(5000, -5000, 1.0));
  EXPECT_DOUBLE_EQ(o.pose().x_m, 0.0);
}

TEST(Odometry, CovarianceGrowsWithTheDistanceDriven)
{
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());
  Odometry o(d, OdometryParams{0.02});
  o.update(0, 0, 0.0);
  const auto c = static_cast<std::int32_t>(std::lround(kCountsPerM));
  o.update(c, -c, 1.0);
  const double var_x_1m = o.pose().covariance[0];
  // Straight travel s (1 m up to the rounding to whole counts): var(x) = 0.25 (var_l + var_r)
  // = 0.25 * 2 * (0.02 s)^2.
  const double s = o.pose().x_m;
  EXPECT_NEAR(var_x_1m, 0.5 * std::pow(0.02 * s, 2), 1e-12);
  EXPECT_GT(o.pose().covariance[8], 0.0);
  o.update(2 * c, -2 * c, 2.0);
  EXPECT_GT(o.pose().covariance[0], var_x_1m);
  // Heading uncertainty turns into lateral uncertainty as the robot drives on.
  EXPECT_GT(o.pose().covariance[4], 0.0);
}

TEST(Odometry, ResetCountersKeepsThePose)
{
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());
  Odometry o(d, OdometryParams{});
  o.update(0, 0, 0.0);
  const auto c = static_cast<std::int32_t>(std::lround(kCountsPerM));
  o.update(c, -c, 1.0);
  o.resetCounters();
  o.update(123456, 654321, 2.0);  // new reference after an amplifier reset
  EXPECT_NEAR(o.pose().x_m, 1.0, 1e-4);
}
