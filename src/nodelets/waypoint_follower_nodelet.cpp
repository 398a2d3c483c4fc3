// waypoint_follower: drives the robot along a fixed polyline of waypoints (pure pursuit),
// for scripted runs in simulation and tests until the topological navigation exists.
//
// Publishes:  cmd_vel (geometry_msgs/Twist), ~path (nav_msgs/Path, latched),
//             ~done (std_msgs/Bool, latched: true once the last waypoint is reached)
// Reads TF:   ~frame -> ~base_frame (default map -> base_link)
// Parameters: ~waypoints (list of numbers x0 y0 x1 y1 ... in ~frame [m], required),
//             ~speed_mps (0.4), ~lookahead_m (0.6), ~goal_tolerance_m (0.15),
//             ~max_angular_radps (1.0), ~rate_hz (20), ~start_delay_s (simulated seconds
//             before moving, 0), ~pose_timeout_s (1.0: no command from a pose older than
//             this [s]), ~frame (map), ~base_frame (base_link)

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/nav/waypoint_tracker.h"
#include "rfid_stereo_nav/ros/conversions.h"
#include "rfid_stereo_nav/ros/navigation_conversions.h"
#include "rfid_stereo_nav/ros/nodelet_startup.h"
#include "rfid_stereo_nav/ros/tf_lookups.h"

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

namespace rfid_stereo_nav
{

class WaypointFollowerNodelet : public nodelet::Nodelet
{
 private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    std::vector<double> numbers;
    if (!pnh.getParam("waypoints", numbers) || numbers.size() < 2 || numbers.size() % 2 != 0) {
      failStartup(getName(), "~waypoints must be a list of numbers x0 y0 x1 y1 ... [m]");
    }
    std::vector<core::PathPoint> path;
    for (std::size_t i = 0; i + 1 < numbers.size(); i += 2)
      path.push_back(core::PathPoint{numbers[i], numbers[i + 1]});
    core::WaypointTrackerParams p;
    pnh.param("speed_mps", p.speed_mps, p.speed_mps);
    pnh.param("lookahead_m", p.lookahead_m, p.lookahead_m);
    pnh.param("goal_tolerance_m", p.goal_tolerance_m, p.goal_tolerance_m);
    pnh.param("max_angular_radps", p.max_angular_radps, p.max_angular_radps);
    double rate_hz = 20.0;
    pnh.param("rate_hz", rate_hz, rate_hz);
    pnh.param("start_delay_s", start_delay_s_, 0.0);
    pnh.param("pose_timeout_s", pose_timeout_s_, 1.0);
    pnh.param<std::string>("frame", frame_, "map");
    pnh.param<std::string>("base_frame", base_frame_, "base_link");
    try {
      if (!(rate_hz > 0.0)) throw core::ConfigError("~rate_hz must be > 0");
      if (!(pose_timeout_s_ > 0.0)) throw core::ConfigError("~pose_timeout_s must be > 0");
      tracker_ = std::make_unique<core::WaypointTracker>(p, path);
    } catch (const core::ConfigError& e) {
      failStartup(getName(), e.what());
    }

    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    done_pub_ = pnh.advertise<std_msgs::Bool>("done", 1, true);
    path_pub_ = pnh.advertise<nav_msgs::Path>("path", 1, true);
    nav_msgs::Path msg;
    msg.header.frame_id = frame_;
    for (const core::PathPoint& w : path) {
      geometry_msgs::PoseStamped ps;
      ps.header.frame_id = frame_;
      ps.pose = toPoseMsg(w.x_m, w.y_m, 0.0);
      msg.poses.push_back(ps);
    }
    path_pub_.publish(msg);
    std_msgs::Bool done;
    done_pub_.publish(done);
    listener_ = std::make_unique<tf2_ros::TransformListener>(buffer_);
    timer_ = nh.createTimer(ros::Duration(1.0 / rate_hz), &WaypointFollowerNodelet::onTimer, this);
  }

  void onTimer(const ros::TimerEvent&)
  {
    if (tracker_->done()) return;
    if (start_.isZero()) start_ = ros::Time::now();
    if ((ros::Time::now() - start_).toSec() < start_delay_s_) return;
    mrpt::math::TPose2D pose;
    const std::string why = lookupLatestPlanarPose(buffer_, frame_, base_frame_, ros::Time::now(),
                                                   pose_timeout_s_, pose);
    if (!why.empty()) {
      // No pose, no motion: the base's watchdog stops it.
      NODELET_WARN_THROTTLE(5.0, "%s", why.c_str());
      return;
    }
    cmd_pub_.publish(toTwistMsg(tracker_->command(pose)));
    if (tracker_->done()) {
      NODELET_INFO("reached the last waypoint");
      std_msgs::Bool done;
      done.data = true;
      done_pub_.publish(done);
    }
  }

  std::unique_ptr<core::WaypointTracker> tracker_;
  std::string frame_, base_frame_;
  double start_delay_s_ = 0.0;
  double pose_timeout_s_ = 1.0;
  ros::Time start_;
  ros::Publisher cmd_pub_, done_pub_, path_pub_;
  tf2_ros::Buffer buffer_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
  ros::Timer timer_;
};

}  // namespace rfid_stereo_nav

PLUGINLIB_EXPORT_CLASS(rfid_stereo_nav::WaypointFollowerNodelet, nodelet::Nodelet)
