// The true motion of the simulated differential-drive base: the motors' speeds (from the two
// simulated DES amplifiers) through wheels that are not quite what the driver believes and
// that slip on the floor. The driver's odometry sees only the encoders, so it drifts from
// this pose as a real robot's does. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/base/diff_drive.h"

#include <mrpt/math/TPose2D.h>

#include <random>

namespace rfid_stereo_nav::core
{

struct SimBaseParams
{
  /// What the driver is configured with (wheel radius, separation, gear ratio, signs).
  DiffDriveParams nominal;
  /// True wheel radius relative to the nominal one, minus 1 (tyre wear, load) [-].
  double left_radius_error = 0.001;
  double right_radius_error = -0.0005;
  /// True wheel separation relative to the nominal one, minus 1 (contact patch width) [-].
  double separation_error = 0.01;
  /// Slip: each wheel's ground speed is its rolling speed times (1 - s), where s follows an
  /// Ornstein-Uhlenbeck process with this mean [-], stationary standard deviation [-] and
  /// correlation time [s]. Slip grows with the wheel's acceleration by accel_slip_per_mps2.
  double slip_mean = 0.005;
  double slip_sigma = 0.004;
  double slip_correlation_s = 0.5;
  double accel_slip_per_mps2 = 0.02;

  /// Throws ConfigError for radii or separations that make no robot, or bad slip values.
  void validate() const;
};

/// True body state: pose in the map frame [m, rad], velocities in base_link [m/s, rad/s].
struct SimBaseState
{
  mrpt::math::TPose2D pose;
  double linear_mps = 0.0;
  double angular_radps = 0.0;
};

class SimBase
{
 public:
  SimBase(const SimBaseParams& params, const mrpt::math::TPose2D& start, std::uint64_t seed);

  /**
   * Advances the robot by @p dt_s [s] with the motor shafts turning at @p left_rpm and
   * @p right_rpm (as the amplifiers report them: mounting signs not applied) averaged over the
   * step. Throws std::invalid_argument for a negative or non-finite dt_s.
   */
  void step(double dt_s, double left_rpm, double right_rpm);

  const SimBaseState& state() const { return state_; }
  const SimBaseParams& params() const { return params_; }

 private:
  double wheelGroundSpeed(double motor_rpm, int sign, double radius_m, double& slip,
                          double& last_speed, double dt_s);

  SimBaseParams params_;
  SimBaseState state_;
  std::mt19937_64 rng_;
  double slip_left_, slip_right_;
  double last_left_mps_ = 0.0, last_right_mps_ = 0.0;
};

}  // namespace rfid_stereo_nav::core
