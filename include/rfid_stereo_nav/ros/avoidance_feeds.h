// What the navigator knows of the obstacles and people around it, from the topics that tell
// it: the RFID posteriors of obstacle tags (with r from their memory), and the stereo
// detections of obstacles and people. Feeds a core::AvoidanceSupervisor; the handlers are
// public so that a test can call them without a ROS master.
#pragma once

#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/planning/avoidance_supervisor.h"

#include <geometry_msgs/PolygonStamped.h>
#include <rfid_stereo_nav/DetectedObjectArray.h>
#include <rfid_stereo_nav/RfidInventory.h>
#include <rfid_stereo_nav/TagEstimateArray.h>
#include <ros/ros.h>
#include <std_msgs/Header.h>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace rfid_stereo_nav
{

class AvoidanceFeeds
{
 public:
  /// The boresight of the antenna of index @p antenna (RfidInventory's) from base_link's x
  /// axis [rad, counter-clockwise], if known.
  using AntennaBearing = std::function<std::optional<double>(int antenna)>;

  /// @p supervisor must outlive this. Estimates, obstacles, people and searched regions must
  /// come in @p map_frame (the supervisor's); others are left out, each with a warning.
  /// @p antenna_bearing places the person tags' reads (none: they are left out).
  AvoidanceFeeds(core::AvoidanceSupervisor& supervisor, std::string map_frame,
                 AntennaBearing antenna_bearing = {})
      : supervisor_(supervisor),
        map_frame_(std::move(map_frame)),
        antenna_bearing_(std::move(antenna_bearing))
  {}

  /// Subscribes rfid/tag_estimates, rfid/inventory, perception/obstacles, perception/people
  /// and perception/people_searched in @p nh's namespace; the callbacks run on @p nh's queue.
  void subscribe(ros::NodeHandle& nh);

  /// Tag memories (an obstacle's r comes from its description), and the reads of person
  /// tags, each on the side of the antenna that read it (AvoidanceSupervisor::onPersonTagRead):
  /// one read by an antenna whose bearing is not known is left out, with a warning.
  void onInventory(const RfidInventory& msg);
  /// Obstacle posteriors; those of tags not described yet (no r to avoid) and lost tags are
  /// left out.
  void onEstimates(const TagEstimateArray& msg);
  /// Obstacles measured by stereo (map frame).
  void onObstacles(const DetectedObjectArray& msg);
  /// People seen by stereo (their stereo pose, map frame; r from their seen width).
  void onPeople(const DetectedObjectArray& msg);
  /// Where a frame surely looked for people (map frame): walkers' tracks predicted there that
  /// the frame did not find count a miss (AvoidanceSupervisor::onPeopleSearched).
  void onPeopleSearched(const geometry_msgs::PolygonStamped& msg);

  /// Messages left out for coming in another frame than the map's.
  int refused() const { return refused_; }
  /// Person tags' reads left out for coming from an antenna whose bearing is not known.
  int unplacedReads() const { return unplaced_reads_; }

 private:
  /// True when @p header is in map_frame_; otherwise warns (naming @p topic) and counts it.
  bool inMapFrame(const std_msgs::Header& header, const char* topic);

  core::AvoidanceSupervisor& supervisor_;
  std::string map_frame_;
  int refused_ = 0;
  AntennaBearing antenna_bearing_;
  int unplaced_reads_ = 0;
  std::map<std::string, core::TagDescription> descriptions_;
  ros::Subscriber estimates_sub_, inventory_sub_, obstacles_sub_, people_sub_, searched_sub_;
};

}  // namespace rfid_stereo_nav
