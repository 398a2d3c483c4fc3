// Conversions between the core tag-localization types and ROS messages.
#pragma once

#include "rfid_stereo_nav/core/rfid/tag_tracker.h"

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovariance.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <rfid_stereo_nav/TagEstimate.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>
#include <Eigen/Core>

#include <array>
#include <string>

namespace rfid_stereo_nav
{

/**
 * The posterior as an OccupancyGrid in @p frame: cell value = round(100 * p / p_max), so the
 * most probable cell is 100 and rviz's map colour scheme shows where the mass is; cells below
 * 1% of the peak are 0. Resolution and origin are the posterior grid's [m].
 */
nav_msgs::OccupancyGrid toOccupancyGrid(const core::TagPosterior& posterior,
                                        const std::string& frame, const ros::Time& stamp);

/// The estimate message; position in @p map_frame [m], covariance [m^2].
TagEstimate toMsg(const core::TagEstimate& estimate, const std::string& map_frame,
                  const ros::Time& stamp);

/**
 * Markers of one tag in @p frame, namespace "tags", ids from @p id_base: a sphere at the
 * estimate, the outline of its credible region (LINE_LIST along the region's cell edges) and
 * a text label (class, label or id, area).
 */
void appendTagMarkers(const core::TagEstimate& estimate, const core::TagPosterior& posterior,
                      const std::string& frame, const ros::Time& stamp, int id_base,
                      visualization_msgs::MarkerArray& markers);

/// A valid ROS graph name segment for @p tag_id: characters other than [A-Za-z0-9_] become
/// '_', and "tag_" is prefixed when the id does not start with a letter.
std::string rosNameForTag(const std::string& tag_id);

/// The planar pose (x, y, yaw) of a 3-D transform [m, rad].
mrpt::math::TPose2D toPose2D(const geometry_msgs::Transform& transform);

/// The planar pose (x, y, yaw about z) of a 3-D pose [m, rad].
mrpt::math::TPose2D toPose2D(const geometry_msgs::Pose& pose);

/// The 3x3 covariance over (x, y, yaw) of a 6x6 one (x, y, z, roll, pitch, yaw), row-major.
Eigen::Matrix3d xyYawCovariance(const geometry_msgs::PoseWithCovariance::_covariance_type& c);

/// A planar pose as a 3-D pose (z = 0, rotation about z by @p yaw_rad) [m, rad].
geometry_msgs::Pose toPoseMsg(double x_m, double y_m, double yaw_rad);

/**
 * The 6x6 covariance (x, y, z, roll, pitch, yaw) of a planar pose from its 3x3 covariance
 * over (x, y, yaw), row-major; the unobserved z, roll, pitch get 1e6.
 */
geometry_msgs::PoseWithCovariance::_covariance_type planarCovariance(
    const std::array<double, 9>& xy_yaw);

/// A planar pose [m, rad] with its 3x3 covariance over (x, y, yaw) as a 3-D one.
geometry_msgs::PoseWithCovariance toPoseWithCovariance(const mrpt::math::TPose2D& pose,
                                                       const Eigen::Matrix3d& xy_yaw_cov);

/// toPoseWithCovariance stamped @p stamp in @p frame.
geometry_msgs::PoseWithCovarianceStamped toPoseWithCovarianceStamped(
    const mrpt::math::TPose2D& pose, const Eigen::Matrix3d& xy_yaw_cov, const std::string& frame,
    const ros::Time& stamp);

/// A planar pose [m, rad] stamped @p stamp in @p frame.
geometry_msgs::PoseStamped toPoseStamped(const mrpt::math::TPose2D& pose, const std::string& frame,
                                         const ros::Time& stamp);

/// A marker to ADD in namespace @p ns with colour (r, g, b, a) in 0-1 and identity pose.
visualization_msgs::Marker makeMarker(const std::string& ns, int id, int type,
                                      const std::string& frame, const ros::Time& stamp, float r,
                                      float g, float b, float a = 1.0f);

}  // namespace rfid_stereo_nav
