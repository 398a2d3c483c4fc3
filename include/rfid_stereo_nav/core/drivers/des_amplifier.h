// Host-side client of one Maxon DES amplifier over a ByteStream: the two-step handshake with
// acknowledge timeouts and bounded retries, every command, and the start-up and shutdown
// sequences (docs/des_protocol.md).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rfid_stereo_nav/core/drivers/des_protocol.h"
#include "rfid_stereo_nav/core/drivers/serial_port.h"

namespace rfid_stereo_nav::core
{

/// Outcome of one command.
enum class DesResult
{
  kOk,
  kTimeout,        ///< an acknowledge or answer byte did not come within ack_timeout_s
  kNak,            ///< the amplifier answered 'F' (opcode not understood, or bad CRC/frame)
  kCrcError,       ///< the answer frame's CRC stayed wrong after the allowed repeats
  kProtocolError,  ///< a byte that has no place there (e.g. neither 'O' nor 'F'), wrong length
  kStreamClosed,   ///< the stream is closed or a write failed
};

/// Name of @p result for logs ("timeout").
const char* toString(DesResult result);

/// A result with a value; the value is meaningful only when ok().
template <class T>
struct DesReply
{
  DesResult result = DesResult::kTimeout;  ///< outcome of the command
  T value{};                               ///< the decoded answer when ok()

  /// True when the command and its answer went through.
  bool ok() const { return result == DesResult::kOk; }
};

/// Diagnostics counters since construction or resetCounters().
struct DesCounters
{
  std::uint64_t commands = 0;         ///< commands issued (one per method call on the wire)
  std::uint64_t timeouts = 0;         ///< acknowledge / answer bytes that did not come in time
  std::uint64_t naks = 0;             ///< 'F' received
  std::uint64_t crc_errors = 0;       ///< answer frames with a bad CRC
  std::uint64_t protocol_errors = 0;  ///< unexpected bytes, answers of the wrong length
  std::uint64_t retries = 0;          ///< further attempts: command re-sent or answer repeat asked
};

struct DesAmplifierConfig
{
  /// Word order, position parameter numbers, acknowledge timeout.
  DesProtocolOptions protocol;
  /// Attempts after the first one when a command times out, is NAKed, or its answer fails. A
  /// StopMotion (a toggle) is not repeated once its data went out unacknowledged.
  int max_retries = 2;
  /// Times the host answers 'F' to a bad answer frame (the amplifier then repeats it) before
  /// the attempt fails.
  int max_answer_repeats = 2;

  /// Throws ConfigError on bad protocol options or retry counts outside 0..20.
  void validate() const;
};

/// What the start-up sequence writes and how long it waits for the amplifier to become ready.
/// All values are written with SetTempParam as 16-bit parameters.
struct DesStartupConfig
{
  /// Parameter 1; bit 12 (enable by software) is required because start-up sends Enable(1).
  /// The other bits select the amplifier's mode and sensors: take them from its set-up.
  std::uint16_t sys_config_bits = DesParam::kSysConfigEnableBySoftware;
  std::uint16_t encoder_lines_per_turn = 500;      ///< parameter 20 [lines/turn]
  std::uint16_t max_speed_rpm = 8000;              ///< parameter 17 [rpm]
  std::uint16_t acceleration_rpm_per_s = 5000;     ///< parameter 18 [rpm/s]
  std::uint16_t peak_current_ma = 10000;           ///< parameter 14 [mA]
  std::uint16_t max_continuous_current_ma = 5000;  ///< parameter 15 [mA]
  std::uint16_t speed_p_gain_raw = 100;            ///< parameter 5 [device units]
  std::uint16_t speed_i_gain_raw = 50;             ///< parameter 6 [device units]
  /// How long start-up polls the status for enabled, not braking, no error [s].
  double ready_timeout_s = 1.5;
  /// Pause after each round of corrective commands before the status is read again [s].
  double poll_period_s = 0.05;

  /// Throws ConfigError on a zero encoder resolution, speed, acceleration or current, a
  /// continuous current above the peak current, SysConfig without bit 12, or timeouts that
  /// are negative, not finite, or (ready_timeout_s) zero.
  void validate() const;
};

/// Outcome of DesAmplifier::startup().
struct DesStartupReport
{
  bool ready = false;  ///< enabled, not braking, no error pending
  /// kOk when ready; otherwise the last failed command's result (kOk if all went through).
  DesResult result = DesResult::kOk;
  DesStatus last_status;          ///< last status read
  std::uint16_t errors_seen = 0;  ///< OR of all error words read (and cleared)
  int brake_releases = 0;         ///< StopMotion commands sent to release the brake
  int enables = 0;                ///< Enable(1) commands sent
  std::string message;            ///< what happened, for a log line

  bool ok() const { return ready; }
};

/**
 * Client of one DES amplifier. Every command discards stale input, runs the handshake
 * (opcode, 'O'/'F'; LenM1 + words + CRC, 'O'/'F'; for read commands the answer frame with its
 * own handshake) and retries up to DesAmplifierConfig::max_retries times.
 *
 * Not thread-safe (one user of the stream at a time); the stream must outlive the client.
 */
class DesAmplifier
{
 public:
  /// Throws ConfigError when @p config is invalid.
  explicit DesAmplifier(ByteStream& stream, DesAmplifierConfig config = {});

  /// ReadSysStatus: the status word, bit by bit.
  DesReply<DesStatus> readStatus();
  /// ReadError: the error word, bit by bit.
  DesReply<DesErrors> readError();
  /// ClearError: clears the error word (conditions still present set their bits again).
  DesResult clearError();
  /// Restarts the amplifier's firmware.
  DesResult reset();
  /// Enables (true) or disables (false) the power stage; needs SysConfig bit 12.
  DesResult enable(bool on);
  /// Reads parameter @p number as a 16-bit value.
  DesReply<std::uint16_t> readParam16(std::uint16_t number);
  /// Reads parameter @p number as a 32-bit value in the configured word order.
  DesReply<std::uint32_t> readParam32(std::uint16_t number);
  /// Writes parameter @p number as a 16-bit value (RAM; saveParams() makes it permanent).
  DesResult setParam16(std::uint16_t number, std::uint16_t value);
  /// Writes parameter @p number as a 32-bit value in the configured word order.
  DesResult setParam32(std::uint16_t number, std::uint32_t value);
  /// ResetTempParam: parameters in RAM from EEPROM.
  DesResult resetParams();
  /// SaveTempParam: parameters from RAM to EEPROM.
  DesResult saveParams();
  /// ReadVersion: software, hardware, application number and version.
  DesReply<DesVersion> readVersion();
  /// Speed set-point [rpm], positive = counter-clockwise (speed mode).
  DesResult setVelocityRpm(std::int16_t rpm);
  /// Current set-point [mA] (current mode).
  DesResult setCurrentMa(std::int16_t current_ma);
  /// StopMotion. A TOGGLE: brakes, or releases the brake when already braking (status b13).
  DesResult stopMotion();
  /// Actual and set-point speed [rpm].
  DesReply<DesVelocity> readVelocity(DesSampling sampling = DesSampling::kMean);
  /// Actual and set-point current [mA].
  DesReply<DesCurrent> readCurrent(DesSampling sampling = DesSampling::kMean);
  /// Encoder counter (parameter encoder_counter_param, 32 bit) [quadrature counts]; a wrapping
  /// 32-bit counter read as two's complement.
  DesReply<std::int32_t> readEncoderCounts();
  /// Absolute rotor position (parameter rotor_position_param, 32 bit) [quadrature counts].
  DesReply<std::int32_t> readRotorPosition();

  /**
   * Writes the parameters of @p config, then for up to ready_timeout_s reads the status and:
   * on b9 reads the error word and sends ClearError; on b13 sends StopMotion to release the
   * brake; on b10 clear sends SetVelocity(0) and Enable(1). Throws ConfigError when @p config
   * is invalid.
   */
  DesStartupReport startup(const DesStartupConfig& config);
  /**
   * SetVelocity(0); StopMotion only when the status says not braking (a toggle would release
   * it; nothing is toggled when the status cannot be read); Enable(0). Every step is tried;
   * returns the first failure or kOk.
   */
  DesResult shutdown();

  /**
   * One command with retries: sends @p request and, when desAnswerWords(request) > 0, receives
   * the answer into @p answer (may be null for write-only commands).
   */
  DesResult transact(const DesFrame& request, std::vector<std::uint16_t>* answer);

  /// Diagnostics since construction or resetCounters().
  const DesCounters& counters() const { return counters_; }
  /// Sets every counter to 0.
  void resetCounters() { counters_ = DesCounters{}; }
  /// The validated configuration.
  const DesAmplifierConfig& config() const { return config_; }

 private:
  enum class Phase
  {
    kOpCode,  ///< failed before the amplifier accepted the opcode: nothing was executed
    kData,    ///< failed waiting for the data acknowledge: executed or not, unknown
    kAnswer,  ///< the command was executed; its answer failed
  };

  DesResult attempt(const DesFrame& request, std::size_t answer_words,
                    std::vector<std::uint16_t>* answer, Phase& phase);
  DesResult receiveAnswer(std::size_t answer_words, std::vector<std::uint16_t>* answer);
  DesResult readAck();
  DesResult readByte(std::uint8_t& byte);
  bool writeBytes(const std::uint8_t* data, std::size_t size);
  DesReply<std::uint16_t> readWord(const DesFrame& request);

  ByteStream& stream_;
  DesAmplifierConfig config_;
  DesCounters counters_;
  /// Bytes read from the stream but not yet used: emptied with the stale input before each
  /// command.
  std::array<std::uint8_t, 64> rx_{};
  std::size_t rx_pos_ = 0, rx_len_ = 0;
};

}  // namespace rfid_stereo_nav::core
