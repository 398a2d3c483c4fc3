// One OMPL query of the local planner: a forward-only path of bounded curvature (Dubins)
// between two poses that keeps clear of walls and obstacles. Map frame (REP 103) [m, rad].
#pragma once

#include "rfid_stereo_nav/core/planning/avoidance_geometry.h"
#include "rfid_stereo_nav/core/planning/local_planner.h"

#include <mrpt/math/TPose2D.h>

#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// OMPL checks a motion at discrete states; a state must keep this much more than
/// robot_radius_m + clearance_margin_m, so that the chords between them (and between the
/// returned poses) stay clear too. A start with less is no start for the search [m].
constexpr double kDubinsClearancePadM = 0.01;

/// The rectangle the search samples in (map frame) [m].
struct PlanningBox
{
  double min_x_m = 0.0, min_y_m = 0.0, max_x_m = 0.0, max_y_m = 0.0;
};

struct DubinsSegment
{
  bool found = false;  ///< an exact solution was found within the budget
  /// Poses from @p from to @p to, about params.interpolation_step_m apart; empty if !found.
  std::vector<mrpt::math::TPose2D> poses;
  std::string detail;  ///< why nothing was found
};

/**
 * Plans from @p from to @p to in an OMPL SE(2) space whose motions are Dubins curves
 * (turning_radius_m, dubins_curve.h) bounded by @p box with RRT (one forward tree), then
 * shortens the path, all within @p time_budget_s of wall-clock time. A state is valid when its
 * clearance (walls, obstacles) is at least robot_radius_m + clearance_margin_m plus a small pad
 * for the checks' discretisation; a moving obstacle counts with the capsule it sweeps over
 * [t, t + prediction_slack_s], t the earliest time the robot can be there (@p start_time_s +
 * straight-line distance / nominal_speed_mps). The caller verifies the result.
 */
DubinsSegment planDubinsSegment(const mrpt::math::TPose2D& from, const mrpt::math::TPose2D& to,
                                double start_time_s, double time_budget_s, const PlanningBox& box,
                                const std::vector<CorridorStrip>& strips,
                                const std::vector<CircularObstacle>& obstacles,
                                const LocalPlannerParams& params);

}  // namespace rfid_stereo_nav::core
