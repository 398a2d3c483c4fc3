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

}  // namespace

int main(int argc, char** argv)
{
  if (argc < 2) usage("missing mode");
  const std::string mode = argv[1];
  std::uint64_t seed = 1;
  double alpha_deg = 30.0;
  std::string out_path, truth_path;
  RfidTruthParams truth_params;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage(a + " needs a value");
    const std::string v = argv[++i];
    if (a == "--seed") {
      seed = std::stoull(v);
    } else if (a == "--alpha-deg") {
      alpha_deg = std::stod(v);
    } else if (a == "--out") {
      out_path = v;
    } else if (a == "--truth") {
      truth_path = v;
    } else if (a == "--truth-model") {
      truth_params = loadRfidTruthParams(YamlParams::loadFile(v));
    } else {
      usage("unknown argument " + a);
    }
  }
  if (out_path.empty()) usage("--out is required");

  const RfidTruthModel truth{truth_params};
  RfidRecording rec;
  if (mode == "pass") {
    rec = simulatePass(passWithAlpha(alpha_deg), truth, seed);
  } else if (mode == "calibration") {
    rec = simulateCalibration(CalibrationScenario{}, truth, seed);
  } else {
    usage("mode must be pass or calibration");
  }
  std::vector<InventoryCycle> cycles;
  for (const RecordedCycle& c : rec.cycles) cycles.push_back(c.cycle);
  std::vector<std::string> ids;
  for (const TruthTag& t : rec.tags) ids.push_back(t.id);
  std::ofstream out(out_path);
  if (!out) usage("cannot write " + out_path);
  writeCyclesCsv(out, cycles, ids);
  if (!truth_path.empty()) {
    std::ofstream t(truth_path);
    if (!t) usage("cannot write " + truth_path);
    writeTruthJson(rec.tags, t);
  }
  std::printf("%zu cycles, %zu tags -> %s\n", cycles.size(), ids.size(), out_path.c_str());
  return 0;
}
