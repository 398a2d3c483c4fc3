#include "rfid_stereo_nav/core/drivers/des_protocol.h"

#include <cmath>
#include <stdexcept>

#include "rfid_stereo_nav/core/common/crc16.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"

namespace rfid_stereo_nav::core
{
namespace
{

void checkWordCount(const DesFrame& frame)
{
  if (frame.words.empty() || frame.words.size() > kDesMaxWords) {
    throw std::invalid_argument("DES frame needs 1.." + std::to_string(kDesMaxWords) +
                                " data words, got " + std::to_string(frame.words.size()));
  }
}

DesFrame command(DesOpCode op, std::vector<std::uint16_t> words)
{
  return DesFrame{static_cast<std::uint8_t>(op), std::move(words)};
}

DesFrame dummyCommand(DesOpCode op)
{
  return command(op, {0});
}

bool isConfigParam(std::uint16_t number)
{
  switch (number) {
    case DesParam::kBaudRate:
    case DesParam::kSysConfig:
    case DesParam::kSpeedPGain:
    case DesParam::kSpeedIGain:
    case DesParam::kPeakCurrent:
    case DesParam::kMaxContinuousCurrent:
    case DesParam::kMaxSpeed:
    case DesParam::kAcceleration:
    case DesParam::kEncoderResolution:
    case DesParam::kPolePairs:
    case DesParam::kErrorProcedure:
      return true;
    default:
      return false;
  }
}

void appendNames(std::string& out, std::uint16_t word, const char* const names[16],
                 const char* unknown_prefix)
{
  for (int bit = 0; bit < 16; ++bit) {
    if (!(word & (1u << bit))) continue;
    if (!out.empty()) out += ", ";
    if (names[bit]) {
      out += names[bit];
    } else {
      out += unknown_prefix;
      out += std::to_string(bit);
    }
  }
}

}  // namespace

const char* toString(DesOpCode op)
{
  switch (op) {
    case DesOpCode::kReadSysStatus:
      return "ReadSysStatus";
    case DesOpCode::kReadError:
      return "ReadError";
    case DesOpCode::kClearError:
      return "ClearError";
    case DesOpCode::kReset:
      return "Reset";
    case DesOpCode::kEnable:
      return "Enable";
    case DesOpCode::kReadTempParam:
      return "ReadTempParam";
    case DesOpCode::kSetTempParam:
      return "SetTempParam";
    case DesOpCode::kResetTempParam:
      return "ResetTempParam";
    case DesOpCode::kSaveTempParam:
      return "SaveTempParam";
    case DesOpCode::kReadVersion:
      return "ReadVersion";
    case DesOpCode::kSetVelocity:
      return "SetVelocity";
    case DesOpCode::kSetCurrent:
      return "SetCurrent";
    case DesOpCode::kStopMotion:
      return "StopMotion";
    case DesOpCode::kReadVelocityIsMust:
      return "ReadVelocityIsMust";
    case DesOpCode::kReadCurrentIsMust:
      return "ReadCurrentIsMust";
  }
  return "unknown";
}

bool isKnownDesOpCode(std::uint8_t byte)
{
  switch (static_cast<DesOpCode>(byte)) {
    case DesOpCode::kReadSysStatus:
    case DesOpCode::kReadError:
    case DesOpCode::kClearError:
    case DesOpCode::kReset:
    case DesOpCode::kEnable:
    case DesOpCode::kReadTempParam:
    case DesOpCode::kSetTempParam:
    case DesOpCode::kResetTempParam:
    case DesOpCode::kSaveTempParam:
    case DesOpCode::kReadVersion:
    case DesOpCode::kSetVelocity:
    case DesOpCode::kSetCurrent:
    case DesOpCode::kStopMotion:
    case DesOpCode::kReadVelocityIsMust:
    case DesOpCode::kReadCurrentIsMust:
      return true;
  }
  return false;
}

bool desHasAnswer(DesOpCode op)
{
  switch (op) {
    case DesOpCode::kReadSysStatus:
    case DesOpCode::kReadError:
    case DesOpCode::kReadTempParam:
    case DesOpCode::kReadVersion:
    case DesOpCode::kReadVelocityIsMust:
    case DesOpCode::kReadCurrentIsMust:
      return true;
    default:
      return false;
  }
}

void DesProtocolOptions::validate() const
{
  if (!std::isfinite(ack_timeout_s) || ack_timeout_s <= 0.0 || ack_timeout_s > 10.0) {
    throw ConfigError("DES protocol: ack_timeout_s must be in (0, 10] s, got " +
                      std::to_string(ack_timeout_s));
  }
  if (rotor_position_param == encoder_counter_param) {
    throw ConfigError("DES protocol: rotor_position_param and encoder_counter_param are both " +
                      std::to_string(rotor_position_param));
  }
  for (std::uint16_t p : {rotor_position_param, encoder_counter_param}) {
    if (isConfigParam(p)) {
      throw ConfigError("DES protocol: position parameter " + std::to_string(p) +
                        " is a configuration parameter (SysConfig, gains, currents, ...)");
    }
  }
  if (encoder_counts_per_line != 1 && encoder_counts_per_line != 2 &&
      encoder_counts_per_line != 4) {
    throw ConfigError("DES protocol: encoder_counts_per_line must be 1, 2 or 4, got " +
                      std::to_string(encoder_counts_per_line));
  }
}

double desCountsPerTurn(const DesProtocolOptions& options, std::uint16_t encoder_resolution)
{
  return static_cast<double>(encoder_resolution) * options.encoder_counts_per_line;
}

std::uint16_t desFrameCrc(const DesFrame& frame)
{
  checkWordCount(frame);
  // The DES feeds each word high byte first into the CRC although the wire carries it low
  // byte first.
  const std::uint8_t head[2] = {frame.opcode, static_cast<std::uint8_t>(frame.words.size() - 1)};
  std::uint16_t crc = crc16Xmodem(head, sizeof(head));
  for (std::uint16_t w : frame.words) {
    const std::uint8_t be[2] = {static_cast<std::uint8_t>(w >> 8), static_cast<std::uint8_t>(w)};
    crc = crc16Xmodem(be, sizeof(be), crc);
  }
  return crc;
}

std::vector<std::uint8_t> encodeDesFrameBody(const DesFrame& frame)
{
  const std::uint16_t crc = desFrameCrc(frame);
  std::vector<std::uint8_t> out;
  out.reserve(1 + 2 * frame.words.size() + 2);
  out.push_back(static_cast<std::uint8_t>(frame.words.size() - 1));
  for (std::uint16_t w : frame.words) {
    out.push_back(static_cast<std::uint8_t>(w));
    out.push_back(static_cast<std::uint8_t>(w >> 8));
  }
  out.push_back(static_cast<std::uint8_t>(crc));
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
  return out;
}

std::vector<std::uint8_t> encodeDesFrame(const DesFrame& frame)
{
  std::vector<std::uint8_t> out{frame.opcode};
  const std::vector<std::uint8_t> body = encodeDesFrameBody(frame);
  out.insert(out.end(), body.begin(), body.end());
  return out;
}

DesFrame desAnswerFrame(std::vector<std::uint16_t> words)
{
  return DesFrame{kDesAnswerOpCode, std::move(words)};
}

std::array<std::uint16_t, 2> splitDesValue32(std::uint32_t value, DesWordOrder order)
{
  const auto low = static_cast<std::uint16_t>(value & 0xFFFFu);
  const auto high = static_cast<std::uint16_t>(value >> 16);
  if (order == DesWordOrder::kLowFirst) return {low, high};
  return {high, low};
}

std::uint32_t joinDesValue32(std::uint16_t first, std::uint16_t second, DesWordOrder order)
{
  if (order == DesWordOrder::kLowFirst) {
    return static_cast<std::uint32_t>(first) | (static_cast<std::uint32_t>(second) << 16);
  }
  return static_cast<std::uint32_t>(second) | (static_cast<std::uint32_t>(first) << 16);
}

namespace des_command
{
DesFrame readSysStatus()
{
  return dummyCommand(DesOpCode::kReadSysStatus);
}
DesFrame readError()
{
  return dummyCommand(DesOpCode::kReadError);
}
DesFrame clearError()
{
  return dummyCommand(DesOpCode::kClearError);
}
DesFrame reset()
{
  return dummyCommand(DesOpCode::kReset);
}
DesFrame enable(bool on)
{
  return command(DesOpCode::kEnable, {static_cast<std::uint16_t>(on ? 1 : 0)});
}
DesFrame readTempParam(std::uint16_t number, DesParamFormat format)
{
  return command(DesOpCode::kReadTempParam, {number, static_cast<std::uint16_t>(format)});
}
DesFrame setTempParam16(std::uint16_t number, std::uint16_t value)
{
  return command(DesOpCode::kSetTempParam,
                 {number, static_cast<std::uint16_t>(DesParamFormat::k16Bit), value});
}
DesFrame setTempParam32(std::uint16_t number, std::uint32_t value, DesWordOrder order)
{
  const auto w = splitDesValue32(value, order);
  return command(DesOpCode::kSetTempParam,
                 {number, static_cast<std::uint16_t>(DesParamFormat::k32Bit), w[0], w[1]});
}
DesFrame resetTempParam()
{
  return dummyCommand(DesOpCode::kResetTempParam);
}
DesFrame saveTempParam()
{
  return dummyCommand(DesOpCode::kSaveTempParam);
}
DesFrame readVersion()
{
  return dummyCommand(DesOpCode::kReadVersion);
}
DesFrame setVelocity(std::int16_t rpm)
{
  return command(DesOpCode::kSetVelocity, {static_cast<std::uint16_t>(rpm)});
}
DesFrame setCurrent(std::int16_t current_ma)
{
  return command(DesOpCode::kSetCurrent, {static_cast<std::uint16_t>(current_ma)});
}
DesFrame stopMotion()
{
  return dummyCommand(DesOpCode::kStopMotion);
}
DesFrame readVelocityIsMust(DesSampling sampling)
{
  return command(DesOpCode::kReadVelocityIsMust, {static_cast<std::uint16_t>(sampling)});
}
DesFrame readCurrentIsMust(DesSampling sampling)
{
  return command(DesOpCode::kReadCurrentIsMust, {static_cast<std::uint16_t>(sampling)});
}
}  // namespace des_command

bool desRequestWellFormed(const DesFrame& request)
{
  const std::size_t n = request.words.size();
  if (n == 0 || n > kDesMaxWords || !isKnownDesOpCode(request.opcode)) return false;
  switch (static_cast<DesOpCode>(request.opcode)) {
    case DesOpCode::kEnable:
      return request.words[0] <= 1;
    case DesOpCode::kReadTempParam:
      return n >= 2 && request.words[1] <= 1;
    case DesOpCode::kSetTempParam:
      return n >= 3 && request.words[1] <= 1 && n >= 3u + request.words[1];
    case DesOpCode::kReadVelocityIsMust:
    case DesOpCode::kReadCurrentIsMust:
      return request.words[0] <= 1;
    default:
      return true;
  }
}

std::size_t desAnswerWords(const DesFrame& request)
{
  if (!desRequestWellFormed(request)) return 0;
  switch (static_cast<DesOpCode>(request.opcode)) {
    case DesOpCode::kReadSysStatus:
    case DesOpCode::kReadError:
      return 1;
    case DesOpCode::kReadTempParam:
      return request.words[1] == static_cast<std::uint16_t>(DesParamFormat::k32Bit) ? 2 : 1;
    case DesOpCode::kReadVersion:
      return 4;
    case DesOpCode::kReadVelocityIsMust:
    case DesOpCode::kReadCurrentIsMust:
      return 2;
    default:
      return 0;
  }
}

DesStatus decodeDesStatus(std::uint16_t word)
{
  DesStatus s;
  s.raw = word;
  s.index_found = word & DesStatusBit::kIndexFound;
  s.hall_found = word & DesStatusBit::kHallFound;
  s.rotor_position_found = word & DesStatusBit::kRotorPositionFound;
  s.eeprom_write = word & DesStatusBit::kEepromWrite;
  s.current_limited = word & DesStatusBit::kCurrentLimited;
  s.large_current = word & DesStatusBit::kLargeCurrent;
  s.error = word & DesStatusBit::kError;
  s.enabled = word & DesStatusBit::kEnabled;
  s.current_offsets_detected = word & DesStatusBit::kCurrentOffsetsDetected;
  s.braking = word & DesStatusBit::kBraking;
  s.power_stage = static_cast<std::uint8_t>((word & DesStatusBit::kPowerStageMask) >>
                                            DesStatusBit::kPowerStageShift);
  return s;
}

std::uint16_t encodeDesStatus(const DesStatus& s)
{
  std::uint16_t w = 0;
  if (s.index_found) w |= DesStatusBit::kIndexFound;
  if (s.hall_found) w |= DesStatusBit::kHallFound;
  if (s.rotor_position_found) w |= DesStatusBit::kRotorPositionFound;
  if (s.eeprom_write) w |= DesStatusBit::kEepromWrite;
  if (s.current_limited) w |= DesStatusBit::kCurrentLimited;
  if (s.large_current) w |= DesStatusBit::kLargeCurrent;
  if (s.error) w |= DesStatusBit::kError;
  if (s.enabled) w |= DesStatusBit::kEnabled;
  if (s.current_offsets_detected) w |= DesStatusBit::kCurrentOffsetsDetected;
  if (s.braking) w |= DesStatusBit::kBraking;
  w = static_cast<std::uint16_t>(w | ((s.power_stage & 0x3u) << DesStatusBit::kPowerStageShift));
  return w;
}

std::string describeDesStatus(std::uint16_t word)
{
  static const char* const kNames[16] = {"index found",
                                         "hall found",
                                         "rotor position found",
                                         "EEPROM write in progress",
                                         nullptr,
                                         nullptr,
                                         nullptr,
                                         "current limited to continuous",
                                         "large-current region",
                                         "error",
                                         "enabled by software",
                                         nullptr,
                                         "current offsets detected",
                                         "braking",
                                         nullptr,
                                         nullptr};
  // The power stage is a two-bit number, not two flags.
  std::string out;
  appendNames(out, static_cast<std::uint16_t>(word & ~DesStatusBit::kPowerStageMask), kNames,
              "status bit ");
  const int stage = (word & DesStatusBit::kPowerStageMask) >> DesStatusBit::kPowerStageShift;
  if (stage != 0) {
    if (!out.empty()) out += ", ";
    out += "power stage " + std::to_string(stage);
  }
  return out.empty() ? "none" : out;
}

DesErrors decodeDesErrors(std::uint16_t word)
{
  DesErrors e;
  e.raw = word;
  e.hall_offset_detection = word & DesErrorBit::kHallOffsetDetection;
  e.index_processing = word & DesErrorBit::kIndexProcessing;
  e.wrong_encoder_resolution = word & DesErrorBit::kWrongEncoderResolution;
  e.hall_sensor3_not_found = word & DesErrorBit::kHallSensor3NotFound;
  e.over_current = word & DesErrorBit::kOverCurrent;
  e.over_voltage = word & DesErrorBit::kOverVoltage;
  e.over_speed = word & DesErrorBit::kOverSpeed;
  e.supply_voltage_low = word & DesErrorBit::kSupplyVoltageLow;
  e.angle_detection = word & DesErrorBit::kAngleDetection;
  e.unknown_bits = static_cast<std::uint16_t>(word & ~DesErrorBit::kKnownMask);
  return e;
}

std::string describeDesErrors(std::uint16_t word)
{
  static const char* const kNames[16] = {"hall/offset detection",
                                         "index processing",
                                         "wrong encoder resolution",
                                         "hall sensor 3 not found",
                                         "over-current",
                                         "over-voltage",
                                         "over-speed",
                                         "supply voltage too low",
                                         "angle detection",
                                         nullptr,
                                         nullptr,
                                         nullptr,
                                         nullptr,
                                         nullptr,
                                         nullptr,
                                         nullptr};
  std::string out;
  appendNames(out, word, kNames, "unknown error bit ");
  return out.empty() ? "no error" : out;
}

std::optional<std::uint16_t> decodeDesWordAnswer(const DesFrame& answer)
{
  if (answer.opcode != kDesAnswerOpCode || answer.words.empty()) return std::nullopt;
  return answer.words[0];
}

std::optional<std::uint32_t> decodeDesValue32Answer(const DesFrame& answer, DesWordOrder order)
{
  if (answer.opcode != kDesAnswerOpCode || answer.words.size() < 2) return std::nullopt;
  return joinDesValue32(answer.words[0], answer.words[1], order);
}

std::optional<DesVersion> decodeDesVersionAnswer(const DesFrame& answer)
{
  if (answer.opcode != kDesAnswerOpCode || answer.words.size() < 4) return std::nullopt;
  return DesVersion{answer.words[0], answer.words[1], answer.words[2], answer.words[3]};
}

std::optional<DesVelocity> decodeDesVelocityAnswer(const DesFrame& answer)
{
  if (answer.opcode != kDesAnswerOpCode || answer.words.size() < 2) return std::nullopt;
  return DesVelocity{static_cast<std::int16_t>(answer.words[0]),
                     static_cast<std::int16_t>(answer.words[1])};
}

std::optional<DesCurrent> decodeDesCurrentAnswer(const DesFrame& answer)
{
  if (answer.opcode != kDesAnswerOpCode || answer.words.size() < 2) return std::nullopt;
  return DesCurrent{static_cast<std::int16_t>(answer.words[0]),
                    static_cast<std::int16_t>(answer.words[1])};
}

DesFrameParser::DesFrameParser(Mode mode) : mode_(mode) {}

void DesFrameParser::reset()
{
  state_ = State::kOpCode;
  have_low_byte_ = false;
}

DesFrameParser::Event DesFrameParser::feed(std::uint8_t byte)
{
  switch (state_) {
    case State::kOpCode:
      if (mode_ == Mode::kAnswer && byte != kDesAnswerOpCode) return Event::kUnexpectedByte;
      frame_.opcode = byte;
      frame_.words.clear();
      have_low_byte_ = false;
      state_ = State::kLength;
      return Event::kOpCode;
    case State::kLength:
      words_expected_ = static_cast<std::size_t>(byte) + 1;
      frame_.words.reserve(words_expected_);
      state_ = State::kWords;
      return Event::kNone;
    case State::kWords:
      if (!have_low_byte_) {
        low_byte_ = byte;
        have_low_byte_ = true;
        return Event::kNone;
      }
      have_low_byte_ = false;
      frame_.words.push_back(static_cast<std::uint16_t>(low_byte_ | (byte << 8)));
      if (frame_.words.size() == words_expected_) state_ = State::kCrc;
      return Event::kNone;
    case State::kCrc:
      if (!have_low_byte_) {
        low_byte_ = byte;
        have_low_byte_ = true;
        return Event::kNone;
      }
      have_low_byte_ = false;
      received_crc_ = static_cast<std::uint16_t>(low_byte_ | (byte << 8));
      computed_crc_ = desFrameCrc(frame_);
      state_ = State::kOpCode;
      return received_crc_ == computed_crc_ ? Event::kFrame : Event::kCrcError;
  }
  return Event::kNone;
}

const char* toString(DesFrameParser::Event event)
{
  switch (event) {
    case DesFrameParser::Event::kNone:
      return "none";
    case DesFrameParser::Event::kOpCode:
      return "opcode";
    case DesFrameParser::Event::kFrame:
      return "frame";
    case DesFrameParser::Event::kCrcError:
      return "CRC error";
    case DesFrameParser::Event::kUnexpectedByte:
      return "unexpected byte";
  }
  return "unknown";
}

const char* toString(DesDecodeStatus status)
{
  switch (status) {
    case DesDecodeStatus::kOk:
      return "ok";
    case DesDecodeStatus::kTruncated:
      return "truncated";
    case DesDecodeStatus::kCrcError:
      return "CRC error";
    case DesDecodeStatus::kTrailingBytes:
      return "trailing bytes";
  }
  return "unknown";
}

DesDecodeStatus decodeDesFrame(const std::uint8_t* data, std::size_t size, DesFrame& frame)
{
  DesFrameParser parser(DesFrameParser::Mode::kRequest);
  for (std::size_t i = 0; i < size; ++i) {
    const DesFrameParser::Event e = parser.feed(data[i]);
    if (e == DesFrameParser::Event::kCrcError) return DesDecodeStatus::kCrcError;
    if (e == DesFrameParser::Event::kFrame) {
      if (i + 1 != size) return DesDecodeStatus::kTrailingBytes;
      frame = parser.frame();
      return DesDecodeStatus::kOk;
    }
  }
  return DesDecodeStatus::kTruncated;
}

}  // namespace rfid_stereo_nav::core
