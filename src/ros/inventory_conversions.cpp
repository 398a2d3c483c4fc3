#include "rfid_stereo_nav/ros/inventory_conversions.h"

#include "rfid_stereo_nav/ros/conversions.h"

#include <tf2/exceptions.h>

#include <algorithm>

namespace rfid_stereo_nav
{
namespace
{

/// One reading of the message from a tracker read or a reader driver read (same fields).
template <class Read>
RfidReading readingOf(const Read& r)
{
  RfidReading reading;
  reading.tag_id = r.tag_id;
  reading.antenna = static_cast<std::uint8_t>(r.antenna);
  reading.rssi_valid = r.rssi_valid;
  reading.rssi_dbm = static_cast<float>(r.rssi_dbm);
  reading.memory = r.memory;
  return reading;
}

}  // namespace

AntennaLookup lookupAntennas(const tf2::BufferCore& tf, const core::TagLocalizerConfig& config,
                             const RfidInventory& msg)
{
  AntennaLookup out;
  for (const std::uint8_t id : msg.antennas) {
    const auto it = std::find_if(config.antennas.begin(), config.antennas.end(),
                                 [&](const core::AntennaConfig& a) { return a.id == id; });
    if (it == config.antennas.end()) {
      out.antennas.push_back(core::CycleAntenna{id, mrpt::math::TPose2D()});
      continue;
    }
    try {
      const geometry_msgs::TransformStamped t =
          tf.lookupTransform(config.map_frame, it->frame, msg.header.stamp);
      out.antennas.push_back(core::CycleAntenna{id, toPose2D(t.transform)});
    } catch (const tf2::TransformException& e) {
      out.missing_tf.push_back(id);
      out.problems.push_back("no transform " + config.map_frame + " <- " + it->frame + " at " +
                             std::to_string(msg.header.stamp.toSec()) + " s: " + e.what());
    }
  }
  return out;
}

core::InventoryCycle toCycle(const RfidInventory& msg, std::vector<core::CycleAntenna> antennas)
{
  core::InventoryCycle c;
  c.stamp_s = msg.header.stamp.toSec();
  c.antennas = std::move(antennas);
  c.reads.reserve(msg.readings.size());
  for (const RfidReading& r : msg.readings) {
    core::TagRead read;
    read.tag_id = r.tag_id;
    read.antenna = r.antenna;
    read.rssi_valid = r.rssi_valid;
    read.rssi_dbm = r.rssi_dbm;
    read.memory = r.memory;
    c.reads.push_back(std::move(read));
  }
  return c;
}

RfidInventory toMsg(const core::InventoryCycle& cycle, const std::string& frame_id,
                    double cycle_duration_s)
{
  RfidInventory m;
  m.header.stamp = ros::Time(cycle.stamp_s);
  m.header.frame_id = frame_id;
  m.cycle_duration_s = static_cast<float>(cycle_duration_s);
  for (const core::CycleAntenna& a : cycle.antennas) {
    m.antennas.push_back(static_cast<std::uint8_t>(a.antenna));
  }
  for (const core::TagRead& r : cycle.reads) m.readings.push_back(readingOf(r));
  return m;
}

RfidInventory toMsg(const core::RfidCycle& cycle, const std::string& frame_id,
                    const ros::Time& stamp)
{
  RfidInventory m;
  m.header.stamp = stamp;
  m.header.frame_id = frame_id;
  m.cycle_duration_s = static_cast<float>(cycle.duration_s);
  for (const int a : cycle.antennas) m.antennas.push_back(static_cast<std::uint8_t>(a));
  for (const core::RfidTagRead& r : cycle.reads) m.readings.push_back(readingOf(r));
  return m;
}

std::map<std::string, core::TagDescription> describedTags(const RfidInventory& msg)
{
  std::map<std::string, core::TagDescription> out;
  for (const RfidReading& r : msg.readings) {
    core::TagDescription d;
    if (!r.memory.empty() && core::decodeTagMemory(r.memory, d) == core::TagMemoryStatus::kOk)
      out[r.tag_id] = d;
  }
  return out;
}

}  // namespace rfid_stereo_nav
