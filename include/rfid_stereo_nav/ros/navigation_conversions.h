// Conversions between the core navigation types (topological map, routes, paths) and ROS
// messages for rviz.
#pragma once

#include "rfid_stereo_nav/GoToNodeFeedback.h"
#include "rfid_stereo_nav/core/base/diff_drive.h"
#include "rfid_stereo_nav/core/nav/route_navigator.h"
#include "rfid_stereo_nav/core/nav/topological_map.h"
#include "rfid_stereo_nav/core/nav/waypoint_tracker.h"
#include "rfid_stereo_nav/core/planning/avoidance_supervisor.h"

#include <geometry_msgs/PoseWithCovariance.h>
#include <geometry_msgs/Twist.h>

#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <sensor_msgs/Range.h>
#include <visualization_msgs/MarkerArray.h>

#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav
{

/// A polyline as a Path in @p frame [m]; each pose faces along its segment (the last one along
/// the segment before it).
nav_msgs::Path toPathMsg(const std::vector<core::PathPoint>& points, const std::string& frame,
                         const ros::Time& stamp);

/**
 * The topological map in @p frame, namespace "topological_map": a sphere and a label ("B (2)")
 * per node, and an arrow per directed edge: grey, or green for the edges of @p route (node
 * numbers in order).
 * Starts with a DELETEALL so that a shorter route leaves no stale markers.
 */
visualization_msgs::MarkerArray toGraphMarkers(const core::TopologicalMap& map,
                                               const std::vector<int>& route,
                                               const std::string& frame, const ros::Time& stamp);

/// Namespaces of toAvoidanceMarkers: the discs, the arrows of the moving ones, the boxes of
/// the standing ones whose orientation is bounded.
inline constexpr const char* kAvoidanceNs = "avoidance";
inline constexpr const char* kAvoidanceVelocityNs = "avoidance_velocity";
inline constexpr const char* kAvoidanceBoxNs = "avoidance_box";
/// A moving obstacle's arrow ends where it is predicted this long after the stamp [s].
inline constexpr double kAvoidanceVelocityArrowS = 1.0;

/**
 * What the robot avoids, in @p frame: namespace "avoidance", a flat orange disc of radius
 * R = r + r_err per obstacle (walkers where predicted at @p stamp); namespace
 * "avoidance_velocity", for each one that moves, an arrow (same marker id as its disc) from its
 * centre to where it is predicted kAvoidanceVelocityArrowS later; namespace "avoidance_box",
 * for a standing one with a footprint box, that box grown by its errors (same id; the region
 * avoided is where disc and box overlap). Starts with a DELETEALL.
 */
visualization_msgs::MarkerArray toAvoidanceMarkers(
    const std::vector<core::CircularObstacle>& obstacles, const std::string& frame,
    const ros::Time& stamp);

/// The obstacles of toAvoidanceMarkers' output back: centre, radius_m = R (position_error_m
/// 0), velocity from the arrow; id the marker id. Other markers are skipped.
std::vector<core::CircularObstacle> fromAvoidanceMarkers(
    const visualization_msgs::MarkerArray& markers);

/// The planar position and its 2x2 covariance [m, m^2] of @p pose.
core::PositionEstimate toPositionEstimate(const geometry_msgs::PoseWithCovariance& pose);

/// go_to_node's feedback for a robot at @p now (map frame) on @p navigator's route: the last
/// node passed, the nodes ahead, the distance left [m] and @p state, what it is doing.
GoToNodeFeedback toGoToNodeFeedback(const core::RouteNavigator& navigator,
                                    const mrpt::math::TPose2D& now, const std::string& state);

/// A body-frame command as cmd_vel (REP 103: x forwards [m/s], z up [rad/s]).
geometry_msgs::Twist toTwistMsg(const core::BodyTwist& twist);

/**
 * The near field's distance ahead of base_link [m] from its @p range (REP 117: -inf, something
 * nearer than min_range, reads as min_range; +inf, nothing within max_range, stays +inf).
 * Nothing, with @p why saying why, for a frame other than @p base_frame or a NaN range.
 */
std::optional<double> nearFieldAheadM(const sensor_msgs::Range& range,
                                      const std::string& base_frame, std::string* why);

}  // namespace rfid_stereo_nav
