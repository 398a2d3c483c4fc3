#include "rfid_stereo_nav/core/planning/command_safety.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <gtest/gtest.h>

#include <vector>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;

namespace
{

constexpr double kRadiusM = 0.30;

NavigatorConfig config()
{
  NavigatorConfig c;
  c.planner.robot_radius_m = kRadiusM;
  return c;
}

/// The chair of command_guard_test's first test: front-left, 9 cm from the disc.
std::vector<CircularObstacle> chairFrontLeft()
{
  CircularObstacle o;
  o.id = "chair";
  o.x_m = 0.45;
  o.y_m = 0.45;
  o.radius_m = 0.25;
  return {o};
}

const BodyTwist kSetOffRight{0.25, -1.0};
const BodyTwist kTurningLeft{0.2, 1.0};

}  // namespace

TEST(CommandSafety, GuardsFirstThenLimitsWhatTheGuardLeft)
{
  const NavigatorConfig c = config();
  CommandSafety safety(c);
  const TPose2D pose(0, 0, 0);
  const GuardedCommand guarded =
      guardCommand(kSetOffRight, kTurningLeft, pose, chairFrontLeft(), kRadiusM, c.command_guard);
  ASSERT_TRUE(guarded.cut);
  ASSERT_GT(guarded.twist.linear_mps, 0.0) << "the case needs a speed left to slow";
  // Something half-way between the slow and the stop gap: the near field slows the robot.
  const double ahead_m = kRadiusM + 0.5 * (c.near_field.stop_gap_m + c.near_field.slow_gap_m);
  safety.onNearField(ahead_m, 10.0);
  const SafeCommand out = safety.apply(kSetOffRight, kTurningLeft, pose, chairFrontLeft(), 10.1);
  const NearFieldLimited expected =
      limitForNearField(guarded.twist, ahead_m, 0.1, kRadiusM, c.near_field);
  ASSERT_LT(expected.twist.linear_mps, guarded.twist.linear_mps);
  EXPECT_TRUE(out.guard_cut);
  EXPECT_EQ(out.hold, NearFieldHold::kNone);
  EXPECT_TRUE(out.held.empty());
  EXPECT_TRUE(out.abort_reason.empty());
  EXPECT_NEAR(out.twist.linear_mps, expected.twist.linear_mps, 1e-12);
  EXPECT_DOUBLE_EQ(out.twist.angular_radps, kSetOffRight.angular_radps);
}

TEST(CommandSafety, AHoldIsSaidInWordsAndTheTurnIsKept)
{
  CommandSafety safety(config());
  safety.onNearField(kRadiusM + 0.1, 0.0);
  const SafeCommand out =
      safety.apply(BodyTwist{0.3, 0.4}, BodyTwist{0.3, 0.4}, TPose2D(0, 0, 0), {}, 0.05);
  EXPECT_EQ(out.hold, NearFieldHold::kTooClose);
  EXPECT_FALSE(out.guard_cut);
  EXPECT_DOUBLE_EQ(out.twist.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(out.twist.angular_radps, 0.4);
  EXPECT_NE(out.held.find("0.40 m ahead"), std::string::npos) << out.held;
  EXPECT_TRUE(out.abort_reason.empty());
}

TEST(CommandSafety, HeldForLongerThanMaxBlockedTheGoalIsGivenUpWithAStop)
{
  NavigatorConfig c = config();
  c.max_blocked_s = 3.0;
  CommandSafety safety(c);
  const BodyTwist forward{0.3, 0.2};
  // No reading ever: no look, no drive. Held from t = 0.
  SafeCommand out;
  double t = 0.0;
  for (; t < 2.9; t += 0.05) {
    out = safety.apply(forward, forward, TPose2D(0, 0, 0), {}, t);
    ASSERT_EQ(out.hold, NearFieldHold::kNoReading);
    ASSERT_TRUE(out.abort_reason.empty()) << "at " << t << " s";
  }
  EXPECT_DOUBLE_EQ(out.twist.angular_radps, 0.2) << "held, it may still turn";
  out = safety.apply(forward, forward, TPose2D(0, 0, 0), {}, 3.1);
  EXPECT_NE(out.abort_reason.find("held by the near field for 3 s"), std::string::npos)
      << out.abort_reason;
  EXPECT_DOUBLE_EQ(out.twist.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(out.twist.angular_radps, 0.0) << "giving up is a stop";
}

TEST(CommandSafety, ANewGoalStartsTheHoldsCountAgain)
{
  NavigatorConfig c = config();
  c.max_blocked_s = 3.0;
  CommandSafety safety(c);
  const BodyTwist forward{0.3, 0.0};
  EXPECT_TRUE(safety.apply(forward, forward, TPose2D(0, 0, 0), {}, 0.0).abort_reason.empty());
  EXPECT_TRUE(safety.apply(forward, forward, TPose2D(0, 0, 0), {}, 2.0).abort_reason.empty());
  safety.reset();
  EXPECT_TRUE(safety.apply(forward, forward, TPose2D(0, 0, 0), {}, 4.0).abort_reason.empty());
  EXPECT_FALSE(safety.apply(forward, forward, TPose2D(0, 0, 0), {}, 7.5).abort_reason.empty());
}

TEST(CommandSafety, WithoutTheNearFieldOnlyTheGuardActs)
{
  CommandSafety safety(config(), false);
  const SafeCommand free =
      safety.apply(BodyTwist{0.3, 0.0}, BodyTwist{0.3, 0.0}, TPose2D(0, 0, 0), {}, 100.0);
  EXPECT_EQ(free.hold, NearFieldHold::kNone);
  EXPECT_DOUBLE_EQ(free.twist.linear_mps, 0.3) << "no reading, yet not held";
  const SafeCommand cut =
      safety.apply(kSetOffRight, kTurningLeft, TPose2D(0, 0, 0), chairFrontLeft(), 100.0);
  EXPECT_TRUE(cut.guard_cut);
  EXPECT_LT(cut.twist.linear_mps, kSetOffRight.linear_mps);
  EXPECT_EQ(safety.backOffs(), 0);
}

TEST(CommandSafety, RejectsBadParameters)
{
  NavigatorConfig c = config();
  c.max_blocked_s = 0.0;
  EXPECT_THROW(CommandSafety{c}, ConfigError);
  c = config();
  c.command_guard.horizon_s = -1.0;
  EXPECT_THROW(CommandSafety{c}, ConfigError);
  c = config();
  c.near_field.back_off_m = 0.0;
  EXPECT_THROW(CommandSafety{c}, ConfigError);
  c = config();
  c.planner.robot_radius_m = 0.0;
  EXPECT_THROW(CommandSafety{c}, ConfigError);
}
