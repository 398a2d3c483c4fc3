// evaluator: compares the stack's estimates with the simulator's ground truth while a simulated
// run goes on, and writes metrics.json (schema: docs/metrics.md). The metrics themselves are
// core::RunMetrics; this node only subscribes, converts and writes.
//
// Subscribes (node namespace): ground_truth/odom, ground_truth/objects, rfid/tag_estimates,
// odom, localization/pose; for stage timing also rfid/inventory and stereo/left/image_raw; for
// what the navigator believed at a contact, go_to_node/feedback (its state) and
// navigation/obstacles (the circles it avoided).
//
// Parameters (private):
//   ~world_file        the run's maps/*.world.yaml: walls, obstacles, start pose (required)
//   ~output            path of metrics.json (required)
//   ~duration_s        simulated seconds after the first ground-truth pose; then the file is
//                      written and the node exits with status 0. 0: until shutdown [s]
//   ~robot_radius_m    robot footprint circle, for clearance [m], default 0.30
//   ~goal_x_m, ~goal_y_m   goal in the map frame [m]; both or neither (then goal is null)
//   ~goal_node, ~topological_map_file   the goal as a node of a maps/*.topo.yaml instead
//   ~goal_tolerance_m  [m], default 0.30
//   ~write_period_s    wall seconds between intermediate writes [s], default 5
//   ~seed              the run's seed, copied into the file (int, optional)
// Exit status: 0 after writing the final file, 1 when that write fails, 2 for bad parameters
// or an unreadable world file.

#include "rfid_stereo_nav/core/eval/run_metrics.h"

#include "rfid_stereo_nav/core/nav/topological_map.h"
#include "rfid_stereo_nav/ros/navigation_conversions.h"

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/Odometry.h>
#include <rfid_stereo_nav/GoToNodeActionFeedback.h>
#include <rfid_stereo_nav/GroundTruthObjectArray.h>
#include <rfid_stereo_nav/RfidInventory.h>
#include <rfid_stereo_nav/TagEstimateArray.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <csignal>
#include <memory>
#include <optional>
#include <string>
#include <vector>

using namespace rfid_stereo_nav;

namespace
{

constexpr int kExitBadInput = 2;

struct EvaluatorParams
{
  std::string world_file;
  std::string output;
  double duration_s = 0.0;
  double write_period_s = 5.0;
  core::RunMetricsParams metrics;
};

double yawOf(const geometry_msgs::Quaternion& q)
{
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

core::PlanarPose planar(const geometry_msgs::Pose& pose)
{
  return {pose.position.x, pose.position.y, yawOf(pose.orientation)};
}

/// The parameters, or nullopt after a ROS_FATAL naming the bad one.
std::optional<EvaluatorParams> loadParams(const ros::NodeHandle& pnh)
{
  EvaluatorParams p;
  const auto fatal = [&pnh](const std::string& key, const std::string& why) {
    ROS_FATAL("evaluator: parameter %s %s", pnh.resolveName(key).c_str(), why.c_str());
    return std::nullopt;
  };
  if (!pnh.getParam("world_file", p.world_file) || p.world_file.empty()) {
    return fatal("world_file", "is not set: the run's maps/*.world.yaml");
  }
  if (!pnh.getParam("output", p.output) || p.output.empty()) {
    return fatal("output", "is not set: the path of metrics.json to write");
  }
  p.duration_s = pnh.param("duration_s", 0.0);
  if (!std::isfinite(p.duration_s) || p.duration_s < 0.0) {
    return fatal("duration_s", "must be >= 0 [s] (0: until shutdown)");
  }
  p.write_period_s = pnh.param("write_period_s", 5.0);
  if (!std::isfinite(p.write_period_s) || p.write_period_s <= 0.0) {
    return fatal("write_period_s", "must be > 0 [s]");
  }
  p.metrics.robot_radius_m = pnh.param("robot_radius_m", p.metrics.robot_radius_m);
  p.metrics.goal_tolerance_m = pnh.param("goal_tolerance_m", p.metrics.goal_tolerance_m);
  double gx = 0.0, gy = 0.0;
  const bool has_x = pnh.getParam("goal_x_m", gx), has_y = pnh.getParam("goal_y_m", gy);
  if (has_x != has_y) {
    return fatal(has_x ? "goal_y_m" : "goal_x_m",
                 "is not set: the goal needs both ~goal_x_m and ~goal_y_m (or neither)");
  }
  if (has_x) p.metrics.goal = core::Point2{gx, gy};
  std::string goal_node, topo_file;
  pnh.getParam("goal_node", goal_node);
  pnh.getParam("topological_map_file", topo_file);
  if (!goal_node.empty()) {
    if (has_x) return fatal("goal_node", "and ~goal_x_m/~goal_y_m: give the goal one way");
    if (topo_file.empty())
      return fatal("topological_map_file", "is not set: the map ~goal_node is a node of");
    try {
      const core::TopologicalMap map = core::loadTopologicalMap(topo_file);
      const core::TopoNode* node = map.node(goal_node);
      if (!node) return fatal("goal_node", "'" + goal_node + "' is not a node of " + topo_file);
      p.metrics.goal = core::Point2{node->x_m, node->y_m};
    } catch (const std::exception& e) {
      return fatal("topological_map_file", std::string("cannot be loaded: ") + e.what());
    }
  }
  int seed = 0;
  if (pnh.hasParam("seed")) {
    if (!pnh.getParam("seed", seed)) return fatal("seed", "must be an integer");
    p.metrics.seed = seed;
  }
  try {
    p.metrics.validate();
  } catch (const std::invalid_argument& e) {
    // The fields that can fail here are named as their private parameters.
    ROS_FATAL("evaluator: parameter %s/%s", pnh.getNamespace().c_str(), e.what());
    return std::nullopt;
  }
  return p;
}

class Evaluator
{
 public:
  Evaluator(ros::NodeHandle& nh, const EvaluatorParams& params, core::World world)
      : params_(params), metrics_(std::move(world), params.metrics)
  {
    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    subs_.push_back(nh.subscribe("ground_truth/odom", 100, &Evaluator::onTruth, this, hints));
    subs_.push_back(nh.subscribe("ground_truth/objects", 20, &Evaluator::onObjects, this, hints));
    subs_.push_back(nh.subscribe("rfid/tag_estimates", 20, &Evaluator::onEstimates, this, hints));
    subs_.push_back(nh.subscribe("odom", 100, &Evaluator::onOdometry, this, hints));
    subs_.push_back(nh.subscribe("localization/pose", 20, &Evaluator::onFix, this, hints));
    subs_.push_back(
        nh.subscribe("go_to_node/feedback", 20, &Evaluator::onNavigatorFeedback, this, hints));
    subs_.push_back(
        nh.subscribe("navigation/obstacles", 20, &Evaluator::onNavigatorObstacles, this, hints));
    subscribeStage<RfidInventory>(nh, "rfid_inventory", "rfid/inventory");
    metrics_.declareStage("tag_estimates", nh.resolveName("rfid/tag_estimates"));
    metrics_.declareStage("odom", nh.resolveName("odom"));
    subscribeStage<sensor_msgs::Image>(nh, "stereo_left", "stereo/left/image_raw");
    timer_ = nh.createWallTimer(ros::WallDuration(params_.write_period_s),
                                [this](const ros::WallTimerEvent&) { write("running"); });
  }

  /// Writes the file; false (and an error logged) when it cannot.
  bool write(const std::string& status)
  {
    try {
      core::writeFileAtomically(params_.output, metrics_.toJson(status));
      return true;
    } catch (const std::exception& e) {
      if (status == "running") {
        ROS_ERROR_THROTTLE(10.0, "evaluator: %s", e.what());
      } else {
        ROS_ERROR("evaluator: %s", e.what());
      }
      return false;
    }
  }

  /// True once ~duration_s of simulated time has been evaluated and the file written.
  bool finished() const { return finished_; }

 private:
  template <class M>
  void subscribeStage(ros::NodeHandle& nh, const std::string& stage, const std::string& topic)
  {
    metrics_.declareStage(stage, nh.resolveName(topic));
    subs_.push_back(nh.subscribe<M>(
        topic, 10,
        [this, stage](const typename M::ConstPtr& m) { stageMessage(stage, m->header.stamp); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay()));
  }

  void stageMessage(const std::string& stage, const ros::Time& stamp)
  {
    metrics_.addStageMessage(stage, ros::Time::now().toSec(), stamp.toSec());
  }

  void onTruth(const nav_msgs::Odometry::ConstPtr& m)
  {
    if (finished_) return;
    metrics_.addTruthPose(m->header.stamp.toSec(), ros::WallTime::now().toSec(),
                          planar(m->pose.pose), m->twist.twist.linear.x);
    if (params_.duration_s > 0.0 && metrics_.simDurationS() >= params_.duration_s) {
      finished_ = write("duration_reached");
      if (finished_)
        ROS_INFO("evaluator: %.1f s simulated, wrote %s", params_.duration_s,
                 params_.output.c_str());
      ros::shutdown();
    }
  }

  void onObjects(const GroundTruthObjectArray::ConstPtr& m)
  {
    std::vector<core::TruthObject> objects;
    objects.reserve(m->objects.size());
    for (const GroundTruthObject& o : m->objects) {
      // The message's kind and class values are the tag memory's enums (GroundTruthObject.msg).
      objects.push_back({o.id, o.tag_id, static_cast<core::TagKind>(o.kind),
                         static_cast<core::ObjectClass>(o.object_class), o.pose.position.x,
                         o.pose.position.y});
    }
    metrics_.addObjects(m->header.stamp.toSec(), objects);
  }

  void onEstimates(const TagEstimateArray::ConstPtr& m)
  {
    stageMessage("tag_estimates", m->header.stamp);
    for (const TagEstimate& e : m->estimates) {
      core::TagEstimateSample s;
      s.tag_id = e.tag_id;
      s.stamp_s = (e.header.stamp.isZero() ? m->header.stamp : e.header.stamp).toSec();
      s.x_m = e.pose.pose.position.x;
      s.y_m = e.pose.pose.position.y;
      s.area90_m2 = e.area90_m2;
      s.updates = e.updates;
      s.state = static_cast<core::TagState>(e.state);
      metrics_.addTagEstimate(s);
    }
  }

  void onOdometry(const nav_msgs::Odometry::ConstPtr& m)
  {
    stageMessage("odom", m->header.stamp);
    metrics_.addOdometry(m->header.stamp.toSec(), planar(m->pose.pose));
  }

  void onFix(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& m)
  {
    metrics_.addLocalizationFix(m->header.stamp.toSec(), planar(m->pose.pose));
  }

  void onNavigatorFeedback(const GoToNodeActionFeedback::ConstPtr& m)
  {
    metrics_.addNavigatorState(m->header.stamp.toSec(), m->feedback.state);
  }

  void onNavigatorObstacles(const visualization_msgs::MarkerArray::ConstPtr& m)
  {
    // Every disc of one message carries the same stamp (toAvoidanceMarkers); the DELETEALL
    // that opens it has none.
    ros::Time stamp;
    for (const visualization_msgs::Marker& marker : m->markers) {
      if (marker.ns == kAvoidanceNs) stamp = marker.header.stamp;
    }
    std::vector<core::KnownObstacle> known;
    for (const core::CircularObstacle& o : fromAvoidanceMarkers(*m))
      known.push_back({o.x_m, o.y_m, o.avoidanceRadius(), o.vx_mps, o.vy_mps});
    metrics_.addNavigatorObstacles(stamp.isZero() ? ros::Time::now().toSec() : stamp.toSec(),
                                   known);
  }

  EvaluatorParams params_;
  core::RunMetrics metrics_;
  std::vector<ros::Subscriber> subs_;
  ros::WallTimer timer_;
  bool finished_ = false;
};

void onSigterm(int)
{
  // roslaunch escalates to SIGTERM when SIGINT was not enough: still leave a final file.
  ros::requestShutdown();
}

}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "evaluator");
  ros::NodeHandle nh, pnh("~");
  const std::optional<EvaluatorParams> params = loadParams(pnh);
  if (!params) return kExitBadInput;
  core::World world;
  try {
    world = core::loadWorld(params->world_file);
  } catch (const std::exception& e) {
    ROS_FATAL("evaluator: cannot load ~world_file %s: %s", params->world_file.c_str(), e.what());
    return kExitBadInput;
  }
  Evaluator evaluator(nh, *params, std::move(world));
  // An unwritable ~output is found now, not at the end of a long run.
  if (!evaluator.write("running")) {
    ROS_FATAL("evaluator: cannot write ~output %s", params->output.c_str());
    return kExitBadInput;
  }
  std::signal(SIGTERM, onSigterm);
  ros::spin();
  if (evaluator.finished()) return 0;
  if (!evaluator.write("shutdown")) return 1;
  ROS_INFO("evaluator: shut down, wrote %s", params->output.c_str());
  return 0;
}
