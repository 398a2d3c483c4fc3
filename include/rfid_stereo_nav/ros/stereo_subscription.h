// The stereo camera as the three stereo nodelets take it: stereo/{left,right}/{image_raw,
// camera_info}, the four matched by approximate time, subscribed only while wanted (the
// camera's 9 MB/s are not taken for nothing). Messages go to one callback, on the queue of
// the node handle given.
#pragma once

#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/synchronizer.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <cstdint>
#include <functional>
#include <memory>

namespace rfid_stereo_nav
{

class StereoSubscription
{
 public:
  using Image = sensor_msgs::Image;
  using Info = sensor_msgs::CameraInfo;
  /// Left image, left camera_info, right image, right camera_info.
  using Callback = std::function<void(const Image::ConstPtr&, const Info::ConstPtr&,
                                      const Image::ConstPtr&, const Info::ConstPtr&)>;

  /// Not subscribed yet: call setWanted(true). @p sync_queue_size [messages] > 0.
  StereoSubscription(const ros::NodeHandle& nh, std::uint32_t sync_queue_size, Callback callback);

  /// Subscribes or unsubscribes the four topics; true when that changed anything.
  bool setWanted(bool wanted);
  bool subscribed() const { return subscribed_; }

 private:
  using Policy = message_filters::sync_policies::ApproximateTime<Image, Info, Image, Info>;

  void dispatch(const Image::ConstPtr& li, const Info::ConstPtr& lc, const Image::ConstPtr& ri,
                const Info::ConstPtr& rc)
  {
    callback_(li, lc, ri, rc);
  }

  ros::NodeHandle nh_;
  Callback callback_;
  message_filters::Subscriber<Image> left_image_, right_image_;
  message_filters::Subscriber<Info> left_info_, right_info_;
  std::unique_ptr<message_filters::Synchronizer<Policy>> sync_;
  bool subscribed_ = false;
};

}  // namespace rfid_stereo_nav
