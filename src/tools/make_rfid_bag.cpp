// make_rfid_bag: records a simulated corridor pass as a rosbag, the way the robot's drivers
// would: rfid/inventory cycles, TF map->odom->base_link->antennas, and the ground truth.
//
//   make_rfid_bag --seed 7 --out test/data/rfid_pass_seed7.bag [--alpha-deg 30]
//                 [--truth-json truth.json]
//
// Topics: /rfid/inventory (RfidInventory, frame base_link), /tf, /tf_static,
// /ground_truth/tags (TagEstimateArray: true positions, zero covariance),
// /ground_truth/robot_pose (geometry_msgs/PoseStamped, map frame).

#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/sim/rfid_pass.h"
#include "rfid_stereo_nav/ros/inventory_conversions.h"

#include <geometry_msgs/PoseStamped.h>
#include <rfid_stereo_nav/TagEstimateArray.h>
#include <rosbag/bag.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace rfid_stereo_nav;

namespace
{

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "make_rfid_bag: " << why
            << "\nusage: make_rfid_bag --seed N --out FILE.bag [--alpha-deg A]"
               " [--truth-json FILE]\n";
  std::exit(2);
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child,
                                          const mrpt::math::TPose2D& p, const ros::Time& stamp)
{
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = stamp;
  t.child_frame_id = child;
  t.transform.translation.x = p.x;
  t.transform.translation.y = p.y;
  tf2::Quaternion q;
  q.setRPY(0.0, 0.0, p.phi);
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

struct Options
{
  std::uint64_t seed = 7;
  double alpha_deg = 30.0;
  std::string out_path;
  std::string truth_json_path;  ///< empty: no truth file
};

/// The options of the command line; a bad flag exits through usage(). A number that does not
/// parse throws (std::stoull, std::stod).
Options parseArgs(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--seed") {
      o.seed = std::stoull(v);
    } else if (a == "--alpha-deg") {
      o.alpha_deg = std::stod(v);
    } else if (a == "--out") {
      o.out_path = v;
    } else if (a == "--truth-json") {
      o.truth_json_path = v;
    } else {
      usage("unknown argument " + a);
    }
  }
  if (o.out_path.empty()) usage("--out is required");
  return o;
}

/// The tagged chair of the pass, as its tag memory describes it.
core::TagDescription chairDescription()
{
  core::TagDescription chair;
  chair.kind = core::TagKind::kObstacle;
  chair.object_class = core::ObjectClass::kChair;
  chair.hue_min = 0;
  chair.hue_max = 10;
  chair.sat_min = 120;
  chair.val_min = 60;
  chair.footprint_length_m = chair.footprint_width_m = 0.45;
  chair.radius_m = 0.32;
  chair.height_m = 0.85;
  chair.label = "red chair";
  return chair;
}

struct Result
{
  core::TagDescription chair;
  double cycle_period_s = 0.0;
  core::RfidRecording recording;
};

/// The simulated pass.
Result run(const Options& o)
{
  Result r;
  r.chair = chairDescription();
  const auto memory = core::encodeTagMemory(r.chair);
  core::PassScenario scenario = core::passWithAlpha(o.alpha_deg);
  scenario.tag_memory.assign(memory.begin(), memory.end());
  const core::RfidTruthModel truth{core::RfidTruthParams{}};
  r.recording = core::simulatePass(scenario, truth, o.seed);
  r.cycle_period_s = 1.0 / scenario.cycle_rate_hz;
  return r;
}

/// The true tag positions of @p rec, stamped @p stamp in the map frame.
TagEstimateArray truthMessage(const core::RfidRecording& rec, const core::TagDescription& chair,
                              const ros::Time& stamp)
{
  TagEstimateArray truth_msg;
  truth_msg.header.frame_id = "map";
  truth_msg.header.stamp = stamp;
  for (const core::TruthTag& t : rec.tags) {
    TagEstimate e;
    e.header = truth_msg.header;
    e.tag_id = t.id;
    e.kind = static_cast<std::uint8_t>(chair.kind);
    e.object_class = static_cast<std::uint8_t>(chair.object_class);
    e.label = chair.label;
    e.pose.pose.position.x = t.x_m;
    e.pose.pose.position.y = t.y_m;
    e.pose.pose.orientation.w = 1.0;
    truth_msg.estimates.push_back(e);
  }
  return truth_msg;
}

/// One cycle of the pass: TF, ground-truth pose and inventory, with stamps shifted by @p t0_s.
void writeCycle(rosbag::Bag& bag, const core::RecordedCycle& c, double t0_s, double period_s)
{
  const ros::Time stamp(t0_s + c.cycle.stamp_s);
  tf2_msgs::TFMessage tf;
  tf.transforms.push_back(transform("map", "odom", mrpt::math::TPose2D(0, 0, 0), stamp));
  tf.transforms.push_back(transform("odom", "base_link", c.reported_robot, stamp));
  bag.write("/tf", stamp, tf);
  geometry_msgs::PoseStamped gt;
  gt.header.frame_id = "map";
  gt.header.stamp = stamp;
  const geometry_msgs::TransformStamped g = transform("map", "base_link", c.true_robot, stamp);
  gt.pose.position.x = g.transform.translation.x;
  gt.pose.position.y = g.transform.translation.y;
  gt.pose.orientation = g.transform.rotation;
  bag.write("/ground_truth/robot_pose", stamp, gt);
  core::InventoryCycle shifted = c.cycle;
  shifted.stamp_s += t0_s;
  // The reader stamps a cycle a little after the pose it was read at; the TF is there first.
  bag.write("/rfid/inventory", stamp + ros::Duration(0.001), toMsg(shifted, "base_link", period_s));
}

/// Writes the bag of --out. More antennas than frame names exits through usage(); a bag that
/// cannot be written throws.
void writeBag(const Result& r, const std::string& path)
{
  const core::RfidRecording& rec = r.recording;
  // Stamps start at a round 100 s: a bag should not start at time zero (ros::Time(0) means
  // "latest" to TF).
  const double t0 = 100.0;
  const std::vector<std::string> antenna_frames{"rfid_antenna_left", "rfid_antenna_right"};
  if (rec.antenna_mounts.size() > antenna_frames.size()) usage("more antennas than frames");
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  bag.setCompression(rosbag::compression::BZ2);
  const ros::Time start(t0 + rec.cycles.front().cycle.stamp_s - 0.1);

  tf2_msgs::TFMessage statics;
  for (std::size_t a = 0; a < rec.antenna_mounts.size(); ++a) {
    statics.transforms.push_back(
        transform("base_link", antenna_frames[a], rec.antenna_mounts[a], start));
  }
  bag.write("/tf_static", start, statics);
  const TagEstimateArray truth_msg = truthMessage(rec, r.chair, start);
  bag.write("/ground_truth/tags", start, truth_msg);
  for (const core::RecordedCycle& c : rec.cycles) writeCycle(bag, c, t0, r.cycle_period_s);
  bag.write("/ground_truth/tags", ros::Time(t0 + rec.cycles.back().cycle.stamp_s), truth_msg);
  bag.close();
}

/// Writes the bag and the truth file, then prints the summary line. A truth file that cannot
/// be written exits through usage().
void report(const Result& r, const Options& o)
{
  writeBag(r, o.out_path);
  const core::RfidRecording& rec = r.recording;
  if (!o.truth_json_path.empty()) {
    std::ofstream t(o.truth_json_path);
    if (!t) usage("cannot write " + o.truth_json_path);
    core::writeTruthJson(rec.tags, t);
  }
  std::printf("%zu cycles, tag %s at (%.3f, %.3f) -> %s\n", rec.cycles.size(),
              rec.tags.front().id.c_str(), rec.tags.front().x_m, rec.tags.front().y_m,
              o.out_path.c_str());
}

}  // namespace

int main(int argc, char** argv)
{
  const Options options = parseArgs(argc, argv);
  report(run(options), options);
  return 0;
}
