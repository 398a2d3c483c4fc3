// sim_checker: rostest checker of the whole simulated robot (launch/sim.launch with a short
// scripted drive): the robot moves, the wheel odometry and the ground truth agree, the camera
// runs at its rate, and the RFID inventory agrees with where the tags really are.
//
// Parameters (private): ~min_distance_m (the drive's length, at least), ~timeout_s (simulated
// seconds to wait for waypoint_follower/done), ~odom_tolerance_m (odometry against truth at
// the end), ~max_read_range_m (no tag is read from further than this: the truth model's
// spurious-read range plus a margin), ~min_camera_hz (frames per simulated second).

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rfid_stereo_nav/GroundTruthObjectArray.h>
#include <rfid_stereo_nav/RfidInventory.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Bool.h>
#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>

#include <cmath>
#include <deque>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace
{

double yawOf(const geometry_msgs::Quaternion& q)
{
  double roll = 0.0, pitch = 0.0, yaw = 0.0;
  tf2::Matrix3x3(tf2::Quaternion(q.x, q.y, q.z, q.w)).getRPY(roll, pitch, yaw);
  return yaw;
}

struct State
{
  std::mutex mutex;
  std::deque<nav_msgs::Odometry> truth;  // the last minute of it
  nav_msgs::Odometry first_truth, odom;
  bool have_truth = false, have_odom = false, done = false;
  std::map<std::string, geometry_msgs::Point> tags;  // true positions
  int cycles = 0, reads = 0, reads_too_far = 0, reads_unknown = 0;
  double farthest_read_m = 0.0;
  double max_read_range_m = 6.5;
  std::set<std::string> read_tags;
  int frames = 0;
  ros::Time first_frame, last_frame;
} g;

const nav_msgs::Odometry* truthAt(const ros::Time& t)
{
  const nav_msgs::Odometry* best = nullptr;
  for (const auto& m : g.truth) {
    if (!best ||
        std::abs((m.header.stamp - t).toSec()) < std::abs((best->header.stamp - t).toSec()))
      best = &m;
  }
  return best;
}

void onTruth(const nav_msgs::Odometry::ConstPtr& m)
{
  std::lock_guard<std::mutex> lock(g.mutex);
  if (!g.have_truth) g.first_truth = *m;
  g.have_truth = true;
  g.truth.push_back(*m);
  while (g.truth.size() > 3000) g.truth.pop_front();
}

void onOdom(const nav_msgs::Odometry::ConstPtr& m)
{
  std::lock_guard<std::mutex> lock(g.mutex);
  g.odom = *m;
  g.have_odom = true;
}

void onObjects(const rfid_stereo_nav::GroundTruthObjectArray::ConstPtr& m)
{
  std::lock_guard<std::mutex> lock(g.mutex);
  for (const auto& o : m->objects) g.tags[o.tag_id] = o.pose.position;
}

/// Counts the cycle's reads, and those of unknown tags or from beyond the truth model's reach
/// (the distance from the robot's true position at the cycle's stamp).
void onInventory(const rfid_stereo_nav::RfidInventory::ConstPtr& m)
{
  std::lock_guard<std::mutex> lock(g.mutex);
  const nav_msgs::Odometry* robot = truthAt(m->header.stamp);
  if (!robot || g.tags.empty()) return;
  ++g.cycles;
  for (const auto& r : m->readings) {
    ++g.reads;
    g.read_tags.insert(r.tag_id);
    const auto it = g.tags.find(r.tag_id);
    if (it == g.tags.end()) {
      ++g.reads_unknown;
      continue;
    }
    const double d = std::hypot(it->second.x - robot->pose.pose.position.x,
                                it->second.y - robot->pose.pose.position.y);
    g.farthest_read_m = std::max(g.farthest_read_m, d);
    g.reads_too_far += d > g.max_read_range_m;
  }
}

void onImage(const sensor_msgs::Image::ConstPtr& m)
{
  std::lock_guard<std::mutex> lock(g.mutex);
  if (g.frames++ == 0) g.first_frame = m->header.stamp;
  g.last_frame = m->header.stamp;
}

void onDone(const std_msgs::Bool::ConstPtr& m)
{
  std::lock_guard<std::mutex> lock(g.mutex);
  g.done = g.done || m->data;
}

std::vector<ros::Subscriber> subscribeAll(ros::NodeHandle& nh)
{
  return {nh.subscribe("ground_truth/odom", 100, onTruth),
          nh.subscribe("odom", 100, onOdom),
          nh.subscribe("ground_truth/objects", 100, onObjects),
          nh.subscribe("rfid/inventory", 100, onInventory),
          nh.subscribe("stereo/left/image_raw", 100, onImage),
          nh.subscribe("waypoint_follower/done", 100, onDone)};
}

/// Waits for waypoint_follower/done, at most @p timeout_s simulated seconds from the first
/// tick of the clock, and three times that in wall time (the simulated clock might not run).
void waitUntilDone(double timeout_s)
{
  const ros::WallTime wall_deadline = ros::WallTime::now() + ros::WallDuration(3.0 * timeout_s);
  ros::Time start;
  for (;;) {
    ros::WallDuration(0.1).sleep();
    std::lock_guard<std::mutex> lock(g.mutex);
    if (start.isZero() && !ros::Time::now().isZero()) start = ros::Time::now();
    if (g.done) return;
    ASSERT_LT(ros::WallTime::now(), wall_deadline) << "the simulated clock does not advance";
    ASSERT_TRUE(start.isZero() || (ros::Time::now() - start).toSec() < timeout_s)
        << "waypoint_follower/done never came";
  }
}

}  // namespace

TEST(SimChecker, OdometryGroundTruthAndInventoryAgree)
{
  ros::NodeHandle nh, pnh("~");
  const double min_distance_m = pnh.param("min_distance_m", 1.0);
  const double timeout_s = pnh.param("timeout_s", 60.0);
  const double odom_tolerance_m = pnh.param("odom_tolerance_m", 0.05);
  g.max_read_range_m = pnh.param("max_read_range_m", 6.5);
  const double min_camera_hz = pnh.param("min_camera_hz", 9.5);

  const std::vector<ros::Subscriber> subscribers = subscribeAll(nh);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ASSERT_NO_FATAL_FAILURE(waitUntilDone(timeout_s));
  ros::WallDuration(1.0).sleep();  // a last odometry and truth after the stop
  std::lock_guard<std::mutex> lock(g.mutex);
  ASSERT_TRUE(g.have_truth && g.have_odom);

  // The robot moved as far as the drive is long.
  const auto& p0 = g.first_truth.pose.pose;
  const auto& p1 = g.truth.back().pose.pose;
  const double travelled = std::hypot(p1.position.x - p0.position.x, p1.position.y - p0.position.y);
  EXPECT_GE(travelled, min_distance_m);

  // Odometry, mapped into the map frame by the start pose (map -> odom is fixed there), lands
  // where the robot really is: within the tolerance, but not exactly (slip, radius errors).
  const double yaw0 = yawOf(p0.orientation);
  const auto& o = g.odom.pose.pose.position;
  const double ox = p0.position.x + std::cos(yaw0) * o.x - std::sin(yaw0) * o.y;
  const double oy = p0.position.y + std::sin(yaw0) * o.x + std::cos(yaw0) * o.y;
  const double odom_error = std::hypot(ox - p1.position.x, oy - p1.position.y);
  EXPECT_LT(odom_error, odom_tolerance_m) << "odometry (" << ox << ", " << oy << ") truth ("
                                          << p1.position.x << ", " << p1.position.y << ")";
  EXPECT_GT(odom_error, 0.0);

  // Every tag read is a tag of the world, read from within the truth model's reach; and the
  // reader did read (several tags of node A lie within reach of this drive).
  EXPECT_GT(g.cycles, 50);
  EXPECT_EQ(g.reads_unknown, 0);
  EXPECT_EQ(g.reads_too_far, 0) << "farthest read " << g.farthest_read_m << " m";
  EXPECT_GE(g.read_tags.size(), 3u);

  // The camera keeps its rate in simulated time.
  ASSERT_GT(g.frames, 10);
  const double camera_hz = (g.frames - 1) / (g.last_frame - g.first_frame).toSec();
  EXPECT_GE(camera_hz, min_camera_hz);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "sim_checker");
  return RUN_ALL_TESTS();
}
