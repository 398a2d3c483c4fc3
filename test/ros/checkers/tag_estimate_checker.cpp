// tag_estimate_checker: the generic rostest checker of tag localization. Waits for the
// ground truth and for the estimates, and at the end checks every true tag against the last
// estimate of the same id.
//
// Parameters (private):
//   ~truth_topic         ground truth (TagEstimateArray), default /ground_truth/tags
//   ~truth_objects_topic when set, the ground truth is the simulator's GroundTruthObjectArray
//                        on this topic instead
//   ~tags                when set, only these tags (comma-separated ids) are checked
//   ~estimates_topic     default /rfid/tag_estimates
//   ~duration_s          how long to collect after the first estimate [s, ROS time]
//   ~max_error_m         largest allowed distance estimate - truth [m]
//   ~max_area90_m2       largest allowed 90% region [m^2]
//   ~min_updates         fewest posterior updates the estimate must have had
//   ~expect_label        when set, the label the estimate must carry (from tag memory)
//   ~grid_topic          when set, a posterior grid (OccupancyGrid) must arrive on it

#include <gtest/gtest.h>
#include <nav_msgs/OccupancyGrid.h>
#include <rfid_stereo_nav/GroundTruthObjectArray.h>
#include <rfid_stereo_nav/TagEstimateArray.h>
#include <ros/ros.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>

namespace
{

rfid_stereo_nav::TagEstimateArray g_truth, g_last;
bool g_have_truth = false;
int g_estimates = 0;
int g_grids = 0;
ros::Time g_first_estimate;

void onTruth(const rfid_stereo_nav::TagEstimateArray::ConstPtr& m)
{
  g_truth = *m;
  g_have_truth = true;
}

/// The simulator's ground truth, as the TagEstimateArray the checks read.
void onTruthObjects(const rfid_stereo_nav::GroundTruthObjectArray::ConstPtr& m)
{
  g_truth.header = m->header;
  g_truth.estimates.clear();
  for (const auto& o : m->objects) {
    rfid_stereo_nav::TagEstimate t;
    t.tag_id = o.tag_id;
    t.pose.pose = o.pose;
    g_truth.estimates.push_back(t);
  }
  g_have_truth = true;
}

void onEstimates(const rfid_stereo_nav::TagEstimateArray::ConstPtr& m)
{
  if (m->estimates.empty()) return;
  if (g_estimates++ == 0) g_first_estimate = ros::Time::now();
  g_last = *m;
}

void onGrid(const nav_msgs::OccupancyGrid::ConstPtr& g)
{
  if (!g->data.empty()) ++g_grids;
}

TEST(TagEstimateChecker, EstimatesMatchTheRecordedTruth)
{
  ros::NodeHandle nh, pnh("~");
  const std::string truth_topic = pnh.param<std::string>("truth_topic", "/ground_truth/tags");
  const std::string estimates_topic =
      pnh.param<std::string>("estimates_topic", "/rfid/tag_estimates");
  const double duration_s = pnh.param("duration_s", 20.0);
  const double max_error_m = pnh.param("max_error_m", 0.3);
  const double max_area_m2 = pnh.param("max_area90_m2", 0.5);
  const int min_updates = pnh.param("min_updates", 10);
  const std::string expect_label = pnh.param<std::string>("expect_label", "");
  const std::string grid_topic = pnh.param<std::string>("grid_topic", "");

  const std::string truth_objects_topic = pnh.param<std::string>("truth_objects_topic", "");
  std::set<std::string> only;
  std::stringstream tags(pnh.param<std::string>("tags", ""));
  for (std::string t; std::getline(tags, t, ',');) only.insert(t);

  ros::Subscriber truth_sub = truth_objects_topic.empty()
                                  ? nh.subscribe(truth_topic, 10, onTruth)
                                  : nh.subscribe(truth_objects_topic, 10, onTruthObjects);
  ros::Subscriber est_sub = nh.subscribe(estimates_topic, 10, onEstimates);
  ros::Subscriber grid_sub;
  if (!grid_topic.empty()) grid_sub = nh.subscribe(grid_topic, 10, onGrid);

  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(120.0);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::spinOnce();
    ros::WallDuration(0.01).sleep();
    if (g_estimates > 0 && (ros::Time::now() - g_first_estimate).toSec() > duration_s) break;
  }
  ASSERT_TRUE(g_have_truth) << "no ground truth on " << truth_topic;
  ASSERT_GT(g_estimates, 0) << "no estimates on " << estimates_topic;
  ASSERT_FALSE(g_truth.estimates.empty());
  std::size_t checked = 0;
  for (const auto& truth : g_truth.estimates) {
    if (!only.empty() && !only.count(truth.tag_id)) continue;
    ++checked;
    const rfid_stereo_nav::TagEstimate* found = nullptr;
    for (const auto& e : g_last.estimates) {
      if (e.tag_id == truth.tag_id) found = &e;
    }
    ASSERT_NE(found, nullptr) << "no estimate of tag " << truth.tag_id;
    EXPECT_EQ(found->header.frame_id, g_truth.header.frame_id);
    const double error = std::hypot(found->pose.pose.position.x - truth.pose.pose.position.x,
                                    found->pose.pose.position.y - truth.pose.pose.position.y);
    EXPECT_LE(error, max_error_m) << "tag " << truth.tag_id;
    EXPECT_LE(found->area90_m2, max_area_m2) << "tag " << truth.tag_id;
    EXPECT_GE(static_cast<int>(found->updates), min_updates) << "tag " << truth.tag_id;
    EXPECT_GT(found->pose.covariance[0], 0.0);
    EXPECT_GT(found->pose.covariance[7], 0.0);
    if (!expect_label.empty()) {
      EXPECT_EQ(found->label, expect_label);
    }
  }
  EXPECT_EQ(checked, only.empty() ? g_truth.estimates.size() : only.size())
      << "a tag of ~tags is not in the ground truth";
  if (!grid_topic.empty()) {
    EXPECT_GT(g_grids, 0) << "no posterior grid on " << grid_topic;
  }
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "tag_estimate_checker");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
