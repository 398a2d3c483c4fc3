// Distances between a point and what stands in a simulated world (walls, obstacle footprints,
// people): the evaluator's clearance metric, and the room walkers have to give way. All points
// in the map frame [m].
#pragma once

#include "rfid_stereo_nav/core/sim/world.h"

#include <limits>
#include <string>

namespace rfid_stereo_nav::core
{

/// Distance from @p p to the segment @p a - @p b [m]; a degenerate segment is its point.
double pointSegmentDistance(const Point2& p, const Point2& a, const Point2& b);

/// Signed distance from @p p to a circle of @p radius_m around @p centre [m]: negative inside.
double pointCircleDistance(const Point2& p, const Point2& centre, double radius_m);

/**
 * Signed distance from @p p to a rectangle centred at @p centre, rotated by @p yaw_rad, with
 * side @p length_m along its own x axis and @p width_m along its y axis [m]: negative inside
 * (minus the distance to the nearest side).
 */
double pointRectangleDistance(const Point2& p, const Point2& centre, double yaw_rad,
                              double length_m, double width_m);

/**
 * Signed distance from @p p to the footprint of @p obstacle [m]: its rectangle
 * (footprint_length_m x footprint_width_m at its pose) when both sides are positive, else the
 * circle of description.radius_m around it.
 */
double obstacleDistance(const Point2& p, const WorldObstacle& obstacle);

enum class ClearanceTarget
{
  kNone,
  kWall,
  kObstacle,
  kPerson,
};

/// "none", "wall", "obstacle", "person".
const char* toString(ClearanceTarget target);

/// The nearest thing to a point, and how far its surface is.
struct NearestThing
{
  /// Signed distance from the point to the thing's surface [m] (negative: inside it).
  double distance_m = std::numeric_limits<double>::infinity();
  ClearanceTarget target = ClearanceTarget::kNone;
  /// Obstacle or person id of the world file; walls: "walls[i]", i their index in the file.
  std::string id;
};

/// The nearest wall or obstacle of @p world to @p p; kNone and +inf when the world has neither.
NearestThing nearestStatic(const World& world, const Point2& p);

}  // namespace rfid_stereo_nav::core
