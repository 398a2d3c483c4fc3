#include "rfid_stereo_nav/core/base/diff_drive.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>

namespace rfid_stereo_nav::core
{

void DiffDriveParams::validate() const
{
  auto bad = [](const std::string& what) { throw ConfigError("diff drive: " + what); };
  if (!(wheel_radius_m > 0.0)) bad("wheel_radius_m must be > 0");
  if (!(wheel_separation_m > 0.0)) bad("wheel_separation_m must be > 0");
  if (!(gear_ratio > 0.0)) bad("gear_ratio must be > 0");
  if (encoder_counts_per_rev <= 0) bad("encoder_counts_per_rev must be > 0");
  if (std::abs(left_sign) != 1 || std::abs(right_sign) != 1) bad("signs must be +1 or -1");
  if (!(max_linear_mps > 0.0) || !(max_angular_radps > 0.0)) bad("velocity limits must be > 0");
  if (!(max_linear_accel_mps2 > 0.0) || !(max_angular_accel_radps2 > 0.0)) {
    bad("acceleration limits must be > 0");
  }
  if (!(max_motor_rpm > 0.0)) bad("max_motor_rpm must be > 0");
}

DiffDrive::DiffDrive(const DiffDriveParams& params) : params_(params)
{
  params_.validate();
}

BodyTwist DiffDrive::clampVelocity(const BodyTwist& c) const
{
  // One common factor keeps the curvature v / omega.
  double scale = 1.0;
  if (std::abs(c.linear_mps) > params_.max_linear_mps) {
    scale = std::min(scale, params_.max_linear_mps / std::abs(c.linear_mps));
  }
  if (std::abs(c.angular_radps) > params_.max_angular_radps) {
    scale = std::min(scale, params_.max_angular_radps / std::abs(c.angular_radps));
  }
  return BodyTwist{c.linear_mps * scale, c.angular_radps * scale};
}

BodyTwist rampTwist(const BodyTwist& current, const BodyTwist& target, double dt_s,
                    double linear_accel_mps2, double angular_accel_radps2)
{
  auto step = [dt_s](double from, double to, double max_rate) {
    const double max_step = max_rate * std::max(0.0, dt_s);
    return from + std::clamp(to - from, -max_step, max_step);
  };
  return BodyTwist{step(current.linear_mps, target.linear_mps, linear_accel_mps2),
                   step(current.angular_radps, target.angular_radps, angular_accel_radps2)};
}

BodyTwist DiffDrive::rampTowards(const BodyTwist& current, const BodyTwist& target,
                                 double dt_s) const
{
  return rampTwist(current, target, dt_s, params_.max_linear_accel_mps2,
                   params_.max_angular_accel_radps2);
}

MotorRpm DiffDrive::toMotorRpm(const BodyTwist& t) const
{
  const double half = 0.5 * params_.wheel_separation_m;
  const double to_rpm = params_.gear_ratio * 60.0 / (2.0 * M_PI * params_.wheel_radius_m);
  double left = (t.linear_mps - half * t.angular_radps) * to_rpm;
  double right = (t.linear_mps + half * t.angular_radps) * to_rpm;
  const double peak = std::max(std::abs(left), std::abs(right));
  if (peak > params_.max_motor_rpm) {
    left *= params_.max_motor_rpm / peak;
    right *= params_.max_motor_rpm / peak;
  }
  return MotorRpm{params_.left_sign * left, params_.right_sign * right};
}

BodyTwist DiffDrive::fromMotorRpm(const MotorRpm& rpm) const
{
  const double to_mps = 2.0 * M_PI * params_.wheel_radius_m / (60.0 * params_.gear_ratio);
  const double left = params_.left_sign * rpm.left_rpm * to_mps;
  const double right = params_.right_sign * rpm.right_rpm * to_mps;
  return BodyTwist{0.5 * (left + right), (right - left) / params_.wheel_separation_m};
}

double DiffDrive::countsToDistanceM(std::int64_t counts, bool left) const
{
  const double sign = left ? params_.left_sign : params_.right_sign;
  return sign * static_cast<double>(counts) * 2.0 * M_PI * params_.wheel_radius_m /
         (params_.gear_ratio * params_.encoder_counts_per_rev);
}

}  // namespace rfid_stereo_nav::core
