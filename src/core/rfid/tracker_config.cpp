#include "rfid_stereo_nav/core/rfid/tracker_config.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <set>

namespace rfid_stereo_nav::core
{
namespace
{

PosteriorParams loadPosterior(const YamlParams& y)
{
  PosteriorParams p;
  y.get("initial_size_m", p.initial_size_m);
  y.get("cell_size_m", p.cell_size_m);
  y.get("max_size_m", p.max_size_m);
  y.get("grow_step_m", p.grow_step_m);
  y.get("border_cells", p.border_cells);
  y.get("growth_check_interval", p.growth_check_interval);
  y.get("growth_relative_probability", p.growth_relative_probability);
  y.get("growth_max_region_fraction", p.growth_max_region_fraction);
  y.get("likelihood_weight", p.likelihood_weight);
  y.get("credible_mass", p.credible_mass);
  y.get("outside_free_space_prior", p.outside_free_space_prior);
  y.get("max_history", p.max_history);
  y.finish();
  return p;
}

}  // namespace

std::map<int, SensorModelPtr> TagLocalizerConfig::models() const
{
  std::map<int, SensorModelPtr> m;
  for (const AntennaConfig& a : antennas) m[a.id] = a.model;
  return m;
}

TagLocalizerConfig loadTagLocalizerConfig(const std::string& path)
{
  const YamlParams y = YamlParams::loadFile(path);
  TagLocalizerConfig c;
  y.get("map_frame", c.map_frame);
  y.get("publish_rate_hz", c.publish_rate_hz);
  y.get("tf_timeout_s", c.tf_timeout_s);
  if (!(c.publish_rate_hz > 0.0)) y.fail("publish_rate_hz", "must be > 0");
  if (!(c.tf_timeout_s >= 0.0)) y.fail("tf_timeout_s", "must be >= 0");
  if (c.map_frame.empty()) y.fail("map_frame", "must not be empty");

  TrackerParams& t = c.tracker;
  y.get("use_negative_information", t.use_negative_information);
  y.get("pre_detection_history_s", t.pre_detection_history_s);
  y.get("max_tracked_tags", t.max_tracked_tags);
  y.get("lost_timeout_s", t.lost_timeout_s);
  y.get("converged_area_m2", t.converged_area_m2);
  y.get("position_min_interval_s", t.position_min_interval_s);
  y.get("detection_buffer_cycles", t.detection_buffer_cycles);
  std::string point = "argmax";
  y.get("estimate_point", point);
  if (point == "argmax") {
    t.estimate_point = EstimatePoint::kArgmax;
  } else if (point == "mean") {
    t.estimate_point = EstimatePoint::kMean;
  } else {
    y.fail("estimate_point", "must be 'argmax' or 'mean', not '" + point + "'");
  }
  if (y.has("posterior")) t.posterior = loadPosterior(y.child("posterior"));
  if (y.get("tag_registry_file", c.tag_registry_file) && !c.tag_registry_file.empty()) {
    c.registry = loadTagRegistry(y.resolvePath(c.tag_registry_file));
  }
  validateIn(t, path);

  std::set<int> ids;
  std::set<std::string> frames;
  for (const YamlParams& a : y.childList("antennas")) {
    AntennaConfig ac;
    a.require("id", ac.id);
    a.require("frame", ac.frame);
    a.require("sensor_model_file", ac.sensor_model_file);
    a.finish();
    if (ac.id < 0 || ac.id > 255) a.fail("id", "must be in [0, 255]");
    if (!ids.insert(ac.id).second) a.fail("id", "is used by two antennas");
    if (!frames.insert(ac.frame).second) a.fail("frame", "is used by two antennas");
    ac.model = loadSensorModel(a.resolvePath(ac.sensor_model_file));
    c.antennas.push_back(ac);
  }
  if (c.antennas.empty()) y.fail("antennas", "must list at least one antenna");
  y.finish();
  return c;
}

}  // namespace rfid_stereo_nav::core
