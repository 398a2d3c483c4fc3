#include "rfid_stereo_nav/ros/stereo_subscription.h"

#include <stdexcept>
#include <utility>

namespace rfid_stereo_nav
{

namespace
{
// Each topic's own queue: the synchroniser holds the pairs; old frames are worth nothing.
constexpr std::uint32_t kTopicQueueSize = 2;
}  // namespace

StereoSubscription::StereoSubscription(const ros::NodeHandle& nh, std::uint32_t sync_queue_size,
                                       Callback callback)
    : nh_(nh), callback_(std::move(callback))
{
  if (sync_queue_size == 0) throw std::invalid_argument("stereo: sync_queue_size must be > 0");
  sync_ = std::make_unique<message_filters::Synchronizer<Policy>>(
      Policy(sync_queue_size), left_image_, left_info_, right_image_, right_info_);
  sync_->registerCallback(&StereoSubscription::dispatch, this);
}

bool StereoSubscription::setWanted(bool wanted)
{
  if (wanted == subscribed_) return false;
  subscribed_ = wanted;
  if (wanted) {
    left_image_.subscribe(nh_, "stereo/left/image_raw", kTopicQueueSize);
    left_info_.subscribe(nh_, "stereo/left/camera_info", kTopicQueueSize);
    right_image_.subscribe(nh_, "stereo/right/image_raw", kTopicQueueSize);
    right_info_.subscribe(nh_, "stereo/right/camera_info", kTopicQueueSize);
  } else {
    left_image_.unsubscribe();
    left_info_.unsubscribe();
    right_image_.unsubscribe();
    right_info_.unsubscribe();
  }
  return true;
}

}  // namespace rfid_stereo_nav
