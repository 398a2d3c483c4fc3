// landmark_localizer: the robot's pose from the printed markers of the landmark tags the reader
// reads (paper section 6), fused with odometry; core::LandmarkLocalizer does the work, this
// class only feeds it and publishes.
//
// Subscribes  rfid/inventory             (rfid_stereo_nav/RfidInventory: which landmarks are
//                                         near, their memory: map position, node, marker id)
//             odom                       (nav_msgs/Odometry: odom -> base_link)
//             initialpose                (geometry_msgs/PoseWithCovarianceStamped, map frame:
//                                         rviz's "2D Pose Estimate" resets the estimate)
//             stereo/{left,right}/{image_raw,camera_info}  (synchronised; lazily: only while
//                                         a landmark with a marker was read lately)
// Publishes   localization/pose          (PoseWithCovarianceStamped, map: the fused estimate
//                                         of base_link, after each odometry message)
//             localization/landmark_pose (PoseWithCovarianceStamped, map: each least-squares
//                                         fix, at its image's stamp)
//             localization/closed_form_pose (PoseStamped, map: the paper's closed form, when
//                                         the four tags of one node were seen)
//             TF map -> odom (REP 105)   /diagnostics (fixes used, rejected and why)
// Reads TF:   base_link -> the left optical frame (the camera's mount), odom -> base_link at
//             each image's stamp
// Parameter   ~config_file               (launch/config/landmark_localizer.yaml's format)

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/localization/landmark_localizer_config.h"
#include "rfid_stereo_nav/ros/conversions.h"
#include "rfid_stereo_nav/ros/inventory_conversions.h"
#include "rfid_stereo_nav/ros/nodelet_startup.h"
#include "rfid_stereo_nav/ros/perception_conversions.h"
#include "rfid_stereo_nav/ros/sim_conversions.h"
#include "rfid_stereo_nav/ros/stereo_subscription.h"
#include "rfid_stereo_nav/ros/tf_lookups.h"
#include "rfid_stereo_nav/ros/warning_throttle.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <rfid_stereo_nav/RfidInventory.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

namespace rfid_stereo_nav
{

class LandmarkLocalizerNodelet : public nodelet::Nodelet
{
  using Image = sensor_msgs::Image;
  using Info = sensor_msgs::CameraInfo;
  using PoseCov = geometry_msgs::PoseWithCovarianceStamped;
  static constexpr double kWarnPeriodS = 5.0;

  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    const std::string config_file = requireStringParam(
        getPrivateNodeHandle(), getName(), "config_file", "give a landmark_localizer.yaml");
    try {
      config_ = core::loadLandmarkLocalizerConfig(config_file);
      const double s = config_.initial_sigma_m, r = config_.initial_sigma_rad;
      localizer_ = std::make_unique<core::LandmarkLocalizer>(
          config_.localizer,
          mrpt::math::TPose2D(config_.initial_x_m, config_.initial_y_m, config_.initial_yaw_rad),
          Eigen::Vector3d(s * s, s * s, r * r).asDiagonal());
    } catch (const core::ConfigError& e) {
      failStartup(getName(), e.what());
    }
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(10.0));
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    // Before anything whose callback may call updateSubscription(): they run on the
    // manager's threads while onInit() still runs. The images have a queue and a thread of
    // their own: waiting for TF at an image's stamp and detecting markers take up to a frame's
    // time, and the odometry and the map -> odom broadcast must not wait behind them (the
    // other nodes look up map -> odom at their images' stamps too).
    ros::NodeHandle stereo_nh(nh);
    stereo_nh.setCallbackQueue(&stereo_queue_);
    stereo_ = std::make_unique<StereoSubscription>(
        stereo_nh, static_cast<std::uint32_t>(config_.sync_queue_size),
        [this](const Image::ConstPtr& li, const Info::ConstPtr& lc, const Image::ConstPtr& ri,
               const Info::ConstPtr& rc) { onStereo(li, lc, ri, rc); });
    pose_pub_ = nh.advertise<PoseCov>("localization/pose", 10);
    fix_pub_ = nh.advertise<PoseCov>("localization/landmark_pose", 10);
    closed_form_pub_ =
        nh.advertise<geometry_msgs::PoseStamped>("localization/closed_form_pose", 10);
    inventory_sub_ =
        nh.subscribe("rfid/inventory", 50, &LandmarkLocalizerNodelet::onInventory, this);
    odom_sub_ = nh.subscribe("odom", 50, &LandmarkLocalizerNodelet::onOdometry, this);
    initial_sub_ = nh.subscribe("initialpose", 2, &LandmarkLocalizerNodelet::onInitialPose, this);
    tf_timer_ = nh.createTimer(ros::Duration(1.0 / config_.publish_rate_hz),
                               [this](const ros::TimerEvent&) { broadcastMapToOdom(); });
    timer_ = nh.createTimer(ros::Duration(1.0), [this](const ros::TimerEvent&) {
      updateSubscription();
      diagnostics_.update();
    });
    diagnostics_.setHardwareID("landmark_localization");
    diagnostics_.add("landmark localization", this, &LandmarkLocalizerNodelet::diagnose);
    stereo_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &stereo_queue_);
    stereo_spinner_->start();
  }

 public:
  ~LandmarkLocalizerNodelet() override
  {
    // No image callback may run into members being destroyed.
    if (stereo_spinner_) stereo_spinner_->stop();
    stereo_.reset();
  }

 private:
  void onInventory(const RfidInventory::ConstPtr& msg)
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    const double stamp_s = msg->header.stamp.toSec();
    const std::map<std::string, core::TagDescription> described = describedTags(*msg);
    for (const RfidReading& r : msg->readings) {
      const auto d = described.find(r.tag_id);
      if (d != described.end())
        localizer_->onTagRead(r.tag_id, d->second, stamp_s);
      else
        localizer_->onTagSeen(r.tag_id, stamp_s);
    }
    updateSubscription();
  }

  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg)
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    if (!odom_frame_checked_) {
      odom_frame_checked_ = true;
      if (msg->header.frame_id != config_.odom_frame || msg->child_frame_id != config_.base_frame)
        warn("odom is " + msg->header.frame_id + " -> " + msg->child_frame_id + ", configured " +
             config_.odom_frame + " -> " + config_.base_frame);
    }
    if (!localizer_->onOdometry(toPose2D(msg->pose.pose), msg->header.stamp.toSec())) {
      ++odometry_out_of_order_;
      return;
    }
    odom_stamp_ = msg->header.stamp;
    pose_pub_.publish(toPoseWithCovarianceStamped(localizer_->pose(), localizer_->covariance(),
                                                  config_.map_frame, msg->header.stamp));
  }

  void onInitialPose(const PoseCov::ConstPtr& msg)
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    if (msg->header.frame_id != config_.map_frame) {
      warn("initialpose in frame '" + msg->header.frame_id + "' ignored: give it in " +
           config_.map_frame);
      return;
    }
    const mrpt::math::TPose2D p = toPose2D(msg->pose.pose);
    try {
      localizer_->reset(p, xyYawCovariance(msg->pose.covariance));
      NODELET_INFO("pose reset to (%.2f, %.2f) by initialpose", p.x, p.y);
    } catch (const std::invalid_argument& e) {
      warn(std::string("initialpose ignored: ") + e.what());
    }
  }

  // Lazy: the camera's 9 MB/s are only taken while a landmark with a marker was read lately.
  void updateSubscription()
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    const bool wanted = !localizer_->expectedMarkers(ros::Time::now().toSec()).empty();
    stereo_->setWanted(wanted);
  }

  // On the image thread: only the estimate (localizer_, the counters, the publishers' data)
  // is taken under the mutex, the rest (rectification, TF, detection) is this thread's own.
  void onStereo(const Image::ConstPtr& li, const Info::ConstPtr& lc, const Image::ConstPtr& ri,
                const Info::ConstPtr& rc)
  {
    const ros::Time stamp = li->header.stamp;
    if (aboveRateCap(stamp, last_processed_, config_.max_rate_hz)) return;
    StereoCalibration calib;
    cv::Mat left, right;
    std::string why = stereoPairFromMsgs(*li, *lc, *ri, *rc, rectifier_, calib, left, right);
    core::CameraMount2D mount;
    mrpt::math::TPose2D odom_at_image;
    if (why.empty())
      why = lookupLevelCameraMount(*tf_buffer_, config_.base_frame, li->header.frame_id, stamp,
                                   config_.tf_timeout_s, mount);
    if (why.empty())
      why = lookupPlanarPose(*tf_buffer_, config_.odom_frame, config_.base_frame, stamp,
                             config_.tf_timeout_s, odom_at_image);
    if (!why.empty()) {
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      return skip(why);
    }
    last_processed_ = stamp;
    const core::PinholeIntrinsics k{calib.camera.fx, calib.camera.fy, calib.camera.cx,
                                    calib.camera.cy, calib.baseline_m};
    std::vector<int> expected;
    {
      std::lock_guard<std::recursive_mutex> lock(mutex_);
      expected = localizer_->expectedMarkers(stamp.toSec());
    }
    std::unique_lock<std::recursive_mutex> lock(mutex_, std::defer_lock);
    core::LandmarkFix fix;
    try {
      core::MarkerDetections found;
      if (!expected.empty())
        found = core::detectMarkers(left, &right, k, localizer_->markerParams(), &expected);
      lock.lock();
      fix =
          localizer_->onMarkers(std::move(found), expected, k, mount, odom_at_image, stamp.toSec());
    } catch (const std::exception& e) {
      if (!lock.owns_lock()) lock.lock();
      return skip(std::string("landmark localization failed: ") + e.what());
    }
    publishFix(fix, stamp);
  }

  void publishFix(const core::LandmarkFix& fix, const ros::Time& stamp)
  {
    if (fix.least_squares.status == core::PoseStatus::kOk)
      fix_pub_.publish(toPoseWithCovarianceStamped(
          fix.least_squares.pose, fix.least_squares.covariance, config_.map_frame, stamp));
    if (fix.closed_form && fix.closed_form->status == core::PoseStatus::kOk)
      closed_form_pub_.publish(toPoseStamped(fix.closed_form->pose, config_.map_frame, stamp));
    if (counts_.onFix(fix)) last_fix_ = stamp;
  }

  void broadcastMapToOdom()
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    if (odom_stamp_.isZero()) return;  // no odometry yet: nothing to hang the map on
    // Once per odometry stamp: tf2 drops (and warns of) a second transform at the same stamp.
    if (odom_stamp_ == broadcast_stamp_) return;
    broadcast_stamp_ = odom_stamp_;
    const mrpt::math::TPose2D t = localizer_->mapToOdom();
    tf_broadcaster_.sendTransform(
        toTransform(t.x, t.y, 0.0, t.phi, config_.map_frame, config_.odom_frame,
                    odom_stamp_ + ros::Duration(config_.transform_tolerance_s)));
  }

  void skip(const std::string& why)
  {
    counts_.onSkipped(why);
    warn("stereo frame skipped: " + why);
  }

  void warn(const std::string& message)
  {
    if (warnings_.due(message)) NODELET_WARN("%s", message.c_str());
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    const double since_fix = last_fix_.isZero() ? -1.0 : (ros::Time::now() - last_fix_).toSec();
    if (odom_stamp_.isZero()) {
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "no odometry yet: no map -> odom");
    } else {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, stereo_->subscribed()
                                                                ? "looking for landmarks"
                                                                : "idle (no landmark read lately)");
    }
    status.add("frames processed", counts_.frames);
    status.add("fixes used", counts_.fixes_used);
    status.add("seconds since the last fix", since_fix);
    status.add("odometry out of order", odometry_out_of_order_);
    for (const auto& [why, n] : counts_.unused) status.add("fix not used: " + why, n);
    for (const auto& [why, n] : counts_.skipped) status.add("frame skipped: " + why, n);
  }

  core::LandmarkLocalizerConfig config_;
  std::unique_ptr<core::LandmarkLocalizer> localizer_;
  std::recursive_mutex mutex_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Publisher pose_pub_, fix_pub_, closed_form_pub_;
  ros::Subscriber inventory_sub_, odom_sub_, initial_sub_;
  ros::CallbackQueue stereo_queue_;
  std::unique_ptr<StereoSubscription> stereo_;
  std::unique_ptr<ros::AsyncSpinner> stereo_spinner_;
  StereoRectifier rectifier_;
  ros::Timer timer_, tf_timer_;
  diagnostic_updater::Updater diagnostics_;
  bool odom_frame_checked_ = false;
  ros::Time odom_stamp_, broadcast_stamp_, last_processed_, last_fix_;
  std::uint64_t odometry_out_of_order_ = 0;
  core::LandmarkFrameCounts counts_;
  WarningThrottle warnings_{kWarnPeriodS};
};

}  // namespace rfid_stereo_nav

PLUGINLIB_EXPORT_CLASS(rfid_stereo_nav::LandmarkLocalizerNodelet, nodelet::Nodelet)
