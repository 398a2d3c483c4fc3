// eval_rfid: the simulated corridor pass (a tag on a chair beside the path) over many seeds,
// for the detection-trajectory angles, with and without negative information, for each
// sensor model. Prints a table and, as its last line, one JSON object of figures.
//
//   eval_rfid --seeds 50 --model simplified=launch/config/sensor_model_simplified.yaml
//             --model table=launch/config/sensor_model_table.yaml [--alphas 0,15,30,45,60]

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/sim/rfid_experiment.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

struct Config
{
  std::string model_name;
  SensorModelPtr model;
  double alpha_deg;
  bool negative;
};

struct Row
{
  Config config;
  double median_error_m, p90_error_m, worst_error_m, median_area_m2, coverage, detected;
};

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "eval_rfid: " << why
            << "\nusage: eval_rfid --seeds N --model NAME=FILE [--model NAME=FILE ...]"
               " [--alphas A,B,...] [--first-seed S]\n";
  std::exit(2);
}

std::vector<double> parseList(const std::string& s)
{
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(std::stod(item));
  return out;
}

/// The antenna mounts of --antennas: "X,Y,YAW_DEG;X,Y,YAW_DEG..." (yaw converted to radians).
std::vector<mrpt::math::TPose2D> parseAntennas(const std::string& text)
{
  std::vector<mrpt::math::TPose2D> mounts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ';')) {
    const std::vector<double> v = parseList(item);
    if (v.size() != 3) usage("--antennas takes X,Y,YAW_DEG;X,Y,YAW_DEG...");
    mounts.emplace_back(v[0], v[1], v[2] * M_PI / 180.0);
  }
  return mounts;
}

struct Options
{
  int seeds = 50;
  std::uint64_t first_seed = 1000;
  std::vector<double> alphas_deg{0, 15, 30, 45, 60};
  /// The filter's sensor models, loaded, by name, in the order given.
  std::vector<std::pair<std::string, SensorModelPtr>> models;
  RfidTruthParams truth_params;
  bool estimate_mean = false;
  double likelihood_weight = 1.0;
  double pre_detection_history_s = TrackerParams{}.pre_detection_history_s;
  double leg_length_m = DetectionTrajectoryParams{}.leg_length_m;
  std::vector<mrpt::math::TPose2D> antenna_mounts = PassScenario{}.antenna_mounts;
  double speed_mps = PassScenario{}.speed_mps;
};

/// The flags in order; files (--truth, --model) are loaded as they are met. Throws what
/// parsing a number or loading a file throws; a malformed flag exits through usage().
Options parseFlags(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--seeds") {
      o.seeds = std::stoi(next());
    } else if (a == "--first-seed") {
      o.first_seed = std::stoull(next());
    } else if (a == "--truth") {
      o.truth_params = loadRfidTruthParams(YamlParams::loadFile(next()));
    } else if (a == "--likelihood-weight") {
      o.likelihood_weight = std::stod(next());
    } else if (a == "--pre-detection-history-s") {
      o.pre_detection_history_s = std::stod(next());
    } else if (a == "--leg-length-m") {
      o.leg_length_m = std::stod(next());
    } else if (a == "--estimate") {
      o.estimate_mean = next() == "mean";
    } else if (a == "--antennas") {
      o.antenna_mounts = parseAntennas(next());
    } else if (a == "--speed-mps") {
      o.speed_mps = std::stod(next());
    } else if (a == "--alphas") {
      o.alphas_deg = parseList(next());
    } else if (a == "--model") {
      const std::string v = next();
      const auto eq = v.find('=');
      if (eq == std::string::npos) usage("--model takes NAME=FILE");
      o.models.emplace_back(v.substr(0, eq), loadSensorModel(v.substr(eq + 1)));
    } else {
      usage("unknown argument " + a);
    }
  }
  return o;
}

/// The options of the command line. A file that does not load exits with its error and
/// status 2; any other bad argument exits through usage().
Options parseArgs(int argc, char** argv)
{
  Options o;
  try {
    o = parseFlags(argc, argv);
  } catch (const ConfigError& e) {
    std::cerr << "eval_rfid: " << e.what() << "\n";
    std::exit(2);
  } catch (const std::exception& e) {
    usage(e.what());
  }
  if (o.models.empty()) usage("give at least one --model");
  if (o.seeds < 1) usage("--seeds must be >= 1");
  return o;
}

/// The figures of one configuration over all seeds.
Row scoreConfig(const Options& o, const RfidTruthModel& truth, const Config& config)
{
  PassScenario scenario = passWithAlpha(config.alpha_deg);
  scenario.antenna_mounts = o.antenna_mounts;
  scenario.speed_mps = o.speed_mps;
  TrackerParams params;
  params.use_negative_information = config.negative;
  if (o.estimate_mean) params.estimate_point = EstimatePoint::kMean;
  params.posterior.likelihood_weight = o.likelihood_weight;
  params.pre_detection_history_s = o.pre_detection_history_s;
  scenario.trajectory.leg_length_m = o.leg_length_m;
  std::vector<double> errors, areas;
  int covered = 0, detected = 0;
  for (int s = 0; s < o.seeds; ++s) {
    // The same seed gives the same tag (position, facing) for every configuration.
    const RfidRecording rec = simulatePass(scenario, truth, o.first_seed + s);
    const PassScore score = scorePass(rec, params, config.model);
    if (!score.detected) continue;
    ++detected;
    errors.push_back(score.error_m);
    areas.push_back(score.area_m2);
    covered += score.covered ? 1 : 0;
  }
  return Row{config,
             median(errors),
             quantile(errors, 0.9),
             quantile(errors, 1.0),
             median(areas),
             detected ? double(covered) / detected : 0.0,
             double(detected) / o.seeds};
}

/// One row per model, negative information off then on, and alpha, in that order.
std::vector<Row> run(const Options& o)
{
  const RfidTruthModel truth{o.truth_params};
  std::vector<Row> rows;
  for (const auto& [name, model] : o.models) {
    for (const bool negative : {false, true}) {
      for (const double alpha : o.alphas_deg)
        rows.push_back(scoreConfig(o, truth, Config{name, model, alpha, negative}));
    }
  }
  return rows;
}

/// Prints the table, the best configuration and, as the last line, the JSON object.
void report(const std::vector<Row>& rows, const Options& o)
{
  std::printf(
      "RFID tag localization, simulated corridor pass, %d seeds (truth model != filter model)\n",
      o.seeds);
  std::printf("%-11s %5s %9s %10s %10s %11s %11s %9s %8s\n", "model", "alpha", "negative",
              "median_m", "p90_m", "worst_m", "area90_m2", "coverage", "detected");
  for (const Row& r : rows) {
    std::printf("%-11s %5.0f %9s %10.3f %10.3f %11.3f %11.3f %9.2f %8.2f\n",
                r.config.model_name.c_str(), r.config.alpha_deg, r.config.negative ? "on" : "off",
                r.median_error_m, r.p90_error_m, r.worst_error_m, r.median_area_m2, r.coverage,
                r.detected);
  }
  // Best: smallest median error; ties broken by area.
  const Row* best = &rows.front();
  const Row* paper = nullptr;
  for (const Row& r : rows) {
    if (r.median_error_m < best->median_error_m ||
        (r.median_error_m == best->median_error_m && r.median_area_m2 < best->median_area_m2)) {
      best = &r;
    }
    if (r.config.model_name == "simplified" && r.config.alpha_deg == 30 && !r.config.negative) {
      paper = &r;
    }
  }
  std::printf("best: model %s, alpha %.0f deg, negative information %s\n",
              best->config.model_name.c_str(), best->config.alpha_deg,
              best->config.negative ? "on" : "off");
  std::printf(
      "{\"seeds\": %d, \"best_model\": \"%s\", \"best_alpha_deg\": %.0f, "
      "\"best_negative_information\": %s, \"median_error_m\": %.4f, \"p90_error_m\": %.4f, "
      "\"median_area90_m2\": %.4f, \"coverage90\": %.3f",
      o.seeds, best->config.model_name.c_str(), best->config.alpha_deg,
      best->config.negative ? "true" : "false", best->median_error_m, best->p90_error_m,
      best->median_area_m2, best->coverage);
  if (paper) {
    std::printf(", \"paper_config_median_error_m\": %.4f, \"paper_config_median_area90_m2\": %.4f",
                paper->median_error_m, paper->median_area_m2);
  }
  std::printf("}\n");
}

}  // namespace

int main(int argc, char** argv)
{
  const Options options = parseArgs(argc, argv);
  report(run(options), options);
  return 0;
}
