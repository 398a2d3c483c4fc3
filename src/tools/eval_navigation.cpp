// eval_navigation: the whole task in the simulated corridor (core/eval/navigation_trial.h),
// one closed-loop run per seed: route to the goal node, landmark localization, obstacle and
// people avoidance. Prints a line per seed and, as its last line, one JSON object of figures.
//
//   eval_navigation --root DIR [--seeds 20] [--first-seed 1] [--goal F] [--out-dir DIR]
//                   [--no-landmarks] [--no-near-field] [--planning-iterations 2000]
//                   [--blind-walkers]
// The walkers give way to the robot as simulator.yaml's walkers say
// (core/sim/giving_way_walkers.h); --blind-walkers makes them walk their path whatever stands
// on it, into a robot that waits (the stress test).
// DIR is the package's source folder (maps/ and launch/config/ are read from it).
// --planning-iterations bounds each OMPL search by work rather than by navigator.yaml's
// wall-clock budget, so that a run repeats exactly on a busy machine; 0: the wall clock, as on
// the robot. The default is kEvaluationPlanningIterations (core/eval/navigation_trial.h, which
// says how it was chosen). --out-dir (created if missing)
// writes per seed track_<seed>.csv (time, truth, estimate, odometry), fixes_<seed>.csv and
// plans_<seed>.csv (every local route planned) for scripts/lib/plot_navigation.py, and
// contacts_<seed>.csv (each collision or strike as it began, with what the robot believed) and
// decisions_<seed>.csv (every planning tick: the truth, the decision, the circles avoided).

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

}  // namespace

int main(int argc, char** argv)
{
  std::string root, out_dir;
  int seeds = 20;
  std::uint64_t first_seed = 1;
  NavigationTrialParams params;
  params.planning_iterations = kEvaluationPlanningIterations;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage(a + " needs a value");
      return argv[++i];
    };
    if (a == "--root") {
      root = value();
    } else if (a == "--seeds") {
      seeds = std::atoi(value().c_str());
    } else if (a == "--first-seed") {
      first_seed = std::strtoull(value().c_str(), nullptr, 10);
    } else if (a == "--goal") {
      params.goal_node = value();
    } else if (a == "--out-dir") {
      out_dir = value();
    } else if (a == "--no-landmarks") {
      params.use_landmarks = false;
    } else if (a == "--no-near-field") {
      params.use_near_field = false;
    } else if (a == "--blind-walkers") {
      params.blind_walkers = true;
    } else if (a == "--planning-iterations") {
      const long n = std::atol(value().c_str());
      if (n < 0) usage("--planning-iterations must be >= 0");
      params.planning_iterations = static_cast<unsigned>(n);
    } else {
      usage("unknown argument " + a);
    }
  }
  if (root.empty()) usage("--root is required");
  if (seeds < 1) usage("--seeds must be >= 1");
  if (!out_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(out_dir, error);
    if (error) {
      std::cerr << "eval_navigation: cannot create --out-dir " << out_dir << ": " << error.message()
                << "\n";
      return 1;
    }
  }
  params.world_file = root + "/maps/corridor.world.yaml";
  params.topo_file = root + "/maps/corridor.topo.yaml";
  params.simulator_config_file = root + "/launch/config/simulator.yaml";
  params.localizer_config_file = root + "/launch/config/tag_localizer.yaml";
  params.perception_config_file = root + "/launch/config/perception.yaml";
  params.navigator_config_file = root + "/launch/config/navigator.yaml";
  params.landmark_config_file = root + "/launch/config/landmark_localizer.yaml";
  params.near_field_config_file = root + "/launch/config/near_field.yaml";

  int successes = 0, collisions = 0, struck = 0, detours = 0, replans = 0, stops = 0, yields = 0;
  int tracks_dropped = 0, person_looks = 0, walker_stops = 0, walker_turnbacks = 0, back_offs = 0;
  bool walkers_gave_way = false;
  double min_clearance = 1e9, min_wall = 1e9, near_field_stop_s = 0.0, guard_cut_s = 0.0;
  std::vector<double> times, clearances;
  Errors ls, cf, ekf;
  int fixes = 0, cf_fixes = 0, cf_single_frame = 0, cf_attempts = 0, rejected = 0;
  for (int k = 0; k < seeds; ++k) {
    const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(k);
    NavigationTrialResult r;
    try {
      r = runNavigationTrial(params, seed);
    } catch (const ConfigError& e) {
      std::cerr << "eval_navigation: " << e.what() << "\n";
      return 1;
    }
    successes += r.success;
    collisions += r.collisions;
    struck += r.struck_by_people;
    detours += r.detours;
    replans += r.replans;
    stops += r.stops;
    yields += r.yields;
    tracks_dropped += r.tracks_dropped_unseen;
    person_looks += r.person_looks;
    walkers_gave_way = r.walkers_gave_way;
    walker_stops += r.walker_stops;
    walker_turnbacks += r.walker_turnbacks;
    near_field_stop_s += r.near_field_stop_s;
    back_offs += r.near_field_back_offs;
    guard_cut_s += r.command_guard_cut_s;
    min_clearance = std::min(min_clearance, r.min_clearance_m);
    min_wall = std::min(min_wall, r.min_wall_clearance_m);
    clearances.push_back(r.min_clearance_m);
    times.push_back(r.time_s);
    Errors seed_ls;
    for (const LocalizationFix& f : r.fixes) {
      if (f.least_squares_ok) {
        ls.add(f.least_squares, f.truth);
        seed_ls.add(f.least_squares, f.truth);
        ++fixes;
        rejected += !f.accepted;
      }
      cf_attempts += !f.closed_form_status.empty();
      if (f.closed_form_ok) {
        cf.add(f.closed_form, f.truth);
        ++cf_fixes;
        cf_single_frame += f.closed_form_carried == 0;
      }
    }
    for (const TrackSample& t : r.track) ekf.add(t.estimate, t.truth);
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
    if (!out_dir.empty()) writeCsv(out_dir, seed, r);
  }
  JsonObject j;
  j.add("seeds", seeds);
  j.add("walkers", std::string(walkers_gave_way ? "giving way" : "blind"));
  j.add("success_rate", static_cast<double>(successes) / seeds);
  j.add("collisions", collisions);
  j.add("struck_by_people", struck);
  j.add("min_clearance_m", min_clearance);
  j.add("median_min_clearance_m", median(clearances));
  j.add("min_wall_clearance_m", min_wall);
  j.add("loc_mean_error_m", mean(ls.position_m));
  j.add("loc_mean_heading_deg", mean(ls.heading_deg));
  j.add("loc_median_error_m", median(ls.position_m));
  j.add("loc_worst_error_m", worst(ls.position_m));
  j.add("loc_fixes", fixes);
  j.add("loc_fixes_rejected_by_gate", rejected);
  j.add("closed_form_mean_error_m", mean(cf.position_m));
  j.add("closed_form_mean_heading_deg", mean(cf.heading_deg));
  j.add("closed_form_median_error_m", median(cf.position_m));
  j.add("closed_form_fixes", cf_fixes);
  j.add("closed_form_single_frame_fixes", cf_single_frame);
  j.add("closed_form_attempts", cf_attempts);
  j.add("track_mean_error_m", mean(ekf.position_m));
  j.add("track_worst_error_m", worst(ekf.position_m));
  j.add("median_time_s", median(times));
  j.add("detours", detours);
  j.add("replans", replans);
  j.add("stops", stops);
  j.add("yields", yields);
  j.add("tracks_dropped_unseen", tracks_dropped);
  j.add("person_looks", person_looks);
  j.add("near_field_stop_s", near_field_stop_s);
  j.add("near_field_back_offs", back_offs);
  j.add("command_guard_cut_s", guard_cut_s);
  j.add("walker_stops", walker_stops);
  j.add("walker_turnbacks", walker_turnbacks);
  std::cout << j.str() << std::endl;
  return 0;
}
