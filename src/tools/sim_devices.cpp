// sim_devices: the robot's serial devices, simulated on pseudo-terminals, so that the real
// drivers (base_driver, rfid_reader) run against them: two Maxon DES amplifiers and the RFID
// reader. Each device's pseudo-terminal is linked at a path of your choice.
//
//   sim_devices --left /tmp/rsn_left --right /tmp/rsn_right --reader /tmp/rsn_reader
//               [--tags E2000001,E2000002] [--seen-probability 0.8] [--seed 1]
//
// The reader sees every listed tag on every antenna with the given probability per cycle
// (a stand-in; the corridor simulator brings the truth model). Runs until SIGINT/SIGTERM and
// removes its links.

#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/sim/device_server.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

std::atomic<bool> g_stop{false};

void onSignal(int)
{
  g_stop = true;
}

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "sim_devices: " << why
            << "\nusage: sim_devices --left PATH --right PATH --reader PATH [--tags ID,ID]"
               " [--seen-probability P] [--seed N]\n";
  std::exit(2);
}

/// Links @p target at @p link, replacing a stale link left by an earlier run.
void link(const std::string& target, const std::string& link)
{
  ::unlink(link.c_str());
  if (::symlink(target.c_str(), link.c_str()) != 0) usage("cannot create the link " + link);
}

}  // namespace

int main(int argc, char** argv)
{
  std::string left, right, reader;
  std::vector<std::string> tags{"E2000001"};
  double p_seen = 0.8;
  unsigned seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    // roslaunch appends __name:= and __log:= arguments; they are not ours.
    if (a.rfind("__", 0) == 0) continue;
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--left") {
      left = v;
    } else if (a == "--right") {
      right = v;
    } else if (a == "--reader") {
      reader = v;
    } else if (a == "--tags") {
      tags.clear();
      std::stringstream ss(v);
      std::string t;
      while (std::getline(ss, t, ',')) tags.push_back(t);
    } else if (a == "--seen-probability") {
      p_seen = std::stod(v);
    } else if (a == "--seed") {
      seed = static_cast<unsigned>(std::stoul(v));
    } else {
      usage("unknown argument " + a);
    }
  }
  if (left.empty() || right.empty() || reader.empty())
    usage("--left, --right and --reader are required");
  if (!(p_seen >= 0.0 && p_seen <= 1.0)) usage("--seen-probability must be in [0, 1]");

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  DesDeviceServer left_amp, right_amp;
  RfidReaderDeviceServer reader_dev;
  TagDescription chair;
  chair.kind = TagKind::kObstacle;
  chair.object_class = ObjectClass::kChair;
  chair.radius_m = 0.32;
  chair.height_m = 0.85;
  chair.label = "simulated chair";
  std::mutex rng_mutex;
  std::mt19937 rng(seed);
  for (const std::string& t : tags) reader_dev.simulator().setTagMemory(t, encodeTagMemory(chair));
  reader_dev.simulator().setScene([&](int) {
    std::lock_guard<std::mutex> lock(rng_mutex);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<RfidSighting> seen;
    for (const std::string& t : tags) {
      if (u(rng) < p_seen) {
        RfidSighting s;
        s.tag_id = t;
        s.rssi_dbm = -55;
        seen.push_back(s);
      }
    }
    return seen;
  });

  link(left_amp.path(), left);
  link(right_amp.path(), right);
  link(reader_dev.path(), reader);
  std::printf("sim_devices: left amplifier %s -> %s, right amplifier %s -> %s, reader %s -> %s\n",
              left.c_str(), left_amp.path().c_str(), right.c_str(), right_amp.path().c_str(),
              reader.c_str(), reader_dev.path().c_str());
  std::fflush(stdout);
  while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  for (const std::string& l : {left, right, reader}) ::unlink(l.c_str());
  return 0;
}
