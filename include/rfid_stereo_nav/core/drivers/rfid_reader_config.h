// The RFID reader driver's configuration file (launch/config/rfid_reader.yaml).
#pragma once

#include "rfid_stereo_nav/core/drivers/rfid_reader.h"

#include <string>

namespace rfid_stereo_nav::core
{

struct RfidReaderDriverConfig
{
  RfidReaderParams reader;
  /// Inventory cycles per second [Hz]; a cycle that takes longer delays the next one.
  double cycle_rate_hz = 10.0;
  /// frame_id of the published cycles: the frame the antenna frames are fixed to.
  std::string frame_id = "base_link";
  int baud = 38400;
  /// Reconnection after the line is lost: waits from reconnect_initial_s doubling up to
  /// reconnect_max_s [s]; the line counts as lost after this many failed cycles in a row.
  double reconnect_initial_s = 0.5;
  double reconnect_max_s = 8.0;
  int max_consecutive_failures = 5;
};

/// Loads and validates @p path; throws ConfigError naming the file and the key.
RfidReaderDriverConfig loadRfidReaderConfig(const std::string& path);

}  // namespace rfid_stereo_nav::core
