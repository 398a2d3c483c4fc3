// The base's control loop, ROS-free: velocity commands with a watchdog, an emergency stop,
// acceleration limits, odometry from the encoders, and recovery from amplifier faults.
#pragma once

#include "rfid_stereo_nav/core/base/diff_drive.h"
#include "rfid_stereo_nav/core/base/motor_amplifier.h"
#include "rfid_stereo_nav/core/base/odometry.h"
#include "rfid_stereo_nav/core/common/backoff.h"

#include <string>

namespace rfid_stereo_nav::core
{

struct BaseControllerParams
{
  DiffDriveParams drive;
  OdometryParams odometry;
  /// No velocity command for this long: zero speed at once [s].
  double cmd_vel_timeout_s = 0.5;
  /// Wait after a failed connection attempt, doubled after each failure up to the maximum [s].
  double reconnect_initial_s = 0.5;
  double reconnect_max_s = 8.0;
  /// An amplifier is declared lost after this many consecutive failed exchanges.
  int max_consecutive_failures = 3;
  /// Status words are read every this many control periods (they cost a round trip).
  int status_every = 10;

  void validate() const;
};

/// Why the base is not following the commanded twist, if it is not.
enum class BaseMode
{
  kRunning,        ///< following the (ramped) command
  kIdle,           ///< no fresh command: watchdog zero
  kEmergencyStop,  ///< latched stop, released only by the user
  kFault,          ///< an amplifier lost or in error: both held at zero, recovering
};
const char* toString(BaseMode mode);

/// One amplifier as the controller sees it.
struct SideState
{
  explicit SideState(const Backoff& b) : backoff(b) {}
  bool connected = false;
  int consecutive_failures = 0;
  Backoff backoff;
  std::string last_problem;
  AmplifierStatus status;
  double last_rpm_sent = 0.0;
};

class BaseController
{
 public:
  /// The amplifiers must outlive the controller.
  BaseController(const BaseControllerParams& params, MotorAmplifier& left, MotorAmplifier& right);

  /// A velocity command (REP 103 body twist) received at @p stamp_s [s].
  void command(const BodyTwist& twist, double stamp_s);
  /// Engages (true) or releases (false) the latched emergency stop.
  void setEmergencyStop(bool engaged);
  /**
   * One control period at @p now_s [s]: connects or reconnects amplifiers that are due,
   * applies watchdog, e-stop and limits, sends the set-points, reads the encoders and
   * updates the odometry. Whenever one side is lost or in error both sides get zero.
   */
  void step(double now_s);
  /// Runs the shutdown sequence on both amplifiers.
  void shutdown();

  BaseMode mode() const { return mode_; }
  const Odometry& odometry() const { return odometry_; }
  /// The twist sent to the motors in the last period (after ramps and limits).
  const BodyTwist& appliedTwist() const { return applied_; }
  const SideState& left() const { return left_state_; }
  const SideState& right() const { return right_state_; }
  const BaseControllerParams& params() const { return params_; }

 private:
  void connectIfDue(MotorAmplifier& amp, SideState& side, double now_s);
  void fail(MotorAmplifier& amp, SideState& side, double now_s, const std::string& why);
  bool send(MotorAmplifier& amp, SideState& side, double rpm, double now_s);

  BaseControllerParams params_;
  DiffDrive drive_;
  Odometry odometry_;
  MotorAmplifier& left_amp_;
  MotorAmplifier& right_amp_;
  SideState left_state_, right_state_;
  BodyTwist target_, applied_;
  double last_command_s_ = -1e300;
  double last_step_s_ = -1e300;
  bool emergency_stop_ = false;
  BaseMode mode_ = BaseMode::kIdle;
  long steps_ = 0;
};

}  // namespace rfid_stereo_nav::core
