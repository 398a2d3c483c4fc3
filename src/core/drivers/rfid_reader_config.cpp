#include "rfid_stereo_nav/core/drivers/rfid_reader_config.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/drivers/serial_port.h"

namespace rfid_stereo_nav::core
{

RfidReaderDriverConfig loadRfidReaderConfig(const std::string& path)
{
  const YamlParams y = YamlParams::loadFile(path);
  RfidReaderDriverConfig c;
  RfidReaderParams& r = c.reader;
  y.get("codec", r.codec);
  if (y.has("antennas")) {
    r.antennas.clear();
    for (const double a : y.requireNumbers("antennas")) r.antennas.push_back(static_cast<int>(a));
  }
  y.get("cycle_timeout_s", r.cycle_timeout_s);
  y.get("memory_timeout_s", r.memory_timeout_s);
  y.get("retries", r.retries);
  y.get("read_memory_on_first_sight", r.read_memory_on_first_sight);
  y.get("cycle_rate_hz", c.cycle_rate_hz);
  y.get("frame_id", c.frame_id);
  y.get("baud", c.baud);
  y.get("reconnect_initial_s", c.reconnect_initial_s);
  y.get("reconnect_max_s", c.reconnect_max_s);
  y.get("max_consecutive_failures", c.max_consecutive_failures);
  validateIn(r, path);
  if (!(c.cycle_rate_hz > 0.0 && c.cycle_rate_hz <= 100.0)) {
    y.fail("cycle_rate_hz", "must be in (0, 100]");
  }
  if (c.frame_id.empty()) y.fail("frame_id", "must not be empty");
  if (!supportedBaud(c.baud)) y.fail("baud", "is not a supported rate");
  if (!(c.reconnect_initial_s > 0.0) || !(c.reconnect_max_s >= c.reconnect_initial_s)) {
    y.fail("reconnect_initial_s", "needs 0 < reconnect_initial_s <= reconnect_max_s");
  }
  if (c.max_consecutive_failures < 1) y.fail("max_consecutive_failures", "must be >= 1");
  y.finish();
  return c;
}

}  // namespace rfid_stereo_nav::core
