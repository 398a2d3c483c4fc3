// The simulated robot's hardware: the two DES amplifiers and the RFID reader on
// pseudo-terminals (so the real drivers run), the base's true motion with slip, and the
// reader's view of the world. Time is simulated: step() advances it. ROS-free, thread-safe.
#pragma once

#include "rfid_stereo_nav/core/sim/device_server.h"
#include "rfid_stereo_nav/core/sim/giving_way_walkers.h"
#include "rfid_stereo_nav/core/sim/rfid_scene.h"
#include "rfid_stereo_nav/core/sim/sim_base.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

struct RobotSimulatorParams
{
  /// Protocol options of both amplifiers (must match the driver's), and the encoder noise.
  DesSimulatorConfig amplifier;
  SimBaseParams base;
  RfidSceneParams rfid;
  RfidReaderSimulatorParams reader;
  std::vector<AntennaMount> antennas;
  std::uint64_t seed = 1;
  /// The robot's disc, which the walkers give way to (and the pictures draw) [m].
  double robot_radius_m = 0.30;
  /// The world's walkers give way to the robot (core/sim/giving_way_walkers.h); false: they
  /// walk their paths whatever stands on them, into a robot that waits (the stress test).
  bool walkers_give_way = true;
  GivingWayParams walkers;
};

class RobotSimulator
{
 public:
  /// Opens the devices and places the robot at the world's start, in a copy of @p world whose
  /// walkers it moves. Throws ConfigError for bad parameters.
  RobotSimulator(const World& world, const RobotSimulatorParams& params);
  ~RobotSimulator();
  RobotSimulator(const RobotSimulator&) = delete;
  RobotSimulator& operator=(const RobotSimulator&) = delete;

  /// Pseudo-terminals the drivers open.
  const std::string& leftAmplifierPath() const { return left_->path(); }
  const std::string& rightAmplifierPath() const { return right_->path(); }
  const std::string& readerPath() const { return reader_->path(); }

  /// Links the three devices as @p dir/left_amplifier, right_amplifier and rfid_reader
  /// (replacing what an earlier run left there; @p dir is made if missing), for drivers
  /// configured with fixed paths. The links go with this object. Throws ConfigError when a
  /// link cannot be made.
  void linkDevices(const std::string& dir);

  /// Advances simulated time by @p dt_s [s]: motors, then the base's true motion, then the
  /// walkers.
  void step(double dt_s);

  /// Simulated time since construction [s].
  double timeS() const;
  /// The base's true state.
  SimBaseState baseState() const;
  /// The world as it is now: its walkers where they have gone (WorldPerson::placed).
  World world() const;
  /// The devices, for fault injection and inspection.
  DesSimulator& leftAmplifier() { return left_->simulator(); }
  DesSimulator& rightAmplifier() { return right_->simulator(); }
  RfidReaderSimulator& reader() { return reader_->simulator(); }

 private:
  std::vector<RfidSighting> sight(int antenna);

  mutable std::mutex mutex_;  // guards world_'s people, walkers_, base_, scene_ and time_s_
  World world_;
  std::optional<GivingWayWalkers> walkers_;
  double robot_radius_m_;
  SimBase base_;
  RfidScene scene_;
  double time_s_ = 0.0;
  std::unique_ptr<DesDeviceServer> left_, right_;
  std::unique_ptr<RfidReaderDeviceServer> reader_;
  std::vector<std::string> links_;
};

}  // namespace rfid_stereo_nav::core
