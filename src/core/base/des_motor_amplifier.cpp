#include "rfid_stereo_nav/core/base/des_motor_amplifier.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfid_stereo_nav::core
{

DesMotorAmplifier::DesMotorAmplifier(DesMotorConfig config)
    : config_(std::move(config)), port_(config_.serial)
{
  config_.amplifier.validate();
  config_.startup.validate();
}

DesMotorAmplifier::~DesMotorAmplifier()
{
  port_.close();
}

bool DesMotorAmplifier::connect(std::string* why)
{
  if (amplifier_) {
    const DesCounters& c = amplifier_->counters();
    previous_.commands += c.commands;
    previous_.timeouts += c.timeouts;
    previous_.naks += c.naks;
    previous_.crc_errors += c.crc_errors;
    amplifier_.reset();
  }
  std::string error;
  if (!port_.open(&error)) {
    if (why) *why = error;
    return false;
  }
  amplifier_ = std::make_unique<DesAmplifier>(port_, config_.amplifier);
  const DesStartupReport report = amplifier_->startup(config_.startup);
  if (!report.ok()) {
    if (why) *why = config_.serial.device + ": start-up failed: " + report.message;
    port_.close();
    return false;
  }
  ++connections_;
  return true;
}

void DesMotorAmplifier::disconnect()
{
  if (amplifier_ && port_.isOpen()) amplifier_->shutdown();
  port_.close();
}

bool DesMotorAmplifier::setVelocityRpm(double rpm)
{
  if (!amplifier_ || !std::isfinite(rpm)) return false;
  const double limit = std::numeric_limits<std::int16_t>::max();
  const auto value = static_cast<std::int16_t>(std::lround(std::clamp(rpm, -limit, limit)));
  return amplifier_->setVelocityRpm(value) == DesResult::kOk;
}

bool DesMotorAmplifier::readEncoder(std::int32_t& counts)
{
  if (!amplifier_) return false;
  const DesReply<std::int32_t> r = amplifier_->readEncoderCounts();
  if (r.ok()) counts = r.value;
  return r.ok();
}

bool DesMotorAmplifier::readStatus(AmplifierStatus& status)
{
  if (!amplifier_) return false;
  const DesReply<DesStatus> s = amplifier_->readStatus();
  if (!s.ok()) return false;
  status.connected = true;
  status.status_word = s.value.raw;
  status.enabled = s.value.enabled;
  status.braking = s.value.braking;
  status.error = s.value.error;
  status.error_word = 0;
  status.error_text.clear();
  if (s.value.error) {
    const DesReply<DesErrors> e = amplifier_->readError();
    if (e.ok()) {
      status.error_word = e.value.raw;
      status.error_text = describeDesErrors(e.value.raw);
    } else {
      status.error_text = "error word not readable";
    }
  }
  return true;
}

bool DesMotorAmplifier::clearError()
{
  return amplifier_ && amplifier_->clearError() == DesResult::kOk;
}

AmplifierCounters DesMotorAmplifier::counters() const
{
  AmplifierCounters c;
  const DesCounters now = amplifier_ ? amplifier_->counters() : DesCounters{};
  c.commands = previous_.commands + now.commands;
  c.timeouts = previous_.timeouts + now.timeouts;
  c.naks = previous_.naks + now.naks;
  c.crc_errors = previous_.crc_errors + now.crc_errors;
  c.reconnects = connections_ > 0 ? connections_ - 1 : 0;
  return c;
}

}  // namespace rfid_stereo_nav::core
