#include "rfid_stereo_nav/core/sim/robot_simulator.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <sys/stat.h>
#include <unistd.h>

namespace rfid_stereo_nav::core
{

namespace
{

DesSimulatorConfig withSeed(DesSimulatorConfig config, std::uint64_t seed)
{
  config.noise_seed = seed;
  return config;
}

}  // namespace

RobotSimulator::RobotSimulator(const World& world, const RobotSimulatorParams& params)
    : world_(world),
      robot_radius_m_(params.robot_radius_m),
      base_(params.base, mrpt::math::TPose2D(world.start_x_m, world.start_y_m, world.start_yaw_rad),
            params.seed),
      // Each random process gets its own stream, so changing one leaves the others alone.
      scene_(world_, params.rfid, params.antennas, params.seed * 4 + 1),
      left_(std::make_unique<DesDeviceServer>(withSeed(params.amplifier, params.seed * 4 + 2),
                                              DesPhysicsClock::kExternal)),
      right_(std::make_unique<DesDeviceServer>(withSeed(params.amplifier, params.seed * 4 + 3),
                                               DesPhysicsClock::kExternal)),
      reader_(std::make_unique<RfidReaderDeviceServer>(params.reader))
{
  if (!(params.robot_radius_m > 0.0))
    throw ConfigError("robot simulator: robot_radius_m must be > 0");
  if (params.walkers_give_way) walkers_.emplace(world_, params.walkers);
  for (const auto& [id, memory] : world_.tagMemories())
    reader_->simulator().setTagMemory(id, memory);
  reader_->simulator().setScene([this](int antenna) { return sight(antenna); });
}

RobotSimulator::~RobotSimulator()
{
  for (const std::string& l : links_) ::unlink(l.c_str());
  // The reader's thread calls sight(): stop it before the scene goes.
  reader_.reset();
}

void RobotSimulator::linkDevices(const std::string& dir)
{
  ::mkdir(dir.c_str(), 0755);
  for (const auto& [target, name] : {std::pair{leftAmplifierPath(), "left_amplifier"},
                                     std::pair{rightAmplifierPath(), "right_amplifier"},
                                     std::pair{readerPath(), "rfid_reader"}}) {
    const std::string link = dir + "/" + name;
    ::unlink(link.c_str());
    if (::symlink(target.c_str(), link.c_str()) != 0)
      throw ConfigError("cannot create the device link " + link);
    links_.push_back(link);
  }
}

std::vector<RfidSighting> RobotSimulator::sight(int antenna)
{
  std::lock_guard<std::mutex> lock(mutex_);
  return scene_.sight(antenna, base_.state().pose, time_s_);
}

void RobotSimulator::step(double dt_s)
{
  // Speeds averaged over the step: the motors ramp within it.
  const double left_before = left_->simulator().actualRpm();
  const double right_before = right_->simulator().actualRpm();
  left_->simulator().step(dt_s);
  right_->simulator().step(dt_s);
  const double left_rpm = 0.5 * (left_before + left_->simulator().actualRpm());
  const double right_rpm = 0.5 * (right_before + right_->simulator().actualRpm());
  std::lock_guard<std::mutex> lock(mutex_);
  base_.step(dt_s, left_rpm, right_rpm);
  time_s_ += dt_s;
  if (walkers_) walkers_->step(world_, dt_s, base_.state().pose, robot_radius_m_);
}

double RobotSimulator::timeS() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return time_s_;
}

SimBaseState RobotSimulator::baseState() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return base_.state();
}

World RobotSimulator::world() const
{
  std::lock_guard<std::mutex> lock(mutex_);
  return world_;
}

}  // namespace rfid_stereo_nav::core
