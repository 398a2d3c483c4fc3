// Messages of the simulator: the world's ground truth and the stereo camera's CameraInfo.
#pragma once

#include "rfid_stereo_nav/GroundTruthObjectArray.h"
#include "rfid_stereo_nav/core/sim/sim_base.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/CameraInfo.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace rfid_stereo_nav
{

/// Every tag of @p world where it is at @p time_s [s] of simulated time (people walk).
GroundTruthObjectArray toGroundTruthObjects(const core::World& world, double time_s,
                                            const std::string& map_frame, const ros::Time& stamp);

/// The world for rviz at @p time_s [s]: walls, furniture as its footprint boxes, people as
/// cylinders, landmark tags as small squares on the walls, and the robot's true footprint
/// (a disc of @p robot_radius_m [m] at @p robot) in namespace "ground_truth robot".
visualization_msgs::MarkerArray toWorldMarkers(const core::World& world, double time_s,
                                               const core::SimBaseState& robot,
                                               double robot_radius_m, const std::string& map_frame,
                                               const ros::Time& stamp);

/// One TF frame per object of @p objects, map -> ground_truth/<ros name of its tag>.
std::vector<geometry_msgs::TransformStamped> toGroundTruthTransforms(
    const GroundTruthObjectArray& objects);

/// The base's true state as odometry: pose in @p map_frame, twist in @p child_frame.
nav_msgs::Odometry toGroundTruthOdometry(const core::SimBaseState& state,
                                         const std::string& map_frame,
                                         const std::string& child_frame, const ros::Time& stamp);

/// A planar pose as a transform from @p parent to @p child.
geometry_msgs::TransformStamped toTransform(double x_m, double y_m, double z_m, double yaw_rad,
                                            const std::string& parent, const std::string& child,
                                            const ros::Time& stamp);

/// The ROS time of simulated time @p sim_s [s]: simulated time 0 is ROS time 1 s, for ROS
/// takes time 0 for "not set".
ros::Time simRosTime(double sim_s);

/**
 * CameraInfo of one camera of the stereo pair (ideal, already rectified geometry; D holds the
 * lenses' k1, k2 as plumb_bob). The right camera's P carries Tx = -fx * baseline, as
 * stereo_image_proc expects.
 */
sensor_msgs::CameraInfo toCameraInfo(const core::StereoCameraModel& model, const std::string& frame,
                                     bool right);

/// A transform message as an isometry.
Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& transform);

}  // namespace rfid_stereo_nav
