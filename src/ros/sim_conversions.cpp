#include "rfid_stereo_nav/ros/sim_conversions.h"

#include "rfid_stereo_nav/TagEstimate.h"
#include "rfid_stereo_nav/core/sim/scene.h"
#include "rfid_stereo_nav/ros/conversions.h"

#include <cmath>

namespace rfid_stereo_nav
{

namespace
{

GroundTruthObject object(const std::string& id, const std::string& tag_id,
                         const core::TagDescription& d, double x_m, double y_m, double z_m,
                         double yaw_rad)
{
  GroundTruthObject o;
  o.id = id;
  o.tag_id = tag_id;
  o.kind = static_cast<std::uint8_t>(d.kind);
  o.object_class = static_cast<std::uint8_t>(d.object_class);
  o.pose = toPoseMsg(x_m, y_m, yaw_rad);
  o.pose.position.z = z_m;
  o.radius_m = static_cast<float>(d.radius_m);
  return o;
}

}  // namespace

GroundTruthObjectArray toGroundTruthObjects(const core::World& world, double time_s,
                                            const std::string& map_frame, const ros::Time& stamp)
{
  GroundTruthObjectArray a;
  a.header.frame_id = map_frame;
  a.header.stamp = stamp;
  for (const core::WorldLandmarkTag& l : world.landmarks) {
    core::TagDescription d;
    d.kind = core::TagKind::kLandmark;
    d.object_class = core::ObjectClass::kWallLandmark;
    a.objects.push_back(object("node " + l.node + " tag " + std::to_string(l.index), l.tag_id, d,
                               l.x_m, l.y_m, l.z_m, l.facing_rad));
  }
  for (const core::WorldObstacle& o : world.obstacles) {
    a.objects.push_back(object(o.id, o.tag_id, o.description, o.x_m, o.y_m, 0.0, o.yaw_rad));
  }
  for (const core::WorldPerson& p : world.people) {
    const core::Point2 at = core::personPosition(p, time_s);
    a.objects.push_back(
        object(p.id, p.tag_id, p.description, at.x_m, at.y_m, 0.0, core::personHeading(p, time_s)));
  }
  return a;
}

visualization_msgs::MarkerArray toWorldMarkers(const core::World& world, double time_s,
                                               const core::SimBaseState& robot,
                                               double robot_radius_m, const std::string& map_frame,
                                               const ros::Time& stamp)
{
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray a;
  int id = 0;
  for (const core::WorldWall& w : world.walls) {
    Marker m = makeMarker("ground_truth walls", id++, Marker::CUBE, map_frame, stamp, 0.75f, 0.72f,
                          0.68f, 0.9f);
    const double dx = w.to.x_m - w.from.x_m, dy = w.to.y_m - w.from.y_m;
    m.pose =
        toPoseMsg(0.5 * (w.from.x_m + w.to.x_m), 0.5 * (w.from.y_m + w.to.y_m), std::atan2(dy, dx));
    m.pose.position.z = 0.5 * w.height_m;
    m.scale.x = std::hypot(dx, dy);
    m.scale.y = 0.06;
    m.scale.z = w.height_m;
    a.markers.push_back(m);
  }
  for (const core::WorldObstacle& o : world.obstacles) {
    const bool chair = o.description.object_class == core::ObjectClass::kChair;
    Marker m = makeMarker("ground_truth obstacles", id++, Marker::CUBE, map_frame, stamp,
                          chair ? 0.85f : 0.6f, chair ? 0.35f : 0.45f, chair ? 0.25f : 0.25f, 0.8f);
    m.pose = toPoseMsg(o.x_m, o.y_m, o.yaw_rad);
    m.pose.position.z = 0.5 * o.description.height_m;
    m.scale.x = o.description.footprint_length_m;
    m.scale.y = o.description.footprint_width_m;
    m.scale.z = o.description.height_m;
    a.markers.push_back(m);
  }
  for (const core::WorldPerson& p : world.people) {
    Marker m = makeMarker("ground_truth people", id++, Marker::CYLINDER, map_frame, stamp, 0.3f,
                          0.6f, 0.95f, 0.8f);
    const core::Point2 at = core::personPosition(p, time_s);
    m.pose = toPoseMsg(at.x_m, at.y_m, 0.0);
    m.pose.position.z = 0.5 * p.height_m;
    m.scale.x = m.scale.y = 0.45;
    m.scale.z = p.height_m;
    a.markers.push_back(m);
  }
  for (const core::WorldLandmarkTag& l : world.landmarks) {
    Marker m = makeMarker("ground_truth landmark tags", id++, Marker::CUBE, map_frame, stamp, 0.1f,
                          0.1f, 0.1f);
    m.pose = toPoseMsg(l.x_m, l.y_m, l.facing_rad);
    m.pose.position.z = l.z_m;
    m.scale.x = 0.08;
    m.scale.y = m.scale.z = core::kTagSquareM;
    a.markers.push_back(m);
  }
  Marker disc = makeMarker("ground_truth robot", id++, Marker::CYLINDER, map_frame, stamp, 0.95f,
                           0.85f, 0.2f, 0.5f);
  disc.pose = toPoseMsg(robot.pose.x, robot.pose.y, robot.pose.phi);
  disc.pose.position.z = 0.05;
  disc.scale.x = disc.scale.y = 2.0 * robot_radius_m;
  disc.scale.z = 0.1;
  a.markers.push_back(disc);
  Marker heading =
      makeMarker("ground_truth robot", id++, Marker::ARROW, map_frame, stamp, 0.95f, 0.85f, 0.2f);
  heading.pose = disc.pose;
  heading.pose.position.z = 0.12;
  heading.scale.x = robot_radius_m * 1.3;
  heading.scale.y = heading.scale.z = 0.06;
  a.markers.push_back(heading);
  return a;
}

std::vector<geometry_msgs::TransformStamped> toGroundTruthTransforms(
    const GroundTruthObjectArray& objects)
{
  std::vector<geometry_msgs::TransformStamped> frames;
  for (const GroundTruthObject& o : objects.objects) {
    geometry_msgs::TransformStamped f;
    f.header = objects.header;
    f.child_frame_id = "ground_truth/" + rosNameForTag(o.tag_id);
    f.transform.translation.x = o.pose.position.x;
    f.transform.translation.y = o.pose.position.y;
    f.transform.translation.z = o.pose.position.z;
    f.transform.rotation = o.pose.orientation;
    frames.push_back(f);
  }
  return frames;
}

nav_msgs::Odometry toGroundTruthOdometry(const core::SimBaseState& state,
                                         const std::string& map_frame,
                                         const std::string& child_frame, const ros::Time& stamp)
{
  nav_msgs::Odometry o;
  o.header.frame_id = map_frame;
  o.header.stamp = stamp;
  o.child_frame_id = child_frame;
  o.pose.pose = toPoseMsg(state.pose.x, state.pose.y, state.pose.phi);
  o.twist.twist.linear.x = state.linear_mps;
  o.twist.twist.angular.z = state.angular_radps;
  // Exact: zero covariance.
  return o;
}

geometry_msgs::TransformStamped toTransform(double x_m, double y_m, double z_m, double yaw_rad,
                                            const std::string& parent, const std::string& child,
                                            const ros::Time& stamp)
{
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = stamp;
  t.child_frame_id = child;
  const geometry_msgs::Pose p = toPoseMsg(x_m, y_m, yaw_rad);
  t.transform.translation.x = p.position.x;
  t.transform.translation.y = p.position.y;
  t.transform.translation.z = z_m;
  t.transform.rotation = p.orientation;
  return t;
}

sensor_msgs::CameraInfo toCameraInfo(const core::StereoCameraModel& model, const std::string& frame,
                                     bool right)
{
  sensor_msgs::CameraInfo info;
  info.header.frame_id = frame;
  info.width = static_cast<std::uint32_t>(model.width);
  info.height = static_cast<std::uint32_t>(model.height);
  info.distortion_model = "plumb_bob";
  info.D = {model.k1, model.k2, 0.0, 0.0, 0.0};
  info.K = {model.fx(), 0.0, model.cx(), 0.0, model.fy(), model.cy(), 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  const double tx = right ? -model.fx() * model.baseline_m : 0.0;
  info.P = {model.fx(), 0.0, model.cx(), tx, 0.0, model.fy(), model.cy(), 0.0, 0.0, 0.0, 1.0, 0.0};
  return info;
}

Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& t)
{
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  m.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return m;
}

ros::Time simRosTime(double sim_s)
{
  return ros::Time(1.0 + sim_s);
}

}  // namespace rfid_stereo_nav
