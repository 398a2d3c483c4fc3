// simulate_rfid: writes simulated inventory cycles as CSV (t,x,y,yaw,tag_id,seen) from the
// truth model, for localize_tags and fit_sensor_model.
//
//   simulate_rfid pass --seed 7 [--alpha-deg 30] --out pass.csv [--truth truth.json]
//   simulate_rfid calibration --seed 1 --out calibration.csv

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/rfid/cycle_csv.h"
#include "rfid_stereo_nav/core/sim/rfid_pass.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "simulate_rfid: " << why
            << "\nusage: simulate_rfid pass|calibration --seed N --out FILE.csv"
               " [--alpha-deg A] [--truth FILE.json] [--truth-model FILE.yaml]\n";
  std::exit(2);
}

struct Options
{
  std::string mode;  ///< pass or calibration (checked by run)
  std::uint64_t seed = 1;
  double alpha_deg = 30.0;
  std::string out_path;
  std::string truth_path;  ///< empty: no truth file
  RfidTruthParams truth_params;
};

/// The options of the command line; a bad flag exits through usage(). A number that does not
/// parse and a --truth-model that does not load throw.
Options parseArgs(int argc, char** argv)
{
  if (argc < 2) usage("missing mode");
  Options o;
  o.mode = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--seed") {
      o.seed = std::stoull(v);
    } else if (a == "--alpha-deg") {
      o.alpha_deg = std::stod(v);
    } else if (a == "--out") {
      o.out_path = v;
    } else if (a == "--truth") {
      o.truth_path = v;
    } else if (a == "--truth-model") {
      o.truth_params = loadRfidTruthParams(YamlParams::loadFile(v));
    } else {
      usage("unknown argument " + a);
    }
  }
  if (o.out_path.empty()) usage("--out is required");
  return o;
}

/// The simulated recording of the mode; an unknown mode exits through usage().
RfidRecording run(const Options& o)
{
  const RfidTruthModel truth{o.truth_params};
  if (o.mode == "pass") return simulatePass(passWithAlpha(o.alpha_deg), truth, o.seed);
  if (o.mode == "calibration") return simulateCalibration(CalibrationScenario{}, truth, o.seed);
  usage("mode must be pass or calibration");
}

/// Writes the cycles as CSV and the truth as JSON, then prints the summary line. A file that
/// cannot be written exits through usage().
void report(const RfidRecording& rec, const Options& o)
{
  std::vector<InventoryCycle> cycles;
  for (const RecordedCycle& c : rec.cycles) cycles.push_back(c.cycle);
  std::vector<std::string> ids;
  for (const TruthTag& t : rec.tags) ids.push_back(t.id);
  std::ofstream out(o.out_path);
  if (!out) usage("cannot write " + o.out_path);
  writeCyclesCsv(out, cycles, ids);
  if (!o.truth_path.empty()) {
    std::ofstream t(o.truth_path);
    if (!t) usage("cannot write " + o.truth_path);
    writeTruthJson(rec.tags, t);
  }
  std::printf("%zu cycles, %zu tags -> %s\n", cycles.size(), ids.size(), o.out_path.c_str());
}

}  // namespace

int main(int argc, char** argv)
{
  const Options options = parseArgs(argc, argv);
  report(run(options), options);
  return 0;
}
