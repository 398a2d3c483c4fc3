// The transforms the nodelets need (a stereo nodelet at an image's stamp, a controller the
// latest), looked up in TF; each returns the reason when there is none (empty when found), for
// the nodelet to count and warn about.
#pragma once

#include "rfid_stereo_nav/core/nav/landmark_pose.h"

#include <mrpt/math/TPose2D.h>
#include <ros/time.h>
#include <tf2_ros/buffer.h>
#include <Eigen/Geometry>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav
{

/// @p child in @p parent at @p stamp; waits up to @p timeout_s.
std::string lookupIsometry(const tf2_ros::Buffer& tf, const std::string& parent,
                           const std::string& child, const ros::Time& stamp, double timeout_s,
                           Eigen::Isometry3d& transform);

/// @p child in @p parent at @p stamp, as a planar pose [m, rad]; waits up to @p timeout_s.
std::string lookupPlanarPose(const tf2_ros::Buffer& tf, const std::string& parent,
                             const std::string& child, const ros::Time& stamp, double timeout_s,
                             mrpt::math::TPose2D& pose);

/// The latest @p child in @p parent, as a planar pose [m, rad], if it is no older than
/// @p max_age_s [s] at @p now: for a controller that must not drive on a stale pose.
std::string lookupLatestPlanarPose(const tf2_ros::Buffer& tf, const std::string& parent,
                                   const std::string& child, const ros::Time& now, double max_age_s,
                                   mrpt::math::TPose2D& pose);

/// The optical centre and viewing direction of @p optical_frame in @p base_frame. The camera
/// must be level within 3 deg: the landmarks' bearings are taken in its horizontal plane.
std::string lookupLevelCameraMount(const tf2_ros::Buffer& tf, const std::string& base_frame,
                                   const std::string& optical_frame, const ros::Time& stamp,
                                   double timeout_s, core::CameraMount2D& mount);

/// The boresights of the antennas of @p frames (by index: RfidInventory's antenna) in
/// @p base_frame, looked up in TF once each (the antennas are bolted on).
class AntennaBoresights
{
 public:
  /// @p tf must outlive this.
  AntennaBoresights(const tf2_ros::Buffer& tf, std::string base_frame,
                    std::vector<std::string> frames)
      : tf_(tf), base_frame_(std::move(base_frame)), frames_(std::move(frames))
  {}
  /// Antenna @p antenna's boresight from the base's x axis [rad, counter-clockwise], if its
  /// frame is configured and its transform known (else a throttled warning says why).
  std::optional<double> bearing(int antenna);

 private:
  const tf2_ros::Buffer& tf_;
  std::string base_frame_;
  std::vector<std::string> frames_;
  std::map<int, double> known_;
};

}  // namespace rfid_stereo_nav
