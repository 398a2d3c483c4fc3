// The perception nodelet's configuration file (launch/config/perception.yaml), loaded with
// errors that name the file and the key.
#pragma once

#include "rfid_stereo_nav/core/perception/perception_pipeline.h"
#include "rfid_stereo_nav/core/perception/search_region.h"

#include <optional>
#include <string>

namespace rfid_stereo_nav::core
{

struct PerceptionConfig
{
  PerceptionParams pipeline;
  /// The trained person model (people.model_file, relative to the config file's folder);
  /// none: person tags are not looked for.
  std::optional<PersonModel> person_model;
  /// Fixed frame of the tag estimates and of the published detections.
  std::string map_frame = "map";
  /// Tags are looked for once their state is at least this: 0 tracking, 1 converged (as in
  /// TagEstimate.state; lost tags are never looked for).
  int min_tag_state = 0;
  /// At most this many frames are processed per second [Hz]; the others are skipped
  /// (counted) so that perception never takes both cores.
  double max_rate_hz = 5.0;
  /// Queue of the left/right image and camera_info synchroniser [messages].
  int sync_queue_size = 5;
  /// How long to wait for the camera's transform at an image's stamp [s].
  double tf_timeout_s = 0.1;
  /// A tag estimate older than this is not used [s] (the localizer stopped).
  double max_estimate_age_s = 5.0;
  /// The robot's frame, for the search region ahead of it.
  std::string base_frame = "base_link";
  /// Where people are looked for: a walker's Bayes grid lags them, so a person tag read
  /// lately is searched for on the floor ahead of the robot, not in its posterior.
  SearchRegionParams person_search;

  /// Throws ConfigError naming the bad field.
  void validate() const;
};

/// Loads and validates the file; throws ConfigError "<file>: key '<key>' <reason>".
PerceptionConfig loadPerceptionConfig(const std::string& path);

}  // namespace rfid_stereo_nav::core
