// A MotorAmplifier on a Maxon DES amplifier behind a serial port.
#pragma once

#include "rfid_stereo_nav/core/base/motor_amplifier.h"
#include "rfid_stereo_nav/core/drivers/des_amplifier.h"
#include "rfid_stereo_nav/core/drivers/serial_port.h"

#include <memory>

namespace rfid_stereo_nav::core
{

struct DesMotorConfig
{
  SerialConfig serial;
  DesAmplifierConfig amplifier;
  DesStartupConfig startup;
};

class DesMotorAmplifier : public MotorAmplifier
{
 public:
  explicit DesMotorAmplifier(DesMotorConfig config);
  ~DesMotorAmplifier() override;

  /// Opens the port and runs the DES start-up sequence (docs/des_protocol.md).
  bool connect(std::string* why) override;
  void disconnect() override;
  /// Rounds and clamps @p rpm to the DES's int16 set-point range.
  bool setVelocityRpm(double rpm) override;
  bool readEncoder(std::int32_t& counts) override;
  /// Status word; when its error bit is set, also the error word and its description.
  bool readStatus(AmplifierStatus& status) override;
  bool clearError() override;
  AmplifierCounters counters() const override;

  const DesMotorConfig& config() const { return config_; }

 private:
  DesMotorConfig config_;
  SerialPort port_;
  std::unique_ptr<DesAmplifier> amplifier_;
  DesCounters previous_;  // counters of earlier connections
  std::uint64_t connections_ = 0;
};

}  // namespace rfid_stereo_nav::core
