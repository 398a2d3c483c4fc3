// The CSV exchange format of inventory cycles: header `t,x,y,yaw,tag_id,seen`, one row per tag
// per cycle; x, y [m], yaw [rad] of the (single) antenna in the map frame; seen 0/1.
#pragma once

#include "rfid_stereo_nav/core/rfid/tag_tracker.h"

#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/**
 * Reads cycles from @p in: rows with equal t form one cycle of antenna 0 (rows must be in
 * time order; a row with seen = 0 records that the cycle happened). Throws ConfigError
 * naming @p source and the line for a malformed row; rows with non-finite numbers are kept
 * (the tracker counts and drops them).
 */
std::vector<InventoryCycle> readCyclesCsv(std::istream& in, const std::string& source);

/// Writes @p cycles: one row per (cycle, tag of @p tag_ids), seen from the cycle's reads.
void writeCyclesCsv(std::ostream& out, const std::vector<InventoryCycle>& cycles,
                    const std::vector<std::string>& tag_ids);

}  // namespace rfid_stereo_nav::core
