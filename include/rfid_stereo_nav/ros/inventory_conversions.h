// RfidInventory messages <-> core inventory cycles, with the antenna poses from TF.
#pragma once

#include "rfid_stereo_nav/core/drivers/rfid_reader.h"
#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/rfid/tracker_config.h"

#include <rfid_stereo_nav/RfidInventory.h>
#include <tf2/buffer_core.h>

#include <map>
#include <string>
#include <vector>

namespace rfid_stereo_nav
{

/// The antennas of one cycle with their map-frame poses, and what could not be resolved.
struct AntennaLookup
{
  /// Antennas with a pose; antennas without a configured frame are passed on (pose 0) for
  /// the tracker to count as unknown.
  std::vector<core::CycleAntenna> antennas;
  /// Configured antennas whose transform to the map frame was not available at the stamp.
  std::vector<int> missing_tf;
  /// One message per missing transform (names the frames and the stamp).
  std::vector<std::string> problems;
};

/// Looks up map_frame <- antenna frame at the message's stamp for every antenna it lists.
AntennaLookup lookupAntennas(const tf2::BufferCore& tf, const core::TagLocalizerConfig& config,
                             const RfidInventory& msg);

/// The core cycle of @p msg with the given antenna poses.
core::InventoryCycle toCycle(const RfidInventory& msg, std::vector<core::CycleAntenna> antennas);

/// The message of @p cycle (antenna poses are not part of it: they come from TF).
RfidInventory toMsg(const core::InventoryCycle& cycle, const std::string& frame_id,
                    double cycle_duration_s);

/// The message of a cycle the reader driver ran, stamped @p stamp (the end of the cycle).
RfidInventory toMsg(const core::RfidCycle& cycle, const std::string& frame_id,
                    const ros::Time& stamp);

/// The descriptions of the tags whose memory @p msg holds and that decode, by tag id (a tag
/// read without its memory, or with memory that does not decode, is left out).
std::map<std::string, core::TagDescription> describedTags(const RfidInventory& msg);

}  // namespace rfid_stereo_nav
