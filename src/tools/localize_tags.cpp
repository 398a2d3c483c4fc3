// localize_tags: tag localization offline, from a rosbag or a CSV of inventory cycles.
//
//   localize_tags --csv cycles.csv --sensor-model model.yaml
//   localize_tags --bag run.bag [--config tag_localizer.yaml] [--sensor-model model.yaml]
//                 [--inventory-topic /rfid/inventory] [--pose-topic /robot_pose --base-frame
//                 base_link]
//
// CSV: header t,x,y,yaw,tag_id,seen (one row per tag per cycle, antenna pose in the map frame).
// Bag: RfidInventory on the inventory topic; antenna poses from /tf and /tf_static, or the
// robot pose from a pose topic (geometry_msgs/PoseStamped, PoseWithCovarianceStamped or
// nav_msgs/Odometry, in the map frame) composed with the antenna mounts from /tf_static.
// --dump-dir DIR writes, for the figures, each tag's posterior after 1 and 5 updates and at the
// end (posterior_<tag>_<n>.txt: "x_min y_min cell nx ny updates stamp" then the
// probabilities, x fastest)
// and the antenna poses of every cycle (path.csv: t,antenna,x,y,yaw,seen).
// Prints a table, then as its last line a JSON array:
//   [{"tag_id": ..., "x": ..., "y": ..., "area90_m2": ..., "updates": ...}]

#include "rfid_stereo_nav/core/common/json.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/rfid/cycle_csv.h"
#include "rfid_stereo_nav/core/rfid/tracker_config.h"
#include "rfid_stereo_nav/ros/inventory_conversions.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <set>
#include <string>

using namespace rfid_stereo_nav;

namespace
{

struct Options
{
  std::string csv, bag, config, sensor_model;
  std::string inventory_topic = "/rfid/inventory";
  std::string pose_topic;
  std::string base_frame = "base_link";
  std::string dump_dir;
};

/// Writes posterior snapshots and the path for the figures (--dump-dir).
class Dumper
{
 public:
  explicit Dumper(const std::string& dir) : dir_(dir)
  {
    if (dir_.empty()) return;
    path_.open(dir_ + "/path.csv");
    if (!path_) throw std::runtime_error("cannot write " + dir_ + "/path.csv");
    path_ << "t,antenna,x,y,yaw,seen\n";
  }

  void cycle(const core::InventoryCycle& c, const core::TagTracker& tracker)
  {
    if (dir_.empty()) return;
    for (const core::CycleAntenna& a : c.antennas) {
      bool seen = false;
      for (const core::TagRead& r : c.reads) seen = seen || r.antenna == a.antenna;
      path_ << c.stamp_s << ',' << a.antenna << ',' << a.pose_in_map.x << ',' << a.pose_in_map.y
            << ',' << a.pose_in_map.phi << ',' << (seen ? 1 : 0) << '\n';
    }
    for (const core::TagRead& r : c.reads) {
      const core::TagPosterior* p = tracker.posterior(r.tag_id);
      if (!p) continue;
      for (const std::size_t n : {std::size_t{1}, std::size_t{5}}) {
        if (p->updates() >= n && !written_.count({r.tag_id, n})) {
          write(*p, r.tag_id, std::to_string(n), c.stamp_s);
          written_.insert({r.tag_id, n});
        }
      }
    }
  }

  void finish(const core::TagTracker& tracker, const std::vector<core::TagEstimate>& estimates)
  {
    if (dir_.empty()) return;
    for (const core::TagEstimate& e : estimates) {
      write(*tracker.posterior(e.tag_id), e.tag_id, "final", e.last_seen_s);
    }
  }

 private:
  void write(const core::TagPosterior& p, const std::string& tag_id, const std::string& suffix,
             double stamp_s)
  {
    const std::string file = dir_ + "/posterior_" + tag_id + "_" + suffix + ".txt";
    std::ofstream out(file);
    if (!out) throw std::runtime_error("cannot write " + file);
    const core::LogGrid& g = p.grid();
    out << g.getXMin() << ' ' << g.getYMin() << ' ' << g.getResolution() << ' ' << g.getSizeX()
        << ' ' << g.getSizeY() << ' ' << p.updates() << ' ' << std::setprecision(12) << stamp_s
        << '\n'
        << std::setprecision(6);
    for (const float v : p.probabilities()) out << v << ' ';
    out << '\n';
  }

  std::string dir_;
  std::ofstream path_;
  std::set<std::pair<std::string, std::size_t>> written_;
};

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "localize_tags: " << why
            << "\nusage: localize_tags (--csv FILE | --bag FILE) [--sensor-model FILE.yaml]"
               " [--config tag_localizer.yaml] [--inventory-topic T] [--pose-topic T]"
               " [--base-frame F] [--dump-dir DIR]\n";
  std::exit(2);
}

Options parse(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--csv") {
      o.csv = v;
    } else if (a == "--bag") {
      o.bag = v;
    } else if (a == "--config") {
      o.config = v;
    } else if (a == "--sensor-model") {
      o.sensor_model = v;
    } else if (a == "--inventory-topic") {
      o.inventory_topic = v;
    } else if (a == "--pose-topic") {
      o.pose_topic = v;
    } else if (a == "--base-frame") {
      o.base_frame = v;
    } else if (a == "--dump-dir") {
      o.dump_dir = v;
    } else {
      usage("unknown argument " + a);
    }
  }
  if (o.csv.empty() == o.bag.empty()) usage("give exactly one of --csv and --bag");
  if (o.config.empty() && o.sensor_model.empty()) usage("give --sensor-model or --config");
  return o;
}

/// The configuration: the file's, or defaults with antenna 0; --sensor-model replaces the
/// model of every antenna.
core::TagLocalizerConfig makeConfig(const Options& o)
{
  core::TagLocalizerConfig c;
  if (!o.config.empty()) {
    c = core::loadTagLocalizerConfig(o.config);
  } else {
    c.antennas.push_back(core::AntennaConfig{0, "rfid_antenna", o.sensor_model, nullptr});
  }
  if (!o.sensor_model.empty()) {
    const core::SensorModelPtr model = core::loadSensorModel(o.sensor_model);
    for (core::AntennaConfig& a : c.antennas) a.model = model;
  }
  return c;
}

geometry_msgs::TransformStamped poseToTransform(const std_msgs::Header& h,
                                                const geometry_msgs::Pose& pose,
                                                const std::string& child)
{
  geometry_msgs::TransformStamped t;
  t.header = h;
  t.child_frame_id = child;
  t.transform.translation.x = pose.position.x;
  t.transform.translation.y = pose.position.y;
  t.transform.translation.z = pose.position.z;
  t.transform.rotation = pose.orientation;
  return t;
}

/// Feeds the bag's cycles to @p tracker; returns the number of cycles, sets @p end_s to the
/// last stamp.
std::size_t runBag(const Options& o, const core::TagLocalizerConfig& config,
                   core::TagTracker& tracker, Dumper& dumper, double& end_s)
{
  rosbag::Bag bag(o.bag, rosbag::bagmode::Read);
  rosbag::View all(bag);
  const ros::Duration span = all.getEndTime() - all.getBeginTime();
  tf2::BufferCore tf(span + ros::Duration(10.0));
  // Every transform first, so each cycle finds the poses on both sides of its stamp.
  std::vector<std::string> tf_topics{"/tf", "/tf_static"};
  if (!o.pose_topic.empty()) tf_topics.push_back(o.pose_topic);
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(tf_topics))) {
    const bool is_static = m.getTopic() == "/tf_static";
    if (const auto msg = m.instantiate<tf2_msgs::TFMessage>()) {
      for (const geometry_msgs::TransformStamped& t : msg->transforms) {
        tf.setTransform(t, "bag", is_static);
      }
    } else if (const auto ps = m.instantiate<geometry_msgs::PoseStamped>()) {
      tf.setTransform(poseToTransform(ps->header, ps->pose, o.base_frame), "bag", false);
    } else if (const auto pc = m.instantiate<geometry_msgs::PoseWithCovarianceStamped>()) {
      tf.setTransform(poseToTransform(pc->header, pc->pose.pose, o.base_frame), "bag", false);
    } else if (const auto od = m.instantiate<nav_msgs::Odometry>()) {
      tf.setTransform(poseToTransform(od->header, od->pose.pose, o.base_frame), "bag", false);
    }
  }
  std::size_t cycles = 0, missing_tf = 0;
  for (const rosbag::MessageInstance& m :
       rosbag::View(bag, rosbag::TopicQuery(o.inventory_topic))) {
    const auto msg = m.instantiate<RfidInventory>();
    if (!msg) continue;
    AntennaLookup lookup = lookupAntennas(tf, config, *msg);
    missing_tf += lookup.missing_tf.size();
    const core::InventoryCycle cycle = toCycle(*msg, std::move(lookup.antennas));
    tracker.process(cycle);
    dumper.cycle(cycle, tracker);
    end_s = std::max(end_s, msg->header.stamp.toSec());
    ++cycles;
  }
  if (cycles == 0) throw std::runtime_error(o.bag + ": no RfidInventory on " + o.inventory_topic);
  if (missing_tf)
    std::fprintf(stderr, "localize_tags: %zu antenna poses missing in TF\n", missing_tf);
  return cycles;
}

}  // namespace

int main(int argc, char** argv)
{
  const Options o = parse(argc, argv);
  try {
    const core::TagLocalizerConfig config = makeConfig(o);
    core::TagTracker tracker(config.tracker, config.models());
    tracker.setRegistry(config.registry);
    Dumper dumper(o.dump_dir);
    std::size_t cycles = 0;
    double end_s = 0.0;
    if (!o.csv.empty()) {
      std::ifstream in(o.csv);
      if (!in) throw core::ConfigError(o.csv + ": cannot open");
      for (const core::InventoryCycle& c : core::readCyclesCsv(in, o.csv)) {
        tracker.process(c);
        dumper.cycle(c, tracker);
        end_s = std::max(end_s, std::isfinite(c.stamp_s) ? c.stamp_s : end_s);
        ++cycles;
      }
    } else {
      cycles = runBag(o, config, tracker, dumper, end_s);
    }
    const core::InputCounters& c = tracker.counters();
    if (c.dropped() > 0) {
      std::fprintf(stderr, "localize_tags: %lu inputs dropped or degraded (see the README)\n",
                   static_cast<unsigned long>(c.dropped()));
    }
    const std::vector<core::TagEstimate> estimates = tracker.estimates(end_s);
    dumper.finish(tracker, estimates);
    std::printf("%zu cycles, %zu tags\n%-20s %9s %9s %10s %8s\n", cycles, estimates.size(),
                "tag_id", "x_m", "y_m", "area90_m2", "updates");
    for (const core::TagEstimate& e : estimates) {
      std::printf("%-20s %9.3f %9.3f %10.4f %8zu\n", e.tag_id.c_str(), e.x_m, e.y_m,
                  e.posterior.credible_area_m2, e.updates);
    }
    std::printf("[");
    for (std::size_t i = 0; i < estimates.size(); ++i) {
      const core::TagEstimate& e = estimates[i];
      std::printf(
          "%s{\"tag_id\": \"%s\", \"x\": %.4f, \"y\": %.4f, \"area90_m2\": %.4f, "
          "\"updates\": %zu}",
          i ? ", " : "", core::jsonEscape(e.tag_id).c_str(), e.x_m, e.y_m,
          e.posterior.credible_area_m2, e.updates);
    }
    std::printf("]\n");
  } catch (const std::exception& e) {
    std::cerr << "localize_tags: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
