#include "rfid_stereo_nav/core/base/diff_drive.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"

#include "test_helpers.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;

TEST(DiffDrive, StraightAheadTurnsBothWheelsForwardWithMirroredSigns)
{
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());
  // 0.2 pi m/s = 1 wheel rev/s = 60 wheel rpm = 600 motor rpm.
  const MotorRpm rpm = d.toMotorRpm(BodyTwist{0.2 * M_PI, 0.0});
  EXPECT_NEAR(rpm.left_rpm, 600.0, 1e-9);
  EXPECT_NEAR(rpm.right_rpm, -600.0, 1e-9);
}

TEST(DiffDrive, TurningOnTheSpotRunsTheWheelsOpposite)
{
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());
  // 1 rad/s with half-separation 0.25 m: each wheel 0.25 m/s = 0.3979 rev/s -> 238.7 motor rpm.
  const MotorRpm rpm = d.toMotorRpm(BodyTwist{0.0, 1.0});
  const double expected = 0.25 / (2 * M_PI * 0.1) * 60.0 * 10.0;
  EXPECT_NEAR(rpm.left_rpm, -expected, 1e-9);
  EXPECT_NEAR(rpm.right_rpm, -expected, 1e-9);  // right wheel forward, mounted mirrored
}

TEST(DiffDrive, InverseKinematicsRoundTrips)
{
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());
  for (const BodyTwist t : {BodyTwist{0.3, 0.2}, BodyTwist{-0.1, 0.7}, BodyTwist{0.0, -1.1}}) {
    const BodyTwist back = d.fromMotorRpm(d.toMotorRpm(t));
    EXPECT_NEAR(back.linear_mps, t.linear_mps, 1e-12);
    EXPECT_NEAR(back.angular_radps, t.angular_radps, 1e-12);
  }
}

TEST(DiffDrive, VelocityClampKeepsTheCurvature)
{
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());
  const BodyTwist c = d.clampVelocity(BodyTwist{1.2, 0.6});  // limits 0.6 m/s, 1.5 rad/s
  EXPECT_NEAR(c.linear_mps, 0.6, 1e-12);
  EXPECT_NEAR(c.angular_radps, 0.3, 1e-12);
  const BodyTwist w = d.clampVelocity(BodyTwist{0.2, -3.0});
  EXPECT_NEAR(w.angular_radps, -1.5, 1e-12);
  EXPECT_NEAR(w.linear_mps, 0.1, 1e-12);
}

TEST(DiffDrive, MotorLimitScalesBothWheels)
{
  DiffDriveParams p = rfid_stereo_nav::test::roundDrive();
  p.max_motor_rpm = 300.0;
  const DiffDrive d(p);
  const MotorRpm rpm = d.toMotorRpm(BodyTwist{0.2 * M_PI, 0.0});  // would be 600
  EXPECT_NEAR(rpm.left_rpm, 300.0, 1e-9);
  EXPECT_NEAR(rpm.right_rpm, -300.0, 1e-9);
}

TEST(DiffDrive, RampRespectsTheAccelerationLimits)
{
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());  // 0.5 m/s^2, 2 rad/s^2
  BodyTwist now{};
  const BodyTwist target{0.6, -1.0};
  now = d.rampTowards(now, target, 0.1);
  EXPECT_NEAR(now.linear_mps, 0.05, 1e-12);
  EXPECT_NEAR(now.angular_radps, -0.2, 1e-12);
  for (int i = 0; i < 30; ++i) now = d.rampTowards(now, target, 0.1);
  EXPECT_NEAR(now.linear_mps, 0.6, 1e-12);
  EXPECT_NEAR(now.angular_radps, -1.0, 1e-12);
}

TEST(DiffDrive, CountsToDistance)
{
  const DiffDrive d(rfid_stereo_nav::test::roundDrive());
  // 10 motor revs = 1 wheel rev = 0.2 pi m; the right motor's counts run backwards.
  EXPECT_NEAR(d.countsToDistanceM(10000, true), 0.2 * M_PI, 1e-12);
  EXPECT_NEAR(d.countsToDistanceM(-10000, false), 0.2 * M_PI, 1e-12);
}

TEST(DiffDrive, BadParametersAreRefused)
{
  DiffDriveParams p = rfid_stereo_nav::test::roundDrive();
  p.wheel_radius_m = 0.0;
  EXPECT_THROW(DiffDrive{p}, ConfigError);
  p = rfid_stereo_nav::test::roundDrive();
  p.left_sign = 2;
  EXPECT_THROW(DiffDrive{p}, ConfigError);
}
