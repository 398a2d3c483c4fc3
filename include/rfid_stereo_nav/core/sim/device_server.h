// Simulated devices served on pseudo-terminals in their own threads, so that the real drivers
// talk to them exactly as to the hardware (tests, the sim_devices tool, the simulator).
#pragma once

#include "rfid_stereo_nav/core/drivers/serial_port.h"
#include "rfid_stereo_nav/core/sim/des_simulator.h"
#include "rfid_stereo_nav/core/sim/rfid_reader_simulator.h"

#include <atomic>
#include <string>
#include <thread>

namespace rfid_stereo_nav::core
{

/// Who advances a simulated motor's physics.
enum class DesPhysicsClock
{
  kWall,      ///< the server's thread, on the wall clock
  kExternal,  ///< the owner, by calling simulator().step() (a simulated clock)
};

/// A DES amplifier simulator on a pseudo-terminal: a thread answers the line and, with
/// DesPhysicsClock::kWall, advances the motor's physics on the wall clock.
class DesDeviceServer
{
 public:
  explicit DesDeviceServer(DesSimulatorConfig config = {},
                           DesPhysicsClock physics = DesPhysicsClock::kWall);
  ~DesDeviceServer();
  DesDeviceServer(const DesDeviceServer&) = delete;
  DesDeviceServer& operator=(const DesDeviceServer&) = delete;

  /// The path a driver opens (the pseudo-terminal's slave side).
  const std::string& path() const { return pty_.path(); }
  /// The simulator, for fault injection and inspection (thread-safe).
  DesSimulator& simulator() { return sim_; }

 private:
  void run();

  PseudoTerminal pty_;
  DesSimulator sim_;
  DesPhysicsClock physics_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

/// An RFID reader simulator on a pseudo-terminal, served by a thread.
class RfidReaderDeviceServer
{
 public:
  explicit RfidReaderDeviceServer(RfidReaderSimulatorParams params = {});
  ~RfidReaderDeviceServer();
  RfidReaderDeviceServer(const RfidReaderDeviceServer&) = delete;
  RfidReaderDeviceServer& operator=(const RfidReaderDeviceServer&) = delete;

  const std::string& path() const { return pty_.path(); }
  RfidReaderSimulator& simulator() { return sim_; }

 private:
  void run();

  PseudoTerminal pty_;
  RfidReaderSimulator sim_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

}  // namespace rfid_stereo_nav::core
