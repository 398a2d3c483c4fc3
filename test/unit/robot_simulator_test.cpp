// The simulated robot's hardware through the real drivers' core: the base controller over the
// amplifiers' pseudo-terminals moves the true robot as commanded (odometry and truth agree,
// but not exactly: the wheels differ from the nominal ones and slip), and the reader answers
// inventories with the world's tags near the robot, memories included.
#include "rfid_stereo_nav/core/sim/robot_simulator.h"
#include "rfid_stereo_nav/core/base/base_controller.h"
#include "rfid_stereo_nav/core/base/base_driver_config.h"
#include "rfid_stereo_nav/core/base/des_motor_amplifier.h"
#include "rfid_stereo_nav/core/common/clock.h"
#include "rfid_stereo_nav/core/drivers/rfid_reader.h"
#include "rfid_stereo_nav/core/drivers/tag_memory.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <set>
#include <thread>

using namespace rfid_stereo_nav::core;

namespace
{

const std::string kSource = RSN_SOURCE_DIR;

class RobotSimulatorTest : public testing::Test
{
 protected:
  RobotSimulatorTest() : world_(loadWorld(kSource + "/maps/corridor.world.yaml"))
  {
    config_ = loadBaseDriverConfig(kSource + "/launch/config/base_driver.yaml");
    RobotSimulatorParams p;
    p.amplifier.protocol = config_.left.amplifier.protocol;
    p.amplifier.encoder_noise_counts = 1.0;
    p.base.nominal = config_.controller.drive;
    p.antennas = {AntennaMount{0, mrpt::math::TPose2D(0.25, 0.10, M_PI / 4)},
                  AntennaMount{1, mrpt::math::TPose2D(0.25, -0.10, -M_PI / 4)}};
    p.seed = 11;
    sim_ = std::make_unique<RobotSimulator>(world_, p);
    config_.left.serial.device = sim_->leftAmplifierPath();
    config_.right.serial.device = sim_->rightAmplifierPath();
    config_.left.amplifier.protocol.ack_timeout_s = config_.right.amplifier.protocol.ack_timeout_s =
        0.1;
    left_ = std::make_unique<DesMotorAmplifier>(config_.left);
    right_ = std::make_unique<DesMotorAmplifier>(config_.right);
    base_ = std::make_unique<BaseController>(config_.controller, *left_, *right_);
  }

  /// The 50 Hz control loop for @p seconds of wall time, simulated time following it.
  void run(double seconds, const BodyTwist& cmd)
  {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    double last = steadyNowSeconds();
    while (std::chrono::steady_clock::now() < end) {
      base_->command(cmd, steadyNowSeconds());
      base_->step(steadyNowSeconds());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const double now = steadyNowSeconds();
      sim_->step(now - last);
      last = now;
    }
  }

  World world_;
  BaseDriverConfig config_;
  std::unique_ptr<RobotSimulator> sim_;
  std::unique_ptr<DesMotorAmplifier> left_, right_;
  std::unique_ptr<BaseController> base_;
};

}  // namespace

TEST_F(RobotSimulatorTest, StartsAtTheWorldsStartPose)
{
  EXPECT_DOUBLE_EQ(sim_->baseState().pose.x, world_.start_x_m);
  EXPECT_DOUBLE_EQ(sim_->baseState().pose.y, world_.start_y_m);
  sim_->step(1.0);
  EXPECT_DOUBLE_EQ(sim_->timeS(), 1.0);
  // No driver, no motion.
  EXPECT_DOUBLE_EQ(sim_->baseState().pose.x, world_.start_x_m);
}

TEST_F(RobotSimulatorTest, TheDriversMoveTheTrueRobotAsTheirOdometrySays)
{
  run(1.5, BodyTwist{});
  ASSERT_TRUE(base_->left().connected) << base_->left().last_problem;
  ASSERT_TRUE(base_->right().connected) << base_->right().last_problem;
  const auto start = sim_->baseState().pose;
  const auto odom_start = base_->odometry().pose();
  run(3.0, BodyTwist{0.3, 0.0});
  run(0.5, BodyTwist{});
  const auto end = sim_->baseState().pose;
  const double true_m = std::hypot(end.x - start.x, end.y - start.y);
  const double odom_m = std::hypot(base_->odometry().pose().x_m - odom_start.x_m,
                                   base_->odometry().pose().y_m - odom_start.y_m);
  // About 3 s at 0.3 m/s (ramps, loop jitter); odometry within 3% of the truth, the slip and
  // the wheels' radius errors being about 1%.
  EXPECT_NEAR(true_m, 0.9, 0.2);
  EXPECT_NEAR(odom_m, true_m, 0.03 * true_m);
  EXPECT_GT(end.x, start.x);
}

TEST_F(RobotSimulatorTest, TheReaderReportsTheWorldsTagsNearTheRobotWithTheirMemory)
{
  SerialConfig serial;
  serial.device = sim_->readerPath();
  SerialPort port(serial);
  std::string why;
  ASSERT_TRUE(port.open(&why)) << why;
  RfidReaderParams params;
  params.antennas = {0, 1};
  RfidReader reader(port, params);
  std::set<std::string> seen;
  for (int i = 0; i < 30; ++i) {
    const RfidInventoryResult r = reader.runInventory();
    ASSERT_TRUE(r.ok()) << r.detail;
    for (const RfidTagRead& t : r.cycle.reads) seen.insert(t.tag_id);
  }
  // At the start (x 0.3) node A's tags are within reach, node F's (14 m away) are not.
  EXPECT_TRUE(seen.count("10000101") || seen.count("10000103")) << seen.size();
  EXPECT_FALSE(seen.count("10000601"));
  const RfidMemoryResult m = reader.readMemory("10000101");
  ASSERT_TRUE(m.ok()) << m.detail;
  TagDescription d;
  ASSERT_EQ(decodeTagMemory(m.memory, d), TagMemoryStatus::kOk);
  EXPECT_EQ(d.kind, TagKind::kLandmark);
  EXPECT_NEAR(d.world_x_m, 0.415, 0.01);
}

TEST_F(RobotSimulatorTest, LinksItsDevicesAndRemovesTheLinksWhenGone)
{
  const std::string dir = testing::TempDir() + "/rsn_links";
  sim_->linkDevices(dir);
  char target[256] = {};
  ASSERT_GT(::readlink((dir + "/rfid_reader").c_str(), target, sizeof(target) - 1), 0);
  EXPECT_EQ(std::string(target), sim_->readerPath());
  left_.reset();
  right_.reset();
  base_.reset();
  sim_.reset();
  EXPECT_NE(::access((dir + "/left_amplifier").c_str(), F_OK), 0);
}

TEST_F(RobotSimulatorTest, ItsWalkersGiveWayToTheRobotUnlessToldToWalkBlindly)
{
  // The visitor walks from 5 m ahead of the standing robot to just in front of its centre.
  World world = world_;
  for (WorldPerson& p : world.people) {
    if (p.speed_mps <= 0.0) continue;
    p.path = {Point2{world.start_x_m + 5.0, world.start_y_m},
              Point2{world.start_x_m + 0.05, world.start_y_m}};
  }
  auto least_gap = [&](bool give_way) {
    RobotSimulatorParams p;
    p.amplifier.protocol = config_.left.amplifier.protocol;
    p.base.nominal = config_.controller.drive;
    p.antennas = {AntennaMount{0, mrpt::math::TPose2D(0.25, 0.10, M_PI / 4)}};
    p.walkers_give_way = give_way;
    RobotSimulator sim(world, p);
    double least = 1e9;
    for (int i = 0; i < 2000; ++i) {
      sim.step(0.01);
      const mrpt::math::TPose2D robot = sim.baseState().pose;
      for (const WorldPerson& q : sim.world().people) {
        if (q.speed_mps <= 0.0) continue;
        EXPECT_EQ(q.placed.has_value(), give_way);
        const Point2 at = personPosition(q, sim.timeS());
        least = std::min(least, std::hypot(at.x_m - robot.x, at.y_m - robot.y) -
                                    p.robot_radius_m - p.walkers.person_radius_m * q.width_scale);
      }
    }
    return least;
  };
  EXPECT_GE(least_gap(true), GivingWayParams{}.squeeze_gap_m - 0.01);
  EXPECT_LT(least_gap(false), 0.0) << "a blind walker walks into the robot";
}
