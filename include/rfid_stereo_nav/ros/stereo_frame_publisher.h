// The simulated stereo camera's topics: what a driver such as a stereo camera's would publish,
// plus the renderer's ground truth.
//
// Publishes  stereo/{left,right}/image_raw (bgr8), stereo/{left,right}/camera_info
//            ground_truth/stereo/depth (32FC1, metres along the left optical axis; NaN: none)
//            ground_truth/stereo/labels (16SC1, index into ground_truth/objects; -1 building)
#pragma once

#include "rfid_stereo_nav/core/sim/simulator_config.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <ros/node_handle.h>
#include <ros/publisher.h>
#include <sensor_msgs/CameraInfo.h>

namespace rfid_stereo_nav
{

class StereoFramePublisher
{
 public:
  /// Advertises the topics in @p nh's namespace, frames and intrinsics from @p camera.
  StereoFramePublisher(ros::NodeHandle& nh, const core::SimCameraConfig& camera);

  /// Someone listens to the images or the ground truth (else the frame need not be drawn).
  bool wanted() const;
  /// Both images and their camera_info at @p stamp; the ground truth only when subscribed.
  void publish(const core::StereoFrame& frame, const ros::Time& stamp);

 private:
  ros::Publisher left_, right_, left_info_pub_, right_info_pub_, depth_, labels_;
  sensor_msgs::CameraInfo left_info_, right_info_;
};

}  // namespace rfid_stereo_nav
