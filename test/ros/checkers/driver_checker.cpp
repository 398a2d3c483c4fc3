// driver_checker: rostest checker of the hardware drivers (base_driver, rfid_reader) running
// against simulated devices: inventory cycles arrive, cmd_vel moves the base and odometry sees
// it, the watchdog stops it, the emergency stop holds it, diagnostics report the amplifiers.
//
// Parameters (private): ~tag_id (expected in rfid/inventory), ~speed_mps (commanded),
// ~drive_s (how long), ~cmd_vel_timeout_s (the driver's), ~tolerance (relative, on the speed).

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rfid_stereo_nav/RfidInventory.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>

#include <cmath>
#include <mutex>
#include <string>

namespace
{

std::mutex g_mutex;
nav_msgs::Odometry g_odom;
int g_odoms = 0;
int g_cycles = 0;
int g_cycles_with_tag = 0;
int g_cycles_with_memory = 0;
std::string g_tag;
std::map<std::string, std::uint8_t> g_diagnostics;

void onOdom(const nav_msgs::Odometry::ConstPtr& m)
{
  std::lock_guard<std::mutex> lock(g_mutex);
  g_odom = *m;
  ++g_odoms;
}

void onInventory(const rfid_stereo_nav::RfidInventory::ConstPtr& m)
{
  std::lock_guard<std::mutex> lock(g_mutex);
  ++g_cycles;
  bool seen = false, memory = false;
  for (const auto& r : m->readings) {
    seen = seen || r.tag_id == g_tag;
    memory = memory || (r.tag_id == g_tag && r.memory.size() == 72);
  }
  g_cycles_with_tag += seen;
  g_cycles_with_memory += memory;
}

void onDiagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& m)
{
  std::lock_guard<std::mutex> lock(g_mutex);
  for (const auto& s : m->status) g_diagnostics[s.name] = s.level;
}

/// Spins for @p seconds of wall time, publishing @p cmd at 20 Hz when @p publish.
void spinFor(double seconds, ros::Publisher* pub = nullptr, const geometry_msgs::Twist& cmd = {})
{
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::ok() && ros::WallTime::now() < end) {
    if (pub) pub->publish(cmd);
    ros::spinOnce();
    ros::WallDuration(0.05).sleep();
  }
}

double odomSpeed()
{
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_odom.twist.twist.linear.x;
}

double odomX()
{
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_odom.pose.pose.position.x;
}

/// Mean forward speed over @p seconds while @p cmd is published [m/s]: one odometry message's
/// twist jitters with the timing of the control loop.
double speedOver(double seconds, ros::Publisher& pub, const geometry_msgs::Twist& cmd)
{
  const double x0 = odomX();
  const ros::WallTime t0 = ros::WallTime::now();
  spinFor(seconds, &pub, cmd);
  return (odomX() - x0) / (ros::WallTime::now() - t0).toSec();
}

TEST(DriverChecker, DriversRunAgainstTheSimulatedDevices)
{
  ros::NodeHandle nh, pnh("~");
  g_tag = pnh.param<std::string>("tag_id", "E2000001");
  const double speed = pnh.param("speed_mps", 0.2);
  const double drive_s = pnh.param("drive_s", 3.0);
  const double timeout_s = pnh.param("cmd_vel_timeout_s", 0.5);
  const double tolerance = pnh.param("tolerance", 0.05);
  ros::Subscriber odom_sub = nh.subscribe("odom", 50, onOdom);
  ros::Subscriber inv_sub = nh.subscribe("rfid/inventory", 50, onInventory);
  ros::Subscriber diag_sub = nh.subscribe("/diagnostics", 50, onDiagnostics);
  ros::Publisher cmd_pub = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  ros::ServiceClient estop = nh.serviceClient<std_srvs::SetBool>("base_driver/emergency_stop");

  // Both drivers connect (with their backoff) once the devices are there.
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    spinFor(0.2);
    std::lock_guard<std::mutex> lock(g_mutex);
    if (g_cycles >= 10 && g_odoms > 10 && g_diagnostics.count("base_driver: left amplifier") &&
        g_diagnostics["base_driver: left amplifier"] == diagnostic_msgs::DiagnosticStatus::OK &&
        g_diagnostics["base_driver: right amplifier"] == diagnostic_msgs::DiagnosticStatus::OK) {
      break;
    }
  }
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    ASSERT_GE(g_cycles, 10) << "too few rfid/inventory cycles";
    EXPECT_GT(g_cycles_with_tag, 0) << "tag " << g_tag << " never reported";
    EXPECT_GT(g_cycles_with_memory, 0) << "tag memory never read";
    ASSERT_EQ(g_diagnostics["base_driver: left amplifier"], diagnostic_msgs::DiagnosticStatus::OK);
    ASSERT_EQ(g_diagnostics["base_driver: right amplifier"], diagnostic_msgs::DiagnosticStatus::OK);
    EXPECT_EQ(g_odom.header.frame_id, "odom");
    EXPECT_EQ(g_odom.child_frame_id, "base_link");
  }

  geometry_msgs::Twist cmd;
  cmd.linear.x = speed;
  const double x0 = odomX();
  spinFor(drive_s - 1.0, &cmd_pub, cmd);
  EXPECT_NEAR(speedOver(1.0, cmd_pub, cmd), speed, tolerance * speed);
  // The ramp (0.5 m/s^2) costs speed / 2 / 0.5 s of travel at speed.
  EXPECT_NEAR(odomX() - x0, speed * (drive_s - speed / 1.0), 0.1 * speed * drive_s);

  // Watchdog: no more commands.
  spinFor(timeout_s + 0.6);
  EXPECT_NEAR(odomSpeed(), 0.0, 0.01);

  // Emergency stop: commands are ignored until it is released.
  std_srvs::SetBool engage;
  engage.request.data = true;
  ASSERT_TRUE(estop.waitForExistence(ros::Duration(5.0)));
  ASSERT_TRUE(estop.call(engage));
  EXPECT_TRUE(engage.response.success);
  spinFor(1.5, &cmd_pub, cmd);
  EXPECT_NEAR(odomSpeed(), 0.0, 0.01);
  std_srvs::SetBool release;
  release.request.data = false;
  ASSERT_TRUE(estop.call(release));
  spinFor(1.5, &cmd_pub, cmd);
  EXPECT_NEAR(speedOver(1.0, cmd_pub, cmd), speed, tolerance * speed);
}

}  // namespace

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "driver_checker");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
