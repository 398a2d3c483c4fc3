// What the base controller needs of one motor amplifier: the DES client implements it, tests
// use fakes.
#pragma once

#include <cstdint>
#include <string>

namespace rfid_stereo_nav::core
{

/// Last known state of an amplifier, for diagnostics.
struct AmplifierStatus
{
  bool connected = false;
  bool enabled = false;
  bool braking = false;
  bool error = false;
  std::uint16_t status_word = 0;
  std::uint16_t error_word = 0;
  std::string error_text;  ///< decoded error bits, empty when none
};

/// Communication counters since start, for diagnostics.
struct AmplifierCounters
{
  std::uint64_t commands = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t naks = 0;
  std::uint64_t crc_errors = 0;
  std::uint64_t reconnects = 0;
};

class MotorAmplifier
{
 public:
  virtual ~MotorAmplifier() = default;
  /// Opens the line and runs the start-up sequence (parameters, brake release, enable,
  /// clear errors). On failure returns false with the reason in @p why.
  virtual bool connect(std::string* why) = 0;
  /// Best-effort shutdown sequence (zero speed, brake, disable), then closes the line.
  virtual void disconnect() = 0;
  /// Speed set-point [motor rpm, positive counter-clockwise]; false when it did not arrive.
  virtual bool setVelocityRpm(double rpm) = 0;
  /// The raw 32-bit encoder counter [counts]; false when it could not be read.
  virtual bool readEncoder(std::int32_t& counts) = 0;
  /// Reads status and error words; false when they could not be read.
  virtual bool readStatus(AmplifierStatus& status) = 0;
  /// Clears a latched amplifier error; false when it did not arrive.
  virtual bool clearError() = 0;
  virtual AmplifierCounters counters() const = 0;
};

}  // namespace rfid_stereo_nav::core
