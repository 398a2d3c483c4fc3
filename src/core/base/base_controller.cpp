#include "rfid_stereo_nav/core/base/base_controller.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>

namespace rfid_stereo_nav::core
{

void BaseControllerParams::validate() const
{
  drive.validate();
  auto bad = [](const std::string& what) { throw ConfigError("base controller: " + what); };
  if (!(cmd_vel_timeout_s > 0.0)) bad("cmd_vel_timeout_s must be > 0");
  if (!(reconnect_initial_s > 0.0) || !(reconnect_max_s >= reconnect_initial_s)) {
    bad("need 0 < reconnect_initial_s <= reconnect_max_s");
  }
  if (max_consecutive_failures < 1) bad("max_consecutive_failures must be >= 1");
  if (status_every < 1) bad("status_every must be >= 1");
  if (!(odometry.slip_fraction >= 0.0)) bad("slip_fraction must be >= 0");
}

const char* toString(BaseMode mode)
{
  switch (mode) {
    case BaseMode::kRunning:
      return "running";
    case BaseMode::kIdle:
      return "idle (no fresh cmd_vel)";
    case BaseMode::kEmergencyStop:
      return "emergency stop";
    case BaseMode::kFault:
      return "fault";
  }
  return "?";
}

BaseController::BaseController(const BaseControllerParams& params, MotorAmplifier& left,
                               MotorAmplifier& right)
    : params_(params),
      drive_(params.drive),
      odometry_(drive_, params.odometry),
      left_amp_(left),
      right_amp_(right),
      left_state_(Backoff(params.reconnect_initial_s, params.reconnect_max_s)),
      right_state_(Backoff(params.reconnect_initial_s, params.reconnect_max_s))
{
  params_.validate();
}

void BaseController::command(const BodyTwist& twist, double stamp_s)
{
  if (!std::isfinite(twist.linear_mps) || !std::isfinite(twist.angular_radps)) return;
  target_ = drive_.clampVelocity(twist);
  last_command_s_ = stamp_s;
}

void BaseController::setEmergencyStop(bool engaged)
{
  emergency_stop_ = engaged;
}

void BaseController::connectIfDue(MotorAmplifier& amp, SideState& side, double now_s)
{
  if (side.connected || !side.backoff.due(now_s)) return;
  std::string why;
  if (amp.connect(&why)) {
    side.connected = true;
    side.consecutive_failures = 0;
    side.backoff.succeeded();
    // A reconnected amplifier may have restarted its counter.
    odometry_.resetCounters();
    return;
  }
  side.backoff.failed(now_s);
  side.last_problem = why;
}

void BaseController::fail(MotorAmplifier& amp, SideState& side, double now_s,
                          const std::string& why)
{
  side.last_problem = why;
  if (++side.consecutive_failures < params_.max_consecutive_failures) return;
  amp.disconnect();
  side.connected = false;
  // Lost now: the first reconnection attempt after the initial wait.
  side.backoff.succeeded();
  side.backoff.failed(now_s);
}

bool BaseController::send(MotorAmplifier& amp, SideState& side, double rpm, double now_s)
{
  if (!side.connected) return false;
  if (!amp.setVelocityRpm(rpm)) {
    fail(amp, side, now_s, "set-point not acknowledged");
    return false;
  }
  side.consecutive_failures = 0;
  side.last_rpm_sent = rpm;
  return true;
}

void BaseController::step(double now_s)
{
  // The first period, and a loop that stalled, must not ramp by a large step at once.
  const double dt = steps_ == 0 ? 0.0 : std::clamp(now_s - last_step_s_, 0.0, 0.1);
  last_step_s_ = now_s;
  connectIfDue(left_amp_, left_state_, now_s);
  connectIfDue(right_amp_, right_state_, now_s);

  if (++steps_ % params_.status_every == 0) {
    for (auto [amp, side] : {std::pair<MotorAmplifier*, SideState*>{&left_amp_, &left_state_},
                             std::pair<MotorAmplifier*, SideState*>{&right_amp_, &right_state_}}) {
      if (!side->connected) continue;
      if (!amp->readStatus(side->status)) {
        fail(*amp, *side, now_s, "status not readable");
      } else if (side->status.error) {
        side->last_problem = "amplifier error: " + side->status.error_text;
        amp->clearError();
      }
    }
  }

  // One failed exchange already means the line is in doubt: both motors stop until it
  // answers again or is declared lost and reconnected.
  const auto sound = [](const SideState& side) {
    return side.connected && side.consecutive_failures == 0 && !side.status.error;
  };
  const bool healthy = sound(left_state_) && sound(right_state_);
  if (emergency_stop_) {
    mode_ = BaseMode::kEmergencyStop;
  } else if (!healthy) {
    mode_ = BaseMode::kFault;
  } else if (now_s - last_command_s_ > params_.cmd_vel_timeout_s) {
    mode_ = BaseMode::kIdle;
  } else {
    mode_ = BaseMode::kRunning;
  }
  // Any stop is immediate (the amplifiers decelerate under their own ramp); only the
  // commanded motion is ramped.
  applied_ = mode_ == BaseMode::kRunning ? drive_.rampTowards(applied_, target_, dt) : BodyTwist{};
  const MotorRpm rpm = drive_.toMotorRpm(applied_);
  const bool left_ok = send(left_amp_, left_state_, rpm.left_rpm, now_s);
  const bool right_ok = send(right_amp_, right_state_, rpm.right_rpm, now_s);
  // Never leave one motor running alone.
  if (left_ok != right_ok) {
    applied_ = BodyTwist{};
    if (left_ok) send(left_amp_, left_state_, 0.0, now_s);
    if (right_ok) send(right_amp_, right_state_, 0.0, now_s);
  }

  // Only sides that just answered are read: a dead line must not block the loop twice.
  std::int32_t left_counts = 0, right_counts = 0;
  const bool left_read = left_ok && left_amp_.readEncoder(left_counts);
  const bool right_read = right_ok && right_amp_.readEncoder(right_counts);
  if (left_ok && !left_read) fail(left_amp_, left_state_, now_s, "encoder not readable");
  if (right_ok && !right_read) fail(right_amp_, right_state_, now_s, "encoder not readable");
  // The counters are cumulative: a missed read loses nothing, the next delta spans the gap.
  if (left_read && right_read) odometry_.update(left_counts, right_counts, now_s);
}

void BaseController::shutdown()
{
  for (auto [amp, side] : {std::pair<MotorAmplifier*, SideState*>{&left_amp_, &left_state_},
                           std::pair<MotorAmplifier*, SideState*>{&right_amp_, &right_state_}}) {
    if (!side->connected) continue;
    amp->setVelocityRpm(0.0);
    amp->disconnect();
    side->connected = false;
  }
  applied_ = BodyTwist{};
}

}  // namespace rfid_stereo_nav::core
