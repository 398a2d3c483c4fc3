// End to end over pseudo-terminals: BaseController -> DesMotorAmplifier -> serial line ->
// simulated DES amplifiers (their own threads, real time) -> encoders -> odometry; the
// watchdog; faults on the lines and in the amplifiers.
#include "rfid_stereo_nav/core/base/base_controller.h"
#include "rfid_stereo_nav/core/base/base_driver_config.h"
#include "rfid_stereo_nav/core/base/des_motor_amplifier.h"
#include "rfid_stereo_nav/core/common/clock.h"
#include "rfid_stereo_nav/core/sim/device_server.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

using namespace rfid_stereo_nav::core;

namespace
{

class BaseEndToEnd : public testing::Test
{
 protected:
  BaseEndToEnd()
  {
    config_ = loadBaseDriverConfig(std::string(RSN_SOURCE_DIR) + "/launch/config/base_driver.yaml");
    config_.left.serial.device = left_server_.path();
    config_.right.serial.device = right_server_.path();
    // Generous on a loaded test machine: one slow answer must not count as a lost line.
    config_.left.amplifier.protocol.ack_timeout_s = config_.right.amplifier.protocol.ack_timeout_s =
        0.1;
    left_ = std::make_unique<DesMotorAmplifier>(config_.left);
    right_ = std::make_unique<DesMotorAmplifier>(config_.right);
    base_ = std::make_unique<BaseController>(config_.controller, *left_, *right_);
  }

  static double now() { return steadyNowSeconds(); }

  /// Runs the 50 Hz loop for @p seconds of wall time; commands @p cmd each period if @p fresh.
  void run(double seconds, const BodyTwist& cmd, bool fresh = true)
  {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    auto next = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() < end) {
      if (fresh) {
        last_command_s_ = now();
        base_->command(cmd, last_command_s_);
      }
      base_->step(now());
      next += std::chrono::milliseconds(20);
      std::this_thread::sleep_until(next);
    }
  }

  /// Drives until both amplifiers are connected (start-up done), at most 5 s.
  void connect()
  {
    for (int i = 0; i < 250 && !(base_->left().connected && base_->right().connected); ++i) {
      run(0.02, BodyTwist{}, false);
    }
    ASSERT_TRUE(base_->left().connected) << base_->left().last_problem;
    ASSERT_TRUE(base_->right().connected) << base_->right().last_problem;
  }

  DesDeviceServer left_server_, right_server_;
  BaseDriverConfig config_;
  std::unique_ptr<DesMotorAmplifier> left_, right_;
  std::unique_ptr<BaseController> base_;
  double last_command_s_ = 0.0;  ///< stamp of the last command() run() gave [s, steady clock]
};

}  // namespace

TEST_F(BaseEndToEnd, OdometryMatchesTheCommandedMotionWithinOnePercent)
{
  connect();
  // Both amplifiers were configured by the start-up sequence: enabled, brake released.
  EXPECT_TRUE(left_server_.simulator().enabled());
  EXPECT_FALSE(right_server_.simulator().braking());
  const double x0 = base_->odometry().pose().x_m;
  run(2.0, BodyTwist{0.3, 0.0});
  // Steady state: the speed over a 2 s window of wall time.
  const double x1 = base_->odometry().pose().x_m;
  const auto t1 = std::chrono::steady_clock::now();
  run(2.0, BodyTwist{0.3, 0.0});
  const double window_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  EXPECT_NEAR((base_->odometry().pose().x_m - x1) / window_s, 0.3, 0.01 * 0.3);
  // At steady state the wheels turn at the commanded speed (the right one mirrored).
  const double rpm = 0.3 / (2 * M_PI * 0.075) * 60.0 * 26.0;
  EXPECT_NEAR(left_server_.simulator().actualRpm(), rpm, 0.01 * rpm);
  EXPECT_NEAR(right_server_.simulator().actualRpm(), -rpm, 0.01 * rpm);
  // The distance: integrate what the motors really did, from their own counters.
  const double per_count = 2 * M_PI * 0.075 / (26.0 * 2000);
  const double left_m =
      static_cast<std::int32_t>(left_server_.simulator().encoderCounter()) * per_count;
  const double right_m =
      -static_cast<std::int32_t>(right_server_.simulator().encoderCounter()) * per_count;
  const double driven = base_->odometry().pose().x_m - x0;
  EXPECT_GT(driven, 0.9);
  EXPECT_NEAR(driven, 0.5 * (left_m + right_m), 0.01 * driven);
}

TEST_F(BaseEndToEnd, WatchdogStopsTheMotorsWithinTheTimeoutPlusOnePeriod)
{
  connect();
  run(2.0, BodyTwist{0.3, 0.5});
  ASSERT_GT(std::abs(left_server_.simulator().setpointRpm()), 100.0);
  // The control periods after the last command, counted by the stamps the controller is
  // given (not by how late the test thread wakes on a loaded machine): the motors run while
  // the command is fresh and are stopped in the first period that finds it older than
  // cmd_vel_timeout_s, the stop going out over both serial lines within that period.
  const double timeout_s = config_.controller.cmd_vel_timeout_s;
  auto next = std::chrono::steady_clock::now();
  int periods_past_timeout = 0;
  bool stopped = false;
  for (int period = 0; period < 150 && !stopped; ++period) {
    const double stamp_s = now();
    base_->step(stamp_s);
    stopped = left_server_.simulator().setpointRpm() == 0.0 &&
              right_server_.simulator().setpointRpm() == 0.0;
    if (stamp_s - last_command_s_ <= timeout_s) {
      EXPECT_FALSE(stopped) << "stopped " << stamp_s - last_command_s_
                            << " s after the last command, before the timeout";
    } else {
      ++periods_past_timeout;
    }
    next += std::chrono::milliseconds(20);
    std::this_thread::sleep_until(next);
  }
  ASSERT_TRUE(stopped) << "the motors were never stopped";
  EXPECT_EQ(periods_past_timeout, 1);
}

TEST_F(BaseEndToEnd, CorruptedAndDroppedBytesAreSurvived)
{
  connect();
  left_server_.simulator().setDropEveryNthTxByte(37);
  right_server_.simulator().setDropEveryNthRxByte(41);
  run(3.0, BodyTwist{0.2, 0.0});
  for (int i = 0; i < 5; ++i) left_server_.simulator().corruptNextAnswerCrc();
  run(1.0, BodyTwist{0.2, 0.0});
  left_server_.simulator().setDropEveryNthTxByte(0);
  right_server_.simulator().setDropEveryNthRxByte(0);
  run(1.5, BodyTwist{0.2, 0.0});
  // Back at speed: measured over a second (one period's speed jitters with the loop timing).
  const double x1 = base_->odometry().pose().x_m;
  const auto t1 = std::chrono::steady_clock::now();
  run(1.0, BodyTwist{0.2, 0.0});
  const double window_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  EXPECT_NEAR((base_->odometry().pose().x_m - x1) / window_s, 0.2, 0.01);
  EXPECT_EQ(base_->mode(), BaseMode::kRunning);
  const AmplifierCounters l = left_->counters(), r = right_->counters();
  EXPECT_GT(l.timeouts + l.crc_errors + r.timeouts + r.naks, 0u) << "no fault was seen at all";
}

TEST_F(BaseEndToEnd, APortUnpluggedForTwoSecondsStopsBothAndRecovers)
{
  connect();
  run(1.5, BodyTwist{0.3, 0.0});
  right_server_.simulator().setSilent(true);
  run(0.5, BodyTwist{0.3, 0.0});
  EXPECT_EQ(base_->mode(), BaseMode::kFault);
  // Never one motor running alone: the left one was told to stop at the first lost exchange.
  EXPECT_EQ(left_server_.simulator().setpointRpm(), 0.0);
  run(1.5, BodyTwist{0.3, 0.0});
  EXPECT_FALSE(base_->right().connected);
  EXPECT_EQ(left_server_.simulator().setpointRpm(), 0.0);
  right_server_.simulator().setSilent(false);
  run(6.0, BodyTwist{0.3, 0.0});
  EXPECT_TRUE(base_->right().connected) << base_->right().last_problem;
  EXPECT_EQ(base_->mode(), BaseMode::kRunning);
  EXPECT_GE(right_->counters().reconnects, 1u);
  EXPECT_GT(left_server_.simulator().setpointRpm(), 100.0);
}

TEST_F(BaseEndToEnd, AnAmplifierErrorIsReportedClearedAndSurvived)
{
  connect();
  run(1.0, BodyTwist{0.3, 0.0});
  left_server_.simulator().injectOverCurrent();
  run(0.6, BodyTwist{0.3, 0.0});
  EXPECT_NE(base_->left().last_problem.find("over-current"), std::string::npos)
      << base_->left().last_problem;
  run(2.0, BodyTwist{0.3, 0.0});
  EXPECT_EQ(base_->mode(), BaseMode::kRunning);
  EXPECT_EQ(left_server_.simulator().errorWord(), 0);
}
