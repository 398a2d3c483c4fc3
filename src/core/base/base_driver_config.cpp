#include "rfid_stereo_nav/core/base/base_driver_config.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <cmath>

namespace rfid_stereo_nav::core
{
namespace
{

/// Reads an unsigned 16-bit value, refusing what does not fit.
void getU16(const YamlParams& y, const std::string& key, std::uint16_t& value)
{
  int v = value;
  if (!y.get(key, v)) return;
  if (v < 0 || v > 0xFFFF) y.fail(key, "must be in [0, 65535]");
  value = static_cast<std::uint16_t>(v);
}

}  // namespace

BaseDriverConfig loadBaseDriverConfig(const std::string& path)
{
  const YamlParams y = YamlParams::loadFile(path);
  BaseDriverConfig c;
  y.get("control_rate_hz", c.control_rate_hz);
  if (!(c.control_rate_hz > 0.0 && c.control_rate_hz <= 1000.0)) {
    y.fail("control_rate_hz", "must be in (0, 1000]");
  }
  y.get("odom_frame", c.odom_frame);
  y.get("base_frame", c.base_frame);
  y.get("publish_tf", c.publish_tf);
  if (c.odom_frame.empty() || c.base_frame.empty() || c.odom_frame == c.base_frame) {
    y.fail("odom_frame", "and base_frame must be two non-empty, different frames");
  }

  BaseControllerParams& b = c.controller;
  y.get("cmd_vel_timeout_s", b.cmd_vel_timeout_s);
  y.get("reconnect_initial_s", b.reconnect_initial_s);
  y.get("reconnect_max_s", b.reconnect_max_s);
  y.get("max_consecutive_failures", b.max_consecutive_failures);
  y.get("status_every", b.status_every);
  if (y.has("odometry")) {
    const YamlParams o = y.child("odometry");
    o.get("slip_fraction", b.odometry.slip_fraction);
    o.finish();
  }
  if (y.has("drive")) {
    const YamlParams d = y.child("drive");
    DiffDriveParams& p = b.drive;
    d.get("wheel_radius_m", p.wheel_radius_m);
    d.get("wheel_separation_m", p.wheel_separation_m);
    d.get("gear_ratio", p.gear_ratio);
    d.get("left_sign", p.left_sign);
    d.get("right_sign", p.right_sign);
    d.get("max_linear_mps", p.max_linear_mps);
    d.get("max_angular_radps", p.max_angular_radps);
    d.get("max_linear_accel_mps2", p.max_linear_accel_mps2);
    d.get("max_angular_accel_radps2", p.max_angular_accel_radps2);
    d.get("max_motor_rpm", p.max_motor_rpm);
    d.finish();
  }

  DesMotorConfig& m = c.left;
  y.get("baud", m.serial.baud);
  if (!supportedBaud(m.serial.baud)) y.fail("baud", "is not a supported rate");
  if (y.has("amplifier")) {
    const YamlParams a = y.child("amplifier");
    DesProtocolOptions& o = m.amplifier.protocol;
    std::string order = "low_first";
    a.get("word_order", order);
    if (order == "low_first") {
      o.word_order = DesWordOrder::kLowFirst;
    } else if (order == "high_first") {
      o.word_order = DesWordOrder::kHighFirst;
    } else {
      a.fail("word_order", "must be low_first or high_first, not '" + order + "'");
    }
    getU16(a, "encoder_counter_param", o.encoder_counter_param);
    getU16(a, "rotor_position_param", o.rotor_position_param);
    a.get("encoder_counts_per_line", o.encoder_counts_per_line);
    a.get("ack_timeout_s", o.ack_timeout_s);
    a.get("max_retries", m.amplifier.max_retries);
    a.get("max_answer_repeats", m.amplifier.max_answer_repeats);
    a.finish();
  }
  if (y.has("startup")) {
    const YamlParams s = y.child("startup");
    DesStartupConfig& st = m.startup;
    getU16(s, "sys_config_bits", st.sys_config_bits);
    getU16(s, "encoder_lines_per_turn", st.encoder_lines_per_turn);
    getU16(s, "max_speed_rpm", st.max_speed_rpm);
    getU16(s, "acceleration_rpm_per_s", st.acceleration_rpm_per_s);
    getU16(s, "peak_current_ma", st.peak_current_ma);
    getU16(s, "max_continuous_current_ma", st.max_continuous_current_ma);
    getU16(s, "speed_p_gain_raw", st.speed_p_gain_raw);
    getU16(s, "speed_i_gain_raw", st.speed_i_gain_raw);
    s.get("ready_timeout_s", st.ready_timeout_s);
    s.get("poll_period_s", st.poll_period_s);
    s.finish();
  }
  validateIn(m.amplifier, path);
  validateIn(m.startup, path);
  b.drive.encoder_counts_per_rev = static_cast<int>(
      std::lround(desCountsPerTurn(m.amplifier.protocol, m.startup.encoder_lines_per_turn)));
  // The amplifier refuses speeds above its parameter 17; the kinematics must know it.
  b.drive.max_motor_rpm = std::min(b.drive.max_motor_rpm, double(m.startup.max_speed_rpm));
  validateIn(b, path);
  c.right = c.left;
  y.finish();
  return c;
}

}  // namespace rfid_stereo_nav::core
