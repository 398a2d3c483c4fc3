// Where the stereo camera sits on the robot, for the tools that render frames without TF
// (evaluation, training, benchmarks). The same mount as launch/include/robot_frames.launch,
// which is what the running stack uses: keep the two equal.
#pragma once

#include <Eigen/Geometry>

namespace rfid_stereo_nav::core
{

struct CameraMount
{
  double x_m = 0.20;  ///< ahead of base_link [m]
  double z_m = 1.00;  ///< above the floor [m]
  /// Tilt down [rad]; 0: level (why level: docs/perception.md, the camera).
  double pitch_rad = 0.0;
  double half_baseline_m = 0.06;  ///< the left optical centre is this far left [m]
};

/// base_link in the map for a robot at (x, y, yaw) [m, rad] on the floor.
inline Eigen::Isometry3d baseInMap(double x_m, double y_m, double yaw_rad)
{
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  base.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return base;
}

/// The left optical frame (REP 103 optical: z forward, x right, y down) in the map for a
/// robot at (x, y, yaw) [m, rad] on the floor.
inline Eigen::Isometry3d leftOpticalInMap(double x_m, double y_m, double yaw_rad,
                                          const CameraMount& mount = {})
{
  const Eigen::Isometry3d base = baseInMap(x_m, y_m, yaw_rad);
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  camera.translation() = Eigen::Vector3d(mount.x_m, 0.0, mount.z_m);
  camera.linear() = Eigen::AngleAxisd(mount.pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Isometry3d optical = Eigen::Isometry3d::Identity();
  optical.translation() = Eigen::Vector3d(0.0, mount.half_baseline_m, 0.0);
  optical.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return base * camera * optical;
}

}  // namespace rfid_stereo_nav::core
