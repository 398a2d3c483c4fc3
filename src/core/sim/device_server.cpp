#include "rfid_stereo_nav/core/sim/device_server.h"

#include <chrono>

namespace rfid_stereo_nav::core
{

DesDeviceServer::DesDeviceServer(DesSimulatorConfig config, DesPhysicsClock physics)
    : sim_(std::move(config)), physics_(physics), thread_([this] { run(); })
{}

DesDeviceServer::~DesDeviceServer()
{
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void DesDeviceServer::run()
{
  using Clock = std::chrono::steady_clock;
  auto last = Clock::now();
  while (running_) {
    // Short waits: the physics advances at least every 2 ms whether or not bytes come.
    sim_.serve(pty_.device(), 0.002);
    const auto now = Clock::now();
    if (physics_ == DesPhysicsClock::kWall) {
      sim_.step(std::chrono::duration<double>(now - last).count());
    }
    last = now;
  }
}

RfidReaderDeviceServer::RfidReaderDeviceServer(RfidReaderSimulatorParams params)
    : sim_(std::move(params)), thread_([this] { run(); })
{}

RfidReaderDeviceServer::~RfidReaderDeviceServer()
{
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

void RfidReaderDeviceServer::run()
{
  while (running_) sim_.serve(pty_.device(), 0.01);
}

}  // namespace rfid_stereo_nav::core
