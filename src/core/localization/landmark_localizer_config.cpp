#include "rfid_stereo_nav/core/localization/landmark_localizer_config.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

namespace rfid_stereo_nav::core
{

void LandmarkLocalizerConfig::validate() const
{
  localizer.validate();
  auto bad = [](const std::string& what) { throw ConfigError("landmark_localizer: " + what); };
  if (!(initial_sigma_m > 0.0 && initial_sigma_rad > 0.0)) bad("initial sigmas must be > 0");
  if (map_frame.empty() || odom_frame.empty() || base_frame.empty())
    bad("map_frame, odom_frame and base_frame must not be empty");
  if (!(max_rate_hz > 0.0)) bad("max_rate_hz must be > 0");
  if (sync_queue_size < 1) bad("sync_queue_size must be >= 1");
  if (!(tf_timeout_s >= 0.0)) bad("tf_timeout_s must be >= 0");
  if (!(publish_rate_hz > 0.0)) bad("publish_rate_hz must be > 0");
  if (!(transform_tolerance_s >= 0.0)) bad("transform_tolerance_s must be >= 0");
}

LandmarkLocalizerConfig loadLandmarkLocalizerConfig(const std::string& path)
{
  LandmarkLocalizerConfig c;
  const YamlParams y = YamlParams::loadFile(path);
  LandmarkLocalizerParams& l = c.localizer;
  y.get("landmark_timeout_s", l.landmark_timeout_s);
  y.get("min_markers", l.min_markers);
  y.get("closed_form_memory_s", l.closed_form_memory_s);
  y.get("max_fix_sigma_m", l.max_fix_sigma_m);
  y.get("map_frame", c.map_frame);
  y.get("odom_frame", c.odom_frame);
  y.get("base_frame", c.base_frame);
  y.get("max_rate_hz", c.max_rate_hz);
  y.get("sync_queue_size", c.sync_queue_size);
  y.get("tf_timeout_s", c.tf_timeout_s);
  y.get("publish_rate_hz", c.publish_rate_hz);
  y.get("transform_tolerance_s", c.transform_tolerance_s);
  if (y.has("initial_pose")) {
    const YamlParams p = y.child("initial_pose");
    p.get("x_m", c.initial_x_m);
    p.get("y_m", c.initial_y_m);
    p.get("yaw_rad", c.initial_yaw_rad);
    p.get("sigma_m", c.initial_sigma_m);
    p.get("sigma_rad", c.initial_sigma_rad);
    p.finish();
  }
  if (y.has("markers")) {
    const YamlParams m = y.child("markers");
    m.get("dictionary", l.markers.dictionary);
    m.get("marker_size_m", l.markers.marker_size_m);
    m.get("max_row_difference_px", l.markers.max_row_difference_px);
    m.get("min_disparity_px", l.markers.min_disparity_px);
    m.get("corner_sigma_px", l.noise.corner_sigma_px);
    m.get("disparity_sigma_px", l.noise.disparity_sigma_px);
    m.finish();
  }
  if (y.has("least_squares")) {
    const YamlParams s = y.child("least_squares");
    s.get("max_iterations", l.least_squares.max_iterations);
    s.get("huber_threshold", l.least_squares.huber_threshold);
    s.get("max_condition", l.least_squares.max_condition);
    s.finish();
  }
  if (y.has("ekf")) {
    const YamlParams e = y.child("ekf");
    e.get("trans_noise_m2_per_m", l.ekf.trans_noise_m2_per_m);
    e.get("rot_noise_rad2_per_rad", l.ekf.rot_noise_rad2_per_rad);
    e.get("rot_noise_rad2_per_m", l.ekf.rot_noise_rad2_per_m);
    e.get("gate_chi2", l.ekf.gate_chi2);
    e.finish();
  }
  y.finish();
  validateIn(c, path);
  return c;
}

}  // namespace rfid_stereo_nav::core
