// Wheel odometry from the amplifiers' encoder counters: exact integration of each period's
// count deltas, with the counters' 32-bit wrap-around.
#pragma once

#include "rfid_stereo_nav/core/base/diff_drive.h"

#include <array>
#include <cstdint>

namespace rfid_stereo_nav::core
{

struct OdometryParams
{
  /// Wheel slip and encoder noise: each wheel's travel has a standard deviation of
  /// slip_fraction * |travel| (grows with the distance driven, like real odometry).
  double slip_fraction = 0.02;
};

/// Pose of base_link in the odom frame (REP 105): x, y [m], yaw [rad], and its 3x3 covariance
/// over (x, y, yaw), row-major [m^2, m^2 rad, rad^2].
struct OdometryPose
{
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  std::array<double, 9> covariance{};
};

class Odometry
{
 public:
  Odometry(const DiffDrive& drive, const OdometryParams& params);

  /**
   * One reading of both raw 32-bit encoder counters at @p stamp_s [s]. The first reading only
   * sets the reference. Deltas are taken modulo 2^32 (the counters wrap). Returns false, and
   * changes nothing, when the stamp does not advance.
   */
  bool update(std::int32_t left_counts, std::int32_t right_counts, double stamp_s);
  /// Forgets the counter reference (e.g. after an amplifier reset); the pose is kept.
  void resetCounters();

  const OdometryPose& pose() const { return pose_; }
  /// Body twist over the last update's period [m/s, rad/s].
  const BodyTwist& twist() const { return twist_; }

  /// Pose change for wheel travels @p left_m, @p right_m from @p start, exactly along the arc.
  static OdometryPose integrate(const OdometryPose& start, double left_m, double right_m,
                                double separation_m);

 private:
  const DiffDrive& drive_;
  OdometryParams params_;
  OdometryPose pose_;
  BodyTwist twist_;
  bool have_reference_ = false;
  std::int32_t last_left_ = 0, last_right_ = 0;
  double last_stamp_s_ = 0.0;
};

}  // namespace rfid_stereo_nav::core
