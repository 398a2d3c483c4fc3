// Kinematics of the differential-drive base: two driven wheels on a common axis, each turned
// by a Maxon EC motor through a gearhead (the paper's cart).
#pragma once

#include <cstdint>

namespace rfid_stereo_nav::core
{

struct DiffDriveParams
{
  double wheel_radius_m = 0.075;
  /// Distance between the two wheels' contact points [m].
  double wheel_separation_m = 0.45;
  /// Motor revolutions per wheel revolution.
  double gear_ratio = 26.0;
  /// Encoder counts per motor revolution (quadrature edges: 4 x lines).
  int encoder_counts_per_rev = 2000;
  /// Sign from "positive rpm" (counter-clockwise seen from the motor's shaft end) to "wheel
  /// drives forward", per side: the two motors are mounted mirrored.
  int left_sign = 1;
  int right_sign = -1;
  double max_linear_mps = 0.6;
  double max_angular_radps = 1.5;
  double max_linear_accel_mps2 = 0.5;
  double max_angular_accel_radps2 = 2.0;
  /// Largest motor speed the amplifiers accept [rpm] (DES parameter 17).
  double max_motor_rpm = 12000.0;

  /// Throws ConfigError for non-positive sizes or limits, or signs other than +-1.
  void validate() const;
};

/// Body velocity: forward [m/s] and counter-clockwise rotation [rad/s] (REP 103).
struct BodyTwist
{
  double linear_mps = 0.0;
  double angular_radps = 0.0;
};

/// Motor set-points of the two amplifiers, signs of the mounting included [rpm].
struct MotorRpm
{
  double left_rpm = 0.0;
  double right_rpm = 0.0;
};

/// One period of @p dt_s [s] from @p current towards @p target, the change of each component
/// limited by its acceleration [m/s^2, rad/s^2]: the ramp the base controller applies.
BodyTwist rampTwist(const BodyTwist& current, const BodyTwist& target, double dt_s,
                    double linear_accel_mps2, double angular_accel_radps2);

class DiffDrive
{
 public:
  explicit DiffDrive(const DiffDriveParams& params);

  /// @p command clamped to the velocity limits; the turn radius is kept when the linear or
  /// angular limit binds.
  BodyTwist clampVelocity(const BodyTwist& command) const;
  /// One control period of @p dt_s [s] from @p current towards @p target under the
  /// acceleration limits.
  BodyTwist rampTowards(const BodyTwist& current, const BodyTwist& target, double dt_s) const;
  /// Motor rpm for a body twist (no limits applied; scaled down together if a motor would
  /// exceed max_motor_rpm, so that the path's curvature is kept).
  MotorRpm toMotorRpm(const BodyTwist& twist) const;
  /// The body twist that motor speeds [rpm] produce.
  BodyTwist fromMotorRpm(const MotorRpm& rpm) const;
  /// Distance a wheel rolls for @p counts encoder counts of its motor (mounting sign applied)
  /// [m].
  double countsToDistanceM(std::int64_t counts, bool left) const;

  const DiffDriveParams& params() const { return params_; }

 private:
  DiffDriveParams params_;
};

}  // namespace rfid_stereo_nav::core
