#include "rfid_stereo_nav/core/sim/des_simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "rfid_stereo_nav/core/common/yaml_params.h"

namespace rfid_stereo_nav::core
{
namespace
{

const std::map<std::uint16_t, std::uint32_t>& defaultParams()
{
  static const std::map<std::uint16_t, std::uint32_t> params{
      {DesParam::kBaudRate, 3},  // 38400
      {DesParam::kSysConfig, 0},
      {DesParam::kSpeedPGain, 100},
      {DesParam::kSpeedIGain, 50},
      {DesParam::kPeakCurrent, 10000},
      {DesParam::kMaxContinuousCurrent, 5000},
      {DesParam::kMaxSpeed, 10000},
      {DesParam::kAcceleration, 5000},
      {DesParam::kEncoderResolution, 500},
      {DesParam::kPolePairs, 1},
      {DesParam::kErrorProcedure, 0},
  };
  return params;
}

std::int16_t saturate16(double v)
{
  const double r = std::round(v);
  if (r >= std::numeric_limits<std::int16_t>::max())
    return std::numeric_limits<std::int16_t>::max();
  if (r <= std::numeric_limits<std::int16_t>::min())
    return std::numeric_limits<std::int16_t>::min();
  return static_cast<std::int16_t>(r);
}

}  // namespace

void DesSimulatorConfig::validate() const
{
  protocol.validate();
  if (!std::isfinite(inter_byte_timeout_s) || inter_byte_timeout_s <= 0.0) {
    throw ConfigError("DES simulator: inter_byte_timeout_s must be a positive number of seconds");
  }
  if (!std::isfinite(encoder_noise_counts) || encoder_noise_counts < 0.0) {
    throw ConfigError("DES simulator: encoder_noise_counts must be >= 0");
  }
}

DesSimulator::DesSimulator(DesSimulatorConfig config)
    : config_(std::move(config)),
      start_(std::chrono::steady_clock::now()),
      noise_rng_(config_.noise_seed)
{
  config_.validate();
  eeprom_ = defaultParams();
  powerUp();
}

void DesSimulator::powerUp()
{
  ram_ = eeprom_;
  enabled_ = false;
  braking_ = false;
  errors_ = persistent_errors_;
  actual_rpm_ = 0.0;
  setpoint_rpm_ = 0.0;
  setpoint_current_ma_ = 0;
  counter_base_ = 0;
  travelled_counts_ = 0.0;
  travelled_turns_ = 0.0;
  index_found_ = false;
}

double DesSimulator::secondsSinceStart() const
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool DesSimulator::serve(ByteStream& stream, double timeout_s)
{
  const double deadline = secondsSinceStart() + std::max(0.0, timeout_s);
  std::uint8_t buf[64];
  for (;;) {
    const double remaining = std::max(0.0, deadline - secondsSinceStart());
    const long n = stream.read(buf, sizeof(buf), remaining);
    if (n < 0) return false;
    if (n > 0) {
      std::vector<std::uint8_t> out;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const double now = secondsSinceStart();
        for (long i = 0; i < n; ++i) feedLocked(buf[i], now, out);
      }
      if (!out.empty() && !stream.write(out.data(), out.size())) return false;
    }
    if (remaining <= 0.0) return true;
  }
}

std::vector<std::uint8_t> DesSimulator::feed(std::uint8_t byte, double time_s)
{
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::uint8_t> out;
  feedLocked(byte, time_s, out);
  return out;
}

void DesSimulator::resetLink()
{
  parser_.reset();
  link_ = Link::kIdle;
}

void DesSimulator::emit(std::uint8_t byte, std::vector<std::uint8_t>& out)
{
  ++tx_bytes_;
  if (drop_tx_every_ > 0 && tx_bytes_ % static_cast<std::uint64_t>(drop_tx_every_) == 0) {
    ++dropped_;
    return;
  }
  out.push_back(byte);
}

void DesSimulator::emitAnswerBody(std::vector<std::uint8_t>& out)
{
  std::vector<std::uint8_t> body = encodeDesFrameBody(pending_answer_);
  if (corrupt_next_crc_) {
    // Only the first transmission is damaged, so the host's 'F' gets a good repeat.
    corrupt_next_crc_ = false;
    body[body.size() - 2] ^= 0x5A;
  }
  for (std::uint8_t b : body) emit(b, out);
}

void DesSimulator::feedLocked(std::uint8_t byte, double time_s, std::vector<std::uint8_t>& out)
{
  if (silent_) {
    // An unpowered amplifier also forgets any half-received frame.
    resetLink();
    have_last_byte_ = false;
    return;
  }
  ++rx_bytes_;
  if (drop_rx_every_ > 0 && rx_bytes_ % static_cast<std::uint64_t>(drop_rx_every_) == 0) {
    ++dropped_;
    return;
  }
  if (link_ != Link::kIdle && have_last_byte_ &&
      time_s - last_byte_time_s_ > config_.inter_byte_timeout_s) {
    resetLink();
  }
  have_last_byte_ = true;
  last_byte_time_s_ = time_s;

  switch (link_) {
    case Link::kIdle:
    case Link::kReceiving:
      handleRequestByte(byte, out);
      return;
    case Link::kAwaitAnswerOpAck:
      if (byte == kDesAck) {
        emitAnswerBody(out);
        link_ = Link::kAwaitAnswerAck;
      } else if (byte == kDesNak) {
        emit(kDesAnswerOpCode, out);
      } else {
        // The host gave up on this answer and starts a new command.
        resetLink();
        handleRequestByte(byte, out);
      }
      return;
    case Link::kAwaitAnswerAck:
      if (byte == kDesAck) {
        link_ = Link::kIdle;
      } else if (byte == kDesNak) {
        emit(kDesAnswerOpCode, out);
        link_ = Link::kAwaitAnswerOpAck;
      } else {
        resetLink();
        handleRequestByte(byte, out);
      }
      return;
  }
}

void DesSimulator::handleRequestByte(std::uint8_t byte, std::vector<std::uint8_t>& out)
{
  switch (parser_.feed(byte)) {
    case DesFrameParser::Event::kOpCode:
      if (!isKnownDesOpCode(byte)) {
        parser_.reset();
        link_ = Link::kIdle;
        emit(kDesNak, out);
      } else {
        link_ = Link::kReceiving;
        emit(kDesAck, out);
      }
      return;
    case DesFrameParser::Event::kNone:
    case DesFrameParser::Event::kUnexpectedByte:
      return;
    case DesFrameParser::Event::kCrcError:
      ++rejected_;
      link_ = Link::kIdle;
      emit(kDesNak, out);
      return;
    case DesFrameParser::Event::kFrame: {
      const DesFrame request = parser_.frame();
      if (!desRequestWellFormed(request)) {
        ++rejected_;
        link_ = Link::kIdle;
        emit(kDesNak, out);
        return;
      }
      emit(kDesAck, out);
      std::vector<std::uint16_t> answer;
      ++executed_[request.opcode];
      if (execute(request, answer)) {
        pending_answer_ = desAnswerFrame(std::move(answer));
        emit(kDesAnswerOpCode, out);
        link_ = Link::kAwaitAnswerOpAck;
      } else {
        link_ = Link::kIdle;
      }
      return;
    }
  }
}

std::uint32_t DesSimulator::counterLocked() const
{
  double jitter = 0.0;
  if (config_.encoder_noise_counts > 0.0) {
    jitter = std::normal_distribution<double>(0.0, config_.encoder_noise_counts)(noise_rng_);
  }
  const std::int64_t total = counter_base_ + std::llround(travelled_counts_ + jitter);
  return static_cast<std::uint32_t>(static_cast<std::uint64_t>(total) & 0xFFFFFFFFu);
}

std::uint32_t DesSimulator::paramLocked(std::uint16_t number) const
{
  if (number == config_.protocol.encoder_counter_param ||
      number == config_.protocol.rotor_position_param) {
    return counterLocked();
  }
  const auto it = ram_.find(number);
  return it == ram_.end() ? 0 : it->second;
}

void DesSimulator::writeParamLocked(std::uint16_t number, std::uint32_t value)
{
  if (number == config_.protocol.encoder_counter_param ||
      number == config_.protocol.rotor_position_param) {
    counter_base_ = value;
    travelled_counts_ = 0.0;
    return;
  }
  ram_[number] = value;
  if (number == DesParam::kMaxSpeed) clampSetpointLocked();
}

void DesSimulator::clampSetpointLocked()
{
  const double max_rpm = static_cast<double>(paramLocked(DesParam::kMaxSpeed));
  setpoint_rpm_ = std::clamp(setpoint_rpm_, -max_rpm, max_rpm);
}

bool DesSimulator::execute(const DesFrame& request, std::vector<std::uint16_t>& answer)
{
  const std::vector<std::uint16_t>& w = request.words;
  const bool driven = enabled_ && !braking_ && errors_ == 0;
  switch (static_cast<DesOpCode>(request.opcode)) {
    case DesOpCode::kReadSysStatus:
      answer = {statusWordLocked()};
      return true;
    case DesOpCode::kReadError:
      answer = {errors_};
      return true;
    case DesOpCode::kClearError:
      errors_ = persistent_errors_;
      return false;
    case DesOpCode::kReset:
      powerUp();
      return false;
    case DesOpCode::kEnable:
      if (w[0] == 0) {
        enabled_ = false;
      } else if (paramLocked(DesParam::kSysConfig) & DesParam::kSysConfigEnableBySoftware) {
        enabled_ = true;
      }
      return false;
    case DesOpCode::kReadTempParam: {
      const std::uint32_t v = paramLocked(w[0]);
      if (w[1] == static_cast<std::uint16_t>(DesParamFormat::k32Bit)) {
        const auto words = splitDesValue32(v, config_.protocol.word_order);
        answer = {words[0], words[1]};
      } else {
        answer = {static_cast<std::uint16_t>(v & 0xFFFFu)};
      }
      return true;
    }
    case DesOpCode::kSetTempParam:
      if (w[1] == static_cast<std::uint16_t>(DesParamFormat::k32Bit)) {
        writeParamLocked(w[0], joinDesValue32(w[2], w[3], config_.protocol.word_order));
      } else {
        writeParamLocked(w[0], w[2]);
      }
      return false;
    case DesOpCode::kResetTempParam:
      ram_ = eeprom_;
      clampSetpointLocked();  // the restored max speed may be lower
      return false;
    case DesOpCode::kSaveTempParam:
      eeprom_ = ram_;
      return false;
    case DesOpCode::kReadVersion:
      answer = {config_.version.software, config_.version.hardware,
                config_.version.application_number, config_.version.application_version};
      return true;
    case DesOpCode::kSetVelocity: {
      const double max_rpm = static_cast<double>(paramLocked(DesParam::kMaxSpeed));
      setpoint_rpm_ =
          std::clamp(static_cast<double>(static_cast<std::int16_t>(w[0])), -max_rpm, max_rpm);
      return false;
    }
    case DesOpCode::kSetCurrent:
      setpoint_current_ma_ = static_cast<std::int16_t>(w[0]);
      return false;
    case DesOpCode::kStopMotion:
      braking_ = !braking_;
      return false;
    case DesOpCode::kReadVelocityIsMust:
      answer = {static_cast<std::uint16_t>(saturate16(actual_rpm_)),
                static_cast<std::uint16_t>(saturate16(setpoint_rpm_))};
      return true;
    case DesOpCode::kReadCurrentIsMust:
      answer = {static_cast<std::uint16_t>(driven ? setpoint_current_ma_ : 0),
                static_cast<std::uint16_t>(setpoint_current_ma_)};
      return true;
  }
  return false;
}

void DesSimulator::step(double dt_s)
{
  if (!std::isfinite(dt_s) || dt_s < 0.0) {
    throw std::invalid_argument("DesSimulator::step: dt_s must be >= 0, got " +
                                std::to_string(dt_s));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const bool driven = enabled_ && !braking_ && errors_ == 0;
  const double target = driven ? setpoint_rpm_ : 0.0;
  const double accel = static_cast<double>(paramLocked(DesParam::kAcceleration));
  const double v0 = actual_rpm_;
  double v1 = target;
  double rpm_seconds = 0.0;  // integral of the speed over the step [rpm s]
  if (accel <= 0.0) {
    rpm_seconds = target * dt_s;
  } else {
    const double dv = target - v0;
    const double max_dv = accel * dt_s;
    if (std::abs(dv) <= max_dv) {
      // The set-point is reached inside the step: a ramp part and a constant part, so the
      // encoder gets the exact area and not the end speed times dt.
      const double t_reach = std::abs(dv) / accel;
      rpm_seconds = 0.5 * (v0 + target) * t_reach + target * (dt_s - t_reach);
    } else {
      v1 = v0 + std::copysign(max_dv, dv);
      rpm_seconds = 0.5 * (v0 + v1) * dt_s;
    }
  }
  actual_rpm_ = v1;
  const double turns = rpm_seconds / 60.0;
  travelled_turns_ += std::abs(turns);
  if (travelled_turns_ >= 1.0) index_found_ = true;
  travelled_counts_ +=
      turns * desCountsPerTurn(config_.protocol, static_cast<std::uint16_t>(
                                                     paramLocked(DesParam::kEncoderResolution)));
}

std::uint16_t DesSimulator::statusWordLocked() const
{
  DesStatus s;
  s.index_found = index_found_;
  s.hall_found = true;
  s.rotor_position_found = true;
  s.current_offsets_detected = true;
  s.error = errors_ != 0;
  s.enabled = enabled_;
  s.braking = braking_;
  return encodeDesStatus(s);
}

void DesSimulator::injectFault(std::uint16_t error_bits, bool persistent)
{
  std::lock_guard<std::mutex> lock(mutex_);
  errors_ |= error_bits;
  if (persistent) persistent_errors_ |= error_bits;
}

void DesSimulator::injectOverCurrent(bool persistent)
{
  injectFault(DesErrorBit::kOverCurrent, persistent);
}

void DesSimulator::injectUnderVoltage(bool persistent)
{
  injectFault(DesErrorBit::kSupplyVoltageLow, persistent);
}

void DesSimulator::removePersistentFaults()
{
  std::lock_guard<std::mutex> lock(mutex_);
  persistent_errors_ = 0;
}

void DesSimulator::setSilent(bool silent)
{
  std::lock_guard<std::mutex> lock(mutex_);
  silent_ = silent;
  resetLink();
}

void DesSimulator::setDropEveryNthRxByte(int n)
{
  std::lock_guard<std::mutex> lock(mutex_);
  drop_rx_every_ = std::max(0, n);
  rx_bytes_ = 0;
}

void DesSimulator::setDropEveryNthTxByte(int n)
{
  std::lock_guard<std::mutex> lock(mutex_);
  drop_tx_every_ = std::max(0, n);
  tx_bytes_ = 0;
}

void DesSimulator::corruptNextAnswerCrc()
{
  std::lock_guard<std::mutex> lock(mutex_);
  corrupt_next_crc_ = true;
}

void DesSimulator::setBraking(bool braking)
{
  std::lock_guard<std::mutex> lock(mutex_);
  braking_ = braking;
}

void DesSimulator::setEncoderCounter(std::uint32_t counts)
{
  std::lock_guard<std::mutex> lock(mutex_);
  counter_base_ = counts;
  travelled_counts_ = 0.0;
}

void DesSimulator::setParam(std::uint16_t number, std::uint32_t value)
{
  std::lock_guard<std::mutex> lock(mutex_);
  writeParamLocked(number, value);
}

std::uint16_t DesSimulator::statusWord() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return statusWordLocked();
}

std::uint16_t DesSimulator::errorWord() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return errors_;
}

bool DesSimulator::enabled() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return enabled_;
}

bool DesSimulator::braking() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return braking_;
}

double DesSimulator::actualRpm() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return actual_rpm_;
}

double DesSimulator::setpointRpm() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return setpoint_rpm_;
}

std::int16_t DesSimulator::setpointCurrentMa() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return setpoint_current_ma_;
}

std::uint32_t DesSimulator::encoderCounter() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return counterLocked();
}

std::uint32_t DesSimulator::param(std::uint16_t number) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return paramLocked(number);
}

std::uint32_t DesSimulator::eepromParam(std::uint16_t number) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = eeprom_.find(number);
  return it == eeprom_.end() ? 0 : it->second;
}

std::size_t DesSimulator::executedCount(DesOpCode op) const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return executed_[static_cast<std::uint8_t>(op)];
}

std::size_t DesSimulator::rejectedFrames() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return rejected_;
}

std::size_t DesSimulator::droppedBytes() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

}  // namespace rfid_stereo_nav::core
