// simulator: the robot and its world, standing in for the hardware. The real drivers run
// against its devices on pseudo-terminals; it publishes the simulated clock, the stereo
// camera, and ground truth under ground_truth/ (that no estimator subscribes to).
//
// Publishes:  /clock (rosgraph_msgs/Clock; run everything with /use_sim_time true)
//             the stereo camera's images and ground truth (ros/stereo_frame_publisher.h)
//             ground_truth/odom (nav_msgs/Odometry, map -> ground_truth/base_link)
//             ground_truth/objects (GroundTruthObjectArray)
//             ground_truth/world_markers (MarkerArray: walls, furniture, people, tags, robot)
//             TF: map -> ground_truth/base_link, map -> ground_truth/<tag>, and map -> odom at
//             the start pose (publish_map_to_odom); else initialpose (PoseWithCovarianceStamped,
//             latched): the start pose, +-5 cm, +-0.03 rad, for the localization
// Reads TF:   base_link -> the antennas' and the left camera's frames (fixed mounts)
// Parameters: ~config_file (launch/config/simulator.yaml), and overrides ~world_file, ~seed,
//             ~real_time_factor, ~device_dir.

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/sim/camera_mount.h"
#include "rfid_stereo_nav/core/sim/frame_worker.h"
#include "rfid_stereo_nav/core/sim/robot_simulator.h"
#include "rfid_stereo_nav/core/sim/scene.h"
#include "rfid_stereo_nav/core/sim/simulator_config.h"
#include "rfid_stereo_nav/ros/conversions.h"
#include "rfid_stereo_nav/ros/nodelet_startup.h"
#include "rfid_stereo_nav/ros/sim_conversions.h"
#include "rfid_stereo_nav/ros/stereo_frame_publisher.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>
#include <pluginlib/class_list_macros.hpp>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

namespace rfid_stereo_nav
{

class SimulatorNodelet : public nodelet::Nodelet
{
 public:
  ~SimulatorNodelet() override
  {
    running_ = false;
    if (physics_.joinable()) physics_.join();
    frames_.reset();
  }

 private:
  void onInit() override
  {
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    const std::string config_file =
        requireStringParam(pnh, getName(), "config_file", "give the path of a simulator.yaml");
    try {
      config_ = core::loadSimulatorConfig(config_file);
      pnh.param("world_file", config_.world_file, config_.world_file);
      int seed = static_cast<int>(config_.seed);
      pnh.param("seed", seed, seed);
      if (seed < 0) throw core::ConfigError("~seed must be >= 0");
      config_.seed = config_.robot.seed = static_cast<std::uint64_t>(seed);
      config_.camera.render.seed = static_cast<std::uint32_t>(seed);
      pnh.param("real_time_factor", config_.real_time_factor, config_.real_time_factor);
      if (!(config_.real_time_factor >= 0.0))
        throw core::ConfigError("~real_time_factor must be >= 0 (0: as fast as possible)");
      pnh.param("device_dir", config_.device_dir, config_.device_dir);
      // Off when a localization (landmark_localizer) publishes map -> odom instead.
      pnh.param("publish_map_to_odom", config_.publish_map_to_odom, config_.publish_map_to_odom);
      world_ = core::loadWorld(config_.world_file);
    } catch (const core::ConfigError& e) {
      failStartup(getName(), e.what());
    }
    bool use_sim_time = false;
    if (!ros::param::get("/use_sim_time", use_sim_time) || !use_sim_time) {
      NODELET_WARN(
          "/use_sim_time is not true: the other nodes will not follow the simulated clock");
    }

    ros::NodeHandle& nh = getNodeHandle();
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    gt_odom_pub_ = nh.advertise<nav_msgs::Odometry>("ground_truth/odom", 50);
    gt_objects_pub_ = nh.advertise<GroundTruthObjectArray>("ground_truth/objects", 10, true);
    gt_markers_pub_ =
        nh.advertise<visualization_msgs::MarkerArray>("ground_truth/world_markers", 2, true);
    if (config_.camera.rate_hz > 0.0)
      camera_pub_ = std::make_unique<StereoFramePublisher>(nh, config_.camera);
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);

    diagnostics_.setHardwareID("simulator (" + world_.name + ")");
    diagnostics_.add("simulator", this, &SimulatorNodelet::diagnose);
    diagnostics_timer_ = nh.createWallTimer(
        ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { diagnostics_.update(); });
    running_ = true;
    physics_ = std::thread([this] { run(); });
  }

  /// A fixed mount on the robot, from TF (waits up to 10 s of wall time: static transforms
  /// come when their publishers start).
  bool lookupMount(const std::string& frame, geometry_msgs::Transform& mount)
  {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (running_ && std::chrono::steady_clock::now() < deadline) {
      try {
        mount = tf_buffer_.lookupTransform(config_.base_frame, frame, ros::Time(0)).transform;
        return true;
      } catch (const tf2::TransformException&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
    NODELET_FATAL("no transform %s -> %s in TF after 10 s: is robot_frames.launch running?",
                  config_.base_frame.c_str(), frame.c_str());
    return false;
  }

  void run()
  {
    // The clock stands at 0 while the mounts are looked up, so that nodes waiting for time
    // start.
    publishClock(0.0);
    std::vector<core::AntennaMount> mounts;
    for (const core::SimAntennaFrame& a : config_.antennas) {
      geometry_msgs::Transform t;
      if (!lookupMount(a.frame, t)) return;
      mounts.push_back(core::AntennaMount{a.id, toPose2D(t)});
    }
    if (config_.camera.rate_hz > 0.0) {
      geometry_msgs::Transform t;
      if (!lookupMount(config_.camera.left_frame, t)) return;
      camera_in_base_ = toIsometry(t);
    }
    core::RobotSimulatorParams params = config_.robot;
    params.antennas = mounts;
    try {
      auto robot = std::make_unique<core::RobotSimulator>(world_, params);
      robot->linkDevices(config_.device_dir);
      std::lock_guard<std::mutex> lock(stats_mutex_);
      robot_ = std::move(robot);
    } catch (const core::ConfigError& e) {
      NODELET_FATAL("%s", e.what());
      return;
    }
    NODELET_INFO("simulating %s (seed %lu) at %.2fx real time; devices in %s", world_.file.c_str(),
                 static_cast<unsigned long>(config_.seed), config_.real_time_factor,
                 config_.device_dir.c_str());
    const mrpt::math::TPose2D start{world_.start_x_m, world_.start_y_m, world_.start_yaw_rad};
    if (config_.publish_map_to_odom) {
      static_tf_.sendTransform(toTransform(start.x, start.y, 0.0, start.phi, config_.map_frame,
                                           config_.odom_frame, simRosTime(0.0)));
    } else {
      // The localization is told where the robot was put down, as an operator tells it with
      // rviz's 2D Pose Estimate: in every world, not only the one its configuration names.
      initial_pose_pub_ = getNodeHandle().advertise<geometry_msgs::PoseWithCovarianceStamped>(
          "initialpose", 1, true);
      const Eigen::Vector3d variance(0.05 * 0.05, 0.05 * 0.05, 0.03 * 0.03);
      initial_pose_pub_.publish(toPoseWithCovarianceStamped(start, variance.asDiagonal(),
                                                            config_.map_frame, simRosTime(0.0)));
    }
    if (config_.camera.rate_hz > 0.0) {
      renderer_ =
          std::make_unique<core::StereoRenderer>(config_.camera.model, config_.camera.render);
      frames_ = std::make_unique<core::FrameWorker>([this](const core::FrameJob& j) { draw(j); });
    }

    const double dt = 1.0 / config_.physics_rate_hz;
    core::PeriodicDue ground_truth{1.0 / config_.ground_truth_rate_hz, 0.0};
    core::PeriodicDue objects{1.0 / config_.objects_rate_hz, 0.0};
    core::PeriodicDue camera{config_.camera.rate_hz > 0.0 ? 1.0 / config_.camera.rate_hz : 0.0,
                             0.0};
    const auto wall_start = std::chrono::steady_clock::now();
    std::uint64_t steps = 0;
    while (running_ && ros::ok()) {
      const double t = static_cast<double>(steps) * dt;
      if (config_.real_time_factor > 0.0) {
        std::this_thread::sleep_until(
            wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(t / config_.real_time_factor)));
      }
      if (camera.at(t)) requestFrame(t);
      if (ground_truth.at(t)) publishGroundTruth(t);
      if (objects.at(t)) publishObjects(t);
      robot_->step(dt);
      ++steps;
      publishClock(static_cast<double>(steps) * dt);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      std::lock_guard<std::mutex> lock(stats_mutex_);
      sim_time_s_ = static_cast<double>(steps) * dt;
      wall_time_s_ = wall;
    }
  }

  void publishClock(double t_s)
  {
    rosgraph_msgs::Clock c;
    c.clock = simRosTime(t_s);
    clock_pub_.publish(c);
  }

  void publishGroundTruth(double t_s)
  {
    const core::SimBaseState s = robot_->baseState();
    gt_odom_pub_.publish(toGroundTruthOdometry(
        s, config_.map_frame, "ground_truth/" + config_.base_frame, simRosTime(t_s)));
    tf_.sendTransform(toTransform(s.pose.x, s.pose.y, 0.0, s.pose.phi, config_.map_frame,
                                  "ground_truth/" + config_.base_frame, simRosTime(t_s)));
  }

  void publishObjects(double t_s)
  {
    const core::World now = robot_->world();
    const GroundTruthObjectArray a =
        toGroundTruthObjects(now, t_s, config_.map_frame, simRosTime(t_s));
    gt_objects_pub_.publish(a);
    if (gt_markers_pub_.getNumSubscribers() > 0) {
      gt_markers_pub_.publish(toWorldMarkers(now, t_s, robot_->baseState(),
                                             config_.robot.robot_radius_m, config_.map_frame,
                                             simRosTime(t_s)));
    }
    tf_.sendTransform(toGroundTruthTransforms(a));
  }

  /// Hands the frame at @p t_s to the frame worker (which makes the clock wait while the last
  /// one is still being drawn), unless nobody looks.
  void requestFrame(double t_s)
  {
    if (!camera_pub_->wanted()) {
      ++frames_unwanted_;
      return;
    }
    if (frames_->submit(core::FrameJob{t_s, robot_->baseState().pose, robot_->world()}))
      ++frames_waited_;
  }

  void draw(const core::FrameJob& job)
  {
    const Eigen::Isometry3d base = core::baseInMap(job.pose.x, job.pose.y, job.pose.phi);
    renderer_->render(core::buildScene(job.world, job.time_s), base * camera_in_base_, frame_);
    camera_pub_->publish(frame_, simRosTime(job.time_s));
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& s)
  {
    std::lock_guard<std::mutex> lock(stats_mutex_);
    if (!robot_) {
      s.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "not running (see the log)");
      return;
    }
    const double rtf = wall_time_s_ > 0.0 ? sim_time_s_ / wall_time_s_ : 0.0;
    if (config_.real_time_factor > 0.0 && rtf < 0.9 * config_.real_time_factor) {
      s.summary(diagnostic_msgs::DiagnosticStatus::WARN, "slower than the requested rate");
    } else {
      s.summary(diagnostic_msgs::DiagnosticStatus::OK, "running");
    }
    s.add("simulated time [s]", sim_time_s_);
    s.add("real-time factor (requested)", config_.real_time_factor);
    s.add("real-time factor (achieved)", rtf);
    s.add("frames rendered", frames_ ? frames_->framesDrawn() : 0);
    s.add("frames not rendered (no subscriber)", frames_unwanted_.load());
    s.add("frames the clock waited for", frames_waited_.load());
    s.add("mean render time [ms]", frames_ ? frames_->meanDrawMs() : 0.0);
    s.add("left amplifier", robot_->leftAmplifierPath());
    s.add("right amplifier", robot_->rightAmplifierPath());
    s.add("rfid reader", robot_->readerPath());
  }

  core::SimulatorConfig config_;
  core::World world_;
  std::unique_ptr<core::RobotSimulator> robot_;
  Eigen::Isometry3d camera_in_base_ = Eigen::Isometry3d::Identity();

  ros::Publisher clock_pub_, gt_odom_pub_, gt_objects_pub_, gt_markers_pub_, initial_pose_pub_;
  std::unique_ptr<StereoFramePublisher> camera_pub_;  // null without a camera
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  diagnostic_updater::Updater diagnostics_;
  ros::WallTimer diagnostics_timer_;

  std::atomic<bool> running_{false};
  std::thread physics_;
  std::unique_ptr<core::StereoRenderer> renderer_;
  core::StereoFrame frame_;  // drawn in the frame worker's thread only
  std::unique_ptr<core::FrameWorker> frames_;

  std::mutex stats_mutex_;  // guards the statistics below
  double sim_time_s_ = 0.0, wall_time_s_ = 0.0;
  std::atomic<std::uint64_t> frames_unwanted_{0}, frames_waited_{0};
};

}  // namespace rfid_stereo_nav

PLUGINLIB_EXPORT_CLASS(rfid_stereo_nav::SimulatorNodelet, nodelet::Nodelet)
