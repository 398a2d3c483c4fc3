// near_field: the nearest thing ahead in the band the robot sweeps, from the whole stereo pair
// shrunk (core::NearField does the work); the navigator does not drive forwards into it.
//
// Subscribes  stereo/{left,right}/{image_raw,camera_info}  (synchronised)
// Publishes   near_field/range  (sensor_msgs/Range in base_frame: range is the distance ahead
//                                along its x axis of the nearest thing in the band [m]; REP 117:
//                                +inf nothing within max_range, -inf nearer than min_range,
//                                the nearest depth the disparity search reaches)
//             /diagnostics      (frames processed and skipped, why, processing time)
// Reads TF:   base_frame -> the left optical frame at each image's stamp (the camera's mount),
//             map_frame -> base_frame there (where the map's walls are: they are left out;
//             without it they count, and the robot stops short of walls too)
// Parameters  ~config_file      (launch/config/near_field.yaml's format)
//             ~map_file         (maps/*.topo.yaml: its corridors give the walls; empty: none)

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/nav/topological_map.h"
#include "rfid_stereo_nav/core/perception/near_field_config.h"
#include "rfid_stereo_nav/core/planning/avoidance_geometry.h"
#include "rfid_stereo_nav/core/planning/near_field_limit.h"
#include "rfid_stereo_nav/ros/nodelet_startup.h"
#include "rfid_stereo_nav/ros/perception_conversions.h"
#include "rfid_stereo_nav/ros/stereo_subscription.h"
#include "rfid_stereo_nav/ros/tf_lookups.h"
#include "rfid_stereo_nav/ros/warning_throttle.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/Range.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace rfid_stereo_nav
{

class NearFieldNodelet : public nodelet::Nodelet
{
  using Image = sensor_msgs::Image;
  using Info = sensor_msgs::CameraInfo;
  static constexpr double kWarnPeriodS = 5.0;

  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    const std::string config_file = requireStringParam(getPrivateNodeHandle(), getName(),
                                                       "config_file", "give a near_field.yaml");
    std::string map_file;
    getPrivateNodeHandle().param("map_file", map_file, std::string());
    try {
      config_ = core::loadNearFieldConfig(config_file);
      near_field_ = std::make_unique<core::NearField>(config_.near_field);
      if (!map_file.empty()) strips_ = core::stripsOf(core::loadTopologicalMap(map_file));
    } catch (const core::ConfigError& e) {
      failStartup(getName(), e.what());
    }
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(10.0));
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    range_pub_ = nh.advertise<sensor_msgs::Range>("near_field/range", 5);
    stereo_ = std::make_unique<StereoSubscription>(
        nh, static_cast<std::uint32_t>(config_.sync_queue_size),
        [this](const Image::ConstPtr& li, const Info::ConstPtr& lc, const Image::ConstPtr& ri,
               const Info::ConstPtr& rc) { onStereo(li, lc, ri, rc); });
    stereo_->setWanted(true);  // always: the navigator does not drive forwards without it
    diagnostics_.setHardwareID("stereo camera (near field)");
    diagnostics_.add("near field", this, &NearFieldNodelet::diagnose);
    timer_ = nh.createTimer(ros::Duration(1.0),
                            [this](const ros::TimerEvent&) { diagnostics_.update(); });
  }

  void onStereo(const Image::ConstPtr& li, const Info::ConstPtr& lc, const Image::ConstPtr& ri,
                const Info::ConstPtr& rc)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time stamp = li->header.stamp;
    if (aboveRateCap(stamp, last_processed_, config_.max_rate_hz)) return;
    StereoCalibration calib;
    cv::Mat left, right;
    std::string why = stereoPairFromMsgs(*li, *lc, *ri, *rc, rectifier_, calib, left, right);
    Eigen::Isometry3d optical_in_base;
    if (why.empty())
      why = lookupIsometry(*tf_buffer_, config_.base_frame, li->header.frame_id, stamp,
                           config_.tf_timeout_s, optical_in_base);
    if (!why.empty()) return skip(why);
    last_processed_ = stamp;
    std::function<bool(const Eigen::Vector3d&)> walls;
    if (!strips_.empty()) {
      mrpt::math::TPose2D base_in_map;
      const std::string no_pose = lookupPlanarPose(*tf_buffer_, config_.map_frame,
                                                   config_.base_frame, stamp, 0.0, base_in_map);
      if (no_pose.empty()) {
        walls = core::mapWalls(strips_, base_in_map, config_.wall_margin_m);
      } else {
        ++walls_kept_;
      }
    }
    const auto start = std::chrono::steady_clock::now();
    core::NearFieldReading reading;
    try {
      reading =
          near_field_->measure(left, right, calib.camera, calib.baseline_m, optical_in_base, walls);
    } catch (const std::exception& e) {
      return skip(std::string("near field failed: ") + e.what());
    }
    total_ms_ +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ++frames_;
    last_reading_ = reading;
    range_pub_.publish(toRange(reading, calib, optical_in_base.translation().x(), stamp));
  }

  /// The reading as a Range; @p camera_x_m: the camera ahead of base_frame's origin [m].
  sensor_msgs::Range toRange(const core::NearFieldReading& reading, const StereoCalibration& calib,
                             double camera_x_m, const ros::Time& stamp) const
  {
    const core::NearFieldParams& p = config_.near_field;
    sensor_msgs::Range r;
    r.header.stamp = stamp;
    r.header.frame_id = config_.base_frame;
    r.radiation_type = sensor_msgs::Range::INFRARED;  // the nearest of the two kinds the type has
    r.field_of_view = static_cast<float>(2.0 * std::atan2(0.5 * calib.size.width, calib.camera.fx));
    // Nearer than the search reaches, the reading is that nearest depth (REP 117: -inf).
    const double nearest_depth_m =
        calib.camera.fx / p.downscale * calib.baseline_m / p.num_disparities;
    r.min_range = static_cast<float>(nearest_depth_m + camera_x_m);
    r.max_range = static_cast<float>(p.max_range_m);
    if (std::isinf(reading.ahead_m)) {
      r.range = std::numeric_limits<float>::infinity();
    } else if (reading.ahead_m <= r.min_range) {
      r.range = -std::numeric_limits<float>::infinity();
    } else {
      r.range = static_cast<float>(reading.ahead_m);
    }
    return r;
  }

  void skip(const std::string& why)
  {
    ++skipped_[why.substr(0, why.find(':'))];
    if (warnings_.due(why)) NODELET_WARN("stereo frame skipped: %s", why.c_str());
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (frames_ == 0) {
      status.summary(diagnostic_msgs::DiagnosticStatus::WARN,
                     "no stereo pair processed yet: the navigator will not drive forwards");
    } else {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "watching ahead");
    }
    status.add("frames processed", frames_);
    status.add("mean processing time [ms]", frames_ ? total_ms_ / frames_ : 0.0);
    status.add("nearest ahead [m]", last_reading_.ahead_m);
    status.add("points in the band", last_reading_.points);
    status.add("frames with the walls kept (no map -> base pose)", walls_kept_);
    for (const auto& [why, n] : skipped_) status.add("frame skipped: " + why, n);
  }

  core::NearFieldConfig config_;
  std::unique_ptr<core::NearField> near_field_;
  std::mutex mutex_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher range_pub_;
  std::unique_ptr<StereoSubscription> stereo_;
  StereoRectifier rectifier_;
  ros::Timer timer_;
  diagnostic_updater::Updater diagnostics_;
  ros::Time last_processed_;
  std::vector<core::CorridorStrip> strips_;  // the map's free space; empty: no map given
  std::uint64_t frames_ = 0, walls_kept_ = 0;
  double total_ms_ = 0.0;
  core::NearFieldReading last_reading_;
  std::map<std::string, std::uint64_t> skipped_;
  WarningThrottle warnings_{kWarnPeriodS};
};

}  // namespace rfid_stereo_nav

PLUGINLIB_EXPORT_CLASS(rfid_stereo_nav::NearFieldNodelet, nodelet::Nodelet)
