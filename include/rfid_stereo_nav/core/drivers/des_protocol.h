// Maxon DES (4-Q-EC DES 50/5, DES 70/10) RS-232 protocol codec: frames, CRC, command builders,
// status and error words (docs/des_protocol.md, with its test vectors). Pure: bytes in, frames
// out, no I/O. The host client (des_amplifier.h), the device simulator (des_simulator.h)
// and the fuzz target all use this one codec.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// Acknowledge byte 'O' (0x4F): opcode understood / CRC good.
constexpr std::uint8_t kDesAck = 0x4F;
/// Negative acknowledge byte 'F' (0x46): opcode not understood / CRC or frame error.
constexpr std::uint8_t kDesNak = 0x46;
/// OpCode byte that opens every answer frame (amplifier to host).
constexpr std::uint8_t kDesAnswerOpCode = 0x00;
/// A frame carries 1..256 data words (LenM1 is one byte: words - 1).
constexpr std::size_t kDesMaxWords = 256;
/// Longest frame on the wire [bytes]: opcode, LenM1, 256 words, CRC.
constexpr std::size_t kDesMaxFrameBytes = 1 + 1 + 2 * kDesMaxWords + 2;

/// Every command of the DES RS-232 command table this codebase uses.
enum class DesOpCode : std::uint8_t
{
  kReadSysStatus = 0x01,       ///< answer: 1 word, status bits (DesStatus)
  kReadError = 0x02,           ///< answer: 1 word, error bits (DesErrors)
  kClearError = 0x03,          ///< no answer
  kReset = 0x04,               ///< restarts the firmware; no answer
  kEnable = 0x05,              ///< 1 enable / 0 disable; needs SysConfig bit 12; no answer
  kReadTempParam = 0x14,       ///< ParNb, format; answer: the value (1 or 2 words)
  kSetTempParam = 0x15,        ///< ParNb, format, value (1 or 2 words); no answer
  kResetTempParam = 0x16,      ///< EEPROM to RAM; no answer
  kSaveTempParam = 0x17,       ///< RAM to EEPROM; no answer
  kReadVersion = 0x1A,         ///< answer: 4 words (DesVersion)
  kSetVelocity = 0x21,         ///< int16 [rpm], positive = counter-clockwise; speed mode only
  kSetCurrent = 0x22,          ///< int16 [mA]; current mode only
  kStopMotion = 0x23,          ///< a TOGGLE: brakes, or releases when already braking
  kReadVelocityIsMust = 0x28,  ///< DesSampling; answer: actual and set-point speed [rpm]
  kReadCurrentIsMust = 0x29,   ///< DesSampling; answer: actual and set-point current [mA]
};

/// Name of the command as in the DES command table ("ReadSysStatus"), "unknown" otherwise.
const char* toString(DesOpCode op);
/// True when @p byte is one of the DesOpCode values.
bool isKnownDesOpCode(std::uint8_t byte);
/// True for the commands answered with a frame (ReadSysStatus, ReadError, ReadTempParam,
/// ReadVersion, ReadVelocityIsMust, ReadCurrentIsMust).
bool desHasAnswer(DesOpCode op);

/// Order of the two 16-bit words of a 32-bit parameter value on the wire. UNCERTAIN in the
/// sources, so it is configurable; kLowFirst is the default.
enum class DesWordOrder
{
  kLowFirst,   ///< bits 0-15 in the first word, bits 16-31 in the second
  kHighFirst,  ///< bits 16-31 in the first word, bits 0-15 in the second
};

/// Format word of ReadTempParam / SetTempParam.
enum class DesParamFormat : std::uint16_t
{
  k16Bit = 0,
  k32Bit = 1,
};

/// Parameter word of ReadVelocityIsMust / ReadCurrentIsMust.
enum class DesSampling : std::uint16_t
{
  kMean = 0,
  kRealTime = 1,
};

/// DES system parameter numbers (for ReadTempParam / SetTempParam) used by this codebase.
struct DesParam
{
  static constexpr std::uint16_t kBaudRate = 0;      ///< 0=9600 ... 3=38400, 4=57600, 5=115200
  static constexpr std::uint16_t kSysConfig = 1;     ///< bit field; bit 12 = enable by SW
  static constexpr std::uint16_t kSpeedPGain = 5;    ///< speed regulator P [device units]
  static constexpr std::uint16_t kSpeedIGain = 6;    ///< speed regulator I [device units]
  static constexpr std::uint16_t kPeakCurrent = 14;  ///< [mA]
  static constexpr std::uint16_t kMaxContinuousCurrent = 15;  ///< [mA]
  static constexpr std::uint16_t kMaxSpeed = 17;              ///< [rpm]
  static constexpr std::uint16_t kAcceleration = 18;          ///< [rpm/s]
  static constexpr std::uint16_t kEncoderResolution = 20;     ///< [encoder lines/turn], see docs
  static constexpr std::uint16_t kPolePairs = 21;
  static constexpr std::uint16_t kErrorProcedure = 43;
  /// SysConfig bit 12: the power stage is enabled by the Enable command.
  static constexpr std::uint16_t kSysConfigEnableBySoftware = 1u << 12;
};

/// The protocol choices the sources disagree on or do not decode (docs/des_protocol.md).
struct DesProtocolOptions
{
  /// Word order of 32-bit parameter values (UNCERTAIN).
  DesWordOrder word_order = DesWordOrder::kLowFirst;
  /// Parameter holding the absolute rotor position [quadrature counts, 32 bit]; UNCERTAIN: one
  /// source says 135.
  std::uint16_t rotor_position_param = 136;
  /// Parameter holding the encoder counter [quadrature counts, 32 bit]; UNCERTAIN: one source
  /// says 142.
  std::uint16_t encoder_counter_param = 143;
  /// Wait for each acknowledge byte and for each byte of an answer frame [s].
  double ack_timeout_s = 0.05;
  /// Counter increments per encoder line: parameter 20 holds lines per turn and the counter
  /// counts quadrature edges, so 4 (the default); 1 if parameter 20 already holds counts.
  int encoder_counts_per_line = 4;

  /// Throws ConfigError (yaml_params.h) on a non-positive, non-finite or over 10 s timeout, on
  /// position parameter numbers that are equal or collide with a DesParam configuration
  /// parameter, and on a counts-per-line factor other than 1, 2 or 4.
  void validate() const;
};

/// Encoder counts per motor turn [counts/turn] for @p encoder_resolution (parameter 20).
double desCountsPerTurn(const DesProtocolOptions& options, std::uint16_t encoder_resolution);

/// One frame in either direction: the opcode (0x00 for answers) and its data words.
struct DesFrame
{
  std::uint8_t opcode = 0;  ///< DesOpCode for requests, kDesAnswerOpCode for answers
  /// 1..kDesMaxWords data words, as numbers (the wire order of their bytes is the codec's job).
  std::vector<std::uint16_t> words;

  /// Same opcode and words.
  bool operator==(const DesFrame& other) const
  {
    return opcode == other.opcode && words == other.words;
  }
};

/// CRC-16/XMODEM of @p frame as the DES computes it: over opcode, LenM1, then each word high
/// byte first. Throws std::invalid_argument when the frame has 0 or more than 256 words.
std::uint16_t desFrameCrc(const DesFrame& frame);

/// Whole wire bytes of @p frame: opcode, LenM1, words (low byte first), CRC (low byte first).
/// Throws std::invalid_argument when the frame has 0 or more than 256 words.
std::vector<std::uint8_t> encodeDesFrame(const DesFrame& frame);
/// The bytes sent after the opcode handshake: LenM1, words, CRC (encodeDesFrame without the
/// opcode byte). Throws like encodeDesFrame.
std::vector<std::uint8_t> encodeDesFrameBody(const DesFrame& frame);

/// An answer frame (opcode 0x00) carrying @p words.
DesFrame desAnswerFrame(std::vector<std::uint16_t> words);

/// The two words of a 32-bit value in wire order: [first, second].
std::array<std::uint16_t, 2> splitDesValue32(std::uint32_t value, DesWordOrder order);
/// The 32-bit value of two words received in wire order.
std::uint32_t joinDesValue32(std::uint16_t first, std::uint16_t second, DesWordOrder order);

/// Frame builders for every command; parameterless commands carry the dummy word 0.
namespace des_command
{
/// 0x01, dummy word; answered with the status word.
DesFrame readSysStatus();
/// 0x02, dummy word; answered with the error word.
DesFrame readError();
/// 0x03, dummy word.
DesFrame clearError();
/// 0x04, dummy word: restarts the firmware.
DesFrame reset();
/// @param on true = enable the power stage, false = disable.
DesFrame enable(bool on);
/// @param number parameter number; @param format 16- or 32-bit read.
DesFrame readTempParam(std::uint16_t number, DesParamFormat format);
/// Writes a 16-bit parameter (format 0).
DesFrame setTempParam16(std::uint16_t number, std::uint16_t value);
/// Writes a 32-bit parameter (format 1): the value as two words in @p order.
DesFrame setTempParam32(std::uint16_t number, std::uint32_t value, DesWordOrder order);
/// 0x16, dummy word: parameters in RAM from EEPROM.
DesFrame resetTempParam();
/// 0x17, dummy word: parameters from RAM to EEPROM.
DesFrame saveTempParam();
/// 0x1A, dummy word; answered with 4 words (DesVersion).
DesFrame readVersion();
/// @param rpm motor speed set-point [rpm], positive = counter-clockwise.
DesFrame setVelocity(std::int16_t rpm);
/// @param current_ma motor current set-point [mA].
DesFrame setCurrent(std::int16_t current_ma);
/// 0x23, dummy word: a toggle (brake / release).
DesFrame stopMotion();
/// 0x28; answered with actual and set-point speed [rpm].
DesFrame readVelocityIsMust(DesSampling sampling);
/// 0x29; answered with actual and set-point current [mA].
DesFrame readCurrentIsMust(DesSampling sampling);
}  // namespace des_command

/// True when @p request carries what its command needs (e.g. SetTempParam: ParNb, format 0 or 1
/// and 1 or 2 value words; Enable: 0 or 1). Unknown opcodes are not well formed.
bool desRequestWellFormed(const DesFrame& request);
/// Number of words of the answer to @p request; 0 for write-only commands and for requests that
/// are not well formed.
std::size_t desAnswerWords(const DesFrame& request);

/// Bits of the ReadSysStatus word.
struct DesStatusBit
{
  static constexpr std::uint16_t kIndexFound = 1u << 0;
  static constexpr std::uint16_t kHallFound = 1u << 1;
  static constexpr std::uint16_t kRotorPositionFound = 1u << 2;
  static constexpr std::uint16_t kEepromWrite = 1u << 3;
  static constexpr std::uint16_t kCurrentLimited = 1u << 7;
  static constexpr std::uint16_t kLargeCurrent = 1u << 8;
  static constexpr std::uint16_t kError = 1u << 9;
  static constexpr std::uint16_t kEnabled = 1u << 10;
  static constexpr std::uint16_t kCurrentOffsetsDetected = 1u << 12;
  static constexpr std::uint16_t kBraking = 1u << 13;
  static constexpr int kPowerStageShift = 14;  ///< bits 14-15
  static constexpr std::uint16_t kPowerStageMask = 0xC000;
};

/// The ReadSysStatus word, bit by bit.
struct DesStatus
{
  std::uint16_t raw = 0;                  ///< the whole word as received
  bool index_found = false;               ///< b0
  bool hall_found = false;                ///< b1
  bool rotor_position_found = false;      ///< b2
  bool eeprom_write = false;              ///< b3, EEPROM write in progress
  bool current_limited = false;           ///< b7, current limited to the continuous current
  bool large_current = false;             ///< b8, in the large-current region
  bool error = false;                     ///< b9, read the error word (ReadError)
  bool enabled = false;                   ///< b10, enabled by software
  bool current_offsets_detected = false;  ///< b12
  bool braking = false;                   ///< b13, StopMotion active
  std::uint8_t power_stage = 0;           ///< b14-15 as a number 0..3 (meaning not documented)
};

/// The named bits of a ReadSysStatus word.
DesStatus decodeDesStatus(std::uint16_t word);
/// The word of @p status (its named bits and power stage; raw is ignored).
std::uint16_t encodeDesStatus(const DesStatus& status);
/// The set bits by name, e.g. "enabled, braking"; "none" for 0.
std::string describeDesStatus(std::uint16_t word);

/// Bits of the ReadError word. The bit of "parameter out of range" is UNCERTAIN and not named.
struct DesErrorBit
{
  static constexpr std::uint16_t kHallOffsetDetection = 1u << 0;
  static constexpr std::uint16_t kIndexProcessing = 1u << 1;
  static constexpr std::uint16_t kWrongEncoderResolution = 1u << 2;
  static constexpr std::uint16_t kHallSensor3NotFound = 1u << 3;
  static constexpr std::uint16_t kOverCurrent = 1u << 4;
  static constexpr std::uint16_t kOverVoltage = 1u << 5;
  static constexpr std::uint16_t kOverSpeed = 1u << 6;
  static constexpr std::uint16_t kSupplyVoltageLow = 1u << 7;
  static constexpr std::uint16_t kAngleDetection = 1u << 8;
  static constexpr std::uint16_t kKnownMask = 0x01FF;
};

/// The ReadError word, bit by bit.
struct DesErrors
{
  std::uint16_t raw = 0;                  ///< the whole word as received
  bool hall_offset_detection = false;     ///< b0
  bool index_processing = false;          ///< b1
  bool wrong_encoder_resolution = false;  ///< b2
  bool hall_sensor3_not_found = false;    ///< b3
  bool over_current = false;              ///< b4
  bool over_voltage = false;              ///< b5
  bool over_speed = false;                ///< b6
  bool supply_voltage_low = false;        ///< b7
  bool angle_detection = false;           ///< b8
  std::uint16_t unknown_bits = 0;         ///< b9-15: not documented (e.g. parameter out of range)

  /// True when any bit, documented or not, is set.
  bool any() const { return raw != 0; }
};

/// The named bits of a ReadError word.
DesErrors decodeDesErrors(std::uint16_t word);
/// Human-readable list, e.g. "over-current, supply voltage too low"; "no error" for 0; bits
/// without a documented meaning as "unknown error bit 9".
std::string describeDesErrors(std::uint16_t word);

/// Firmware identification (ReadVersion).
struct DesVersion
{
  std::uint16_t software = 0;             ///< software version, as the amplifier reports it
  std::uint16_t hardware = 0;             ///< hardware version
  std::uint16_t application_number = 0;   ///< application number
  std::uint16_t application_version = 0;  ///< application version
};

/// ReadVelocityIsMust answer.
struct DesVelocity
{
  std::int16_t actual_rpm = 0;    ///< measured motor speed [rpm]
  std::int16_t setpoint_rpm = 0;  ///< commanded motor speed [rpm]
};

/// ReadCurrentIsMust answer.
struct DesCurrent
{
  std::int16_t actual_ma = 0;    ///< measured motor current [mA]
  std::int16_t setpoint_ma = 0;  ///< commanded motor current [mA]
};

/// Answer decoders: nullopt when @p answer is not an answer frame with enough words.
std::optional<std::uint16_t> decodeDesWordAnswer(const DesFrame& answer);
std::optional<std::uint32_t> decodeDesValue32Answer(const DesFrame& answer, DesWordOrder order);
std::optional<DesVersion> decodeDesVersionAnswer(const DesFrame& answer);
std::optional<DesVelocity> decodeDesVelocityAnswer(const DesFrame& answer);
std::optional<DesCurrent> decodeDesCurrentAnswer(const DesFrame& answer);

/**
 * Incremental frame parser, one byte at a time; any byte sequence is safe.
 *
 * Frame layout: opcode, LenM1, LenM1+1 words (low byte first), CRC (low byte first). After the
 * opcode the parser reports kOpCode: that is where the receiver has to acknowledge before the
 * sender continues. kAnswer mode (host side) accepts only opcode 0x00 and reports any other
 * byte in its place as kUnexpectedByte; kRequest mode (device side) accepts every opcode and
 * leaves rejecting unknown ones (and calling reset()) to the caller.
 */
class DesFrameParser
{
 public:
  enum class Mode
  {
    kAnswer,   ///< device to host: frames start with 0x00
    kRequest,  ///< host to device: any opcode
  };
  enum class Event
  {
    kNone,            ///< byte consumed, frame incomplete
    kOpCode,          ///< the opcode was read (frame().opcode): acknowledge it
    kFrame,           ///< a frame with a good CRC is complete: frame()
    kCrcError,        ///< a complete frame whose CRC does not match (frame() has its words)
    kUnexpectedByte,  ///< kAnswer mode: a byte other than 0x00 where an opcode belongs; skipped
  };

  explicit DesFrameParser(Mode mode = Mode::kAnswer);

  /// Consumes one byte. After kFrame and kCrcError the parser waits for the next opcode.
  Event feed(std::uint8_t byte);
  /// Drops a partial frame; the next byte is an opcode.
  void reset();
  /// True when the next byte is taken as an opcode.
  bool idle() const { return state_ == State::kOpCode; }
  /// The frame being received or the last one completed.
  const DesFrame& frame() const { return frame_; }
  /// CRC carried by the last complete frame, and the one computed over its contents.
  std::uint16_t receivedCrc() const { return received_crc_; }
  std::uint16_t computedCrc() const { return computed_crc_; }
  /// The direction given at construction.
  Mode mode() const { return mode_; }

 private:
  enum class State
  {
    kOpCode,
    kLength,
    kWords,
    kCrc,
  };

  Mode mode_;
  State state_ = State::kOpCode;
  DesFrame frame_;
  std::size_t words_expected_ = 0;
  bool have_low_byte_ = false;
  std::uint8_t low_byte_ = 0;
  std::uint16_t received_crc_ = 0;
  std::uint16_t computed_crc_ = 0;
};

/// Name of @p event for logs ("CRC error").
const char* toString(DesFrameParser::Event event);

/// Outcome of decoding one complete frame from a buffer.
enum class DesDecodeStatus
{
  kOk,
  kTruncated,      ///< the buffer ends inside the frame (or is empty)
  kCrcError,       ///< complete frame, CRC mismatch
  kTrailingBytes,  ///< a good frame followed by extra bytes
};

/// Name of @p status for logs ("truncated").
const char* toString(DesDecodeStatus status);

/// Decodes exactly one whole frame (any opcode, no handshake pauses) from @p data; @p frame is
/// written only on kOk.
DesDecodeStatus decodeDesFrame(const std::uint8_t* data, std::size_t size, DesFrame& frame);

}  // namespace rfid_stereo_nav::core
