// The near_field nodelet's configuration (launch/config/near_field.yaml): what the near field
// measures, and the nodelet's rate and frames. The navigation trial loads the same file; the
// navigator's limit on it is navigator.yaml's near_field section.
#pragma once

#include "rfid_stereo_nav/core/perception/near_field.h"

#include <string>

namespace rfid_stereo_nav::core
{

struct NearFieldConfig
{
  NearFieldParams near_field;
  std::string base_frame = "base_link";  ///< the reading is along this frame's x axis
  /// Points nearer the map's walls than this, where the robot believes itself, are the walls,
  /// which the planner keeps its clearance from already: they are left out [m]; < 0: kept.
  double wall_margin_m = 0.10;
  std::string map_frame = "map";  ///< the frame of the walls (the topological map's)
  double max_rate_hz = 5.0;       ///< at most this many stereo frames processed [Hz]
  int sync_queue_size = 5;        ///< left/right image + camera_info synchroniser [messages]
  double tf_timeout_s = 0.1;      ///< wait this long for the camera's mount [s]

  /// Throws ConfigError naming the bad field.
  void validate() const;
};

/// Loads and validates @p path; every key is optional, an unknown key is an error naming it.
NearFieldConfig loadNearFieldConfig(const std::string& path);

}  // namespace rfid_stereo_nav::core
