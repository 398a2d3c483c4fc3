#include "rfid_stereo_nav/core/drivers/des_amplifier.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "rfid_stereo_nav/core/common/yaml_params.h"

namespace rfid_stereo_nav::core
{
namespace
{

using Clock = std::chrono::steady_clock;

double secondsUntil(Clock::time_point deadline)
{
  return std::chrono::duration<double>(deadline - Clock::now()).count();
}

Clock::time_point after(double seconds)
{
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

std::int32_t asSigned(std::uint32_t v)
{
  // Spelled out because unsigned-to-signed narrowing is implementation-defined before C++20.
  if (v <= 0x7FFFFFFFu) return static_cast<std::int32_t>(v);
  return -static_cast<std::int32_t>(~v) - 1;
}

}  // namespace

const char* toString(DesResult result)
{
  switch (result) {
    case DesResult::kOk:
      return "ok";
    case DesResult::kTimeout:
      return "timeout";
    case DesResult::kNak:
      return "NAK";
    case DesResult::kCrcError:
      return "CRC error";
    case DesResult::kProtocolError:
      return "protocol error";
    case DesResult::kStreamClosed:
      return "stream closed";
  }
  return "unknown";
}

void DesAmplifierConfig::validate() const
{
  protocol.validate();
  if (max_retries < 0 || max_retries > 20) {
    throw ConfigError("DES amplifier: max_retries must be in 0..20, got " +
                      std::to_string(max_retries));
  }
  if (max_answer_repeats < 0 || max_answer_repeats > 20) {
    throw ConfigError("DES amplifier: max_answer_repeats must be in 0..20, got " +
                      std::to_string(max_answer_repeats));
  }
}

void DesStartupConfig::validate() const
{
  const auto fail = [](const std::string& what) { throw ConfigError("DES start-up: " + what); };
  if (!(sys_config_bits & DesParam::kSysConfigEnableBySoftware)) {
    fail("sys_config_bits lacks bit 12 (enable by software): Enable(1) would have no effect");
  }
  if (encoder_lines_per_turn == 0) fail("encoder_lines_per_turn must be > 0");
  if (max_speed_rpm == 0) fail("max_speed_rpm must be > 0");
  if (acceleration_rpm_per_s == 0) fail("acceleration_rpm_per_s must be > 0");
  if (peak_current_ma == 0) fail("peak_current_ma must be > 0");
  if (max_continuous_current_ma == 0) fail("max_continuous_current_ma must be > 0");
  if (max_continuous_current_ma > peak_current_ma) {
    fail("max_continuous_current_ma (" + std::to_string(max_continuous_current_ma) +
         ") exceeds peak_current_ma (" + std::to_string(peak_current_ma) + ")");
  }
  if (!std::isfinite(ready_timeout_s) || ready_timeout_s <= 0.0) {
    fail("ready_timeout_s must be a positive number of seconds");
  }
  if (!std::isfinite(poll_period_s) || poll_period_s < 0.0) {
    fail("poll_period_s must be a non-negative number of seconds");
  }
}

DesAmplifier::DesAmplifier(ByteStream& stream, DesAmplifierConfig config)
    : stream_(stream), config_(std::move(config))
{
  config_.validate();
}

bool DesAmplifier::writeBytes(const std::uint8_t* data, std::size_t size)
{
  return stream_.write(data, size);
}

DesResult DesAmplifier::readByte(std::uint8_t& byte)
{
  // A deadline rather than one read() call: read() may return 0 early (EINTR).
  if (rx_pos_ < rx_len_) {
    byte = rx_[rx_pos_++];
    return DesResult::kOk;
  }
  const Clock::time_point deadline = after(config_.protocol.ack_timeout_s);
  for (;;) {
    const double remaining = secondsUntil(deadline);
    if (remaining <= 0.0) break;
    // An answer frame arrives in one piece: one read() takes all of it, not one per byte.
    const long n = stream_.read(rx_.data(), rx_.size(), remaining);
    if (n < 0) return DesResult::kStreamClosed;
    if (n > 0) {
      rx_len_ = static_cast<std::size_t>(n);
      rx_pos_ = 1;
      byte = rx_[0];
      return DesResult::kOk;
    }
  }
  ++counters_.timeouts;
  return DesResult::kTimeout;
}

DesResult DesAmplifier::readAck()
{
  std::uint8_t b = 0;
  const DesResult r = readByte(b);
  if (r != DesResult::kOk) return r;
  if (b == kDesAck) return DesResult::kOk;
  if (b == kDesNak) {
    ++counters_.naks;
    return DesResult::kNak;
  }
  ++counters_.protocol_errors;
  return DesResult::kProtocolError;
}

DesResult DesAmplifier::receiveAnswer(std::size_t answer_words, std::vector<std::uint16_t>* answer)
{
  DesFrameParser parser(DesFrameParser::Mode::kAnswer);
  int repeats = 0;
  for (;;) {
    std::uint8_t b = 0;
    const DesResult r = readByte(b);
    if (r != DesResult::kOk) return r;
    switch (parser.feed(b)) {
      case DesFrameParser::Event::kNone:
        break;
      case DesFrameParser::Event::kUnexpectedByte:
        ++counters_.protocol_errors;
        return DesResult::kProtocolError;
      case DesFrameParser::Event::kOpCode:
        if (!writeBytes(&kDesAck, 1)) return DesResult::kStreamClosed;
        break;
      case DesFrameParser::Event::kFrame: {
        // Intact but unexpected frames are acknowledged too, so the amplifier stops sending.
        if (!writeBytes(&kDesAck, 1)) return DesResult::kStreamClosed;
        if (parser.frame().words.size() != answer_words) {
          ++counters_.protocol_errors;
          return DesResult::kProtocolError;
        }
        if (answer) *answer = parser.frame().words;
        return DesResult::kOk;
      }
      case DesFrameParser::Event::kCrcError:
        ++counters_.crc_errors;
        if (repeats < config_.max_answer_repeats) {
          ++repeats;
          ++counters_.retries;
          if (!writeBytes(&kDesNak, 1)) return DesResult::kStreamClosed;
          break;
        }
        // Giving up: 'O' ends the exchange; an 'F' would start a repeat that nobody reads and
        // that could collide with the next command.
        if (!writeBytes(&kDesAck, 1)) return DesResult::kStreamClosed;
        return DesResult::kCrcError;
    }
  }
}

DesResult DesAmplifier::attempt(const DesFrame& request, std::size_t answer_words,
                                std::vector<std::uint16_t>* answer, Phase& phase)
{
  phase = Phase::kOpCode;
  if (!writeBytes(&request.opcode, 1)) return DesResult::kStreamClosed;
  DesResult r = readAck();
  if (r != DesResult::kOk) return r;
  phase = Phase::kData;
  const std::vector<std::uint8_t> body = encodeDesFrameBody(request);
  if (!writeBytes(body.data(), body.size())) return DesResult::kStreamClosed;
  r = readAck();
  if (r != DesResult::kOk) return r;
  phase = Phase::kAnswer;
  if (answer_words == 0) return DesResult::kOk;
  return receiveAnswer(answer_words, answer);
}

DesResult DesAmplifier::transact(const DesFrame& request, std::vector<std::uint16_t>* answer)
{
  // Encoding first so a malformed request throws before anything goes on the wire.
  encodeDesFrameBody(request);
  const std::size_t answer_words = desAnswerWords(request);
  const bool toggle = request.opcode == static_cast<std::uint8_t>(DesOpCode::kStopMotion);
  ++counters_.commands;
  DesResult last = DesResult::kTimeout;
  for (int i = 0; i <= config_.max_retries; ++i) {
    if (i > 0) ++counters_.retries;
    stream_.discardInput();
    rx_pos_ = rx_len_ = 0;
    Phase phase = Phase::kOpCode;
    last = attempt(request, answer_words, answer, phase);
    if (last == DesResult::kOk || last == DesResult::kStreamClosed) return last;
    // A toggle whose data went out without a clear verdict may have been executed: sending it
    // again could undo it. Only an 'F' says it was rejected.
    if (toggle && phase == Phase::kData && last != DesResult::kNak) return last;
  }
  return last;
}

DesReply<std::uint16_t> DesAmplifier::readWord(const DesFrame& request)
{
  DesReply<std::uint16_t> reply;
  std::vector<std::uint16_t> words;
  reply.result = transact(request, &words);
  if (reply.ok()) reply.value = words.at(0);
  return reply;
}

DesReply<DesStatus> DesAmplifier::readStatus()
{
  const DesReply<std::uint16_t> w = readWord(des_command::readSysStatus());
  return {w.result, decodeDesStatus(w.value)};
}

DesReply<DesErrors> DesAmplifier::readError()
{
  const DesReply<std::uint16_t> w = readWord(des_command::readError());
  return {w.result, decodeDesErrors(w.value)};
}

DesResult DesAmplifier::clearError()
{
  return transact(des_command::clearError(), nullptr);
}

DesResult DesAmplifier::reset()
{
  return transact(des_command::reset(), nullptr);
}

DesResult DesAmplifier::enable(bool on)
{
  return transact(des_command::enable(on), nullptr);
}

DesReply<std::uint16_t> DesAmplifier::readParam16(std::uint16_t number)
{
  return readWord(des_command::readTempParam(number, DesParamFormat::k16Bit));
}

DesReply<std::uint32_t> DesAmplifier::readParam32(std::uint16_t number)
{
  DesReply<std::uint32_t> reply;
  std::vector<std::uint16_t> words;
  reply.result = transact(des_command::readTempParam(number, DesParamFormat::k32Bit), &words);
  if (reply.ok())
    reply.value = joinDesValue32(words.at(0), words.at(1), config_.protocol.word_order);
  return reply;
}

DesResult DesAmplifier::setParam16(std::uint16_t number, std::uint16_t value)
{
  return transact(des_command::setTempParam16(number, value), nullptr);
}

DesResult DesAmplifier::setParam32(std::uint16_t number, std::uint32_t value)
{
  return transact(des_command::setTempParam32(number, value, config_.protocol.word_order), nullptr);
}

DesResult DesAmplifier::resetParams()
{
  return transact(des_command::resetTempParam(), nullptr);
}

DesResult DesAmplifier::saveParams()
{
  return transact(des_command::saveTempParam(), nullptr);
}

DesReply<DesVersion> DesAmplifier::readVersion()
{
  DesReply<DesVersion> reply;
  std::vector<std::uint16_t> words;
  reply.result = transact(des_command::readVersion(), &words);
  if (reply.ok()) reply.value = *decodeDesVersionAnswer(desAnswerFrame(words));
  return reply;
}

DesResult DesAmplifier::setVelocityRpm(std::int16_t rpm)
{
  return transact(des_command::setVelocity(rpm), nullptr);
}

DesResult DesAmplifier::setCurrentMa(std::int16_t current_ma)
{
  return transact(des_command::setCurrent(current_ma), nullptr);
}

DesResult DesAmplifier::stopMotion()
{
  return transact(des_command::stopMotion(), nullptr);
}

DesReply<DesVelocity> DesAmplifier::readVelocity(DesSampling sampling)
{
  DesReply<DesVelocity> reply;
  std::vector<std::uint16_t> words;
  reply.result = transact(des_command::readVelocityIsMust(sampling), &words);
  if (reply.ok()) reply.value = *decodeDesVelocityAnswer(desAnswerFrame(words));
  return reply;
}

DesReply<DesCurrent> DesAmplifier::readCurrent(DesSampling sampling)
{
  DesReply<DesCurrent> reply;
  std::vector<std::uint16_t> words;
  reply.result = transact(des_command::readCurrentIsMust(sampling), &words);
  if (reply.ok()) reply.value = *decodeDesCurrentAnswer(desAnswerFrame(words));
  return reply;
}

DesReply<std::int32_t> DesAmplifier::readEncoderCounts()
{
  const DesReply<std::uint32_t> raw = readParam32(config_.protocol.encoder_counter_param);
  return {raw.result, asSigned(raw.value)};
}

DesReply<std::int32_t> DesAmplifier::readRotorPosition()
{
  const DesReply<std::uint32_t> raw = readParam32(config_.protocol.rotor_position_param);
  return {raw.result, asSigned(raw.value)};
}

DesStartupReport DesAmplifier::startup(const DesStartupConfig& config)
{
  config.validate();
  DesStartupReport report;
  const struct
  {
    std::uint16_t number;
    std::uint16_t value;
    const char* name;
  } writes[] = {
      {DesParam::kSysConfig, config.sys_config_bits, "SysConfig"},
      {DesParam::kEncoderResolution, config.encoder_lines_per_turn, "encoder resolution"},
      {DesParam::kMaxSpeed, config.max_speed_rpm, "max speed"},
      {DesParam::kAcceleration, config.acceleration_rpm_per_s, "acceleration"},
      {DesParam::kPeakCurrent, config.peak_current_ma, "peak current"},
      {DesParam::kMaxContinuousCurrent, config.max_continuous_current_ma, "max continuous current"},
      {DesParam::kSpeedPGain, config.speed_p_gain_raw, "speed P gain"},
      {DesParam::kSpeedIGain, config.speed_i_gain_raw, "speed I gain"},
  };
  for (const auto& w : writes) {
    const DesResult r = setParam16(w.number, w.value);
    if (r != DesResult::kOk) {
      report.result = r;
      report.message = "writing parameter " + std::to_string(w.number) + " (" + w.name +
                       ") failed: " + toString(r);
      return report;
    }
  }

  const Clock::time_point deadline = after(config.ready_timeout_s);
  const auto note = [&report](DesResult r) {
    if (r != DesResult::kOk) report.result = r;
  };
  bool have_status = false;
  for (;;) {
    const DesReply<DesStatus> st = readStatus();
    note(st.result);
    if (st.ok()) {
      have_status = true;
      report.last_status = st.value;
      if (st.value.enabled && !st.value.braking && !st.value.error) {
        report.ready = true;
        report.result = DesResult::kOk;
        report.message = "ready: " + describeDesStatus(st.value.raw);
        if (report.errors_seen) {
          report.message += "; cleared errors: " + describeDesErrors(report.errors_seen);
        }
        return report;
      }
      if (st.value.error) {
        const DesReply<DesErrors> e = readError();
        note(e.result);
        if (e.ok()) report.errors_seen |= e.value.raw;
        note(clearError());
      }
      if (st.value.braking) {
        // StopMotion toggles: this releases the brake only because b13 was just read as set.
        const DesResult r = stopMotion();
        note(r);
        ++report.brake_releases;
      }
      if (!st.value.enabled) {
        // A stale set-point must not start the motor the moment the power stage comes on.
        note(setVelocityRpm(0));
        note(enable(true));
        ++report.enables;
      }
    }
    const double remaining = secondsUntil(deadline);
    if (remaining <= 0.0) break;
    std::this_thread::sleep_for(
        std::chrono::duration<double>(std::min(remaining, config.poll_period_s)));
  }
  report.message = "not ready after " + std::to_string(config.ready_timeout_s) + " s";
  if (have_status) {
    report.message += ": status " + describeDesStatus(report.last_status.raw);
    if (report.last_status.error) {
      report.message += "; errors " + describeDesErrors(report.errors_seen);
    }
  }
  if (report.result != DesResult::kOk) {
    report.message += std::string("; last failure: ") + toString(report.result);
  }
  return report;
}

DesResult DesAmplifier::shutdown()
{
  DesResult first = DesResult::kOk;
  const auto note = [&first](DesResult r) {
    if (first == DesResult::kOk && r != DesResult::kOk) first = r;
  };
  note(setVelocityRpm(0));
  const DesReply<DesStatus> st = readStatus();
  note(st.result);
  if (st.ok() && !st.value.braking) note(stopMotion());
  note(enable(false));
  return first;
}

}  // namespace rfid_stereo_nav::core
