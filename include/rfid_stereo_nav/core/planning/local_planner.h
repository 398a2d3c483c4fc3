// Local avoidance (paper section 5): if the route does not pass an obstacle's avoidance circle
// (R = r + r_err) directly, plan a route around it for the non-holonomic robot with OMPL
// (Dubins curves: forward only, bounded curvature), rejoin the global route beyond it, and
// never hand out a path that collides. Map frame (REP 103) [m, rad]; times [s] from the moment
// the obstacles were observed. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/nav/waypoint_tracker.h"
#include "rfid_stereo_nav/core/planning/avoidance_geometry.h"

#include <mrpt/math/TPose2D.h>

#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

struct LocalPlannerParams
{
  double robot_radius_m = 0.25;      ///< the robot's disc [m]
  double clearance_margin_m = 0.05;  ///< kept beyond the disc from walls and circles [m]
  double turning_radius_m = 0.3;     ///< smallest radius of the Dubins curves [m]
  /// Wall-clock budget of one local plan (search plus shortening) [s].
  double planning_time_s = 0.04;
  /**
   * Work budget of each OMPL search, on top of planning_time_s: the search stops after this
   * many RRT iterations and the shortening after as many of its steps, or at planning_time_s,
   * whichever comes first (0: at planning_time_s alone). The evaluation sets it with a
   * wall-clock budget it never reaches, so that a run repeats exactly however busy the machine
   * is; on the robot the wall clock is what bounds the control loop.
   */
  unsigned planning_iterations = 0;
  /// The local route rejoins the global one this far past the avoidance circle [m].
  double rejoin_distance_m = 1.0;
  double interpolation_step_m = 0.05;  ///< spacing of the returned local poses [m]
  /// Speed assumed to predict when the robot reaches a point (moving obstacles) [m/s].
  double nominal_speed_mps = 0.4;
  /**
   * While planning, a moving obstacle is kept out of the whole capsule it sweeps from the
   * earliest time the robot can reach the state (straight-line distance / nominal speed) to
   * that time plus this slack [s]; the result is then verified at its exact arrival times.
   */
  double prediction_slack_s = 2.0;
  /**
   * Every path handed out, and every check of the path ahead, keeps moving obstacles clear
   * over this long either side of the arrival time at nominal_speed_mps [s]: the robot is
   * slower in turns and ramps, and a walker's velocity is an estimate from two sightings.
   */
  double timing_slack_s = 1.0;
  /**
   * Seed of the search's random samples, used on every call. OMPL's process-wide generator
   * (which the path shortening draws from) accepts one seed per process, before any generator
   * exists: the first plan sets it to this value (ompl::RNG::setSeed, once) and later values
   * are ignored there. So plans repeat exactly only for the same sequence of calls in a fresh
   * process, and only when no time limit cuts the search or the shortening short.
   */
  unsigned seed = 1;

  /// Throws ConfigError naming the bad field (non-positive sizes, times, speeds, step).
  void validate() const;
  /// The sweep (radius, margin, speed) these parameters imply, sampled every @p step_m.
  SweepParams sweep(double step_m = 0.01) const;
};

struct LocalPlanResult
{
  enum Status
  {
    kDirect,            ///< the route passes every obstacle: path is the route itself
    kPlanned,           ///< path goes around the blocking obstacle(s) and rejoins the route
    kNoRoute,           ///< no safe route found in time: stop (path empty)
    kStartInCollision,  ///< the start pose lacks the required clearance (path empty)
    kGoalInCollision,   ///< the route's end lacks the required clearance (path empty)
    kBadInput,          ///< empty route, non-finite values, bad strips or obstacles (path empty)
  };
  Status status = kBadInput;
  /**
   * Poses to follow from the start (map frame; phi along the direction of travel): the local
   * route every interpolation_step_m, then the global route's vertices after the rejoin point.
   * Every point of it keeps robot_radius_m + clearance_margin_m from walls and obstacles
   * (moving ones where predicted when the robot gets there at nominal_speed_mps).
   */
  std::vector<mrpt::math::TPose2D> path;
  double min_clearance_m = 0.0;  ///< smallest clearance() along path (see avoidance_geometry.h)
  double planning_time_s = 0.0;  ///< wall-clock time spent [s]
  std::string detail;            ///< why, for a status other than kDirect / kPlanned
};

/// "direct", "planned", "no_route", "start_in_collision", "goal_in_collision", "bad_input".
const char* toString(LocalPlanResult::Status status);

/**
 * The path from @p start along @p route (the global route from the current position on, map
 * frame) that keeps clear of @p obstacles inside @p strips. The route is followed directly when
 * it passes; otherwise around each blocking obstacle in turn a Dubins route is planned (OMPL
 * RRT, shortened, time-bounded) to a rejoin point rejoin_distance_m past its avoidance
 * circle (moved further along while that point is blocked). Call again with new obstacle
 * positions to replan (people walk). Throws ConfigError for bad @p params only.
 */
LocalPlanResult planAroundObstacles(const mrpt::math::TPose2D& start,
                                    const std::vector<PathPoint>& route,
                                    const std::vector<CorridorStrip>& strips,
                                    const std::vector<CircularObstacle>& obstacles,
                                    const LocalPlannerParams& params);

/// A plan, and how much of the obstacles' position errors it keeps clear of.
struct MarginPlanResult
{
  LocalPlanResult plan;
  /// The fraction of each standing obstacle's r_err the plan respects: 1 = R = r + r_err as
  /// the paper, less when the full circles close the corridor (0: r alone) [-].
  double error_fraction = 1.0;
  /// Obstacles whose circle held the robot's own position even at r alone, shrunk to leave
  /// it its clearance (their estimate is off: the robot stands there).
  std::vector<std::string> shrunk_at_start;
  /// The robot stood nearer a wall than robot_radius_m + clearance_margin_m: the plan keeps
  /// the smaller margin it had.
  bool reduced_wall_margin = false;
  /**
   * No route (kNoRoute) and the passage is truly too narrow: even the footprint without its
   * error leaves the robot's disc and margins no gap beside the first standing obstacle on the
   * route ("too narrow: the widest gap beside 'table' is 0.52 m, the robot needs 0.60 m");
   * also leads plan.detail. Empty otherwise.
   */
  std::string too_narrow;
};

/**
 * planAroundObstacles() with R = r + r_err; when that finds no route, again with the standing
 * obstacles' r_err scaled by each of @p fractions in turn (descending, e.g. 0.75 0.5 0.25 0):
 * a Bayes posterior right after the first reads is wide, and its 2-sigma circle can close a
 * corridor the obstacle itself leaves open (or hold the robot or the route's end). Then the
 * robot passes where the estimate leaves most room. Walkers keep their whole circles: their
 * error is where they may be. A start still inside a standing obstacle's circle at r alone
 * shrinks that circle to leave it its clearance; a start nearer a wall than the margin (not
 * touching it) plans with the margin it has. Bad input is returned at once.
 */
MarginPlanResult planWithLargestMargin(
    const mrpt::math::TPose2D& start, const std::vector<PathPoint>& route,
    const std::vector<CorridorStrip>& strips, const std::vector<CircularObstacle>& obstacles,
    const LocalPlannerParams& params,
    const std::vector<double>& fractions = {0.75, 0.5, 0.25, 0.0});

/**
 * The widest gap beside @p obstacle across the strip its centre lies deepest in: twice the
 * largest clearance() (walls, @p obstacles as they are at time 0) on the line through its
 * centre across that strip [m]; a disc fits through where this exceeds its diameter.
 */
double passageWidthBeside(const CircularObstacle& obstacle,
                          const std::vector<CorridorStrip>& strips,
                          const std::vector<CircularObstacle>& obstacles);

/**
 * Whether @p remaining_path (the part of a plan still ahead, its first pose where the robot is
 * now) still keeps the required clearance from @p obstacles as now observed; false means
 * replan. Throws ConfigError for bad @p params.
 */
bool stillValid(const std::vector<mrpt::math::TPose2D>& remaining_path,
                const std::vector<CircularObstacle>& obstacles,
                const std::vector<CorridorStrip>& strips, const LocalPlannerParams& params);

/// The positions of @p poses, for WaypointTracker.
std::vector<PathPoint> toPathPoints(const std::vector<mrpt::math::TPose2D>& poses);

}  // namespace rfid_stereo_nav::core
