#include "rfid_stereo_nav/ros/stereo_subscription.h"

#include <algorithm>

namespace rfid_stereo_nav
{

StereoSubscription::StereoSubscription(int sync_queue_size, Callback callback)
    : callback_(std::move(callback))
{
  sync_ = std::make_unique<message_filters::Synchronizer<Policy>>(
      Policy(static_cast<std::uint32_t>(std::max(1, sync_queue_size))), left_image_, left_info_,
      right_image_, right_info_);
  sync_->registerCallback(&StereoSubscription::forward, this);
}

bool StereoSubscription::setActive(ros::NodeHandle& nh, bool active)
{
  if (active == active_) return false;
  active_ = active;
  if (active) {
    left_image_.subscribe(nh, "stereo/left/image_raw", 2);
    left_info_.subscribe(nh, "stereo/left/camera_info", 2);
    right_image_.subscribe(nh, "stereo/right/image_raw", 2);
    right_info_.subscribe(nh, "stereo/right/camera_info", 2);
  } else {
    left_image_.unsubscribe();
    left_info_.unsubscribe();
    right_image_.unsubscribe();
    right_info_.unsubscribe();
  }
  return true;
}

bool RepeatedWarning::due(const std::string& message)
{
  const ros::WallTime now = ros::WallTime::now();
  const auto it = last_.find(message);
  if (it != last_.end() && (now - it->second).toSec() < period_s_) return false;
  last_[message] = now;
  return true;
}

}  // namespace rfid_stereo_nav
