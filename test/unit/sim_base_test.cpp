// The simulated base's true motion: exact kinematics without slip, the drift that wrong
// radii cause, and slip's effect on the distance covered.
#include "rfid_stereo_nav/core/sim/sim_base.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

SimBaseParams ideal()
{
  SimBaseParams p;
  p.nominal = rfid_stereo_nav::test::roundDrive();
  p.left_radius_error = p.right_radius_error = p.separation_error = 0.0;
  p.slip_mean = p.slip_sigma = p.accel_slip_per_mps2 = 0.0;
  return p;
}

/// Motor rpm (mounting signs applied) for a wheel ground speed of @p mps.
double rpmFor(double mps, int sign, const DiffDriveParams& d)
{
  return sign * mps / d.wheel_radius_m / (2.0 * M_PI) * 60.0 * d.gear_ratio;
}

void drive(SimBase& base, double seconds, double left_mps, double right_mps)
{
  const DiffDriveParams& d = base.params().nominal;
  for (int i = 0; i < static_cast<int>(std::lround(seconds / 0.005)); ++i) {
    base.step(0.005, rpmFor(left_mps, d.left_sign, d), rpmFor(right_mps, d.right_sign, d));
  }
}

}  // namespace

TEST(SimBase, IdealWheelsDriveStraightAtTheCommandedSpeed)
{
  SimBase base(ideal(), mrpt::math::TPose2D(1.0, 2.0, M_PI / 2), 1);
  drive(base, 2.0, 0.5, 0.5);
  EXPECT_NEAR(base.state().pose.x, 1.0, 1e-9);
  EXPECT_NEAR(base.state().pose.y, 3.0, 1e-9);
  EXPECT_NEAR(base.state().linear_mps, 0.5, 1e-12);
}

TEST(SimBase, IdealWheelsTurnOnTheArcTheirSpeedsDefine)
{
  SimBase base(ideal(), mrpt::math::TPose2D(0, 0, 0), 1);
  // v = 0.3, w = (0.4 - 0.2) / 0.5 = 0.4 rad/s: radius 0.75 m; a quarter turn in pi/0.8 s.
  const double t = (M_PI / 2) / 0.4;
  const DiffDriveParams& d = base.params().nominal;
  base.step(t, rpmFor(0.2, d.left_sign, d), rpmFor(0.4, d.right_sign, d));
  EXPECT_NEAR(base.state().pose.x, 0.75, 1e-9);
  EXPECT_NEAR(base.state().pose.y, 0.75, 1e-9);
  EXPECT_NEAR(base.state().pose.phi, M_PI / 2, 1e-9);
}

TEST(SimBase, ALargerLeftWheelTurnsTheRobotRight)
{
  SimBaseParams p = ideal();
  p.left_radius_error = 0.01;
  SimBase base(p, mrpt::math::TPose2D(0, 0, 0), 1);
  // Commanded straight at 0.5 m/s for 4 s: the left wheel covers 1% more, 0.02 m, so the
  // heading turns by -0.02 / 0.5 rad.
  drive(base, 4.0, 0.5, 0.5);
  EXPECT_NEAR(base.state().pose.phi, -0.02 / 0.5, 1e-6);
  EXPECT_LT(base.state().pose.y, 0.0);
}

TEST(SimBase, SlipShortensTheDistanceByItsMean)
{
  SimBaseParams p = ideal();
  p.slip_mean = 0.05;
  SimBase base(p, mrpt::math::TPose2D(0, 0, 0), 1);
  drive(base, 4.0, 0.5, 0.5);
  EXPECT_NEAR(base.state().pose.x, 2.0 * 0.95, 1e-9);
}

TEST(SimBase, RandomSlipSpreadsTheDistanceOverSeeds)
{
  SimBaseParams p = ideal();
  p.slip_sigma = 0.02;
  double min_x = 1e9, max_x = -1e9;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SimBase base(p, mrpt::math::TPose2D(0, 0, 0), seed);
    drive(base, 4.0, 0.5, 0.5);
    min_x = std::min(min_x, base.state().pose.x);
    max_x = std::max(max_x, base.state().pose.x);
    // Never more than a few sigma from 2 m.
    EXPECT_NEAR(base.state().pose.x, 2.0, 2.0 * 0.02 * 4);
  }
  EXPECT_GT(max_x - min_x, 0.005);
}

TEST(SimBase, RejectsBadInput)
{
  SimBase base(ideal(), mrpt::math::TPose2D(0, 0, 0), 1);
  EXPECT_THROW(base.step(-0.1, 0, 0), std::invalid_argument);
  EXPECT_THROW(base.step(std::nan(""), 0, 0), std::invalid_argument);
  SimBaseParams p = ideal();
  p.slip_correlation_s = 0.0;
  EXPECT_THROW(SimBase(p, mrpt::math::TPose2D(0, 0, 0), 1), ConfigError);
  p = ideal();
  p.left_radius_error = 0.7;
  EXPECT_THROW(SimBase(p, mrpt::math::TPose2D(0, 0, 0), 1), ConfigError);
}
