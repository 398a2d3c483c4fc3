#include "rfid_stereo_nav/core/sim/simulator_config.h"

#include "rfid_stereo_nav/core/base/base_driver_config.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <cmath>
#include <set>

namespace rfid_stereo_nav::core
{

namespace
{

void loadBase(const YamlParams& y, SimBaseParams& b)
{
  y.get("left_radius_error", b.left_radius_error);
  y.get("right_radius_error", b.right_radius_error);
  y.get("separation_error", b.separation_error);
  y.get("slip_mean", b.slip_mean);
  y.get("slip_sigma", b.slip_sigma);
  y.get("slip_correlation_s", b.slip_correlation_s);
  y.get("accel_slip_per_mps2", b.accel_slip_per_mps2);
  y.finish();
}

void loadCamera(const YamlParams& y, SimCameraConfig& c)
{
  y.get("rate_hz", c.rate_hz);
  if (!(c.rate_hz >= 0.0 && c.rate_hz <= 100.0)) y.fail("rate_hz", "must be in [0, 100]");
  y.get("left_frame", c.left_frame);
  y.get("right_frame", c.right_frame);
  y.get("width", c.model.width);
  y.get("height", c.model.height);
  double fov_deg = c.model.horizontal_fov_rad * 180.0 / M_PI;
  y.get("horizontal_fov_deg", fov_deg);
  c.model.horizontal_fov_rad = fov_deg * M_PI / 180.0;
  y.get("baseline_m", c.model.baseline_m);
  y.get("k1", c.model.k1);
  y.get("k2", c.model.k2);
  y.get("noise_sigma", c.render.noise_sigma);
  if (!(c.render.noise_sigma >= 0.0)) y.fail("noise_sigma", "must be >= 0");
  y.finish();
  validateIn(c.model, y.file() + ": camera");
}

void loadRssi(const YamlParams& y, RfidSceneParams& r)
{
  y.get("at_1m_dbm", r.rssi_at_1m_dbm);
  y.get("db_per_decade", r.rssi_db_per_decade);
  y.get("sigma_db", r.rssi_sigma_db);
  if (!(r.rssi_sigma_db >= 0.0)) y.fail("sigma_db", "must be >= 0");
  y.finish();
}

void loadWalkers(const YamlParams& y, RobotSimulatorParams& r)
{
  y.get("give_way", r.walkers_give_way);
  GivingWayParams& w = r.walkers;
  y.get("pass_gap_m", w.pass_gap_m);
  y.get("squeeze_gap_m", w.squeeze_gap_m);
  y.get("heed_ahead_m", w.heed_ahead_m);
  y.get("side_speed_mps", w.side_speed_mps);
  y.get("wait_gap_m", w.wait_gap_m);
  y.get("patience_s", w.patience_s);
  y.get("wall_gap_m", w.wall_gap_m);
  y.finish();
  validateIn(w, y.file());
}

void requirePositive(const YamlParams& y, const std::string& key, double& value)
{
  y.get(key, value);
  if (!(value > 0.0) || !std::isfinite(value)) y.fail(key, "must be a positive number");
}

}  // namespace

SimulatorConfig loadSimulatorConfig(const std::string& path)
{
  const YamlParams y = YamlParams::loadFile(path);
  SimulatorConfig c;
  y.require("world_file", c.world_file);
  c.world_file = y.resolvePath(c.world_file);
  y.require("base_driver_config_file", c.base_driver_config_file);
  c.base_driver_config_file = y.resolvePath(c.base_driver_config_file);
  y.get("seed", c.seed);
  y.get("real_time_factor", c.real_time_factor);
  if (!(c.real_time_factor >= 0.0) || !std::isfinite(c.real_time_factor))
    y.fail("real_time_factor", "must be >= 0 (0: as fast as possible)");
  requirePositive(y, "physics_rate_hz", c.physics_rate_hz);
  requirePositive(y, "ground_truth_rate_hz", c.ground_truth_rate_hz);
  requirePositive(y, "objects_rate_hz", c.objects_rate_hz);
  y.get("map_frame", c.map_frame);
  y.get("odom_frame", c.odom_frame);
  y.get("base_frame", c.base_frame);
  y.get("publish_map_to_odom", c.publish_map_to_odom);
  y.get("device_dir", c.device_dir);
  requirePositive(y, "robot_radius_m", c.robot.robot_radius_m);
  std::set<int> ids;
  for (const YamlParams& a : y.childList("antennas")) {
    SimAntennaFrame f;
    a.require("id", f.id);
    a.require("frame", f.frame);
    a.finish();
    if (f.id < 0 || f.id > 255 || !ids.insert(f.id).second)
      y.fail("antennas", "ids must be distinct, 0-255");
    c.antennas.push_back(f);
  }
  if (c.antennas.empty()) y.fail("antennas", "must list at least one antenna");
  if (y.has("camera")) loadCamera(y.child("camera"), c.camera);
  if (y.has("base")) loadBase(y.child("base"), c.robot.base);
  y.get("encoder_noise_counts", c.robot.amplifier.encoder_noise_counts);
  if (y.has("rfid_truth")) c.robot.rfid.truth = loadRfidTruthParams(y.child("rfid_truth"));
  if (y.has("rssi")) loadRssi(y.child("rssi"), c.robot.rfid);
  if (y.has("walkers")) loadWalkers(y.child("walkers"), c.robot);
  y.finish();

  const BaseDriverConfig driver = loadBaseDriverConfig(c.base_driver_config_file);
  c.robot.base.nominal = driver.controller.drive;
  c.robot.amplifier.protocol = driver.left.amplifier.protocol;
  c.robot.seed = c.seed;
  c.camera.render.seed = static_cast<std::uint32_t>(c.seed);
  c.robot.reader.fitted_antennas.clear();
  for (const SimAntennaFrame& a : c.antennas) c.robot.reader.fitted_antennas.push_back(a.id);
  validateIn(c.robot.base, path);
  validateIn(c.robot.amplifier, path);
  return c;
}

}  // namespace rfid_stereo_nav::core
