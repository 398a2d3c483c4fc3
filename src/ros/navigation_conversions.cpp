#include "rfid_stereo_nav/ros/navigation_conversions.h"

#include "rfid_stereo_nav/ros/conversions.h"

#include <geometry_msgs/Point.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <utility>

namespace rfid_stereo_nav
{

nav_msgs::Path toPathMsg(const std::vector<core::PathPoint>& points, const std::string& frame,
                         const ros::Time& stamp)
{
  nav_msgs::Path path;
  path.header.frame_id = frame;
  path.header.stamp = stamp;
  double yaw = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i + 1 < points.size()) {
      yaw = std::atan2(points[i + 1].y_m - points[i].y_m, points[i + 1].x_m - points[i].x_m);
    }
    geometry_msgs::PoseStamped p;
    p.header = path.header;
    p.pose = toPoseMsg(points[i].x_m, points[i].y_m, yaw);
    path.poses.push_back(p);
  }
  return path;
}

visualization_msgs::MarkerArray toGraphMarkers(const core::TopologicalMap& map,
                                               const std::vector<int>& route,
                                               const std::string& frame, const ros::Time& stamp)
{
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray out;
  Marker clear;
  clear.action = Marker::DELETEALL;
  out.markers.push_back(clear);
  const std::string ns = "topological_map";
  std::set<std::pair<int, int>> on_route;
  for (std::size_t i = 0; i + 1 < route.size(); ++i) on_route.insert({route[i], route[i + 1]});
  int id = 0;
  for (const core::TopoNode& n : map.nodes()) {
    Marker sphere = makeMarker(ns, id++, Marker::SPHERE, frame, stamp, 0.2f, 0.4f, 0.9f);
    sphere.pose = toPoseMsg(n.x_m, n.y_m, 0.0);
    sphere.scale.x = sphere.scale.y = sphere.scale.z = 0.25;
    out.markers.push_back(sphere);
    Marker label = makeMarker(ns, id++, Marker::TEXT_VIEW_FACING, frame, stamp, 1.0f, 1.0f, 1.0f);
    label.pose = toPoseMsg(n.x_m, n.y_m, 0.0);
    label.pose.position.z = 0.45;
    label.scale.z = 0.3;
    label.text = n.id + " (" + std::to_string(n.number) + ")";
    out.markers.push_back(label);
  }
  for (const core::TopoEdge& e : map.edges()) {
    const core::TopoNode* a = map.node(e.from);
    const core::TopoNode* b = map.node(e.to);
    const bool route_edge = on_route.count({e.from, e.to}) > 0;
    Marker arrow = route_edge
                       ? makeMarker(ns, id++, Marker::ARROW, frame, stamp, 0.1f, 0.9f, 0.2f)
                       : makeMarker(ns, id++, Marker::ARROW, frame, stamp, 0.6f, 0.6f, 0.6f, 0.6f);
    // Both directions of a corridor would overlap: each arrow keeps to its right.
    const double dx = b->x_m - a->x_m, dy = b->y_m - a->y_m, len = std::hypot(dx, dy);
    const double ox = len > 0 ? 0.08 * dy / len : 0.0, oy = len > 0 ? -0.08 * dx / len : 0.0;
    geometry_msgs::Point from, to;
    from.x = a->x_m + ox + 0.15 * dx / len;
    from.y = a->y_m + oy + 0.15 * dy / len;
    to.x = b->x_m + ox - 0.15 * dx / len;
    to.y = b->y_m + oy - 0.15 * dy / len;
    from.z = to.z = 0.05;
    arrow.points = {from, to};
    arrow.scale.x = route_edge ? 0.06 : 0.03;  // shaft diameter
    arrow.scale.y = route_edge ? 0.15 : 0.08;  // head diameter
    arrow.scale.z = 0.15;                      // head length
    out.markers.push_back(arrow);
  }
  return out;
}

visualization_msgs::MarkerArray toAvoidanceMarkers(
    const std::vector<core::CircularObstacle>& obstacles, const std::string& frame,
    const ros::Time& stamp)
{
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray out;
  Marker clear;
  clear.action = Marker::DELETEALL;
  out.markers.push_back(clear);
  int id = 0;
  for (const core::CircularObstacle& o : obstacles) {
    Marker m =
        makeMarker(kAvoidanceNs, id++, Marker::CYLINDER, frame, stamp, 1.0f, 0.5f, 0.0f, 0.3f);
    m.pose = toPoseMsg(o.x_m, o.y_m, 0.0);
    m.scale.x = m.scale.y = 2.0 * o.avoidanceRadius();
    m.scale.z = 0.05;
    out.markers.push_back(m);
    if (!o.moving() && o.box.known()) {
      Marker b =
          makeMarker(kAvoidanceBoxNs, m.id, Marker::CUBE, frame, stamp, 1.0f, 0.3f, 0.0f, 0.4f);
      b.pose = toPoseMsg(o.x_m, o.y_m, o.box.yaw_rad);
      b.scale.x = 2.0 * (o.box.half_length_m + o.box.error_length_m);
      b.scale.y = 2.0 * (o.box.half_width_m + o.box.error_width_m);
      b.scale.z = 0.06;
      out.markers.push_back(b);
    }
    if (!o.moving()) continue;
    Marker v =
        makeMarker(kAvoidanceVelocityNs, m.id, Marker::ARROW, frame, stamp, 1.0f, 0.5f, 0.0f, 0.8f);
    geometry_msgs::Point from, to;
    from.x = o.x_m;
    from.y = o.y_m;
    to.x = o.x_m + o.vx_mps * kAvoidanceVelocityArrowS;
    to.y = o.y_m + o.vy_mps * kAvoidanceVelocityArrowS;
    from.z = to.z = 0.06;
    v.points = {from, to};
    v.scale.x = 0.04;  // shaft diameter
    v.scale.y = 0.10;  // head diameter
    out.markers.push_back(v);
  }
  return out;
}

std::vector<core::CircularObstacle> fromAvoidanceMarkers(
    const visualization_msgs::MarkerArray& markers)
{
  using visualization_msgs::Marker;
  std::vector<core::CircularObstacle> out;
  std::map<int, std::size_t> by_id;
  for (const Marker& m : markers.markers) {
    if (m.action != Marker::ADD || m.ns != kAvoidanceNs || m.type != Marker::CYLINDER) continue;
    core::CircularObstacle o;
    o.id = std::to_string(m.id);
    o.x_m = m.pose.position.x;
    o.y_m = m.pose.position.y;
    o.radius_m = 0.5 * m.scale.x;
    by_id[m.id] = out.size();
    out.push_back(o);
  }
  for (const Marker& m : markers.markers) {
    if (m.action != Marker::ADD || m.ns != kAvoidanceVelocityNs || m.points.size() != 2) continue;
    const auto it = by_id.find(m.id);
    if (it == by_id.end()) continue;
    out[it->second].vx_mps = (m.points[1].x - m.points[0].x) / kAvoidanceVelocityArrowS;
    out[it->second].vy_mps = (m.points[1].y - m.points[0].y) / kAvoidanceVelocityArrowS;
  }
  return out;
}

core::PositionEstimate toPositionEstimate(const geometry_msgs::PoseWithCovariance& p)
{
  return core::PositionEstimate{p.pose.position.x, p.pose.position.y, p.covariance[0],
                                p.covariance[1], p.covariance[7]};
}

GoToNodeFeedback toGoToNodeFeedback(const core::RouteNavigator& navigator,
                                    const mrpt::math::TPose2D& now, const std::string& state)
{
  GoToNodeFeedback feedback;
  feedback.current_node = navigator.currentNode();
  feedback.remaining_route = navigator.remainingNodes();
  feedback.distance_remaining_m = static_cast<float>(navigator.distanceRemaining(now));
  feedback.state = state;
  return feedback;
}

geometry_msgs::Twist toTwistMsg(const core::BodyTwist& twist)
{
  geometry_msgs::Twist cmd;
  cmd.linear.x = twist.linear_mps;
  cmd.angular.z = twist.angular_radps;
  return cmd;
}

std::optional<double> nearFieldAheadM(const sensor_msgs::Range& range,
                                      const std::string& base_frame, std::string* why)
{
  if (range.header.frame_id != base_frame) {
    *why = "in frame '" + range.header.frame_id + "': give it in " + base_frame;
    return std::nullopt;
  }
  if (std::isnan(range.range)) {
    *why = "range is NaN";
    return std::nullopt;
  }
  if (range.range == -std::numeric_limits<float>::infinity())
    return static_cast<double>(range.min_range);
  return static_cast<double>(range.range);
}

}  // namespace rfid_stereo_nav
