// The control loop against fake amplifiers: commands, ramps, watchdog, emergency stop, faults
// and reconnection, odometry.
#include "rfid_stereo_nav/core/base/base_controller.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

/// An amplifier that turns its set-point into encoder counts as fake time advances.
class FakeAmplifier : public MotorAmplifier
{
 public:
  explicit FakeAmplifier(int counts_per_rev) : counts_per_rev_(counts_per_rev) {}

  bool connect(std::string* why) override
  {
    ++connects;
    if (refuse_connect) {
      if (why) *why = "unplugged";
      return false;
    }
    connected = true;
    return true;
  }
  void disconnect() override
  {
    connected = false;
    rpm = 0.0;
  }
  bool setVelocityRpm(double value) override
  {
    if (!connected || fail_exchanges > 0) return consume();
    rpm = value;
    ++setpoints;
    return true;
  }
  bool readEncoder(std::int32_t& counts) override
  {
    if (!connected || fail_exchanges > 0) return consume();
    counts = static_cast<std::int32_t>(std::llround(position_counts));
    return true;
  }
  bool readStatus(AmplifierStatus& status) override
  {
    if (!connected || fail_exchanges > 0) return consume();
    status.error = error;
    status.error_text = error ? "over-current" : "";
    return true;
  }
  bool clearError() override
  {
    ++clears;
    error = false;
    return connected;
  }
  AmplifierCounters counters() const override { return {}; }

  /// The motor turns at its set-point for @p dt_s.
  void advance(double dt_s) { position_counts += rpm / 60.0 * dt_s * counts_per_rev_; }

  bool connected = false, refuse_connect = false, error = false;
  int fail_exchanges = 0, connects = 0, clears = 0, setpoints = 0;
  double rpm = 0.0, position_counts = 0.0;

 private:
  bool consume()
  {
    if (fail_exchanges > 0) --fail_exchanges;
    return false;
  }
  int counts_per_rev_;
};

class BaseControllerTest : public testing::Test
{
 protected:
  BaseControllerTest() : left(2000), right(2000), base(params(), left, right) {}

  static BaseControllerParams params()
  {
    BaseControllerParams p;
    p.cmd_vel_timeout_s = 0.5;
    return p;
  }

  /// Runs the loop at 50 Hz for @p seconds, commanding @p cmd every period when @p fresh.
  void run(double seconds, const BodyTwist& cmd, bool fresh = true)
  {
    const int n = static_cast<int>(std::lround(seconds / 0.02));
    for (int i = 0; i < n; ++i) {
      if (fresh) base.command(cmd, t);
      base.step(t);
      left.advance(0.02);
      right.advance(0.02);
      t += 0.02;
    }
  }

  FakeAmplifier left, right;
  BaseController base;
  double t = 10.0;
};

}  // namespace

TEST_F(BaseControllerTest, FollowsTheCommandAfterTheRampAndIntegratesOdometry)
{
  run(3.0, BodyTwist{0.3, 0.0});
  EXPECT_EQ(base.mode(), BaseMode::kRunning);
  EXPECT_NEAR(base.appliedTwist().linear_mps, 0.3, 1e-9);
  // 0.3 m/s with the default wheel (r 0.075 m, gear 26): 993.1 motor rpm, right mirrored.
  const double rpm = 0.3 / (2 * M_PI * 0.075) * 60.0 * 26.0;
  EXPECT_NEAR(left.rpm, rpm, 1e-6);
  EXPECT_NEAR(right.rpm, -rpm, 1e-6);
  // Ramp 0 -> 0.3 m/s at 0.5 m/s^2 takes 0.6 s (0.09 m); then 2.4 s at 0.3 m/s: about 0.81 m
  // (minus one period: odometry lags the set-point by the period it is applied in).
  EXPECT_NEAR(base.odometry().pose().x_m, 0.09 + 0.3 * 2.4, 0.02);
  EXPECT_NEAR(base.odometry().pose().y_m, 0.0, 1e-9);
}

TEST_F(BaseControllerTest, WatchdogStopsWithinTheTimeoutPlusOnePeriod)
{
  run(2.0, BodyTwist{0.3, 0.2});
  ASSERT_GT(std::abs(left.rpm), 100.0);
  const double last_command = t - 0.02;
  while (std::abs(left.rpm) > 0.0 || std::abs(right.rpm) > 0.0) {
    ASSERT_LT(t - last_command, 0.5 + 0.02 + 1e-9) << "motors still commanded to run";
    run(0.02, BodyTwist{}, false);
  }
  EXPECT_EQ(base.mode(), BaseMode::kIdle);
}

TEST_F(BaseControllerTest, EmergencyStopIsLatchedUntilReleased)
{
  run(1.0, BodyTwist{0.3, 0.0});
  base.setEmergencyStop(true);
  run(1.0, BodyTwist{0.3, 0.0});
  EXPECT_EQ(base.mode(), BaseMode::kEmergencyStop);
  EXPECT_EQ(left.rpm, 0.0);
  EXPECT_EQ(right.rpm, 0.0);
  base.setEmergencyStop(false);
  run(1.0, BodyTwist{0.3, 0.0});
  EXPECT_EQ(base.mode(), BaseMode::kRunning);
  EXPECT_GT(left.rpm, 0.0);
}

TEST_F(BaseControllerTest, ALostAmplifierStopsTheOtherAndIsReconnectedWithBackoff)
{
  run(1.0, BodyTwist{0.3, 0.0});
  right.fail_exchanges = 1000;  // unplugged
  right.refuse_connect = true;
  run(0.2, BodyTwist{0.3, 0.0});
  EXPECT_FALSE(base.right().connected);
  EXPECT_EQ(base.mode(), BaseMode::kFault);
  EXPECT_EQ(left.rpm, 0.0) << "the left motor must not run alone";
  const int connects_before = right.connects;
  run(4.0, BodyTwist{0.3, 0.0});
  // Attempts after 0.5, then 0.5 + 1, then + 2 s (doubling): about 3 in 4 s, not 200.
  EXPECT_GE(right.connects - connects_before, 2);
  EXPECT_LE(right.connects - connects_before, 4);
  EXPECT_EQ(left.rpm, 0.0);
  right.fail_exchanges = 0;
  right.refuse_connect = false;
  run(10.0, BodyTwist{0.3, 0.0});
  EXPECT_TRUE(base.right().connected);
  EXPECT_EQ(base.mode(), BaseMode::kRunning);
  EXPECT_GT(left.rpm, 0.0);
  EXPECT_LT(right.rpm, 0.0);
}

TEST_F(BaseControllerTest, AnAmplifierErrorIsClearedAndTheBaseRecovers)
{
  run(1.0, BodyTwist{0.3, 0.0});
  left.error = true;
  run(0.5, BodyTwist{0.3, 0.0});
  EXPECT_GE(left.clears, 1);
  EXPECT_NE(base.left().last_problem.find("over-current"), std::string::npos);
  run(1.5, BodyTwist{0.3, 0.0});
  EXPECT_EQ(base.mode(), BaseMode::kRunning);
}

TEST_F(BaseControllerTest, AFewLostExchangesDoNotDisconnectNorLoseDistance)
{
  run(2.0, BodyTwist{0.3, 0.0});
  left.fail_exchanges = 2;  // below max_consecutive_failures = 3
  run(2.0, BodyTwist{0.3, 0.0});
  EXPECT_TRUE(base.left().connected);
  // Wheel travel from the counters, against the odometry's x.
  const double per_count = 2 * M_PI * 0.075 / (26.0 * 2000);
  const double left_m = left.position_counts * per_count;
  const double right_m = -right.position_counts * per_count;
  EXPECT_NEAR(base.odometry().pose().x_m, 0.5 * (left_m + right_m), 0.02);
}

TEST_F(BaseControllerTest, NonFiniteCommandsAreIgnored)
{
  run(1.0, BodyTwist{0.2, 0.0});
  base.command(BodyTwist{std::nan(""), 0.0}, t);
  run(0.1, BodyTwist{}, false);
  EXPECT_NEAR(base.appliedTwist().linear_mps, 0.2, 1e-9);
}
