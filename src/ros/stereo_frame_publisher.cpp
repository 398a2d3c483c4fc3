#include "rfid_stereo_nav/ros/stereo_frame_publisher.h"

#include "rfid_stereo_nav/ros/sim_conversions.h"

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/Image.h>

namespace rfid_stereo_nav
{

StereoFramePublisher::StereoFramePublisher(ros::NodeHandle& nh, const core::SimCameraConfig& camera)
    : left_(nh.advertise<sensor_msgs::Image>("stereo/left/image_raw", 2)),
      right_(nh.advertise<sensor_msgs::Image>("stereo/right/image_raw", 2)),
      left_info_pub_(nh.advertise<sensor_msgs::CameraInfo>("stereo/left/camera_info", 2)),
      right_info_pub_(nh.advertise<sensor_msgs::CameraInfo>("stereo/right/camera_info", 2)),
      depth_(nh.advertise<sensor_msgs::Image>("ground_truth/stereo/depth", 2)),
      labels_(nh.advertise<sensor_msgs::Image>("ground_truth/stereo/labels", 2)),
      left_info_(toCameraInfo(camera.model, camera.left_frame, false)),
      right_info_(toCameraInfo(camera.model, camera.right_frame, true))
{}

bool StereoFramePublisher::wanted() const
{
  return left_.getNumSubscribers() + right_.getNumSubscribers() + depth_.getNumSubscribers() +
             labels_.getNumSubscribers() >
         0;
}

void StereoFramePublisher::publish(const core::StereoFrame& frame, const ros::Time& stamp)
{
  sensor_msgs::CameraInfo left_info = left_info_, right_info = right_info_;
  left_info.header.stamp = right_info.header.stamp = stamp;
  const std_msgs::Header& left_header = left_info.header;
  left_.publish(cv_bridge::CvImage(left_header, "bgr8", frame.left).toImageMsg());
  right_.publish(cv_bridge::CvImage(right_info.header, "bgr8", frame.right).toImageMsg());
  left_info_pub_.publish(left_info);
  right_info_pub_.publish(right_info);
  if (depth_.getNumSubscribers() > 0)
    depth_.publish(cv_bridge::CvImage(left_header, "32FC1", frame.depth).toImageMsg());
  if (labels_.getNumSubscribers() > 0)
    labels_.publish(cv_bridge::CvImage(left_header, "16SC1", frame.labels).toImageMsg());
}

}  // namespace rfid_stereo_nav
