#include "rfid_stereo_nav/ros/tf_lookups.h"

#include "rfid_stereo_nav/ros/conversions.h"
#include "rfid_stereo_nav/ros/sim_conversions.h"

#include <ros/console.h>

#include <cmath>
#include <cstdio>

namespace rfid_stereo_nav
{

std::string lookupIsometry(const tf2_ros::Buffer& tf, const std::string& parent,
                           const std::string& child, const ros::Time& stamp, double timeout_s,
                           Eigen::Isometry3d& transform)
{
  if (child.empty()) return "no frame_id to look up in " + parent;
  try {
    transform =
        toIsometry(tf.lookupTransform(parent, child, stamp, ros::Duration(timeout_s)).transform);
  } catch (const tf2::TransformException& e) {
    return "no transform " + parent + " <- " + child + ": " + e.what();
  }
  return "";
}

std::string lookupPlanarPose(const tf2_ros::Buffer& tf, const std::string& parent,
                             const std::string& child, const ros::Time& stamp, double timeout_s,
                             mrpt::math::TPose2D& pose)
{
  try {
    pose = toPose2D(tf.lookupTransform(parent, child, stamp, ros::Duration(timeout_s)).transform);
  } catch (const tf2::TransformException& e) {
    return "no transform " + parent + " -> " + child + " at the image's stamp: " + e.what();
  }
  return "";
}

std::string lookupLatestPlanarPose(const tf2_ros::Buffer& tf, const std::string& parent,
                                   const std::string& child, const ros::Time& now, double max_age_s,
                                   mrpt::math::TPose2D& pose)
{
  geometry_msgs::TransformStamped t;
  try {
    t = tf.lookupTransform(parent, child, ros::Time(0));
  } catch (const tf2::TransformException& e) {
    return "no pose " + parent + " -> " + child + ": " + e.what();
  }
  const double age_s = (now - t.header.stamp).toSec();
  if (age_s > max_age_s) {
    char text[64];
    std::snprintf(text, sizeof(text), " is %.2f s old (at most %.2f s)", age_s, max_age_s);
    return "pose " + parent + " -> " + child + text;
  }
  pose = toPose2D(t.transform);
  return "";
}

std::string lookupLevelCameraMount(const tf2_ros::Buffer& tf, const std::string& base_frame,
                                   const std::string& optical_frame, const ros::Time& stamp,
                                   double timeout_s, core::CameraMount2D& mount)
{
  Eigen::Isometry3d optical;
  const std::string why = lookupIsometry(tf, base_frame, optical_frame, stamp, timeout_s, optical);
  if (!why.empty()) return why;
  const Eigen::Vector3d axis = optical.linear().col(2);  // optical z: the viewing direction
  if (std::abs(axis.z()) > std::sin(3.0 * M_PI / 180.0))
    return "the camera is tilted " + std::to_string(std::asin(std::abs(axis.z())) * 180.0 / M_PI) +
           " deg: bearings need it level (within 3 deg)";
  mount.x_m = optical.translation().x();
  mount.y_m = optical.translation().y();
  mount.yaw_rad = std::atan2(axis.y(), axis.x());
  return "";
}

std::optional<double> AntennaBoresights::bearing(int antenna)
{
  if (antenna < 0 || static_cast<std::size_t>(antenna) >= frames_.size()) return std::nullopt;
  const auto known = known_.find(antenna);
  if (known != known_.end()) return known->second;
  mrpt::math::TPose2D mount;
  const std::string why = lookupPlanarPose(
      tf_, base_frame_, frames_[static_cast<std::size_t>(antenna)], ros::Time(0), 0.0, mount);
  if (!why.empty()) {
    ROS_WARN_THROTTLE(5.0, "antenna %d: %s", antenna, why.c_str());
    return std::nullopt;
  }
  known_[antenna] = mount.phi;
  return mount.phi;
}

}  // namespace rfid_stereo_nav
