// Free space for local obstacle avoidance (paper section 5): corridor strips the robot may use
// and obstacles it must keep out of: the avoidance circle R = r + r_err, and for a standing
// obstacle whose orientation is bounded, its footprint's box grown by r_err too. All
// coordinates in the map frame (REP 103: x forward along the corridor, y left) [m]; times [s]
// from the moment the obstacles were observed. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/nav/topological_map.h"
#include "rfid_stereo_nav/core/nav/waypoint_tracker.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/**
 * A box that holds an obstacle's footprint wherever its orientation may be: centred on the
 * obstacle, |u| <= half_length_m along the direction yaw_rad and |v| <= half_width_m across
 * it [m, rad, map frame]; and how far the centre's position error may move it along each of
 * those axes (twice the standard deviation of the position along the axis) [m]. Half sizes 0:
 * no box, the footprint is bounded by its circumscribed circle alone.
 */
struct FootprintBox
{
  double half_length_m = 0.0, half_width_m = 0.0;
  double yaw_rad = 0.0;
  double error_length_m = 0.0, error_width_m = 0.0;
  bool known() const { return half_length_m > 0.0 && half_width_m > 0.0; }
};

/// An obstacle localized by RFID and stereo (a chair, a table), or a walking person.
struct CircularObstacle
{
  std::string id;
  double x_m = 0.0, y_m = 0.0;        ///< centre at time 0 [m]
  double radius_m = 0.0;              ///< circumscribed radius r [m]
  double position_error_m = 0.0;      ///< position error r_err of the localization [m]
  double vx_mps = 0.0, vy_mps = 0.0;  ///< constant velocity (people; 0 for furniture) [m/s]
  /**
   * Standing obstacles: the box their footprint lies in (footprint_box.h). The region avoided is
   * then the circle R = r + r_err intersected with the box grown by its position errors along
   * its axes: a table along a wall leaves the room its 1.2 x 0.6 m leaves, not that of its
   * 0.67 m circle, and a posterior long along the corridor does not widen it across. Ignored
   * for moving obstacles (people are discs).
   */
  FootprintBox box;

  /// R = r + r_err: the circle the robot's disc must stay out of [m].
  double avoidanceRadius() const { return radius_m + position_error_m; }
  bool moving() const { return vx_mps != 0.0 || vy_mps != 0.0; }
  /// Centre predicted at @p time_s with the constant velocity [m].
  PathPoint centreAt(double time_s) const
  {
    return PathPoint{x_m + vx_mps * time_s, y_m + vy_mps * time_s};
  }
};

/// @p obstacles with the standing ones' r_err (and their boxes' errors) scaled by @p fraction
/// [-] (walkers keep theirs: their error is where they may be).
std::vector<CircularObstacle> withErrorFraction(std::vector<CircularObstacle> obstacles,
                                                double fraction);

/**
 * A stretch of corridor: the rectangle of points within half_width_m of the centre line from-to
 * that project onto it is free; its four edges are walls (the ends too: let strips overlap to
 * join corridors). The free space is the union of the strips.
 */
struct CorridorStrip
{
  PathPoint from, to;         ///< centre line [m]
  double half_width_m = 0.0;  ///< distance from the centre line to the walls [m]
};

/// The topological map's corridors as strips.
std::vector<CorridorStrip> stripsOf(const TopologicalMap& map);

/// Empty when the strips and obstacles are usable, else what is wrong with which element.
std::string checkFreeSpace(const std::vector<CorridorStrip>& strips,
                           const std::vector<CircularObstacle>& obstacles);

/**
 * How far (x, y) lies inside the strips [m]: the largest over the strips of the distance to the
 * strip's nearest edge; negative outside all of them. Where strips overlap this underestimates
 * the distance to the union's boundary, which errs on the safe side.
 */
double wallClearance(double x_m, double y_m, const std::vector<CorridorStrip>& strips);

/// How far (x, y) lies inside the one strip @p strip (negative outside it) [m].
double stripClearance(double x_m, double y_m, const CorridorStrip& strip);

/// Index of the strip (x, y) lies deepest in (the largest stripClearance); 0 for no strips.
std::size_t deepestStrip(double x_m, double y_m, const std::vector<CorridorStrip>& strips);

/// Whether (x, y) [m] lies in the strips' union (wallClearance >= 0): the prior of the tag
/// posteriors (TagTracker::setFreeSpace). The strips are copied.
std::function<bool(double x_m, double y_m)> insideStrips(std::vector<CorridorStrip> strips);

/// The point nearest (@p x_m, @p y_m) that lies at least @p inset_m inside one of the strips
/// (wallClearance >= inset_m): itself when it does [m]. Strips narrower than twice the inset
/// offer their centre line; with no strips, the point itself.
PathPoint nearestFreePoint(double x_m, double y_m, const std::vector<CorridorStrip>& strips,
                           double inset_m = 0.0);

/**
 * Distance from (x, y) to what @p obstacle can cover at @p time_s without its position
 * error: its circle of radius r, intersected with its box when it stands [m] (a lower bound
 * of the distance to the intersection, negative inside).
 */
double footprintDistance(double x_m, double y_m, const CircularObstacle& obstacle, double time_s);

/// Signed distance from (x, y) to @p obstacle's avoidance region at @p time_s: its circle
/// R = r + r_err, intersected with its box grown by the box's errors when it stands [m].
double obstacleClearance(double x_m, double y_m, const CircularObstacle& obstacle, double time_s);

/**
 * Signed distance from (x, y) to every avoidance circle @p obstacle covers while it moves from
 * time @p from_s to @p to_s (a capsule) [m]; obstacleClearance for one that stands.
 */
double sweptObstacleClearance(double x_m, double y_m, const CircularObstacle& obstacle,
                              double from_s, double to_s);

/**
 * Signed distance from the point (x, y) to the nearest wall or avoidance region, the obstacles
 * predicted at @p time_s [m]. The robot's disc of radius r fits where this is >= r.
 */
double clearance(double x_m, double y_m, const std::vector<CorridorStrip>& strips,
                 const std::vector<CircularObstacle>& obstacles, double time_s = 0.0);

/// How a polyline is swept by the robot's disc.
struct SweepParams
{
  double robot_radius_m = 0.25;
  double clearance_margin_m = 0.05;  ///< extra distance kept beyond the disc [m]
  double step_m = 0.01;              ///< sampling along the polyline [m]
  /// The robot reaches a point at start_time_s + (arc length to it) / nominal_speed_mps; moving
  /// obstacles are checked where they are predicted at that time.
  double nominal_speed_mps = 0.4;
  double start_time_s = 0.0;
  /// Moving obstacles are kept clear of over this long either side of that time (not from
  /// before start_time_s) [s]: the robot is slower in turns than nominal, and a walker's
  /// velocity is an estimate. 0: at that time only.
  double time_slack_s = 0.0;

  /// robot_radius_m + clearance_margin_m: the clearance every point must keep [m].
  double required() const { return robot_radius_m + clearance_margin_m; }
  /// Throws ConfigError for non-positive radius, step or speed or a negative margin or slack.
  void validate() const;
};

/// Result of sweeping the disc along a polyline.
struct PathCheck
{
  bool passes = true;  ///< every sample keeps the required clearance
  /// The first obstacle (along the path) that comes too close; empty when none does.
  std::optional<std::size_t> blocking_obstacle;
  /// A wall comes too close (or the path leaves the strips) somewhere.
  bool too_close_to_wall = false;
  double first_violation_arc_m = -1.0;  ///< arc length of the first violation; -1 if none [m]
  double min_clearance_m = 0.0;         ///< smallest clearance() over the samples [m]
};

/// Sweeps the disc along @p path (map frame); an empty path passes. Throws ConfigError for bad
/// @p sweep.
PathCheck checkPath(const std::vector<PathPoint>& path, const std::vector<CorridorStrip>& strips,
                    const std::vector<CircularObstacle>& obstacles, const SweepParams& sweep);

/// Index (into @p obstacles) of the first obstacle along @p path closer than sweep.required().
std::optional<std::size_t> firstBlockingObstacle(const std::vector<PathPoint>& path,
                                                 const std::vector<CorridorStrip>& strips,
                                                 const std::vector<CircularObstacle>& obstacles,
                                                 const SweepParams& sweep);

/// The disc passes along @p path keeping sweep.required() from every wall and obstacle.
bool pathPassesDirectly(const std::vector<PathPoint>& path,
                        const std::vector<CorridorStrip>& strips,
                        const std::vector<CircularObstacle>& obstacles, const SweepParams& sweep);

}  // namespace rfid_stereo_nav::core
