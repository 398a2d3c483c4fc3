// navigator: the go_to_node action. Plans the shortest route on the topological map from the
// node nearest the robot to the goal node and drives it (pure pursuit through the nodes),
// around the obstacles and people it knows of (core::AvoidanceSupervisor: R = r + r_err,
// local routes with OMPL); it makes way for walkers it cannot pass, stops when no safe route
// exists and gives up after a while (core::AvoidanceExecutor). Each command then passes
// core::CommandSafety: its next second under the base's ramps is checked against the obstacles
// it knows (command_guard), and it is limited by what the near field sees ahead (near_field).
//
// Subscribes: rfid/tag_estimates (rfid_stereo_nav/TagEstimateArray: obstacle posteriors),
//             rfid/inventory (tag memory: r of each obstacle; person tags' reads: a walker
//             lost is looked for on the reading antenna's side), perception/obstacles and
//             perception/people (rfid_stereo_nav/DetectedObjectArray, stereo),
//             near_field/range (sensor_msgs/Range in ~base_frame: the nearest thing ahead; no
//             forward motion within navigator.yaml's near_field.stop_gap_m of it, nor without
//             a reading younger than near_field.max_age_s; held back_off_after_s, it backs
//             off a little; held for max_blocked_s, the goal is aborted)
// Action:     go_to_node (rfid_stereo_nav/GoToNode): goal node id; feedback: the last node
//             passed, the nodes ahead, the distance left [m], what it is doing; cancel stops
//             the robot.
// Publishes:  cmd_vel (geometry_msgs/Twist; zero once when a goal ends),
//             navigation/route (nav_msgs/Path, latched: the path being followed, map frame),
//             navigation/graph (visualization_msgs/MarkerArray, latched: nodes, edges, the
//             route's edges in green), navigation/obstacles (MarkerArray: the avoidance
//             circles R, people where predicted)
// Reads TF:   ~frame -> ~base_frame (default map -> base_link), ~base_frame -> each of
//             navigator.yaml's antenna_frames (the antennas' boresights)
// Parameters: ~map_file (maps/*.topo.yaml, required), ~config_file (launch/config/
//             navigator.yaml's format, required: rates, frames, route following)

#include "rfid_stereo_nav/GoToNodeAction.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/nav/route_navigator.h"
#include "rfid_stereo_nav/core/planning/avoidance_executor.h"
#include "rfid_stereo_nav/core/planning/avoidance_supervisor.h"
#include "rfid_stereo_nav/core/planning/command_safety.h"
#include "rfid_stereo_nav/core/planning/navigator_config.h"
#include "rfid_stereo_nav/ros/avoidance_feeds.h"
#include "rfid_stereo_nav/ros/conversions.h"
#include "rfid_stereo_nav/ros/navigation_conversions.h"
#include "rfid_stereo_nav/ros/nodelet_startup.h"
#include "rfid_stereo_nav/ros/tf_lookups.h"

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/Range.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>
#include <pluginlib/class_list_macros.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>

namespace rfid_stereo_nav
{

class NavigatorNodelet : public nodelet::Nodelet
{
  using Server = actionlib::SimpleActionServer<GoToNodeAction>;

 private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    const std::string map_file =
        requireStringParam(pnh, getName(), "map_file", "the topological map (maps/*.topo.yaml)");
    const std::string config_file =
        requireStringParam(pnh, getName(), "config_file", "give a navigator.yaml");
    try {
      config_ = core::loadNavigatorConfig(config_file);
      navigator_ =
          std::make_unique<core::RouteNavigator>(core::loadTopologicalMap(map_file), config_.route);
    } catch (const core::ConfigError& e) {
      failStartup(getName(), e.what());
    }
    safety_ = std::make_unique<core::CommandSafety>(config_);
    base_model_ = std::make_unique<core::BaseRampModel>(config_.command_guard);
    supervisor_ =
        std::make_unique<core::AvoidanceSupervisor>(config_, core::stripsOf(navigator_->map()));
    executor_ = std::make_unique<core::AvoidanceExecutor>(config_.max_blocked_s,
                                                          config_.route.tracker.max_angular_radps,
                                                          config_.yield.reverse_speed_mps);
    boresights_ =
        std::make_unique<AntennaBoresights>(buffer_, config_.base_frame, config_.antenna_frames);
    feeds_ = std::make_unique<AvoidanceFeeds>(
        *supervisor_, config_.frame, [this](int antenna) { return boresights_->bearing(antenna); });
    feeds_->subscribe(nh);
    near_field_sub_ = nh.subscribe("near_field/range", 5, &NavigatorNodelet::onNearField, this);
    obstacle_markers_pub_ =
        nh.advertise<visualization_msgs::MarkerArray>("navigation/obstacles", 1);

    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    route_pub_ = nh.advertise<nav_msgs::Path>("navigation/route", 1, true);
    graph_pub_ = nh.advertise<visualization_msgs::MarkerArray>("navigation/graph", 1, true);
    graph_pub_.publish(toGraphMarkers(navigator_->map(), {}, config_.frame, ros::Time::now()));
    listener_ = std::make_unique<tf2_ros::TransformListener>(buffer_);
    server_ = std::make_unique<Server>(nh, "go_to_node", false);
    server_->registerGoalCallback([this] { onGoal(); });
    server_->registerPreemptCallback([this] { onPreempt(); });
    server_->start();
    timer_ = nh.createTimer(ros::Duration(1.0 / config_.rate_hz), &NavigatorNodelet::onTimer, this);
    plan_timer_ = nh.createTimer(ros::Duration(1.0 / config_.planning_rate_hz),
                                 &NavigatorNodelet::onPlanTimer, this);
  }

  // All callbacks run on this nodelet's single-threaded queue (getNodeHandle()): no locks.
  void onNearField(const sensor_msgs::Range::ConstPtr& msg)
  {
    std::string why;
    const std::optional<double> ahead_m = nearFieldAheadM(*msg, config_.base_frame, &why);
    if (!ahead_m) {
      NODELET_WARN_THROTTLE(5.0, "near_field/range ignored: %s", why.c_str());
      return;
    }
    safety_->onNearField(*ahead_m, msg->header.stamp.toSec());
  }

  /// The planning tick: the path ahead against what is known; a detour, or a stop.
  void onPlanTimer(const ros::TimerEvent&)
  {
    const double now_s = ros::Time::now().toSec();
    publishObstacles(now_s);
    if (!server_->isActive() || !navigator_->active()) return;
    const std::optional<mrpt::math::TPose2D> now = pose();
    if (!now) return;
    const core::AvoidanceDecision d = supervisor_->decide(*navigator_, *now, now_s);
    const core::AvoidanceStep s = executor_->apply(d, *navigator_, *now, now_s);
    if (s.new_path) publishRoute();
    if (d.action == core::AvoidanceDecision::kDetour && d.error_fraction < 1.0)
      NODELET_INFO("detour keeps only %.0f %% of r_err clear: the corridor leaves no more",
                   100.0 * d.error_fraction);
    if (s.block_began) NODELET_WARN("stopped: %s", d.why.c_str());
    if (s.gave_up) {
      abandon(executor_->abortReason());
    } else if (executor_->commandsBase()) {
      control(*now, now_s);  // a stop, or backing to a yield spot, at once
    }
  }

  /// Aborts the goal: the robot stops where it is.
  void abandon(const std::string& why)
  {
    const GoToNodeResult result = resultHere(why);
    navigator_->cancel();
    executor_->reset();
    safety_->reset();
    finish(false, result);
  }

  void publishObstacles(double now_s)
  {
    if (obstacle_markers_pub_.getNumSubscribers() > 0)
      obstacle_markers_pub_.publish(
          toAvoidanceMarkers(supervisor_->obstacles(now_s), config_.frame, ros::Time::now()));
  }

  /// The robot's pose in the map, or nothing (and a warning) when TF has none or a stale one.
  std::optional<mrpt::math::TPose2D> pose()
  {
    mrpt::math::TPose2D now;
    const std::string why = lookupLatestPlanarPose(buffer_, config_.frame, config_.base_frame,
                                                   ros::Time::now(), config_.pose_timeout_s, now);
    if (why.empty()) return now;
    NODELET_WARN_THROTTLE(2.0, "%s: stopped", why.c_str());
    return std::nullopt;
  }

  void onGoal()
  {
    const std::string goal = server_->acceptNewGoal()->node_id;
    executor_->reset();
    safety_->reset();
    GoToNodeResult result;
    const std::optional<mrpt::math::TPose2D> now = pose();
    if (!now) {
      result.message =
          "no pose of " + config_.base_frame + " in " + config_.frame + ": cannot plan";
      finish(false, result);
      return;
    }
    std::string detail;
    const core::RouteStatus status = navigator_->start(goal, *now, &detail);
    if (status != core::RouteStatus::kOk) {
      result.message = std::string(core::toString(status)) + ": " + detail;
      finish(false, result);
      return;
    }
    NODELET_INFO("go_to_node %s: route %s", goal.c_str(),
                 core::routeText(navigator_->map(), navigator_->route()).c_str());
    publishRoute();
  }

  void onPreempt()
  {
    const GoToNodeResult result = resultHere("cancelled");
    navigator_->cancel();
    stop();
    server_->setPreempted(result, result.message);
    publishRoute();
  }

  void onTimer(const ros::TimerEvent&)
  {
    base_model_->tick(1.0 / config_.rate_hz);  // the base ramps what was sent (zero between goals)
    if (!server_->isActive() || !navigator_->active()) return;
    const std::optional<mrpt::math::TPose2D> now = pose();
    if (!now) {
      stop();  // without a pose the robot must not drive on an old command
      return;
    }
    control(*now, ros::Time::now().toSec());
  }

  /// One command to the base at @p now (at @p now_s), past the command safety; the goal ends
  /// when the robot arrives or the near field has held it too long.
  void control(const mrpt::math::TPose2D& now, double now_s)
  {
    // Without a safe route it stands, turning at most to keep a walker in view, or it backs to
    // a yield spot: then the executor commands the base, else the route navigator.
    const core::SafeCommand c =
        safety_->apply(executor_->command(*navigator_, now), base_model_->applied(), now,
                       supervisor_->obstacles(now_s), now_s);
    if (c.guard_cut) NODELET_DEBUG_THROTTLE(1.0, "speed cut: the base's turn would close in");
    publishTwist(c.twist);
    if (!c.held.empty()) NODELET_WARN_THROTTLE(5.0, "%s", c.held.c_str());
    if (!c.abort_reason.empty()) {
      abandon(c.abort_reason);
      return;
    }
    server_->publishFeedback(toGoToNodeFeedback(
        *navigator_, now, c.held.empty() ? executor_->state(*navigator_) : c.held));
    if (navigator_->arrived()) {
      NODELET_INFO("go_to_node: arrived at %s", navigator_->currentNode().c_str());
      finish(true, resultHere("arrived"));
    }
  }

  /// The goal's result at the node last passed.
  GoToNodeResult resultHere(const std::string& message) const
  {
    GoToNodeResult result;
    result.final_node = navigator_->currentNode();
    result.message = message;
    return result;
  }

  void finish(bool success, GoToNodeResult result)
  {
    result.success = success;
    stop();
    if (success) {
      server_->setSucceeded(result, result.message);
    } else {
      NODELET_WARN("go_to_node aborted: %s", result.message.c_str());
      server_->setAborted(result, result.message);
    }
  }

  void stop() { publishTwist(core::BodyTwist{}); }

  void publishTwist(const core::BodyTwist& twist)
  {
    cmd_pub_.publish(toTwistMsg(twist));
    base_model_->sent(twist);
  }

  void publishRoute()
  {
    const ros::Time now = ros::Time::now();
    route_pub_.publish(toPathMsg(navigator_->path(), config_.frame, now));
    graph_pub_.publish(toGraphMarkers(navigator_->map(), navigator_->route(), config_.frame, now));
  }

  core::NavigatorConfig config_;
  std::unique_ptr<core::RouteNavigator> navigator_;
  std::unique_ptr<core::AvoidanceSupervisor> supervisor_;
  std::unique_ptr<AntennaBoresights> boresights_;  // before feeds_: outlives its callbacks
  std::unique_ptr<AvoidanceFeeds> feeds_;
  ros::Subscriber near_field_sub_;
  std::unique_ptr<core::CommandSafety> safety_;
  std::unique_ptr<core::BaseRampModel> base_model_;
  ros::Publisher obstacle_markers_pub_;
  ros::Timer plan_timer_;
  std::unique_ptr<core::AvoidanceExecutor> executor_;
  std::unique_ptr<Server> server_;
  ros::Publisher cmd_pub_, route_pub_, graph_pub_;
  tf2_ros::Buffer buffer_;
  std::unique_ptr<tf2_ros::TransformListener> listener_;
  ros::Timer timer_;
};

}  // namespace rfid_stereo_nav

PLUGINLIB_EXPORT_CLASS(rfid_stereo_nav::NavigatorNodelet, nodelet::Nodelet)
