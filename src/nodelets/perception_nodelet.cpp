// perception: stereo only inside the regions of interest the tags' RFID posteriors give, and
// for people read lately the stretch of corridor ahead of the robot (their static posterior
// lags a walker; core/perception/search_region.h); core::PerceptionPipeline
// does the work, this class only feeds and publishes.
//
// Subscribes  rfid/tag_estimates        (rfid_stereo_nav/TagEstimateArray; always)
//             rfid/inventory            (rfid_stereo_nav/RfidInventory: tag memory; always)
//             stereo/{left,right}/{image_raw,camera_info}  (synchronised; lazily: only while
//             an obstacle or person tag is tracked AND someone listens to an output)
//             TF map -> base_link  (where "ahead" is; without it people are looked for in
//             their posteriors, with a warning)
// Publishes   perception/obstacles      (rfid_stereo_nav/DetectedObjectArray, map frame)
//             perception/people         (DetectedObjectArray)
//             perception/people_searched (geometry_msgs/PolygonStamped, map frame: where a
//             frame that searched ahead surely looked for people, core::surelySearched;
//             published after perception/people, for the navigator to drop walkers' tracks
//             predicted there whom the frame did not find)
//             perception/markers        (visualization_msgs/MarkerArray)
//             perception/debug_image    (sensor_msgs/Image bgr8; drawn only when subscribed)
//             /diagnostics              (frames processed, skipped and why)
// Parameter   ~config_file              (launch/config/perception.yaml's format)

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/perception/perception_config.h"
#include "rfid_stereo_nav/ros/conversions.h"
#include "rfid_stereo_nav/ros/inventory_conversions.h"
#include "rfid_stereo_nav/ros/nodelet_startup.h"
#include "rfid_stereo_nav/ros/perception_conversions.h"
#include "rfid_stereo_nav/ros/sim_conversions.h"
#include "rfid_stereo_nav/ros/stereo_subscription.h"
#include "rfid_stereo_nav/ros/tf_lookups.h"
#include "rfid_stereo_nav/ros/warning_throttle.h"

#include <cv_bridge/cv_bridge.h>
#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <rfid_stereo_nav/RfidInventory.h>
#include <rfid_stereo_nav/TagEstimateArray.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include <algorithm>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

namespace rfid_stereo_nav
{

class PerceptionNodelet : public nodelet::Nodelet
{
  using Image = sensor_msgs::Image;
  using Info = sensor_msgs::CameraInfo;
  // The same problem is said again at most this often [s]; different problems each once.
  static constexpr double kWarnPeriodS = 5.0;

  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    const std::string config_file = requireStringParam(getPrivateNodeHandle(), getName(),
                                                       "config_file", "give a perception.yaml");
    try {
      config_ = core::loadPerceptionConfig(config_file);
      pipeline_ =
          std::make_unique<core::PerceptionPipeline>(config_.pipeline, config_.person_model);
    } catch (const core::ConfigError& e) {
      failStartup(getName(), e.what());
    }
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(10.0));
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    // Before anything whose callback may call updateSubscription(): they run on the
    // manager's threads while onInit() still runs.
    stereo_ = std::make_unique<StereoSubscription>(
        nh, static_cast<std::uint32_t>(config_.sync_queue_size),
        [this](const Image::ConstPtr& li, const Info::ConstPtr& lc, const Image::ConstPtr& ri,
               const Info::ConstPtr& rc) { onStereo(li, lc, ri, rc); });
    const auto connect = [this](const ros::SingleSubscriberPublisher&) { updateSubscription(); };
    obstacles_pub_ = nh.advertise<DetectedObjectArray>("perception/obstacles", 5, connect, connect);
    people_pub_ = nh.advertise<DetectedObjectArray>("perception/people", 5, connect, connect);
    searched_pub_ = nh.advertise<geometry_msgs::PolygonStamped>("perception/people_searched", 5,
                                                                connect, connect);
    markers_pub_ =
        nh.advertise<visualization_msgs::MarkerArray>("perception/markers", 5, connect, connect);
    debug_pub_ = nh.advertise<Image>("perception/debug_image", 2, connect, connect);
    estimates_sub_ = nh.subscribe("rfid/tag_estimates", 5, &PerceptionNodelet::onEstimates, this);
    inventory_sub_ = nh.subscribe("rfid/inventory", 50, &PerceptionNodelet::onInventory, this);
    timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) {
      updateSubscription();
      diagnostics_.update();
    });
    diagnostics_.setHardwareID("stereo_perception");
    diagnostics_.add("perception", this, &PerceptionNodelet::diagnose);
  }

  void onInventory(const RfidInventory::ConstPtr& msg)
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    for (const auto& [id, d] : describedTags(*msg)) descriptions_[id] = d;
  }

  void onEstimates(const TagEstimateArray::ConstPtr& msg)
  {
    {
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      estimates_ = msg;
      estimates_received_ = ros::Time::now();
    }
    updateSubscription();
  }

  /// The tags worth looking for now (core::tagsToLookFor): obstacles and people, not lost,
  /// state high enough, with a description from their memory; people read lately searched
  /// ahead of the robot at @p base (map), when given.
  std::vector<core::TrackedTag> trackedTagsLocked(
      const std::optional<mrpt::math::TPose2D>& base = std::nullopt) const
  {
    if (!estimates_ ||
        (ros::Time::now() - estimates_received_).toSec() > config_.max_estimate_age_s)
      return {};
    std::vector<core::KnownTag> known;
    const ros::Time now = ros::Time::now();
    for (const TagEstimate& e : estimates_->estimates) {
      const auto d = descriptions_.find(e.tag_id);
      if (e.state == TagEstimate::STATE_LOST || e.state < config_.min_tag_state ||
          d == descriptions_.end())
        continue;
      known.push_back(toKnownTag(e, d->second, now));
    }
    std::optional<core::BaseInMap> at;
    if (base) at = core::BaseInMap{base->x, base->y, base->phi};
    return core::tagsToLookFor(known, at, config_.person_search);
  }

  // Lazy: the camera's 9 MB/s are only taken while there is something to look for and
  // someone to tell (image_pipeline's connectCb).
  void updateSubscription()
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    const bool listened = obstacles_pub_.getNumSubscribers() + people_pub_.getNumSubscribers() +
                              searched_pub_.getNumSubscribers() + markers_pub_.getNumSubscribers() +
                              debug_pub_.getNumSubscribers() >
                          0;
    const bool wanted = listened && !trackedTagsLocked().empty();
    if (!stereo_->setWanted(wanted)) return;
    NODELET_INFO("%s the stereo camera", wanted ? "subscribing to" : "unsubscribing from");
  }

  void onStereo(const Image::ConstPtr& li, const Info::ConstPtr& lc, const Image::ConstPtr& ri,
                const Info::ConstPtr& rc)
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    const ros::Time stamp = li->header.stamp;
    if (aboveRateCap(stamp, last_processed_, config_.max_rate_hz)) {
      ++skipped_["rate cap"];
      return;
    }
    StereoCalibration calib;
    core::StereoInput in;
    std::string why =
        stereoPairFromMsgs(*li, *lc, *ri, *rc, rectifier_, calib, in.left_bgr, in.right_bgr);
    if (why.empty())
      why = lookupIsometry(*tf_buffer_, config_.map_frame, li->header.frame_id, stamp,
                           config_.tf_timeout_s, in.optical_in_map);
    if (!why.empty()) return skip(why);
    std::optional<mrpt::math::TPose2D> base;
    try {
      base = toPose2D(
          tf_buffer_->lookupTransform(config_.map_frame, config_.base_frame, stamp).transform);
    } catch (const tf2::TransformException& e) {
      warn("people looked for in their posteriors: no " + config_.map_frame + " <- " +
           config_.base_frame + " (" + e.what() + ")");
    }
    in.camera = calib.camera;
    in.baseline_m = calib.baseline_m;
    core::PerceptionResult result;
    const std::vector<core::TrackedTag> tags = trackedTagsLocked(base);
    try {
      result = pipeline_->process(in, tags);
    } catch (const std::exception& e) {
      return skip(std::string("perception failed: ") + e.what());
    }
    last_processed_ = stamp;
    ++processed_;
    report(result);
    dropDisagreeing(result, tags);
    publish(result, in.left_bgr, li->header);
    if (!base) return;
    const std::vector<Eigen::Vector2d> searched =
        core::peopleSearched(tags, core::BaseInMap{base->x, base->y, base->phi}, calib.camera.fx,
                             calib.camera.cx, in.left_bgr.cols, config_.person_search);
    if (!searched.empty()) searched_pub_.publish(toPolygonMsg(searched, stamp, config_.map_frame));
  }

  void skip(const std::string& why)
  {
    ++skipped_frames_;
    ++skipped_[why.substr(0, why.find(':'))];
    warn("stereo frame skipped: " + why);
  }

  void warn(const std::string& message)
  {
    if (warnings_.due(message)) NODELET_WARN("%s", message.c_str());
  }

  void report(const core::PerceptionResult& result)
  {
    for (const core::TagReport& t : result.tags) {
      ++outcomes_[core::toString(t.outcome)];
      if (t.outcome == core::TagOutcome::kRoiOffImage || t.outcome == core::TagOutcome::kNoDepth) {
        warn("tag " + t.tag_id + ": " + core::toString(t.outcome) +
             (t.outcome == core::TagOutcome::kNoDepth
                  ? " (black, saturated or textureless view: no disparity)"
                  : " (behind the camera or out of view: nothing to look at)"));
      }
    }
    people_skipped_ += static_cast<std::uint64_t>(result.people_skipped);
  }

  /// Only an obstacle found where its tag's posterior allows (core::agreesWithPosterior, both
  /// covariances) is published: a blob of the tag's colour elsewhere in its region (a red brick
  /// wall for a red chair) is something else, and the tag localizer and the navigator would
  /// both take it for the tag's object. The ROS-free trial feeds its avoidance the same way.
  void dropDisagreeing(core::PerceptionResult& result, const std::vector<core::TrackedTag>& tags)
  {
    const auto kept = std::stable_partition(
        result.obstacles.begin(), result.obstacles.end(),
        [&tags](const core::ObstacleDetection& d) { return core::agreesWithPosterior(d, tags); });
    outcomes_["outside the posterior (Mahalanobis)"] +=
        static_cast<std::uint64_t>(std::distance(kept, result.obstacles.end()));
    result.obstacles.erase(kept, result.obstacles.end());
  }

  void publish(const core::PerceptionResult& result, const cv::Mat& left, const std_msgs::Header& h)
  {
    const DetectedObjectArray obstacles = toMsg(result.obstacles, h.stamp, config_.map_frame);
    const DetectedObjectArray people = toMsg(result.people, h.stamp, config_.map_frame);
    obstacles_pub_.publish(obstacles);
    people_pub_.publish(people);
    if (markers_pub_.getNumSubscribers() > 0) {
      DetectedObjectArray both = obstacles;
      both.objects.insert(both.objects.end(), people.objects.begin(), people.objects.end());
      markers_pub_.publish(toMarkers(both));
    }
    if (debug_pub_.getNumSubscribers() > 0) {
      debug_pub_.publish(cv_bridge::CvImage(h, "bgr8", drawDebugImage(left, result)).toImageMsg());
    }
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    if (skipped_frames_ > last_skipped_) {
      status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN,
                      "%lu frames skipped since the last "
                      "report (bad input)",
                      static_cast<unsigned long>(skipped_frames_ - last_skipped_));
    } else {
      status.summary(
          diagnostic_msgs::DiagnosticStatus::OK,
          stereo_->subscribed() ? "processing" : "idle (nothing tracked or nobody listening)");
    }
    status.add("rate [Hz]", static_cast<double>(processed_ - last_processed_count_));
    last_skipped_ = skipped_frames_;
    last_processed_count_ = processed_;
    status.add("subscribed to the camera", stereo_->subscribed());
    status.add("frames processed", processed_);
    status.add("frames skipped (bad input)", skipped_frames_);
    for (const auto& [why, n] : skipped_) status.add("skipped: " + why, n);
    for (const auto& [what, n] : outcomes_) status.add("tags: " + what, n);
    status.add("person tags not processed (no person model)", people_skipped_);
  }

  core::PerceptionConfig config_;
  std::unique_ptr<core::PerceptionPipeline> pipeline_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher obstacles_pub_, people_pub_, searched_pub_, markers_pub_, debug_pub_;
  ros::Subscriber estimates_sub_, inventory_sub_;
  std::unique_ptr<StereoSubscription> stereo_;
  ros::Timer timer_;
  diagnostic_updater::Updater diagnostics_;
  StereoRectifier rectifier_;
  TagEstimateArray::ConstPtr estimates_;
  ros::Time estimates_received_, last_processed_;
  std::map<std::string, core::TagDescription> descriptions_;
  WarningThrottle warnings_{kWarnPeriodS};
  std::map<std::string, std::uint64_t> skipped_, outcomes_;
  std::uint64_t processed_ = 0, skipped_frames_ = 0, people_skipped_ = 0;
  std::uint64_t last_skipped_ = 0, last_processed_count_ = 0;
  std::recursive_mutex mutex_;
};

}  // namespace rfid_stereo_nav

PLUGINLIB_EXPORT_CLASS(rfid_stereo_nav::PerceptionNodelet, nodelet::Nodelet)
