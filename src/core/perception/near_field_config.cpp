#include "rfid_stereo_nav/core/perception/near_field_config.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

namespace rfid_stereo_nav::core
{

void NearFieldConfig::validate() const
{
  near_field.validate();
  auto bad = [](const std::string& what) { throw ConfigError("near_field: " + what); };
  if (base_frame.empty() || map_frame.empty()) bad("base_frame and map_frame must not be empty");
  if (!(max_rate_hz > 0.0)) bad("max_rate_hz must be > 0");
  if (sync_queue_size < 1) bad("sync_queue_size must be >= 1");
  if (!(tf_timeout_s >= 0.0)) bad("tf_timeout_s must be >= 0");
}

NearFieldConfig loadNearFieldConfig(const std::string& path)
{
  NearFieldConfig c;
  const YamlParams y = YamlParams::loadFile(path);
  NearFieldParams& n = c.near_field;
  y.get("downscale", n.downscale);
  y.get("num_disparities", n.num_disparities);
  y.get("half_width_m", n.half_width_m);
  y.get("min_height_m", n.min_height_m);
  y.get("max_height_m", n.max_height_m);
  y.get("max_range_m", n.max_range_m);
  y.get("min_points", n.min_points);
  y.get("base_frame", c.base_frame);
  y.get("wall_margin_m", c.wall_margin_m);
  y.get("map_frame", c.map_frame);
  y.get("max_rate_hz", c.max_rate_hz);
  y.get("sync_queue_size", c.sync_queue_size);
  y.get("tf_timeout_s", c.tf_timeout_s);
  y.finish();
  validateIn(c, path);
  return c;
}

}  // namespace rfid_stereo_nav::core
