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

struct Options
{
  std::string left_path, right_path, reader_path;  ///< where the pseudo-terminals are linked
  std::vector<std::string> tags{"E2000001"};
  double seen_probability = 0.8;  ///< per tag and cycle
  unsigned seed = 1;
};

/// The options of the command line; a bad flag exits through usage(). A number that does not
/// parse throws (std::stod, std::stoul).
Options parseArgs(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    // roslaunch appends __name:= and __log:= arguments; they are not ours.
    if (a.rfind("__", 0) == 0) continue;
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--left") {
      o.left_path = v;
    } else if (a == "--right") {
      o.right_path = v;
    } else if (a == "--reader") {
      o.reader_path = v;
    } else if (a == "--tags") {
      o.tags.clear();
      std::stringstream ss(v);
      std::string t;
      while (std::getline(ss, t, ',')) o.tags.push_back(t);
    } else if (a == "--seen-probability") {
      o.seen_probability = std::stod(v);
    } else if (a == "--seed") {
      o.seed = static_cast<unsigned>(std::stoul(v));
    } else {
      usage("unknown argument " + a);
    }
  }
  if (o.left_path.empty() || o.right_path.empty() || o.reader_path.empty())
    usage("--left, --right and --reader are required");
  if (!(o.seen_probability >= 0.0 && o.seen_probability <= 1.0))
    usage("--seen-probability must be in [0, 1]");
  return o;
}

/// The reader's stand-in world: every tag of @p o a simulated chair, each seen on every
/// antenna with the seen probability per cycle, drawn from @p rng under @p rng_mutex (the
/// scene is called from the reader's thread). @p o, @p rng and @p rng_mutex must outlive
/// @p reader.
void simulateTags(RfidReaderDeviceServer& reader, const Options& o, std::mt19937& rng,
                  std::mutex& rng_mutex)
{
  TagDescription chair;
  chair.kind = TagKind::kObstacle;
  chair.object_class = ObjectClass::kChair;
  chair.radius_m = 0.32;
  chair.height_m = 0.85;
  chair.label = "simulated chair";
  for (const std::string& t : o.tags) reader.simulator().setTagMemory(t, encodeTagMemory(chair));
  reader.simulator().setScene([&o, &rng, &rng_mutex](int) {
    std::lock_guard<std::mutex> lock(rng_mutex);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<RfidSighting> seen;
    for (const std::string& t : o.tags) {
      if (u(rng) < o.seen_probability) {
        RfidSighting s;
        s.tag_id = t;
        s.rssi_dbm = -55;
        seen.push_back(s);
      }
    }
    return seen;
  });
}

/// The line saying where each device's pseudo-terminal is linked, flushed so that it shows at
/// once when stdout is a pipe or a file (the process then runs until a signal).
void reportLinks(const Options& o, const DesDeviceServer& left_amp,
                 const DesDeviceServer& right_amp, const RfidReaderDeviceServer& reader)
{
  std::printf("sim_devices: left amplifier %s -> %s, right amplifier %s -> %s, reader %s -> %s\n",
              o.left_path.c_str(), left_amp.path().c_str(), o.right_path.c_str(),
              right_amp.path().c_str(), o.reader_path.c_str(), reader.path().c_str());
  std::fflush(stdout);
}

/// Serves the three devices at their links until SIGINT or SIGTERM, then removes the links.
/// A link that cannot be made exits through usage().
void run(const Options& o)
{
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);

  DesDeviceServer left_amp, right_amp;
  RfidReaderDeviceServer reader_dev;
  std::mutex rng_mutex;
  std::mt19937 rng(o.seed);
  simulateTags(reader_dev, o, rng, rng_mutex);

  link(left_amp.path(), o.left_path);
  link(right_amp.path(), o.right_path);
  link(reader_dev.path(), o.reader_path);
  reportLinks(o, left_amp, right_amp, reader_dev);
  while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  for (const std::string& l : {o.left_path, o.right_path, o.reader_path}) ::unlink(l.c_str());
}

}  // namespace

int main(int argc, char** argv)
{
  run(parseArgs(argc, argv));
  return 0;
}
