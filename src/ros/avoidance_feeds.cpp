#include "rfid_stereo_nav/ros/avoidance_feeds.h"

#include "rfid_stereo_nav/ros/inventory_conversions.h"
#include "rfid_stereo_nav/ros/navigation_conversions.h"

#include <tf2/utils.h>

#include <algorithm>
#include <cmath>

namespace rfid_stereo_nav
{

void AvoidanceFeeds::subscribe(ros::NodeHandle& nh)
{
  estimates_sub_ = nh.subscribe<TagEstimateArray>(
      "rfid/tag_estimates", 5, [this](const TagEstimateArray::ConstPtr& m) { onEstimates(*m); });
  inventory_sub_ = nh.subscribe<RfidInventory>(
      "rfid/inventory", 50, [this](const RfidInventory::ConstPtr& m) { onInventory(*m); });
  obstacles_sub_ = nh.subscribe<DetectedObjectArray>(
      "perception/obstacles", 5,
      [this](const DetectedObjectArray::ConstPtr& m) { onObstacles(*m); });
  people_sub_ = nh.subscribe<DetectedObjectArray>(
      "perception/people", 5, [this](const DetectedObjectArray::ConstPtr& m) { onPeople(*m); });
  searched_sub_ = nh.subscribe<geometry_msgs::PolygonStamped>(
      "perception/people_searched", 5,
      [this](const geometry_msgs::PolygonStamped::ConstPtr& m) { onPeopleSearched(*m); });
}

bool AvoidanceFeeds::inMapFrame(const std_msgs::Header& header, const char* topic)
{
  if (header.frame_id == map_frame_) return true;
  ++refused_;
  ROS_WARN_THROTTLE(5.0, "%s in frame '%s', not the map's '%s': left out (%d so far)", topic,
                    header.frame_id.c_str(), map_frame_.c_str(), refused_);
  return false;
}

void AvoidanceFeeds::onInventory(const RfidInventory& msg)
{
  for (const auto& [id, d] : describedTags(msg)) descriptions_[id] = d;
  for (const RfidReading& r : msg.readings) {
    const auto d = descriptions_.find(r.tag_id);
    if (d == descriptions_.end() || d->second.kind != core::TagKind::kPerson) continue;
    const std::optional<double> bearing =
        antenna_bearing_ ? antenna_bearing_(r.antenna) : std::nullopt;
    if (!bearing) {
      ++unplaced_reads_;
      ROS_WARN_THROTTLE(5.0,
                        "person tag %s read by antenna %d, whose bearing is not known (navigator "
                        "antenna_frames, TF): left out (%d so far)",
                        r.tag_id.c_str(), static_cast<int>(r.antenna), unplaced_reads_);
      continue;
    }
    supervisor_.onPersonTagRead(r.tag_id, *bearing, msg.header.stamp.toSec());
  }
}

void AvoidanceFeeds::onEstimates(const TagEstimateArray& msg)
{
  if (!inMapFrame(msg.header, "rfid/tag_estimates")) return;
  for (const TagEstimate& e : msg.estimates) {
    const auto d = descriptions_.find(e.tag_id);
    // Without its memory there is no r to avoid: it is only "near".
    if (e.kind != TagEstimate::KIND_OBSTACLE || e.state == TagEstimate::STATE_LOST ||
        d == descriptions_.end())
      continue;
    supervisor_.onPosterior(e.tag_id, toPositionEstimate(e.pose), e.area90_m2,
                            core::sizeFromMemory(d->second), msg.header.stamp.toSec());
  }
}

void AvoidanceFeeds::onObstacles(const DetectedObjectArray& msg)
{
  if (!inMapFrame(msg.header, "perception/obstacles")) return;
  for (const DetectedObject& o : msg.objects) {
    // The footprint's sides come from the tag's memory; without it the circle r alone.
    const auto d = descriptions_.find(o.tag_id);
    const core::ObstacleSize size = d != descriptions_.end()
                                        ? core::sizeFromMemory(d->second)
                                        : core::ObstacleSize{o.radius_m, 0.0, 0.0};
    supervisor_.onObstacleSeen(
        o.tag_id, toPositionEstimate(o.pose), size, tf2::getYaw(o.pose.pose.orientation),
        std::sqrt(std::max(0.0, o.pose.covariance[35])), msg.header.stamp.toSec());
  }
}

void AvoidanceFeeds::onPeople(const DetectedObjectArray& msg)
{
  if (!inMapFrame(msg.header, "perception/people")) return;
  for (const DetectedObject& o : msg.objects)
    supervisor_.onPersonSeen(o.tag_id, toPositionEstimate(o.stereo_pose),
                             core::personRadiusM(static_cast<double>(o.width_m)),
                             msg.header.stamp.toSec());
}

void AvoidanceFeeds::onPeopleSearched(const geometry_msgs::PolygonStamped& msg)
{
  if (!inMapFrame(msg.header, "perception/people_searched")) return;
  std::vector<core::PathPoint> searched;
  for (const geometry_msgs::Point32& p : msg.polygon.points)
    searched.push_back(core::PathPoint{p.x, p.y});
  const int dropped = supervisor_.onPeopleSearched(searched, msg.header.stamp.toSec());
  if (dropped > 0) {
    ROS_INFO(
        "dropped %d walker track(s): the camera looked where they were predicted and found "
        "nobody",
        dropped);
  }
}

}  // namespace rfid_stereo_nav
