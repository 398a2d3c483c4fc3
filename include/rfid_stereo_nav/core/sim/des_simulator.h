// The device side of the Maxon DES RS-232 protocol: a simulated amplifier that answers the
// handshake as the real one does, with simple motor physics and injectable faults. Feed it
// bytes in memory (feed()) or from a ByteStream such as PseudoTerminal::device() (serve()).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <random>
#include <vector>

#include "rfid_stereo_nav/core/drivers/des_protocol.h"
#include "rfid_stereo_nav/core/drivers/serial_port.h"

namespace rfid_stereo_nav::core
{

struct DesSimulatorConfig
{
  /// Word order, position parameter numbers and encoder counts per line; must match the
  /// host's options. ack_timeout_s is not used by the simulator.
  DesProtocolOptions protocol;
  /// A partial request or an unacknowledged answer is dropped when the next byte comes after a
  /// longer pause [s]. Keep it below the host's acknowledge timeout so a host that retries
  /// after a lost byte finds the simulator waiting for an opcode again.
  double inter_byte_timeout_s = 0.04;
  /// What ReadVersion answers.
  DesVersion version{0x2010, 0x6010, 0x0001, 0x0100};
  /// Encoder noise: each read of the counter is off by a Gaussian jitter of this standard
  /// deviation [counts], not accumulated (edge jitter, a rotor that rocks at rest); 0 = exact.
  double encoder_noise_counts = 0.0;
  /// Seed of the encoder noise.
  std::uint64_t noise_seed = 1;

  /// Throws ConfigError on bad protocol options or a non-positive, non-finite timeout.
  void validate() const;
};

/**
 * A simulated DES amplifier.
 *
 * Link: 'O' for a known opcode, 'F' for an unknown one; 'F' for a bad CRC or a frame its
 * command cannot use (e.g. Enable(2)); answer frames for read commands, repeated in full
 * (from the 0x00 opcode) after the host's 'F'; nothing at all while silent.
 *
 * Physics (step()): the actual speed ramps to the set-point at parameter 18 [rpm/s] (0 = no
 * ramp); the set-point is clamped to +-parameter 17 [rpm]. The motor is driven only when
 * enabled, not braking and without error, otherwise it ramps to 0 (braking too). The encoder
 * counter (parameters 143 and 136, or whatever DesProtocolOptions names) integrates the actual
 * speed: parameter 20 [lines/turn] x encoder_counts_per_line (4, quadrature) counts per turn,
 * positive rpm counting up, wrapping as a 32-bit counter. Current is not modelled: the actual
 * current is the current set-point while the motor is driven, else 0; mean and real-time
 * readings are the same.
 *
 * Power-up state: disabled, not braking, no error; status b1, b2 and b12 set, b0 once the
 * rotor has turned one full turn. SysConfig (parameter 1) starts at 0, so Enable(1) has no
 * effect until bit 12 is written. Reset returns to this state with RAM parameters from EEPROM
 * and the counter at 0.
 *
 * All methods are thread-safe; serve() must not run in two threads at once.
 */
class DesSimulator
{
 public:
  /// Throws ConfigError when @p config is invalid.
  explicit DesSimulator(DesSimulatorConfig config = {});

  /**
   * Processes whatever bytes arrive on @p stream within @p timeout_s [s] (at least one
   * non-blocking read when it is 0) and writes the replies. Returns false when the stream is
   * closed or a write fails.
   */
  bool serve(ByteStream& stream, double timeout_s);
  /**
   * In-memory link: one byte from the host, received at @p time_s [s] on any monotonic clock
   * (it times the inter-byte timeout); returns the bytes the amplifier sends back.
   */
  std::vector<std::uint8_t> feed(std::uint8_t byte, double time_s);

  /// Advances the motor by @p dt_s [s]; throws std::invalid_argument if negative or not finite.
  void step(double dt_s);

  /// Latches the error bits @p error_bits (DesErrorBit), b9 in the status; the motor stops
  /// until ClearError. A @p persistent fault survives ClearError until removePersistentFaults().
  void injectFault(std::uint16_t error_bits, bool persistent = false);
  /// injectFault(DesErrorBit::kOverCurrent, @p persistent): error bit 4.
  void injectOverCurrent(bool persistent = false);
  /// injectFault(DesErrorBit::kSupplyVoltageLow, @p persistent): error bit 7.
  void injectUnderVoltage(bool persistent = false);
  /// The fault conditions go away; latched bits stay until ClearError.
  void removePersistentFaults();
  /// Unplugged / unpowered: every byte is ignored and nothing is sent.
  void setSilent(bool silent);
  /// Drops every @p n th byte received from the host (0 = off); the count restarts here.
  void setDropEveryNthRxByte(int n);
  /// Drops every @p n th byte the amplifier would send (0 = off); the count restarts here.
  void setDropEveryNthTxByte(int n);
  /// The next answer frame goes out with a wrong CRC (its repeat is correct).
  void corruptNextAnswerCrc();

  /// Test set-up: the brake state, as left by an earlier session.
  void setBraking(bool braking);
  /// Test set-up: the encoder counter [counts].
  void setEncoderCounter(std::uint32_t counts);
  /// Test set-up: a RAM parameter, as SetTempParam would write it.
  void setParam(std::uint16_t number, std::uint32_t value);

  /// What ReadSysStatus would answer now.
  std::uint16_t statusWord() const;
  /// statusWord(), bit by bit.
  DesStatus status() const { return decodeDesStatus(statusWord()); }
  /// What ReadError would answer now (DesErrorBit).
  std::uint16_t errorWord() const;
  /// Power stage enabled by software (status b10).
  bool enabled() const;
  /// StopMotion active (status b13).
  bool braking() const;
  /// Actual motor speed [rpm], positive = counter-clockwise.
  double actualRpm() const;
  /// Speed set-point after clamping to parameter 17 [rpm].
  double setpointRpm() const;
  /// Current set-point [mA].
  std::int16_t setpointCurrentMa() const;
  /// The 32-bit encoder counter [counts].
  std::uint32_t encoderCounter() const;
  /// A RAM parameter (0 when never written).
  std::uint32_t param(std::uint16_t number) const;
  /// A parameter as saved to EEPROM.
  std::uint32_t eepromParam(std::uint16_t number) const;
  /// Well-formed requests of @p op executed since construction.
  std::size_t executedCount(DesOpCode op) const;
  /// Requests answered 'F' after their data (bad CRC, malformed) since construction.
  std::size_t rejectedFrames() const;
  /// Bytes dropped by the drop switches since construction.
  std::size_t droppedBytes() const;

 private:
  enum class Link
  {
    kIdle,              ///< waiting for an opcode
    kReceiving,         ///< opcode acknowledged, reading LenM1, words, CRC
    kAwaitAnswerOpAck,  ///< sent the answer's 0x00, waiting for 'O'
    kAwaitAnswerAck,    ///< sent the answer, waiting for 'O' (or 'F': repeat)
  };

  void feedLocked(std::uint8_t byte, double time_s, std::vector<std::uint8_t>& out);
  void handleRequestByte(std::uint8_t byte, std::vector<std::uint8_t>& out);
  void emit(std::uint8_t byte, std::vector<std::uint8_t>& out);
  void emitAnswerBody(std::vector<std::uint8_t>& out);
  void resetLink();
  bool execute(const DesFrame& request, std::vector<std::uint16_t>& answer);
  void powerUp();
  std::uint16_t statusWordLocked() const;
  std::uint32_t paramLocked(std::uint16_t number) const;
  void writeParamLocked(std::uint16_t number, std::uint32_t value);
  void clampSetpointLocked();
  std::uint32_t counterLocked() const;
  double secondsSinceStart() const;

  mutable std::mutex mutex_;
  DesSimulatorConfig config_;
  std::chrono::steady_clock::time_point start_;

  DesFrameParser parser_{DesFrameParser::Mode::kRequest};
  Link link_ = Link::kIdle;
  DesFrame pending_answer_;
  bool have_last_byte_ = false;
  double last_byte_time_s_ = 0.0;

  std::map<std::uint16_t, std::uint32_t> ram_;
  std::map<std::uint16_t, std::uint32_t> eeprom_;
  bool enabled_ = false;
  bool braking_ = false;
  std::uint16_t errors_ = 0;
  std::uint16_t persistent_errors_ = 0;
  double actual_rpm_ = 0.0;
  double setpoint_rpm_ = 0.0;
  std::int16_t setpoint_current_ma_ = 0;
  std::int64_t counter_base_ = 0;
  mutable std::mt19937_64 noise_rng_;
  double travelled_counts_ = 0.0;
  double travelled_turns_ = 0.0;
  bool index_found_ = false;

  bool silent_ = false;
  int drop_rx_every_ = 0;
  int drop_tx_every_ = 0;
  std::uint64_t rx_bytes_ = 0;
  std::uint64_t tx_bytes_ = 0;
  std::size_t dropped_ = 0;
  bool corrupt_next_crc_ = false;
  std::size_t rejected_ = 0;
  std::array<std::size_t, 256> executed_{};
};

}  // namespace rfid_stereo_nav::core
