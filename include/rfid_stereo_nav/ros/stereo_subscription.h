// The stereo camera's four topics, stereo/{left,right}/{image_raw,camera_info}, approximately
// synchronised and subscribed only while wanted: the camera's 9 MB/s are taken lazily, as
// image_pipeline's nodes do. The perception and landmark_localizer nodelets share it, with a
// warning that is said once per period rather than at the frame rate.
#pragma once

#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/synchronizer.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace rfid_stereo_nav
{

class StereoSubscription
{
 public:
  using Image = sensor_msgs::Image;
  using Info = sensor_msgs::CameraInfo;
  using Callback = std::function<void(const Image::ConstPtr& left, const Info::ConstPtr& left_info,
                                      const Image::ConstPtr& right,
                                      const Info::ConstPtr& right_info)>;

  /// @p sync_queue_size: the synchroniser's queue [messages], >= 1.
  StereoSubscription(int sync_queue_size, Callback callback);

  /// Subscribes on @p nh (@p active) or unsubscribes; true when that changed anything.
  bool setActive(ros::NodeHandle& nh, bool active);
  bool active() const { return active_; }

 private:
  using Policy = message_filters::sync_policies::ApproximateTime<Image, Info, Image, Info>;
  void forward(const Image::ConstPtr& left, const Info::ConstPtr& left_info,
               const Image::ConstPtr& right, const Info::ConstPtr& right_info)
  {
    callback_(left, left_info, right, right_info);
  }

  Callback callback_;
  message_filters::Subscriber<Image> left_image_, right_image_;
  message_filters::Subscriber<Info> left_info_, right_info_;
  std::unique_ptr<message_filters::Synchronizer<Policy>> sync_;
  bool active_ = false;
};

/// Says each distinct message at most once per period (wall clock), so that a problem with
/// every frame does not flood rosout; a new message is said at once.
class RepeatedWarning
{
 public:
  explicit RepeatedWarning(double period_s = 5.0) : period_s_(period_s) {}
  /// Whether @p message is due now (never said, or said period_s ago); if so, it counts as said.
  bool due(const std::string& message);

 private:
  double period_s_;
  std::map<std::string, ros::WallTime> last_;
};

}  // namespace rfid_stereo_nav
