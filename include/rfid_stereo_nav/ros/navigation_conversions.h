// Conversions between the core navigation types (topological map, routes, paths) and ROS
// messages for rviz.
#pragma once

#include "rfid_stereo_nav/core/nav/topological_map.h"
#include "rfid_stereo_nav/core/nav/waypoint_tracker.h"
#include "rfid_stereo_nav/core/planning/avoidance_supervisor.h"

#include <geometry_msgs/PoseWithCovariance.h>

#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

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

/**
 * What the robot avoids, in @p frame, namespace "avoidance": a flat orange disc of radius
 * R = r + r_err per obstacle (walkers where predicted). Starts with a DELETEALL.
 */
visualization_msgs::MarkerArray toAvoidanceMarkers(
    const std::vector<core::CircularObstacle>& obstacles, const std::string& frame,
    const ros::Time& stamp);

/// The planar position and its 2x2 covariance [m, m^2] of @p pose.
core::PositionEstimate toPositionEstimate(const geometry_msgs::PoseWithCovariance& pose);

}  // namespace rfid_stereo_nav
