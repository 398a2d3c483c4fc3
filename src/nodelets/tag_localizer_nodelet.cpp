// tag_localizer: RFID inventory cycles + antenna poses from TF -> one posterior grid per tag.
//
// Subscribes  rfid/inventory          (rfid_stereo_nav/RfidInventory)
//             perception/obstacles    (rfid_stereo_nav/DetectedObjectArray: each object's
//                                      stereo_pose, the camera's measurement alone, refines
//                                      its tag's posterior as a Gaussian likelihood)
// Publishes   rfid/tag_estimates      (rfid_stereo_nav/TagEstimateArray, map frame)
//             rfid/posterior/<tag>    (nav_msgs/OccupancyGrid, latched, 100 = peak cell)
//             rfid/markers            (visualization_msgs/MarkerArray)
//             /diagnostics            (input counters)
// Parameters  ~config_file            (path of launch/config/tag_localizer.yaml's format)
//             ~map_file               (maps/*.topo.yaml: its corridors are the posteriors'
//                                      free space, posterior.outside_free_space_prior;
//                                      empty: a uniform prior)

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/nav/topological_map.h"
#include "rfid_stereo_nav/core/planning/avoidance_geometry.h"
#include "rfid_stereo_nav/core/rfid/tracker_config.h"
#include "rfid_stereo_nav/ros/conversions.h"
#include "rfid_stereo_nav/ros/inventory_conversions.h"
#include "rfid_stereo_nav/ros/nodelet_startup.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nodelet/nodelet.h>
#include <rfid_stereo_nav/DetectedObjectArray.h>
#include <rfid_stereo_nav/RfidInventory.h>
#include <rfid_stereo_nav/TagEstimateArray.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>
#include <pluginlib/class_list_macros.hpp>

#include <deque>
#include <map>
#include <memory>
#include <mutex>

namespace rfid_stereo_nav
{

class TagLocalizerNodelet : public nodelet::Nodelet
{
 public:
  ~TagLocalizerNodelet() override = default;

 private:
  struct Pending
  {
    RfidInventory::ConstPtr msg;
    ros::Time received;
  };

  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    const std::string config_file =
        requireStringParam(pnh, getName(), "config_file", "give the path of a tag_localizer.yaml");
    std::string map_file;
    pnh.param("map_file", map_file, std::string());
    try {
      config_ = core::loadTagLocalizerConfig(config_file);
      if (!map_file.empty()) strips_ = core::stripsOf(core::loadTopologicalMap(map_file));
    } catch (const core::ConfigError& e) {
      failStartup(getName(), e.what());
    }
    const std::string prior =
        strips_.empty() ? std::string("uniform (no ~map_file)") : "the corridors of " + map_file;
    NODELET_INFO("tag posteriors' prior: %s", prior.c_str());
    resetTracker();
    for (const core::AntennaConfig& a : config_.antennas) {
      NODELET_INFO("antenna %d in frame '%s': %s", a.id, a.frame.c_str(),
                   a.model->describe().c_str());
    }

    tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(30.0));
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    estimates_pub_ = nh.advertise<TagEstimateArray>("rfid/tag_estimates", 10);
    markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>("rfid/markers", 10);
    inventory_sub_ = nh.subscribe("rfid/inventory", 200, &TagLocalizerNodelet::onInventory, this);
    obstacles_sub_ =
        nh.subscribe("perception/obstacles", 10, &TagLocalizerNodelet::onObstacles, this);
    drain_timer_ = nh.createTimer(ros::Duration(0.02), [this](const ros::TimerEvent&) { drain(); });
    publish_timer_ = nh.createTimer(ros::Duration(1.0 / config_.publish_rate_hz),
                                    [this](const ros::TimerEvent&) { publish(); });

    diagnostics_.setHardwareID("rfid_tag_localizer");
    diagnostics_.add("tag localizer input", this, &TagLocalizerNodelet::diagnose);
  }

  void onInventory(const RfidInventory::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.push_back(Pending{msg, ros::Time::now()});
    drainLocked();
  }

  // Not stereo_pose's fused sibling `pose`: that already holds this posterior.
  void onObstacles(const DetectedObjectArray::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const DetectedObject& o : msg->objects) {
      const auto& c = o.stereo_pose.covariance;
      core::PositionMeasurement z;
      z.x_m = o.stereo_pose.pose.position.x;
      z.y_m = o.stereo_pose.pose.position.y;
      z.cov_xx_m2 = c[0];
      z.cov_xy_m2 = c[1];
      z.cov_yy_m2 = c[7];
      std::vector<std::string> problems;
      tracker_->applyPosition(o.tag_id, z, msg->header.stamp.toSec(), &problems);
      for (const std::string& problem : problems) {
        NODELET_WARN_THROTTLE(5.0, "perception/obstacles: %s", problem.c_str());
      }
    }
  }

  void drain()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    drainLocked();
  }

  // Cycles are applied in arrival order; one whose transforms are late waits up to
  // tf_timeout_s, then goes in without the antennas that still have no transform.
  void drainLocked()
  {
    resetOnTimeJump();
    while (!pending_.empty()) {
      const Pending& p = pending_.front();
      AntennaLookup lookup = lookupAntennas(*tf_buffer_, config_, *p.msg);
      const bool waited_enough = (ros::Time::now() - p.received).toSec() >= config_.tf_timeout_s ||
                                 ros::Time::now() < p.received;
      if (!lookup.missing_tf.empty() && !waited_enough) return;
      missing_tf_ += lookup.missing_tf.size();
      for (const std::string& problem : lookup.problems) {
        NODELET_WARN_THROTTLE(5.0, "%s", problem.c_str());
      }
      std::vector<std::string> problems;
      tracker_->process(toCycle(*p.msg, std::move(lookup.antennas)), &problems);
      for (const std::string& problem : problems) {
        NODELET_WARN_THROTTLE(5.0, "rfid/inventory: %s", problem.c_str());
      }
      pending_.pop_front();
    }
  }

  void resetTracker()
  {
    tracker_ = std::make_unique<core::TagTracker>(config_.tracker, config_.models());
    tracker_->setRegistry(config_.registry);
    if (!strips_.empty()) tracker_->setFreeSpace(core::insideStrips(strips_));
  }

  // A bag played with --loop, or a restarted simulation, moves the clock back: the stored
  // posteriors belong to another run.
  void resetOnTimeJump()
  {
    const ros::Time now = ros::Time::now();
    if (!last_now_.isZero() && now + ros::Duration(1.0) < last_now_) {
      NODELET_WARN("time jumped back from %.3f to %.3f s: all tag posteriors cleared",
                   last_now_.toSec(), now.toSec());
      resetTracker();
      tf_buffer_->clear();
      pending_.clear();
      grid_pubs_.clear();
    }
    last_now_ = now;
  }

  void publish()
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    TagEstimateArray array;
    array.header.frame_id = config_.map_frame;
    array.header.stamp = now;
    visualization_msgs::MarkerArray markers;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    markers.markers.push_back(clear);
    int marker_id = 0;
    for (const core::TagEstimate& e : tracker_->estimates(now.toSec())) {
      const core::TagPosterior* posterior = tracker_->posterior(e.tag_id);
      array.estimates.push_back(toMsg(e, config_.map_frame, ros::Time(e.last_seen_s)));
      appendTagMarkers(e, *posterior, config_.map_frame, now, marker_id, markers);
      marker_id += 3;
      ros::Publisher& grid_pub = gridPublisher(e.tag_id);
      const auto published = grid_updates_.find(e.tag_id);
      const bool changed = published == grid_updates_.end() || published->second != e.updates;
      if (changed && grid_pub.getNumSubscribers() > 0) {
        grid_pub.publish(toOccupancyGrid(*posterior, config_.map_frame, now));
        grid_updates_[e.tag_id] = e.updates;
      }
    }
    estimates_pub_.publish(array);
    markers_pub_.publish(markers);
    diagnostics_.update();
  }

  ros::Publisher& gridPublisher(const std::string& tag_id)
  {
    auto it = grid_pubs_.find(tag_id);
    if (it == grid_pubs_.end()) {
      const std::string topic = "rfid/posterior/" + rosNameForTag(tag_id);
      // A new subscriber (rviz opened late) gets the last grid at once.
      it = grid_pubs_
               .emplace(tag_id, getNodeHandle().advertise<nav_msgs::OccupancyGrid>(
                                    topic, 1,
                                    [this, tag_id](const ros::SingleSubscriberPublisher&) {
                                      std::lock_guard<std::mutex> lock(mutex_);
                                      grid_updates_.erase(tag_id);
                                    }))
               .first;
    }
    return it->second;
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& status)
  {
    const core::InputCounters& c = tracker_->counters();
    const std::uint64_t dropped = c.dropped() + missing_tf_;
    if (dropped > last_dropped_) {
      status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN,
                      "%lu inputs dropped or degraded since the last report",
                      static_cast<unsigned long>(dropped - last_dropped_));
    } else {
      status.summary(diagnostic_msgs::DiagnosticStatus::OK, "all input accepted");
    }
    last_dropped_ = dropped;
    status.add("tracked tags", tracker_->trackedCount());
    status.add("cycles accepted", c.cycles_accepted);
    status.add("cycles with bad stamp", c.cycles_bad_stamp);
    status.add("cycles with stamp going backwards", c.cycles_stamp_backwards);
    status.add("antennas without transform", missing_tf_);
    status.add("antennas with non-finite pose", c.antennas_bad_pose);
    status.add("unknown antennas", c.antennas_unknown);
    status.add("reads by unusable antennas", c.reads_unknown_antenna);
    status.add("reads without tag id", c.reads_empty_id);
    status.add("reads with non-finite rssi", c.reads_bad_rssi);
    status.add("reads with bad tag memory", c.reads_bad_memory);
    status.add("new tags refused (capacity)", c.tags_refused_capacity);
    status.add("lost tags evicted", c.tags_evicted);
    status.add("stereo positions applied", c.positions_applied);
    status.add("stereo positions rejected", c.positions_rejected);
  }

  core::TagLocalizerConfig config_;
  std::vector<core::CorridorStrip> strips_;  // the map's corridors; empty: no ~map_file
  std::unique_ptr<core::TagTracker> tracker_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber inventory_sub_, obstacles_sub_;
  ros::Publisher estimates_pub_, markers_pub_;
  std::map<std::string, ros::Publisher> grid_pubs_;
  std::map<std::string, std::size_t> grid_updates_;
  ros::Timer drain_timer_, publish_timer_;
  diagnostic_updater::Updater diagnostics_;
  std::deque<Pending> pending_;
  std::uint64_t missing_tf_ = 0;
  std::uint64_t last_dropped_ = 0;
  ros::Time last_now_;
  std::mutex mutex_;
};

}  // namespace rfid_stereo_nav

PLUGINLIB_EXPORT_CLASS(rfid_stereo_nav::TagLocalizerNodelet, nodelet::Nodelet)
