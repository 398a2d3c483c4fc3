// The box an obstacle's footprint (its sides from the tag's memory) lies in when its
// orientation is bounded: by a stereo fit of its yaw, or by the walls it stands between. The
// local avoidance keeps out of that box grown by r_err as well as out of the circle
// R = r + r_err (avoidance_geometry.h). Map frame [m, rad]. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/planning/avoidance_geometry.h"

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

/**
 * The box that holds a footprint of half sizes @p half_length_m x @p half_width_m [m] centred
 * within @p offset_m (its r_err) of (@p x_m, @p y_m), at every orientation at which it can
 * stand inside the strips: a table whose centre is 0.4 m from a wall can only stand nearly
 * along it. Oriented along the strip the centre lies deepest in; no box when the footprint
 * fits at every orientation (then its circle bounds it as tightly). An orientation is ruled
 * out only when a corner of the footprint lies further than @p offset_m outside every strip
 * (sampled every degree, with the room and the reach half a degree adds).
 */
FootprintBox footprintBetweenWalls(double half_length_m, double half_width_m, double x_m,
                                   double y_m, double offset_m,
                                   const std::vector<CorridorStrip>& strips);

}  // namespace rfid_stereo_nav::core
