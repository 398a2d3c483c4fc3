// The landmark localizer's configuration (launch/config/landmark_localizer.yaml): markers,
// pixel noise, pose solvers, the EKF, and the nodelet's frames, rates and start pose. The
// navigation trial loads the same file.
#pragma once

#include "rfid_stereo_nav/core/localization/landmark_localizer.h"

#include <string>

namespace rfid_stereo_nav::core
{

struct LandmarkLocalizerConfig
{
  LandmarkLocalizerParams localizer;
  /// Where the robot is put down (base_link in the map) and how sure that is [m, rad]; rviz's
  /// "2D Pose Estimate" (topic initialpose) resets it.
  double initial_x_m = 0.0, initial_y_m = 0.0, initial_yaw_rad = 0.0;
  double initial_sigma_m = 0.1, initial_sigma_rad = 0.05;
  std::string map_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  double max_rate_hz = 5.0;       ///< at most this many stereo frames processed [Hz]
  int sync_queue_size = 5;        ///< left/right image + camera_info synchroniser [messages]
  double tf_timeout_s = 0.1;      ///< wait this long for a transform at an image's stamp [s]
  double publish_rate_hz = 20.0;  ///< map -> odom broadcast, once per odometry at most [Hz]
  /// map -> odom is stamped this far ahead, so that lookups at the newest odom stamp find it
  /// (AMCL's transform_tolerance) [s].
  double transform_tolerance_s = 0.1;

  /// Throws ConfigError naming the bad field.
  void validate() const;
};

/// Loads and validates @p path; every key is optional, an unknown key is an error naming it.
LandmarkLocalizerConfig loadLandmarkLocalizerConfig(const std::string& path);

}  // namespace rfid_stereo_nav::core
