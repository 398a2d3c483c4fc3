// The box an obstacle's footprint (its sides from the tag's memory) lies in when its
// orientation is bounded: by a stereo fit of its yaw, or by the walls it stands between. The
// local avoidance keeps out of that box grown by the position error along its axes as well as
// out of the circle R = r + r_err (avoidance_geometry.h). Map frame [m, rad]. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/planning/avoidance_geometry.h"
#include "rfid_stereo_nav/core/planning/position_estimate.h"

#include <vector>

namespace rfid_stereo_nav::core
{

/**
 * The box that holds a footprint of half sizes @p half_length_m x @p half_width_m [m] turned
 * by any angle within @p spread_rad of @p yaw_rad (a stereo fit and twice its standard
 * deviation) [rad]; no box when the spread leaves every orientation open.
 */
FootprintBox footprintWithin(double half_length_m, double half_width_m, double yaw_rad,
                             double spread_rad);

/// @p box with the position errors of @p e along its axes (error_length_m, error_width_m).
FootprintBox withPositionError(FootprintBox box, const PositionEstimate& e);

/**
 * The box that holds a footprint of half sizes @p half_length_m x @p half_width_m [m] whose
 * centre is estimated by @p e, at every orientation at which it can stand inside the strips:
 * a table whose centre is 0.4 m from a wall can only stand nearly along it. Oriented along the
 * strip the estimate lies deepest in, with @p e's errors along its axes; no box when the
 * footprint fits at every orientation (then its circle bounds it as tightly). An orientation
 * is ruled out only when a corner of the footprint lies outside the free space wherever
 * within twice its standard deviations the centre truly is: beyond the deepest strip's wall
 * by more than the error across it, and further than r_err outside every other strip (sampled
 * every degree, with the room and the reach half a degree adds).
 */
FootprintBox footprintBetweenWalls(double half_length_m, double half_width_m,
                                   const PositionEstimate& e,
                                   const std::vector<CorridorStrip>& strips);

}  // namespace rfid_stereo_nav::core
