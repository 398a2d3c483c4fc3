// Closed-loop trials of the whole method in the simulated corridor, A to B past the table
// (shorter than the evaluation's A to F): the robot arrives, goes round the table without
// touching it and keeps its clearance, on three seeds. The figures over 20 seeds of the whole
// corridor are scripts/eval navigation's.
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/eval/navigation_trial.h"
#include "rfid_stereo_nav/core/planning/navigator_config.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

NavigationTrialParams corridorTrial(const std::string& goal)
{
  const std::string root = RSN_SOURCE_DIR;
  NavigationTrialParams p;
  p.world_file = root + "/maps/corridor.world.yaml";
  p.topo_file = root + "/maps/corridor.topo.yaml";
  p.simulator_config_file = root + "/launch/config/simulator.yaml";
  p.localizer_config_file = root + "/launch/config/tag_localizer.yaml";
  p.perception_config_file = root + "/launch/config/perception.yaml";
  p.navigator_config_file = root + "/launch/config/navigator.yaml";
  p.landmark_config_file = root + "/launch/config/landmark_localizer.yaml";
  p.near_field_config_file = root + "/launch/config/near_field.yaml";
  p.goal_node = goal;
  // A work budget, not the robot's 50 ms: a busy machine must not change the result.
  p.planning_iterations = kEvaluationPlanningIterations;
  return p;
}

}  // namespace

TEST(NavigationTrial, DrivesToBAroundTheTable)
{
  int detours = 0;
  for (const std::uint64_t seed : {1, 2, 3}) {
    const NavigationTrialResult r = runNavigationTrial(corridorTrial("B"), seed);
    detours += r.detours;
    EXPECT_TRUE(r.success) << seed << ": " << r.outcome;
    EXPECT_EQ(r.collisions + r.struck_by_people, 0) << seed;
    // The table's footprint, not its circumscribed circle: the robot's disc plus 5 cm.
    EXPECT_GE(r.min_clearance_m, 0.30 + 0.05) << seed << ": " << r.min_clearance_to;
    EXPECT_GE(r.min_wall_clearance_m, 0.30 + 0.05) << seed;
    // Three or more markers fix the pose within centimetres; two (bearing and a stereo range
    // 4 m away, where a pixel of disparity is 0.16 m) within decimetres.
    for (const LocalizationFix& f : r.fixes) {
      if (f.least_squares_ok && f.accepted) {
        const double error =
            std::hypot(f.least_squares.x - f.truth.x, f.least_squares.y - f.truth.y);
        EXPECT_LT(error, f.markers >= 3 ? 0.05 : 0.25) << f.markers << " markers";
      }
    }
    // The decision record: one sample per planning tick, each with both people's truth.
    const double rate_hz =
        loadNavigatorConfig(corridorTrial("B").navigator_config_file).planning_rate_hz;
    EXPECT_NEAR(static_cast<double>(r.decisions.size()), r.time_s * rate_hz, 2.0) << seed;
    int detour_ticks = 0;
    for (const DecisionSample& d : r.decisions) {
      EXPECT_EQ(d.people.size(), 2u);
      detour_ticks += d.decision.rfind("detour", 0) == 0;
    }
    EXPECT_EQ(detour_ticks, r.detours) << seed;
    std::printf("seed %d: %s in %.1f s, %d detours, clearance %.2f m (%s), %zu fixes\n",
                static_cast<int>(seed), r.outcome.c_str(), r.time_s, r.detours, r.min_clearance_m,
                r.min_clearance_to.c_str(), r.fixes.size());
  }
  // The table's circle crosses the corridor's centre line: the route bends round it once its
  // posterior is narrow (r_err at most max_obstacle_error_m). The reads may leave it long
  // until the robot is nearly beside it, the camera seeing it only before they narrow it;
  // then the robot passes it without a detour, still clear of the footprint (checked above).
  EXPECT_GE(detours, 2);
}

TEST(NavigationTrial, AnUnknownGoalFailsWithTheReason)
{
  const NavigationTrialResult r = runNavigationTrial(corridorTrial("Z"), 1);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.outcome.find("'Z'"), std::string::npos) << r.outcome;
}

TEST(NavigationTrial, NegativeLatenciesAreRefused)
{
  NavigationTrialParams p = corridorTrial("B");
  p.frame_latency_s = -0.01;
  EXPECT_THROW(runNavigationTrial(p, 1), ConfigError);
  p.frame_latency_s = kStackFrameLatencyS;
  p.command_latency_s = -0.01;
  EXPECT_THROW(runNavigationTrial(p, 1), ConfigError);
}
