// Drives a route of the topological map: the shortest route from the node nearest the robot to
// a goal node, followed with the pure-pursuit tracker through the nodes' positions, with the
// progress a user wants to see (the last node passed, the nodes still ahead, the distance
// left). A detour (a local route around an obstacle, from the avoidance) can replace the part
// of the route ahead until it rejoins it. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/base/diff_drive.h"
#include "rfid_stereo_nav/core/nav/topological_map.h"
#include "rfid_stereo_nav/core/nav/waypoint_tracker.h"

#include <mrpt/math/TPose2D.h>

#include <memory>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

struct RouteNavigatorParams
{
  WaypointTrackerParams tracker;
  /// A route starts from the node nearest the robot, which must be at most this far [m].
  double max_start_distance_m = 3.0;
  /// A node counts as passed once the robot has crossed the line through the node square to
  /// the route, at most this far from the node (a detour passes beside it) [m].
  double node_pass_distance_m = 1.5;
  /**
   * Off the route (after a detour, or on a spot beside it), the robot rejoins it this far
   * ahead of where it stands beside it, measured along the route, past nodes where the route
   * runs straight on (kStraightOnRad) [m]. Heading for the next node instead turns the robot
   * across the corridor, up to 40 deg near the node, and its camera (43 deg of view) then no
   * longer sees the corridor ahead, where walkers come from.
   */
  double rejoin_distance_m = 3.0;

  /// Throws ConfigError for non-positive distances or bad tracker parameters.
  void validate() const;
};

enum class RouteStatus
{
  kOk,
  kUnknownGoal,   ///< the goal id is no node of the map
  kNoNearbyNode,  ///< no node within max_start_distance_m of the robot: it is lost
  kUnreachable,   ///< no edges lead from the start node to the goal
};

const char* toString(RouteStatus status);

class RouteNavigator
{
 public:
  /// Throws ConfigError for bad @p params.
  RouteNavigator(TopologicalMap map, const RouteNavigatorParams& params);

  /**
   * Plans the shortest route to @p goal_id from the node nearest @p pose (base_link in the map
   * frame) and starts following it. On any status but kOk nothing is followed and @p detail
   * (if given) says why, naming the nodes.
   */
  RouteStatus start(const std::string& goal_id, const mrpt::math::TPose2D& pose,
                    std::string* detail = nullptr);
  /// Stops following; step() then commands zero.
  void cancel();

  /// The body twist to follow the route from @p pose; zero when idle or arrived.
  BodyTwist step(const mrpt::math::TPose2D& pose);

  /**
   * Follows @p detour (map frame, from near the robot to a point on the route) and then the
   * rest of the route from the node after the detour's end. Ignored when idle.
   */
  void followDetour(const std::vector<PathPoint>& detour);
  /// Leaves a detour: follows the route again from @p pose through the nodes ahead.
  void followRoute(const mrpt::math::TPose2D& pose);
  bool onDetour() const { return on_detour_; }

  bool active() const { return tracker_ != nullptr && !arrived_; }
  bool arrived() const { return arrived_; }
  const TopologicalMap& map() const { return map_; }

  /// The route's node numbers, start and goal included; empty before start().
  const std::vector<int>& route() const { return route_; }
  /// The id of the last node passed (the start node at first); empty before start().
  std::string currentNode() const;
  /// The ids of the nodes still ahead, the goal last.
  std::vector<std::string> remainingNodes() const;
  /// The polyline the tracker follows (map frame): where the robot started (or the detour),
  /// then the nodes ahead.
  const std::vector<PathPoint>& path() const { return path_; }
  /// What is left of path() ahead of @p pose: the robot's position, then the points ahead.
  std::vector<PathPoint> remainingPath(const mrpt::math::TPose2D& pose) const;
  /// The route ahead regardless of any detour (what a detour must rejoin): the robot's
  /// position, the point rejoin_distance_m along the route ahead of its foot on the route
  /// (at most the next node where the route bends by more than kStraightOnRad), then the
  /// route's points after it.
  std::vector<PathPoint> remainingRoute(const mrpt::math::TPose2D& pose) const;
  /// A node where the route turns by at most this runs straight on: rejoining may pass it.
  static constexpr double kStraightOnRad = 0.2;
  /// Length of remainingPath(@p pose) [m].
  double distanceRemaining(const mrpt::math::TPose2D& pose) const;

 private:
  void updatePassedNodes(const mrpt::math::TPose2D& pose);
  PathPoint nodePoint(std::size_t route_index) const;
  /// The point of route_points_ before node @p route_index (the previous node or a via point).
  PathPoint approachPoint(std::size_t route_index) const;

  TopologicalMap map_;
  RouteNavigatorParams params_;
  std::vector<int> route_;
  std::vector<PathPoint> route_points_;  // the route's nodes with the edges' via points
  std::vector<std::size_t> node_point_;  // per route_ index: its index in route_points_
  std::size_t next_node_ = 0;            // index into route_ of the next node to pass
  std::vector<PathPoint> path_;
  std::unique_ptr<WaypointTracker> tracker_;
  bool arrived_ = false;
  bool on_detour_ = false;
};

}  // namespace rfid_stereo_nav::core
