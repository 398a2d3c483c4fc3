// base_driver: cmd_vel -> the two Maxon DES amplifiers; encoders -> odometry and TF.
//
// Subscribes  cmd_vel                    (geometry_msgs/Twist, base_link: linear.x, angular.z)
// Publishes   odom                       (nav_msgs/Odometry, odom -> base_link, with covariance)
//             /tf                        (odom -> base_link, unless publish_tf is false)
//             /diagnostics               (per amplifier: link, status and error words, counters)
// Service     ~emergency_stop            (std_srvs/SetBool: true engages, false releases)
// Parameters  ~config_file (launch/config/base_driver.yaml), ~left_port, ~right_port, ~baud,
//             ~left_sign, ~right_sign, ~publish_tf (override the file)
//
// The control loop runs in its own thread on the wall clock: the watchdog guards real motors,
// whatever /use_sim_time says. Stamps of the messages are ROS time.

#include "rfid_stereo_nav/core/base/base_controller.h"
#include "rfid_stereo_nav/core/base/base_driver_config.h"
#include "rfid_stereo_nav/core/base/des_motor_amplifier.h"
#include "rfid_stereo_nav/core/common/clock.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/ros/conversions.h"
#include "rfid_stereo_nav/ros/nodelet_startup.h"

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <tf2_ros/transform_broadcaster.h>
#include <pluginlib/class_list_macros.hpp>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <thread>

namespace rfid_stereo_nav
{

class BaseDriverNodelet : public nodelet::Nodelet
{
 public:
  ~BaseDriverNodelet() override
  {
    running_ = false;
    if (loop_.joinable()) loop_.join();
    if (controller_) controller_->shutdown();
  }

 private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    const std::string config_file =
        requireStringParam(pnh, getName(), "config_file", "give the path of a base_driver.yaml");
    config_.left.serial.device =
        requireStringParam(pnh, getName(), "left_port", "the left amplifier's serial device");
    config_.right.serial.device =
        requireStringParam(pnh, getName(), "right_port", "the right amplifier's serial device");
    try {
      const std::string left_port = config_.left.serial.device;
      const std::string right_port = config_.right.serial.device;
      config_ = core::loadBaseDriverConfig(config_file);
      config_.left.serial.device = left_port;
      config_.right.serial.device = right_port;
      int baud = config_.left.serial.baud;
      pnh.param("baud", baud, baud);
      config_.left.serial.baud = config_.right.serial.baud = baud;
      pnh.param("left_sign", config_.controller.drive.left_sign,
                config_.controller.drive.left_sign);
      pnh.param("right_sign", config_.controller.drive.right_sign,
                config_.controller.drive.right_sign);
      pnh.param("publish_tf", config_.publish_tf, config_.publish_tf);
      if (!core::supportedBaud(baud))
        throw core::ConfigError("~baud " + std::to_string(baud) + " is not supported");
      left_ = std::make_unique<core::DesMotorAmplifier>(config_.left);
      right_ = std::make_unique<core::DesMotorAmplifier>(config_.right);
      controller_ = std::make_unique<core::BaseController>(config_.controller, *left_, *right_);
    } catch (const core::ConfigError& e) {
      failStartup(getName(), e.what());
    }

    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odom", 50);
    cmd_sub_ = nh.subscribe("cmd_vel", 10, &BaseDriverNodelet::onCmdVel, this);
    estop_srv_ = pnh.advertiseService("emergency_stop", &BaseDriverNodelet::onEmergencyStop, this);
    diagnostics_.setHardwareID("maxon_des_50_5 x2 (" + config_.left.serial.device + ", " +
                               config_.right.serial.device + ")");
    diagnostics_.add("base", this, &BaseDriverNodelet::diagnoseBase);
    diagnostics_.add("left amplifier", [this](diagnostic_updater::DiagnosticStatusWrapper& s) {
      diagnoseSide(s, true);
    });
    diagnostics_.add("right amplifier", [this](diagnostic_updater::DiagnosticStatusWrapper& s) {
      diagnoseSide(s, false);
    });
    diagnostics_timer_ = nh.createWallTimer(
        ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { diagnostics_.update(); });
    running_ = true;
    loop_ = std::thread([this] { controlLoop(); });
  }

  void onCmdVel(const geometry_msgs::Twist::ConstPtr& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    controller_->command(core::BodyTwist{msg->linear.x, msg->angular.z}, core::steadyNowSeconds());
  }

  bool onEmergencyStop(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    controller_->setEmergencyStop(req.data);
    res.success = true;
    res.message =
        req.data ? "emergency stop engaged: zero speed until released" : "emergency stop released";
    NODELET_WARN("%s", res.message.c_str());
    return true;
  }

  void controlLoop()
  {
    const auto period = std::chrono::duration<double>(1.0 / config_.control_rate_hz);
    auto next = std::chrono::steady_clock::now();
    while (running_ && ros::ok()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const core::BaseMode before = controller_->mode();
        controller_->step(core::steadyNowSeconds());
        if (controller_->mode() != before) {
          NODELET_INFO("base: %s", core::toString(controller_->mode()));
        }
        publishOdometry();
      }
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      std::this_thread::sleep_until(next);
    }
  }

  void publishOdometry()
  {
    const core::OdometryPose& p = controller_->odometry().pose();
    const core::BodyTwist& v = controller_->odometry().twist();
    nav_msgs::Odometry odom;
    odom.header.stamp = ros::Time::now();
    // The loop runs on the wall clock: under a simulated clock that has not moved since the
    // last period there is nothing new to say (and TF rejects a repeated stamp).
    if (odom.header.stamp <= last_stamp_) return;
    last_stamp_ = odom.header.stamp;
    odom.header.frame_id = config_.odom_frame;
    odom.child_frame_id = config_.base_frame;
    odom.pose.pose = toPoseMsg(p.x_m, p.y_m, p.yaw_rad);
    odom.pose.covariance = planarCovariance(p.covariance);
    odom.twist.twist.linear.x = v.linear_mps;
    odom.twist.twist.angular.z = v.angular_radps;
    // Velocity uncertainty: the slip fraction of the speed, per axis.
    const double f = config_.controller.odometry.slip_fraction;
    odom.twist.covariance[0] = std::pow(f * v.linear_mps, 2) + 1e-6;
    odom.twist.covariance[35] = std::pow(f * v.angular_radps, 2) + 1e-6;
    for (const int i : {7, 14, 21, 28}) odom.twist.covariance[static_cast<std::size_t>(i)] = 1e6;
    odom_pub_.publish(odom);
    if (config_.publish_tf) {
      geometry_msgs::TransformStamped t;
      t.header = odom.header;
      t.child_frame_id = config_.base_frame;
      t.transform.translation.x = odom.pose.pose.position.x;
      t.transform.translation.y = odom.pose.pose.position.y;
      t.transform.rotation = odom.pose.pose.orientation;
      tf_.sendTransform(t);
    }
  }

  void diagnoseBase(diagnostic_updater::DiagnosticStatusWrapper& s)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const core::BaseMode mode = controller_->mode();
    const auto level = mode == core::BaseMode::kFault ? diagnostic_msgs::DiagnosticStatus::ERROR
                       : mode == core::BaseMode::kEmergencyStop
                           ? diagnostic_msgs::DiagnosticStatus::WARN
                           : diagnostic_msgs::DiagnosticStatus::OK;
    s.summary(level, core::toString(mode));
    s.add("linear velocity sent [m/s]", controller_->appliedTwist().linear_mps);
    s.add("angular velocity sent [rad/s]", controller_->appliedTwist().angular_radps);
    s.add("control rate [Hz]", config_.control_rate_hz);
    s.add("cmd_vel timeout [s]", config_.controller.cmd_vel_timeout_s);
  }

  void diagnoseSide(diagnostic_updater::DiagnosticStatusWrapper& s, bool left)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const core::SideState& side = left ? controller_->left() : controller_->right();
    const core::AmplifierCounters c = (left ? left_ : right_)->counters();
    if (!side.connected) {
      s.summary(diagnostic_msgs::DiagnosticStatus::ERROR, "not connected: " + side.last_problem);
    } else if (side.status.error) {
      s.summary(diagnostic_msgs::DiagnosticStatus::ERROR,
                "amplifier error: " + side.status.error_text);
    } else if (side.consecutive_failures > 0) {
      s.summary(diagnostic_msgs::DiagnosticStatus::WARN, "exchanges failing: " + side.last_problem);
    } else {
      s.summary(diagnostic_msgs::DiagnosticStatus::OK, "connected");
    }
    s.add("device", (left ? config_.left : config_.right).serial.device);
    s.addf("status word", "0x%04X", side.status.status_word);
    s.addf("error word", "0x%04X", side.status.error_word);
    s.add("enabled", side.status.enabled);
    s.add("braking", side.status.braking);
    s.add("set-point [rpm]", side.last_rpm_sent);
    s.add("commands", c.commands);
    s.add("timeouts", c.timeouts);
    s.add("NAKs", c.naks);
    s.add("CRC errors", c.crc_errors);
    s.add("reconnects", c.reconnects);
    s.add("last problem", side.last_problem);
  }

  core::BaseDriverConfig config_;
  std::unique_ptr<core::DesMotorAmplifier> left_, right_;
  std::unique_ptr<core::BaseController> controller_;
  ros::Publisher odom_pub_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer estop_srv_;
  tf2_ros::TransformBroadcaster tf_;
  diagnostic_updater::Updater diagnostics_;
  ros::WallTimer diagnostics_timer_;
  ros::Time last_stamp_;
  std::thread loop_;
  std::atomic<bool> running_{false};
  std::mutex mutex_;
};

}  // namespace rfid_stereo_nav

PLUGINLIB_EXPORT_CLASS(rfid_stereo_nav::BaseDriverNodelet, nodelet::Nodelet)
