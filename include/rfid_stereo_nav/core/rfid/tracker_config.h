// The tag localizer's configuration file (launch/config/tag_localizer.yaml), loaded with
// errors that name the file and the key.
#pragma once

#include "rfid_stereo_nav/core/rfid/tag_tracker.h"

#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

struct AntennaConfig
{
  int id = 0;
  /// TF frame of the antenna: x along the boresight, y to the left.
  std::string frame = "rfid_antenna";
  /// The sensor model file as given (relative paths are relative to the config file).
  std::string sensor_model_file;
  SensorModelPtr model;
};

struct TagLocalizerConfig
{
  TrackerParams tracker;
  std::vector<AntennaConfig> antennas;
  /// Fixed frame of the posteriors and estimates.
  std::string map_frame = "map";
  /// Rate of the estimates, grids and markers [Hz].
  double publish_rate_hz = 2.0;
  /// How long to wait for the antenna transforms of a cycle [s].
  double tf_timeout_s = 0.2;

  /// Tags whose memory is blank or unreadable, described by id (empty file name: none).
  std::string tag_registry_file;
  TagRegistry registry;

  /// Antenna id -> model, as TagTracker wants it.
  std::map<int, SensorModelPtr> models() const;
};

/// Loads and validates the file; throws ConfigError "<file>: key '<key>' <reason>".
TagLocalizerConfig loadTagLocalizerConfig(const std::string& path);

}  // namespace rfid_stereo_nav::core
