// The base driver's configuration file (launch/config/base_driver.yaml), loaded with errors
// that name the file and the key.
#pragma once

#include "rfid_stereo_nav/core/base/base_controller.h"
#include "rfid_stereo_nav/core/base/des_motor_amplifier.h"

#include <string>

namespace rfid_stereo_nav::core
{

struct BaseDriverConfig
{
  BaseControllerParams controller;
  /// Both amplifiers share protocol and start-up settings; the serial devices differ.
  DesMotorConfig left;
  DesMotorConfig right;
  /// Rate of the control loop: set-points, encoder reads, odometry [Hz].
  double control_rate_hz = 50.0;
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  /// Publish odom -> base_link (false when an external filter publishes it).
  bool publish_tf = true;
};

/**
 * Loads @p path. The encoder counts per motor turn are derived from the amplifiers' encoder
 * resolution (startup.encoder_lines_per_turn x amplifier.encoder_counts_per_line), so that
 * odometry and amplifier cannot disagree. Throws ConfigError naming the file and the key.
 */
BaseDriverConfig loadBaseDriverConfig(const std::string& path);

}  // namespace rfid_stereo_nav::core
