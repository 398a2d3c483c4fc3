// Conversions between the core navigation types (topological map, routes, paths) and ROS
// messages for rviz.
#pragma once

#include "rfid_stereo_nav/core/nav/topological_map.h"
#include "rfid_stereo_nav/core/nav/waypoint_tracker.h"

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

}  // namespace rfid_stereo_nav
