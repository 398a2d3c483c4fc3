// eval_navigation: the whole task in the simulated corridor (core/eval/navigation_trial.h),
// one closed-loop run per seed: route to the goal node, landmark localization, obstacle and
// people avoidance. Prints a line per seed and, as its last line, one JSON object of figures.
//
//   eval_navigation --root DIR [--seeds 20] [--first-seed 1] [--goal F] [--out-dir DIR]
//                   [--no-landmarks] [--no-near-field] [--planning-iterations 2000]
//                   [--blind-walkers] [--frame-latency-s S] [--command-latency-s S]
// The walkers give way to the robot as simulator.yaml's walkers say
// (core/sim/giving_way_walkers.h); --blind-walkers makes them walk their path whatever stands
// on it, into a robot that waits (the stress test).
// DIR is the package's source folder (maps/ and launch/config/ are read from it).
// --planning-iterations bounds each OMPL search by work rather than by navigator.yaml's
// wall-clock budget, so that a run repeats exactly on a busy machine; 0: the wall clock, as on
// the robot. The default is kEvaluationPlanningIterations (core/eval/navigation_trial.h, which
// says how it was chosen). --frame-latency-s and --command-latency-s delay what a camera frame
// yields and each command (NavigationTrialParams); the defaults are the shipped stack's
// (kStackFrameLatencyS, kStackCommandLatencyS). --out-dir (created if missing)
// writes per seed track_<seed>.csv (time, truth, estimate, odometry), fixes_<seed>.csv and
// plans_<seed>.csv (every local route planned) for scripts/lib/plot_navigation.py, and
// contacts_<seed>.csv (each collision or strike as it began, with what the robot believed) and
// decisions_<seed>.csv (every planning tick: the truth, the decision, the circles avoided).

#include "cli_number.h"
#include "rfid_stereo_nav/core/common/angles.h"
#include "rfid_stereo_nav/core/common/json.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/eval/navigation_trial.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

[[noreturn]] void usage(const std::string& why)
{
  std::cerr << "eval_navigation: " << why
            << "\nusage: eval_navigation --root DIR [--seeds N] [--first-seed S] [--goal NODE]"
               " [--out-dir DIR] [--no-landmarks] [--no-near-field] [--planning-iterations N]"
               " [--blind-walkers]\n";
  std::exit(2);
}

double median(std::vector<double> v)
{
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v)
{
  if (v.empty()) return NAN;
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double worst(const std::vector<double>& v)
{
  return v.empty() ? NAN : *std::max_element(v.begin(), v.end());
}

struct Errors
{
  std::vector<double> position_m, heading_deg;
  void add(const mrpt::math::TPose2D& estimate, const mrpt::math::TPose2D& truth)
  {
    position_m.push_back(std::hypot(estimate.x - truth.x, estimate.y - truth.y));
    heading_deg.push_back(std::abs(wrapAngle(estimate.phi - truth.phi)) * 180.0 / M_PI);
  }
};

// A file of --out-dir to write; a file that cannot be written ends the run (the records are
// what the evaluation is read from).
std::ofstream csvFile(const std::string& path)
{
  std::ofstream f(path);
  if (!f) {
    std::cerr << "eval_navigation: cannot write " << path << "\n";
    std::exit(1);
  }
  return f;
}

void writeCsv(const std::string& dir, std::uint64_t seed, const NavigationTrialResult& r)
{
  const std::string s = std::to_string(seed);
  std::ofstream track = csvFile(dir + "/track_" + s + ".csv");
  track << "time_s,truth_x,truth_y,truth_yaw,est_x,est_y,est_yaw,odom_x,odom_y,odom_yaw\n";
  for (const TrackSample& t : r.track) {
    track << t.time_s << ',' << t.truth.x << ',' << t.truth.y << ',' << t.truth.phi << ','
          << t.estimate.x << ',' << t.estimate.y << ',' << t.estimate.phi << ',' << t.odometry.x
          << ',' << t.odometry.y << ',' << t.odometry.phi << '\n';
  }
  std::ofstream fixes = csvFile(dir + "/fixes_" + s + ".csv");
  fixes << "time_s,markers,truth_x,truth_y,truth_yaw,ls_ok,ls_x,ls_y,ls_yaw,cf_ok,cf_x,cf_y,"
           "cf_yaw,accepted\n";
  for (const LocalizationFix& f : r.fixes) {
    fixes << f.time_s << ',' << f.markers << ',' << f.truth.x << ',' << f.truth.y << ','
          << f.truth.phi << ',' << f.least_squares_ok << ',' << f.least_squares.x << ','
          << f.least_squares.y << ',' << f.least_squares.phi << ',' << f.closed_form_ok << ','
          << f.closed_form.x << ',' << f.closed_form.y << ',' << f.closed_form.phi << ','
          << f.accepted << '\n';
  }
  std::ofstream contacts = csvFile(dir + "/contacts_" + s + ".csv");
  contacts << "time_s,thing,struck,robot_x,robot_y,robot_yaw,robot_mps,thing_x,thing_y,known,"
              "known_x,known_y,known_radius,known_vx,known_vy,decision\n";
  for (const ContactEvent& c : r.contacts) {
    contacts << c.time_s << ',' << c.thing_id << ',' << c.struck << ',' << c.robot.x << ','
             << c.robot.y << ',' << c.robot.phi << ',' << c.linear_mps << ',' << c.thing_x_m << ','
             << c.thing_y_m << ',' << c.known << ',' << c.known_x_m << ',' << c.known_y_m << ','
             << c.known_radius_m << ',' << c.known_vx_mps << ',' << c.known_vy_mps << ",\""
             << c.decision << "\"\n";
  }
  // One row per planning tick; people are "x y" and avoided circles "id x y vx vy R",
  // separated by ';'.
  std::ofstream decisions = csvFile(dir + "/decisions_" + s + ".csv");
  decisions << "time_s,robot_x,robot_y,robot_yaw,robot_mps,people,decision,avoided\n";
  for (const DecisionSample& d : r.decisions) {
    decisions << d.time_s << ',' << d.robot.x << ',' << d.robot.y << ',' << d.robot.phi << ','
              << d.linear_mps << ",\"";
    for (std::size_t i = 0; i < d.people.size(); ++i)
      decisions << (i ? ";" : "") << d.people[i].x_m << ' ' << d.people[i].y_m;
    decisions << "\",\"" << d.decision << "\",\"";
    for (std::size_t i = 0; i < d.avoided.size(); ++i) {
      const CircularObstacle& o = d.avoided[i];
      decisions << (i ? ";" : "") << o.id << ' ' << o.x_m << ' ' << o.y_m << ' ' << o.vx_mps << ' '
                << o.vy_mps << ' ' << o.avoidanceRadius();
    }
    decisions << "\"\n";
  }
  std::ofstream plans = csvFile(dir + "/plans_" + s + ".csv");
  plans << "plan,x,y\n";
  for (std::size_t i = 0; i < r.local_plans.size(); ++i) {
    for (const PathPoint& p : r.local_plans[i]) plans << i << ',' << p.x_m << ',' << p.y_m << '\n';
  }
}

struct Options
{
  std::string root;     ///< the package's source folder
  std::string out_dir;  ///< empty: no per-seed files
  int seeds = 20;
  std::uint64_t first_seed = 1;
  /// The trial's parameters; its configuration files are those under root.
  NavigationTrialParams params;
};

/// The options of the command line; a bad argument exits through usage().
Options parseArgs(int argc, char** argv)
{
  Options o;
  NavigationTrialParams& params = o.params;
  params.planning_iterations = kEvaluationPlanningIterations;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--root") {
      o.root = value();
    } else if (a == "--seeds") {
      o.seeds = std::atoi(value().c_str());
    } else if (a == "--first-seed") {
      o.first_seed = std::strtoull(value().c_str(), nullptr, 10);
    } else if (a == "--goal") {
      params.goal_node = value();
    } else if (a == "--out-dir") {
      o.out_dir = value();
    } else if (a == "--no-landmarks") {
      params.use_landmarks = false;
    } else if (a == "--no-near-field") {
      params.use_near_field = false;
    } else if (a == "--blind-walkers") {
      params.blind_walkers = true;
    } else if (a == "--frame-latency-s" || a == "--command-latency-s") {
      const double v = rfid_stereo_nav::tools::cliNumber(a, value(), usage);
      if (v < 0.0) usage(a + " must be >= 0");
      (a == "--frame-latency-s" ? params.frame_latency_s : params.command_latency_s) = v;
    } else if (a == "--planning-iterations") {
      const long n = std::atol(value().c_str());
      if (n < 0) usage("--planning-iterations must be >= 0");
      params.planning_iterations = static_cast<unsigned>(n);
    } else {
      usage("unknown argument " + a);
    }
  }
  if (o.root.empty()) usage("--root is required");
  if (o.seeds < 1) usage("--seeds must be >= 1");
  const std::string& root = o.root;
  params.world_file = root + "/maps/corridor.world.yaml";
  params.topo_file = root + "/maps/corridor.topo.yaml";
  params.simulator_config_file = root + "/launch/config/simulator.yaml";
  params.localizer_config_file = root + "/launch/config/tag_localizer.yaml";
  params.perception_config_file = root + "/launch/config/perception.yaml";
  params.navigator_config_file = root + "/launch/config/navigator.yaml";
  params.landmark_config_file = root + "/launch/config/landmark_localizer.yaml";
  params.near_field_config_file = root + "/launch/config/near_field.yaml";
  return o;
}

/// The figures of all seeds together.
struct Totals
{
  int successes = 0, collisions = 0, struck = 0, detours = 0, replans = 0, stops = 0, yields = 0;
  int tracks_dropped = 0, person_looks = 0, walker_stops = 0, walker_turnbacks = 0, back_offs = 0;
  bool walkers_gave_way = false;  ///< as the last seed's trial ran them
  double robot_radius_m = 0.0;    ///< as the last seed's trial had it
  double min_clearance_m = 1e9, min_wall_m = 1e9, near_field_stop_s = 0.0, guard_cut_s = 0.0;
  std::vector<double> times_s, clearances_m;
  Errors ls, cf, ekf;  ///< least-squares fixes, closed-form fixes, the tracked estimate
  int fixes = 0, cf_fixes = 0, cf_single_frame = 0, cf_attempts = 0, rejected = 0;
};

/// Adds trial @p r to @p t; returns the errors of its least-squares fixes alone.
Errors add(const NavigationTrialResult& r, Totals& t)
{
  t.successes += r.success;
  t.collisions += r.collisions;
  t.struck += r.struck_by_people;
  t.detours += r.detours;
  t.replans += r.replans;
  t.stops += r.stops;
  t.yields += r.yields;
  t.tracks_dropped += r.tracks_dropped_unseen;
  t.person_looks += r.person_looks;
  t.walkers_gave_way = r.walkers_gave_way;
  t.robot_radius_m = r.robot_radius_m;
  t.walker_stops += r.walker_stops;
  t.walker_turnbacks += r.walker_turnbacks;
  t.near_field_stop_s += r.near_field_stop_s;
  t.back_offs += r.near_field_back_offs;
  t.guard_cut_s += r.command_guard_cut_s;
  t.min_clearance_m = std::min(t.min_clearance_m, r.min_clearance_m);
  t.min_wall_m = std::min(t.min_wall_m, r.min_wall_clearance_m);
  t.clearances_m.push_back(r.min_clearance_m);
  t.times_s.push_back(r.time_s);
  Errors seed_ls;
  for (const LocalizationFix& f : r.fixes) {
    if (f.least_squares_ok) {
      t.ls.add(f.least_squares, f.truth);
      seed_ls.add(f.least_squares, f.truth);
      ++t.fixes;
      t.rejected += !f.accepted;
    }
    t.cf_attempts += !f.closed_form_status.empty();
    if (f.closed_form_ok) {
      t.cf.add(f.closed_form, f.truth);
      ++t.cf_fixes;
      t.cf_single_frame += f.closed_form_carried == 0;
    }
  }
  for (const TrackSample& s : r.track) t.ekf.add(s.estimate, s.truth);
  return seed_ls;
}

/// The line of one seed, printed (and flushed) as the seed ends.
void printSeed(std::uint64_t seed, const NavigationTrialResult& r, const Errors& seed_ls)
{
  std::printf(
      "seed %3llu: %-8s %5.1f s  collisions %d (struck %d)  clearance %.2f m (%s)  walls %.2f m  "
      "detours %d  replans %d  stops %d  yields %d  near-field stop %.1f s (%d back-offs)  "
      "guard cut %.1f s  fixes %zu  "
      "fix error %.3f m  goal error %.2f m%s%s\n",
      static_cast<unsigned long long>(seed), r.success ? "arrived" : "FAILED", r.time_s,
      r.collisions, r.struck_by_people, r.min_clearance_m, r.min_clearance_to.c_str(),
      r.min_wall_clearance_m, r.detours, r.replans, r.stops, r.yields, r.near_field_stop_s,
      r.near_field_back_offs, r.command_guard_cut_s, r.fixes.size(), mean(seed_ls.position_m),
      r.final_error_m, r.success ? "" : "  ", r.success ? "" : r.outcome.c_str());
  std::fflush(stdout);
}

/// Runs the trial of every seed, printing its line and writing its files to --out-dir as it
/// ends. Throws ConfigError for a bad configuration file; a folder or file of --out-dir that
/// cannot be written ends the process with status 1.
Totals run(const Options& o)
{
  if (!o.out_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(o.out_dir, error);
    if (error) {
      std::cerr << "eval_navigation: cannot create --out-dir " << o.out_dir << ": "
                << error.message() << "\n";
      std::exit(1);
    }
  }
  Totals t;
  for (int k = 0; k < o.seeds; ++k) {
    const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(k);
    const NavigationTrialResult r = runNavigationTrial(o.params, seed);
    printSeed(seed, r, add(r, t));
    if (!o.out_dir.empty()) writeCsv(o.out_dir, seed, r);
  }
  return t;
}

/// The last line: one JSON object of figures.
void report(const Totals& t, const Options& o)
{
  const int seeds = o.seeds;
  JsonObject j;
  j.add("seeds", seeds);
  j.add("walkers", std::string(t.walkers_gave_way ? "giving way" : "blind"));
  j.add("success_rate", static_cast<double>(t.successes) / seeds);
  j.add("collisions", t.collisions);
  j.add("struck_by_people", t.struck);
  j.add("min_clearance_m", t.min_clearance_m);
  j.add("median_min_clearance_m", median(t.clearances_m));
  j.add("min_wall_clearance_m", t.min_wall_m);
  // The same as the stack's figures (scripts/eval stack): the gap between the robot's disc and
  // a surface.
  std::vector<double> gaps_m;
  for (const double c : t.clearances_m) gaps_m.push_back(c - t.robot_radius_m);
  j.add("min_gap_m", t.min_clearance_m - t.robot_radius_m);
  j.add("median_min_gap_m", median(gaps_m));
  j.add("runs_below_0_05_m", static_cast<int>(std::count_if(gaps_m.begin(), gaps_m.end(),
                                                            [](double g) { return g < 0.05; })));
  j.add("frame_latency_s", o.params.frame_latency_s);
  j.add("command_latency_s", o.params.command_latency_s);
  j.add("loc_mean_error_m", mean(t.ls.position_m));
  j.add("loc_mean_heading_deg", mean(t.ls.heading_deg));
  j.add("loc_median_error_m", median(t.ls.position_m));
  j.add("loc_worst_error_m", worst(t.ls.position_m));
  j.add("loc_fixes", t.fixes);
  j.add("loc_fixes_rejected_by_gate", t.rejected);
  j.add("closed_form_mean_error_m", mean(t.cf.position_m));
  j.add("closed_form_mean_heading_deg", mean(t.cf.heading_deg));
  j.add("closed_form_median_error_m", median(t.cf.position_m));
  j.add("closed_form_fixes", t.cf_fixes);
  j.add("closed_form_single_frame_fixes", t.cf_single_frame);
  j.add("closed_form_attempts", t.cf_attempts);
  j.add("track_mean_error_m", mean(t.ekf.position_m));
  j.add("track_worst_error_m", worst(t.ekf.position_m));
  j.add("median_time_s", median(t.times_s));
  j.add("detours", t.detours);
  j.add("replans", t.replans);
  j.add("stops", t.stops);
  j.add("yields", t.yields);
  j.add("tracks_dropped_unseen", t.tracks_dropped);
  j.add("person_looks", t.person_looks);
  j.add("near_field_stop_s", t.near_field_stop_s);
  j.add("near_field_back_offs", t.back_offs);
  j.add("command_guard_cut_s", t.guard_cut_s);
  j.add("walker_stops", t.walker_stops);
  j.add("walker_turnbacks", t.walker_turnbacks);
  std::cout << j.str() << std::endl;
}

}  // namespace

int main(int argc, char** argv)
{
  const Options options = parseArgs(argc, argv);
  try {
    report(run(options), options);
  } catch (const ConfigError& e) {
    std::cerr << "eval_navigation: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
