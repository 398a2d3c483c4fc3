// The avoidance supervisor on the corridor's topological map: what it avoids (posteriors only
// once narrow, stereo over posteriors, walkers predicted on at their velocity with a growing
// error, then forgotten) and what it decides: keep the clear route, detour round a chair,
// make way for a walker the corridor cannot share and wait beside the route until they have
// passed, and stop (not yield) when a standing obstacle closes the corridor; the executor that
// carries the decisions out and gives up after max_blocked_s.
#include "rfid_stereo_nav/core/planning/avoidance_supervisor.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/planning/avoidance_executor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;

namespace
{

/// A stereo yaw so uncertain that it bounds no orientation: the footprint is its circle.
constexpr double kUnknownYawSigmaRad = M_PI;

const std::string kMap = std::string(RSN_SOURCE_DIR) + "/maps/corridor.topo.yaml";

NavigatorConfig testConfig()
{
  NavigatorConfig c;
  c.planner.robot_radius_m = 0.30;
  c.planner.clearance_margin_m = 0.10;
  // A generous wall-clock budget: the decisions must not depend on how busy the machine is.
  c.planner.planning_time_s = 0.3;
  return c;
}

const PersonTrackParams kTracks = testConfig().person_tracks;
const PersonLookParams kLooks = testConfig().person_looks;

PositionEstimate at(double x, double y, double sigma_m)
{
  return PositionEstimate{x, y, sigma_m * sigma_m, 0.0, sigma_m * sigma_m};
}

struct Fixture
{
  Fixture() : navigator(loadTopologicalMap(kMap), RouteNavigatorParams{})
  {
    supervisor = std::make_unique<AvoidanceSupervisor>(testConfig(), stripsOf(navigator.map()));
    std::string why;
    EXPECT_EQ(navigator.start("F", start, &why), RouteStatus::kOk) << why;
  }
  RouteNavigator navigator;
  std::unique_ptr<AvoidanceSupervisor> supervisor;
  TPose2D start{1.0, 0.0, 0.0};
};

}  // namespace

TEST(AvoidanceSupervisor, AvoidsNarrowPosteriorsStereoFirstAndWalkersWhereTheyWillBe)
{
  Fixture f;
  AvoidanceSupervisor& s = *f.supervisor;
  s.onPosterior("wide", at(3.0, 0.0, 1.0), 9.0, ObstacleSize{0.3},
                0.0);  // 90 % region 9 m^2: not yet
  // Long and thin, 0.43 m^2 but r_err 1.2 m along the corridor: not yet either.
  s.onPosterior("thin", PositionEstimate{4.0, 0.0, 0.36, 0.0, 0.0025}, 0.43, ObstacleSize{0.32},
                0.0);
  s.onPosterior("chair", at(5.0, 0.5, 0.1), 0.2, ObstacleSize{0.32}, 0.0);
  ASSERT_EQ(s.obstacles(0.0).size(), 1u);
  EXPECT_NEAR(s.obstacles(0.0)[0].position_error_m, 0.2, 1e-9);  // 2 sigma
  // Stereo refines it; a later posterior does not undo that.
  s.onObstacleSeen("chair", at(5.1, 0.45, 0.02), ObstacleSize{0.32}, 0.0, kUnknownYawSigmaRad, 1.0);
  s.onPosterior("chair", at(5.0, 0.5, 0.1), 0.2, ObstacleSize{0.32}, 2.0);
  EXPECT_NEAR(s.obstacles(2.0)[0].x_m, 5.1, 1e-9);
  // A walker seen twice 0.5 s apart: predicted on at 0.8 m/s, less certain with time.
  EXPECT_TRUE(s.onPersonSeen("walker", at(10.0, 0.0, 0.05), 0.25, 2.0));
  EXPECT_TRUE(s.onPersonSeen("walker", at(9.6, 0.0, 0.05), 0.25, 2.5));
  EXPECT_FALSE(s.onPersonSeen("walker", at(9.0, 1.5, 0.05), 0.25, 2.6)) << "inside the wall";
  const auto walkerAt = [&](double t) {
    for (const CircularObstacle& o : s.obstacles(t))
      if (o.id == "walker") return std::optional<CircularObstacle>(o);
    return std::optional<CircularObstacle>();
  };
  const auto w = walkerAt(4.5);
  ASSERT_TRUE(w);
  // The line through the two sightings: -0.8 m/s.
  EXPECT_NEAR(w->vx_mps, -0.8, 1e-9);
  EXPECT_NEAR(w->x_m, 9.6 - 0.8 * 2.0, 1e-9);
  const NavigatorConfig c = testConfig();
  EXPECT_NEAR(w->position_error_m, 0.1 + c.person_error_growth_mps * 2.0, 1e-9);
  EXPECT_FALSE(walkerAt(2.5 + c.person_timeout_s + 0.1)) << "forgotten";
}

TEST(AvoidanceSupervisor, AWalkerIsPredictedOnForALimitedTimeAndNeverIntoAWall)
{
  Fixture f;
  AvoidanceSupervisor& s = *f.supervisor;
  const NavigatorConfig c = testConfig();
  const auto walker = [&](const std::string& id, double t) {
    for (const CircularObstacle& o : s.obstacles(t))
      if (o.id == id) return std::optional<CircularObstacle>(o);
    return std::optional<CircularObstacle>();
  };
  // Towards the corridor's end wall (x 16) at 0.6 m/s, last seen at 13.0 m at t = 1.
  ASSERT_TRUE(s.onPersonSeen("ahead", at(12.4, 0.0, 0.05), 0.25, 0.0));
  ASSERT_TRUE(s.onPersonSeen("ahead", at(13.0, 0.0, 0.05), 0.25, 1.0));
  EXPECT_NEAR(walker("ahead", 2.0)->x_m, 13.6, 1e-9) << "moved on while recently seen";
  const double far = 1.0 + c.person_prediction_s;
  EXPECT_NEAR(walker("ahead", far + 2.0)->x_m, 13.0 + 0.6 * c.person_prediction_s, 1e-9)
      << "not moved on beyond person_prediction_s";
  EXPECT_NEAR(walker("ahead", far + 2.0)->position_error_m,
              0.1 + c.person_error_growth_mps * (far + 1.0), 1e-9)
      << "but less and less certain";
  // A clock that went back (a bag played again from its start) neither walks them backwards
  // nor makes them more certain than their last sighting.
  EXPECT_NEAR(walker("ahead", 0.5)->x_m, 13.0, 1e-9);
  EXPECT_NEAR(walker("ahead", 0.5)->position_error_m, 0.1, 1e-9);
  // Towards the right wall (y -1.165) at 0.5 m/s: held half a body's depth before it.
  ASSERT_TRUE(s.onPersonSeen("across", at(5.0, -0.2, 0.05), 0.25, 0.0));
  ASSERT_TRUE(s.onPersonSeen("across", at(5.0, -0.7, 0.05), 0.25, 1.0));
  const double y = walker("across", 1.0 + c.person_prediction_s)->y_m;
  EXPECT_GE(y, -1.165 + c.person_tracks.min_wall_clearance_m - 1e-9);
  EXPECT_LT(y, -1.165 + c.person_tracks.min_wall_clearance_m + 0.06);
  // A "person" with their centre against a wall is something on it: not taken for them.
  EXPECT_FALSE(s.onPersonSeen("ahead", at(13.5, 1.10, 0.05), 0.25, 1.2));
  EXPECT_NEAR(walker("ahead", 1.2)->y_m, 0.0, 1e-9) << "the track is kept";
}

// A walker last seen walking away who turned back while unseen: the camera looks where they
// are predicted, frame after frame, and does not find them there. The track goes after
// misses_to_drop such frames; one predicted outside the looked-at region, or seen in it, stays.
TEST(AvoidanceSupervisor, DropsAWalkersTrackWhereTheCameraLookedAndFoundNobody)
{
  Fixture f;
  AvoidanceSupervisor& s = *f.supervisor;
  const auto tracked = [&](const std::string& id, double t) {
    for (const CircularObstacle& o : s.obstacles(t))
      if (o.id == id) return true;
    return false;
  };
  // Walking away along the corridor (+x, 0.6 m/s), last seen at (8, 0) at t = 1.
  ASSERT_TRUE(s.onPersonSeen("gone", at(7.4, 0.0, 0.05), 0.25, 0.0));
  ASSERT_TRUE(s.onPersonSeen("gone", at(8.0, 0.0, 0.05), 0.25, 1.0));
  // Standing in the side branch, outside the region looked at.
  ASSERT_TRUE(s.onPersonSeen("aside", at(7.0, 3.0, 0.05), 0.25, 1.0));
  // The region the camera surely looked at: x 7-12 across the corridor.
  const std::vector<PathPoint> looked{{7.0, -0.8}, {12.0, -0.8}, {12.0, 0.8}, {7.0, 0.8}};
  for (int i = 1; i < kTracks.misses_to_drop; ++i) {
    EXPECT_EQ(s.onPeopleSearched(looked, 1.0 + 0.2 * i), 0);
    EXPECT_TRUE(tracked("gone", 1.0 + 0.2 * i)) << "kept after " << i << " misses";
  }
  EXPECT_EQ(s.onPeopleSearched(looked, 1.0 + 0.2 * kTracks.misses_to_drop), 1);
  EXPECT_FALSE(tracked("gone", 2.0));
  EXPECT_TRUE(tracked("aside", 2.0));
  EXPECT_EQ(s.tracksDroppedUnseen(), 1);

  // Seen in the frame that looked (onPersonSeen first, at the frame's time): never a miss.
  ASSERT_TRUE(s.onPersonSeen("here", at(9.0, 0.0, 0.05), 0.25, 3.0));
  for (int i = 0; i < 2 * kTracks.misses_to_drop; ++i) {
    const double t = 3.2 + 0.2 * i;
    ASSERT_TRUE(s.onPersonSeen("here", at(9.0, 0.0, 0.05), 0.25, t));
    EXPECT_EQ(s.onPeopleSearched(looked, t), 0);
  }
  // A miss, then a frame that did not look there: the count starts again.
  EXPECT_EQ(s.onPeopleSearched(looked, 4.6), 0);
  EXPECT_EQ(s.onPeopleSearched({{0.0, -0.8}, {2.0, -0.8}, {2.0, 0.8}, {0.0, 0.8}}, 4.8), 0);
  EXPECT_EQ(s.onPeopleSearched(looked, 5.0), 0);
  EXPECT_EQ(s.onPeopleSearched(looked, 5.2), 0);
  EXPECT_TRUE(tracked("here", 5.2));
  // Standing obstacles are not the camera's people search's to drop.
  s.onObstacleSeen("chair", at(10.0, 0.5, 0.05), ObstacleSize{0.4}, 0.0, kUnknownYawSigmaRad, 5.2);
  for (int i = 1; i <= kTracks.misses_to_drop; ++i) s.onPeopleSearched(looked, 5.2 + 0.2 * i);
  EXPECT_TRUE(tracked("chair", 5.8));
  EXPECT_FALSE(tracked("here", 5.8)) << "three misses in a row at last";
}

TEST(AvoidanceSupervisor, AWalkersVelocityComesFromTheirRecentTrackNotOneJitteryPair)
{
  Fixture f;
  AvoidanceSupervisor& s = *f.supervisor;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.08);  // stereo's error on a person [m]
  double worst_pair_mps = 0.0, previous_x = 0.0;
  for (int i = 0; i <= 10; ++i) {
    const double t = 0.2 * i;
    const double x = 12.0 - 0.6 * t + noise(rng), y = -0.4 + 0.09 * t + noise(rng);
    ASSERT_TRUE(s.onPersonSeen("walker", at(x, y, 0.05), 0.25, t));
    if (i > 0) worst_pair_mps = std::max(worst_pair_mps, std::abs((x - previous_x) / 0.2 + 0.6));
    previous_x = x;
  }
  const CircularObstacle w = s.obstacles(2.0).at(0);
  // Two sightings alone would be off by worst_pair_mps; the 1.5 s track is not.
  EXPECT_GT(worst_pair_mps, 0.3);
  EXPECT_NEAR(w.vx_mps, -0.6, 0.15);
  EXPECT_NEAR(w.vy_mps, 0.09, 0.15);
  EXPECT_NEAR(w.x_m, 12.0 - 0.6 * 2.0, 0.1);
  // A detection 3 m away 0.2 s later is not the same walker's step: someone else the search
  // held, avoided too, under their own track; the walker's track goes on.
  ASSERT_TRUE(s.onPersonSeen("walker", at(7.0, 0.0, 0.05), 0.25, 2.2));
  std::vector<CircularObstacle> o = s.obstacles(2.2);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].id, "walker");
  EXPECT_NEAR(o[0].vx_mps, -0.6, 0.15);
  EXPECT_EQ(o[1].id, std::string("walker") + AvoidanceSupervisor::kOtherPersonSuffix);
  EXPECT_NEAR(o[1].x_m, 7.0, 1e-9);
  EXPECT_DOUBLE_EQ(o[1].vx_mps, 0.0);
  // Each sighting continues the track that predicts it: the walker's step, the other's place.
  ASSERT_TRUE(s.onPersonSeen("walker", at(10.55, -0.2, 0.05), 0.25, 2.4));
  ASSERT_TRUE(s.onPersonSeen("walker", at(7.02, 0.01, 0.05), 0.25, 2.6));
  o = s.obstacles(2.6);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_NEAR(o[0].vx_mps, -0.6, 0.15) << "the walker's track, continued";
  EXPECT_NEAR(o[1].x_m, 7.0, 0.05) << "the other person's, standing";
  // Unseen for longer than the hold, the walker may be anywhere: a sighting neither track
  // reaches restarts the tag's track there.
  ASSERT_TRUE(s.onPersonSeen("walker", at(1.0, 0.5, 0.05), 0.25, 2.4 + 3.5));
  o = s.obstacles(5.9);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_NEAR(o[0].x_m, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(o[0].vx_mps, 0.0);
}

TEST(AvoidanceSupervisor, KeepsAClearRouteAndDetoursRoundAChair)
{
  Fixture f;
  EXPECT_STREQ(toString(AvoidanceDecision::kKeep), "keep");
  EXPECT_STREQ(toString(AvoidanceDecision::kDetour), "detour");
  EXPECT_STREQ(toString(AvoidanceDecision::kBackToRoute), "back to route");
  EXPECT_STREQ(toString(AvoidanceDecision::kStop), "stop");
  EXPECT_EQ(f.supervisor->decide(f.navigator, f.start, 0.0).action, AvoidanceDecision::kKeep);
  f.supervisor->onObstacleSeen("chair", at(3.0, 0.0, 0.02), ObstacleSize{0.32}, 0.0,
                               kUnknownYawSigmaRad, 0.0);
  const AvoidanceDecision d = f.supervisor->decide(f.navigator, f.start, 0.0);
  ASSERT_EQ(d.action, AvoidanceDecision::kDetour) << d.why;
  EXPECT_FALSE(d.yielding);
  // The detour passes the chair with R = r + r_err and the margins.
  for (const PathPoint& p : d.path)
    EXPECT_GE(std::hypot(p.x_m - 3.0, p.y_m) - 0.32 - 0.04, 0.40 - 0.02) << p.x_m;
}

TEST(AvoidanceSupervisor, MakesWayForAWalkerTheCorridorCannotShareAndWaitsUntilTheyPassed)
{
  Fixture f;
  AvoidanceSupervisor& s = *f.supervisor;
  // Two people side by side (0.45 m radius) walking at 0.6 m/s along the centre line: the
  // 2.33 m corridor leaves no way past them for a 0.3 m robot with 0.1 m margins.
  s.onPersonSeen("walker", at(5.0, 0.0, 0.02), 0.45, 0.0);
  s.onPersonSeen("walker", at(4.76, 0.0, 0.02), 0.45, 0.4);
  AvoidanceDecision d = s.decide(f.navigator, f.start, 0.4);
  ASSERT_EQ(d.action, AvoidanceDecision::kDetour) << d.why;
  EXPECT_TRUE(d.yielding) << d.why;
  EXPECT_NE(d.why.find("making way"), std::string::npos) << d.why;
  const PathPoint spot = d.path.back();
  EXPECT_GT(std::abs(spot.y_m), 0.5) << "beside the route, out of the walkers' way";
  f.navigator.followDetour(d.path);
  // At the spot it waits while they come by (predicted from the last sighting).
  const TPose2D there(spot.x_m, spot.y_m, 0.0);
  d = s.decide(f.navigator, there, 1.0);
  EXPECT_EQ(d.action, AvoidanceDecision::kStop) << d.why;
  EXPECT_TRUE(d.yielding);
  // Facing them meanwhile, where they are predicted to be by now (x 4.4 at 1.0 s).
  ASSERT_TRUE(d.face_yaw_rad.has_value());
  EXPECT_NEAR(*d.face_yaw_rad, std::atan2(-spot.y_m, 5.0 - 0.6 * 1.0 - spot.x_m), 0.1);
  // Seen again behind the robot, walking away: the route is free, the robot goes on.
  s.onPersonSeen("walker", at(-0.5, 0.0, 0.02), 0.45, 9.6);
  s.onPersonSeen("walker", at(-0.74, 0.0, 0.02), 0.45, 10.0);
  d = s.decide(f.navigator, there, 10.0);
  EXPECT_EQ(d.action, AvoidanceDecision::kBackToRoute) << d.why;
  EXPECT_FALSE(d.yielding);
}

TEST(AvoidanceSupervisor, MakesWayBesideAWidePosteriorRatherThanWaitInTheWalkersPath)
{
  // A chair known only by its first reads (R = 0.32 + 0.98 m, r_err within
  // max_obstacle_error_m) to the right ahead, its circle 0.25 m from the robot, a walker coming
  // down the robot's line. With the chair's whole circle every way to the right comes nearer
  // it, and the only spot left is to the left, half a metre from the walker's line; with less
  // of the chair's r_err there is room to the right.
  Fixture f;
  AvoidanceSupervisor& s = *f.supervisor;
  s.onPosterior("chair", at(9.0, -0.9, 0.49), 1.5, ObstacleSize{0.32}, 0.0);
  s.onPersonSeen("walker", at(12.25, 0.3, 0.02), 0.25, 0.0);
  s.onPersonSeen("walker", at(12.0, 0.3, 0.02), 0.25, 0.4);
  const TPose2D here(8.0, 0.3, 0.0);
  const AvoidanceDecision d = s.decide(f.navigator, here, 0.4);
  ASSERT_TRUE(d.yielding) << d.why;
  // Forwards or backing (a spot behind), but on the way.
  ASSERT_TRUE(d.action == AvoidanceDecision::kDetour || d.action == AvoidanceDecision::kReverse)
      << toString(d.action) << ": " << d.why;
  const PathPoint spot = d.path.back();
  // Well out of the walker's line, and clear of the chair itself (r alone).
  EXPECT_GT(std::abs(spot.y_m - 0.3), 0.8) << spot.x_m << " " << spot.y_m;
  EXPECT_GT(std::hypot(spot.x_m - 9.0, spot.y_m + 0.9), 0.32 + 0.4);
}

TEST(AvoidanceSupervisor, StopsWithoutYieldingWhenAStandingObstacleClosesTheCorridor)
{
  Fixture f;
  f.supervisor->onObstacleSeen("cupboard", at(3.0, 0.0, 0.02), ObstacleSize{1.0}, 0.0,
                               kUnknownYawSigmaRad, 0.0);
  const AvoidanceDecision d = f.supervisor->decide(f.navigator, f.start, 0.0);
  EXPECT_EQ(d.action, AvoidanceDecision::kStop);
  EXPECT_FALSE(d.yielding);
  EXPECT_FALSE(d.face_yaw_rad.has_value()) << "nobody to keep in view: no turning";
  EXPECT_NE(d.why.find("no_route"), std::string::npos) << d.why;
}

TEST(AvoidanceExecutor, StopsGivesUpAfterMaxBlockedAndFollowsDetoursAndTheRoute)
{
  Fixture f;
  AvoidanceExecutor x(30.0, 1.0, 0.2);
  AvoidanceDecision stop;
  stop.action = AvoidanceDecision::kStop;
  stop.why = "no_route: boxed in";
  AvoidanceStep s = x.apply(stop, f.navigator, f.start, 100.0);
  EXPECT_TRUE(s.blocked && s.block_began && !s.gave_up);
  EXPECT_EQ(x.state(f.navigator), "stopped: no safe route (no_route: boxed in)");
  EXPECT_EQ(x.baseCommand(f.start).angular_radps, 0.0);
  s = x.apply(stop, f.navigator, f.start, 129.0);
  EXPECT_TRUE(s.blocked && !s.block_began && !s.gave_up);
  s = x.apply(stop, f.navigator, f.start, 130.5);
  EXPECT_TRUE(s.gave_up);
  EXPECT_EQ(x.abortReason(), "no safe route for 30 s: no_route: boxed in");
  // A clear path again: not blocked, and the next halt is a new one.
  s = x.apply(AvoidanceDecision{}, f.navigator, f.start, 131.0);
  EXPECT_FALSE(s.blocked || s.new_path);
  EXPECT_FALSE(x.blocked());
  EXPECT_EQ(x.state(f.navigator), "following route");
  EXPECT_TRUE(x.apply(stop, f.navigator, f.start, 132.0).block_began);
  x.reset();
  EXPECT_FALSE(x.blocked());
  // Detours: the navigator follows them; a second one replaces the first.
  AvoidanceDecision detour;
  detour.action = AvoidanceDecision::kDetour;
  detour.path = {{1.0, 0.0}, {2.0, 0.6}, {3.0, 0.6}, {4.0, 0.0}};
  s = x.apply(detour, f.navigator, f.start, 140.0);
  EXPECT_TRUE(s.new_path && !s.replanned);
  EXPECT_TRUE(f.navigator.onDetour());
  EXPECT_EQ(x.state(f.navigator), "avoiding");
  EXPECT_TRUE(x.apply(detour, f.navigator, f.start, 140.2).replanned);
  AvoidanceDecision back;
  back.action = AvoidanceDecision::kBackToRoute;
  EXPECT_TRUE(x.apply(back, f.navigator, f.start, 141.0).new_path);
  EXPECT_FALSE(f.navigator.onDetour());
  // Making way, then waiting beside the route.
  AvoidanceDecision yield = detour;
  yield.yielding = true;
  yield.why = "making way for a walker (no_route)";
  x.apply(yield, f.navigator, f.start, 142.0);
  EXPECT_EQ(x.state(f.navigator), "making way for a walker (no_route)");
  EXPECT_EQ(x.baseCommand(f.start).angular_radps, 0.0) << "not blocked: the navigator drives";
  yield.action = AvoidanceDecision::kStop;
  // Waiting, it turns on the spot towards the walker: left, and no faster than allowed.
  yield.face_yaw_rad = 2.0;
  x.apply(yield, f.navigator, f.start, 143.0);
  EXPECT_EQ(x.state(f.navigator), "waiting: making way for a walker (no_route)");
  const TPose2D facing_away(f.start.x, f.start.y, -3.0);  // 2.0 is 1.28 rad to its right
  EXPECT_DOUBLE_EQ(x.baseCommand(f.start).angular_radps, 1.0);
  EXPECT_EQ(x.baseCommand(f.start).linear_mps, 0.0);
  EXPECT_NEAR(x.baseCommand(facing_away).angular_radps, -1.0, 1e-9);
  EXPECT_NEAR(x.baseCommand(TPose2D(0.0, 0.0, 1.9)).angular_radps, 0.15, 1e-9);
  EXPECT_EQ(x.baseCommand(TPose2D(0.0, 0.0, 1.97)).angular_radps, 0.0) << "facing them";
  // Backing to a spot behind: the back turned to it, then straight back at the reverse speed
  // while the way to the spot is kept; a decision of anything else ends it.
  AvoidanceDecision reverse = yield;
  reverse.action = AvoidanceDecision::kReverse;
  reverse.face_yaw_rad.reset();
  reverse.path = {{0.0, 0.0}, {-0.6, 0.0}};
  EXPECT_FALSE(x.apply(reverse, f.navigator, f.start, 144.0).blocked);
  EXPECT_TRUE(x.backing() && x.commandsBase());
  const TPose2D facing_spot(0.0, 0.0, M_PI);
  EXPECT_DOUBLE_EQ(x.baseCommand(TPose2D(0.0, 0.0, 0.0)).linear_mps, -0.2);
  EXPECT_EQ(x.baseCommand(facing_spot).linear_mps, 0.0) << "turns its back to it first";
  EXPECT_NE(x.baseCommand(facing_spot).angular_radps, 0.0);
  EXPECT_NEAR(x.baseCommand(TPose2D(-0.5, 0.0, 0.0)).linear_mps, -0.1, 1e-9) << "slowing";
  EXPECT_EQ(x.baseCommand(TPose2D(-0.58, 0.0, 0.0)).linear_mps, 0.0) << "there";
  AvoidanceDecision on_the_way = yield;
  on_the_way.action = AvoidanceDecision::kKeep;
  x.apply(on_the_way, f.navigator, f.start, 144.2);
  EXPECT_TRUE(x.backing());
  EXPECT_NE(x.state(f.navigator).find("backing"), std::string::npos) << x.state(f.navigator);
  x.apply(AvoidanceDecision{}, f.navigator, f.start, 144.4);
  EXPECT_FALSE(x.backing() || x.commandsBase()) << "a clear route: the navigator drives";
  EXPECT_THROW(AvoidanceExecutor(0.0, 1.0, 0.2), ConfigError);
  EXPECT_THROW(AvoidanceExecutor(30.0, 0.0, 0.2), ConfigError);
  EXPECT_THROW(AvoidanceExecutor(30.0, 1.0, -0.1), ConfigError);
}

TEST(AvoidanceSupervisor, TurnsOnTheSpotWhenNoForwardCurvePassesFromItsHeading)
{
  // Standing before the table, facing it: the planner's curves go forward only, no tighter
  // than 0.3 m, and none passes from this heading.
  Fixture f;
  f.supervisor->onObstacleSeen("table", at(2.5, -0.75, 0.1), ObstacleSize{0.67}, 0.0,
                               kUnknownYawSigmaRad, 0.0);
  const TPose2D here(1.53, 0.12, -0.6);
  const AvoidanceDecision d = f.supervisor->decide(f.navigator, here, 0.0);
  ASSERT_EQ(d.action, AvoidanceDecision::kStop) << "a route from its own heading: " << d.why;
  ASSERT_TRUE(d.face_yaw_rad.has_value()) << d.why;
  EXPECT_NE(d.why.find("turning on the spot"), std::string::npos) << d.why;
  // Turned so, it passes.
  const TPose2D turned(here.x, here.y, *d.face_yaw_rad);
  const AvoidanceDecision then = f.supervisor->decide(f.navigator, turned, 0.2);
  EXPECT_EQ(then.action, AvoidanceDecision::kDetour) << then.why;
}

TEST(AvoidanceSupervisor, LooksAtAnObstacleTheReadsAlonePlaceBeforeTryingOtherHeadings)
{
  // Blocked before a table the reads alone place (r_err 0.45 m): turned to where a route
  // passes with r alone, the robot would face the wall, and the camera would never measure
  // the table. Here even r alone closes the corridor.
  Fixture f;
  f.supervisor->onPosterior("table", at(3.0, 0.0, 0.225), 0.8, ObstacleSize{0.67}, 0.0);
  const AvoidanceDecision d = f.supervisor->decide(f.navigator, TPose2D(1.0, 0.0, 1.2), 0.0);
  ASSERT_EQ(d.action, AvoidanceDecision::kStop) << d.why;
  ASSERT_TRUE(d.face_yaw_rad.has_value()) << d.why;
  EXPECT_NEAR(*d.face_yaw_rad, 0.0, 1e-9) << "towards the table";
  EXPECT_NE(d.why.find("looking at 'table'"), std::string::npos) << d.why;
  // In view, it is looked at for dwell_s (five camera frames), then no longer.
  const TPose2D facing(1.0, 0.0, 0.0);
  EXPECT_NE(f.supervisor->decide(f.navigator, facing, 0.2).why.find("looking"), std::string::npos);
  const double done = 0.2 + testConfig().obstacle_looks.dwell_s;
  const AvoidanceDecision then = f.supervisor->decide(f.navigator, facing, done);
  EXPECT_EQ(then.action, AvoidanceDecision::kStop);
  EXPECT_EQ(then.why.find("looking"), std::string::npos) << then.why;
  // Each halt looks anew: once a route passed, a new block looks again.
  f.supervisor->onObstacleSeen("table", at(3.0, -0.9, 0.02), ObstacleSize{0.3}, 0.0,
                               kUnknownYawSigmaRad, done + 0.2);
  EXPECT_NE(f.supervisor->decide(f.navigator, facing, done + 0.4).action, AvoidanceDecision::kStop);
  f.supervisor->onObstacleSeen("table", at(3.0, 0.0, 0.225), ObstacleSize{0.67}, 0.0,
                               kUnknownYawSigmaRad, done + 0.6);
  EXPECT_NE(f.supervisor->decide(f.navigator, facing, done + 0.8).why.find("looking"),
            std::string::npos);
}

TEST(AvoidanceSupervisor, FacingABranchsWallItTurnsOnTheSpotToLeave)
{
  // On a yield spot in the branch towards E, facing its right wall (x 8) 0.4 m off: too near
  // for any forward curve.
  Fixture f;
  const TPose2D in_branch{7.6, 2.09, 0.526};  // 0.4 m from the wall: just the margin
  const AvoidanceDecision d = f.supervisor->decide(f.navigator, in_branch, 0.0);
  ASSERT_EQ(d.action, AvoidanceDecision::kStop) << d.why;
  ASSERT_TRUE(d.face_yaw_rad) << d.why;
  const TPose2D turned{in_branch.x, in_branch.y, *d.face_yaw_rad};
  const AvoidanceDecision then = f.supervisor->decide(f.navigator, turned, 0.5);
  EXPECT_NE(then.action, AvoidanceDecision::kStop)
      << "turned to " << *d.face_yaw_rad << " rad: " << then.why;
}

TEST(AvoidanceSupervisor, LooksToTheSideWhoseAntennaReadsAPersonItLostThenGoesOn)
{
  // A visitor who turned back while unseen stands for the robot 49 deg to its right, where
  // the right antenna reads their tag and the camera does not look: driving on, the robot
  // would drive into them.
  Fixture f;
  AvoidanceSupervisor& s = *f.supervisor;
  const auto lookingFor = [](const AvoidanceDecision& d, const std::string& tag) {
    return d.why.find("looking for the person of tag '" + tag + "'") != std::string::npos;
  };
  EXPECT_TRUE(s.onPersonSeen("visitor", at(6.0, -0.85, 0.05), 0.25, 0.0));
  // Someone never seen: their tag may be read through a wall; and the visitor was just seen.
  s.onPersonTagRead("stranger", M_PI / 4, 0.5);
  s.onPersonTagRead("visitor", -M_PI / 4, 0.5);
  const AvoidanceDecision fresh = s.decide(f.navigator, f.start, 0.5);
  EXPECT_FALSE(lookingFor(fresh, "stranger")) << fresh.why;
  EXPECT_FALSE(lookingFor(fresh, "visitor")) << fresh.why;
  // Unseen for more than seen_fresh_s, read on the right: stop and look there.
  const double lost = kLooks.seen_fresh_s + 0.5;
  s.onPersonTagRead("visitor", -M_PI / 4, lost);
  const AvoidanceDecision d = s.decide(f.navigator, f.start, lost);
  ASSERT_EQ(d.action, AvoidanceDecision::kStop) << d.why;
  ASSERT_TRUE(d.face_yaw_rad);
  EXPECT_NEAR(*d.face_yaw_rad, -M_PI / 4, 1e-9) << "the right antenna's side";
  EXPECT_TRUE(lookingFor(d, "visitor")) << d.why;
  EXPECT_NE(d.why.find("right"), std::string::npos) << d.why;
  EXPECT_EQ(s.personLooks(), 1);
  // Turning does not turn the look with it: the side is the one the read came from.
  const TPose2D turning{1.0, 0.0, -0.5};
  s.onPersonTagRead("visitor", -M_PI / 4, lost + 0.5);
  const AvoidanceDecision on = s.decide(f.navigator, turning, lost + 0.5);
  EXPECT_TRUE(lookingFor(on, "visitor")) << on.why;
  ASSERT_TRUE(on.face_yaw_rad);
  EXPECT_NEAR(*on.face_yaw_rad, -M_PI / 4, 1e-9);
  // Seen: the look ends.
  EXPECT_TRUE(s.onPersonSeen("visitor", at(2.2, -0.8, 0.05), 0.25, lost + 0.7));
  s.onPersonTagRead("visitor", -M_PI / 4, lost + 0.9);
  EXPECT_FALSE(lookingFor(s.decide(f.navigator, turning, lost + 0.9), "visitor"));
  // Lost again within look_s + cooldown_s of the look's start: on.
  const double again = lost + kLooks.look_s + kLooks.cooldown_s;
  EXPECT_TRUE(s.onPersonSeen("visitor", at(2.2, -0.8, 0.05), 0.25, again - 2.0));
  s.onPersonTagRead("visitor", -M_PI / 4, again - 0.5);
  EXPECT_FALSE(lookingFor(s.decide(f.navigator, f.start, again - 0.5), "visitor"));
  EXPECT_EQ(s.personLooks(), 1);
  // After it, a read by both antennas in one cycle: looked for ahead.
  s.onPersonTagRead("visitor", M_PI / 4, again + 0.5);
  s.onPersonTagRead("visitor", -M_PI / 4, again + 0.5);
  const AvoidanceDecision ahead = s.decide(f.navigator, f.start, again + 0.5);
  EXPECT_TRUE(lookingFor(ahead, "visitor")) << ahead.why;
  ASSERT_TRUE(ahead.face_yaw_rad);
  EXPECT_NEAR(*ahead.face_yaw_rad, 0.0, 1e-9);
  EXPECT_EQ(s.personLooks(), 2);
  // A read older than read_fresh_s says nothing of where they are now.
  const double stale = again + 0.5 + kLooks.read_fresh_s + 0.1;
  EXPECT_FALSE(lookingFor(s.decide(f.navigator, f.start, stale), "visitor"));
  // Once the cooldown is over, someone last seen longer than memory_s ago is not
  // looked for either.
  const double forgotten = again + 0.5 + kLooks.look_s + kLooks.cooldown_s;
  ASSERT_GT(forgotten - (again - 2.0), kLooks.memory_s);
  s.onPersonTagRead("visitor", -M_PI / 4, forgotten + 0.1);
  EXPECT_FALSE(lookingFor(s.decide(f.navigator, f.start, forgotten + 0.1), "visitor"));
  EXPECT_EQ(s.personLooks(), 2);
}

TEST(AvoidanceSupervisor, APosteriorsMeanBeyondAWallIsMovedOntoItItsErrorKept)
{
  // Reads that put a chair at y -1.82, 0.75 m beyond the corridor's wall (y -1.165): a
  // detour round a circle there leads into the chair, which stands inside the corridor.
  Fixture f;
  AvoidanceSupervisor& s = *f.supervisor;
  s.onPosterior("beyond", at(5.0, -1.82, 0.2), 0.5, ObstacleSize{0.32}, 0.0);
  s.onPosterior("inside", at(9.0, -0.5, 0.2), 0.5, ObstacleSize{0.32}, 0.0);
  // A table (1.2 x 0.6 m) placed 0.1 m from the wall: passing that circle, the robot would
  // pass within centimetres of the table's edge. Its centre stands at least half its 0.6 m
  // width from the wall, also when the reads put it beyond one.
  s.onPosterior("table", at(2.6, -1.06, 0.3), 0.9, ObstacleSize{0.67, 2.0 * 0.3, 0.3}, 0.0);
  s.onPosterior("table beyond", at(12.0, -1.5, 0.3), 0.9, ObstacleSize{0.67, 2.0 * 0.3, 0.3}, 0.0);
  s.onPosterior("table clear", at(14.0, 0.8, 0.3), 0.9, ObstacleSize{0.67, 2.0 * 0.3, 0.3}, 0.0);
  std::map<std::string, CircularObstacle> by_id;
  for (const CircularObstacle& o : s.obstacles(0.0)) by_id[o.id] = o;
  ASSERT_EQ(by_id.count("beyond"), 1u);
  EXPECT_NEAR(by_id["beyond"].x_m, 5.0, 1e-9);
  EXPECT_NEAR(by_id["beyond"].y_m, -1.165, 1e-9) << "onto the wall";
  EXPECT_NEAR(by_id["beyond"].position_error_m, 0.4, 1e-9) << "r_err kept";
  ASSERT_EQ(by_id.count("inside"), 1u);
  EXPECT_NEAR(by_id["inside"].y_m, -0.5, 1e-9) << "where the reads put it";
  for (const char* id : {"table", "table beyond"}) {
    ASSERT_EQ(by_id.count(id), 1u) << id;
    EXPECT_NEAR(by_id[id].y_m, -1.165 + 0.3, 1e-9) << id;
    EXPECT_NEAR(by_id[id].position_error_m, 0.6, 1e-9) << id;
  }
  EXPECT_NEAR(by_id["table"].x_m, 2.6, 1e-9);
  EXPECT_NEAR(by_id["table clear"].y_m, 0.8, 1e-9) << "0.365 m from the wall: where it was";
}

TEST(AvoidanceSupervisor, AfterALookItTurnsBackToItsHeadingBeforeItDrivesOn)
{
  // Looked to its left beside a chair, a robot that drove on from that heading would arc
  // back to the route (pure pursuit) through the chair.
  Fixture f;
  AvoidanceSupervisor& s = *f.supervisor;
  EXPECT_TRUE(s.onPersonSeen("visitor", at(6.0, -0.85, 0.05), 0.25, 0.0));
  const double began = kLooks.seen_fresh_s + 0.5;
  s.onPersonTagRead("visitor", M_PI / 4, began);
  const AvoidanceDecision look = s.decide(f.navigator, f.start, began);
  ASSERT_TRUE(look.looking) << look.why;
  AvoidanceExecutor executor(30.0, 1.0, 0.2);
  executor.apply(look, f.navigator, f.start, began);
  EXPECT_EQ(executor.state(f.navigator).find("no safe route"), std::string::npos)
      << executor.state(f.navigator);
  // The look is over; facing where it looked, it turns back before it drives on.
  const double over = began + kLooks.look_s + 0.1;
  s.onPersonTagRead("visitor", M_PI / 4, over);
  const TPose2D looked{1.0, 0.0, M_PI / 4};
  const AvoidanceDecision back = s.decide(f.navigator, looked, over);
  EXPECT_EQ(back.action, AvoidanceDecision::kStop) << back.why;
  EXPECT_TRUE(back.looking);
  ASSERT_TRUE(back.face_yaw_rad);
  EXPECT_NEAR(*back.face_yaw_rad, f.start.phi, 1e-9);
  EXPECT_NE(back.why.find("turning back"), std::string::npos) << back.why;
  // Back within resume_tolerance_rad: on its way.
  const TPose2D resumed{1.0, 0.0, 0.5 * kLooks.resume_tolerance_rad};
  const AvoidanceDecision on = s.decide(f.navigator, resumed, over + 0.2);
  EXPECT_FALSE(on.looking) << on.why;
  EXPECT_NE(on.action, AvoidanceDecision::kStop) << on.why;
}

TEST(AvoidanceSupervisor, ALookASightingEndedIsNotTurnedBackFromOneThatWentOnIs)
{
  // A visitor seen during a look ends it, and the robot drives on: 2 s after the look began
  // it must not stop to turn to the heading it had where it looked. A look that ran its
  // course is turned back from.
  const double began = kLooks.seen_fresh_s + 0.5;
  const double over = began + kLooks.look_s + 0.1;
  const TPose2D elsewhere{1.0, 0.0, M_PI / 4};
  for (const bool lost_again : {false, true}) {
    Fixture f;
    AvoidanceSupervisor& s = *f.supervisor;
    EXPECT_TRUE(s.onPersonSeen("visitor", at(6.0, -0.85, 0.05), 0.25, 0.0));
    s.onPersonTagRead("visitor", M_PI / 4, began);
    ASSERT_TRUE(s.decide(f.navigator, f.start, began).looking);
    // Seen early in the look: it ends, and the robot drives on.
    const double found = began + 0.2;
    EXPECT_TRUE(s.onPersonSeen("visitor", at(6.0, -0.85, 0.05), 0.25, found));
    s.onPersonTagRead("visitor", M_PI / 4, found);
    EXPECT_FALSE(s.decide(f.navigator, f.start, found).looking);
    if (lost_again) {
      // Unseen again for seen_fresh_s while read, within the look's time: it looks on,
      // and this look ran its course.
      const double again = found + kLooks.seen_fresh_s + 0.1;
      ASSERT_LT(again, began + kLooks.look_s);
      s.onPersonTagRead("visitor", M_PI / 4, again);
      EXPECT_TRUE(s.decide(f.navigator, f.start, again).looking);
    }
    s.onPersonTagRead("visitor", M_PI / 4, over);
    const AvoidanceDecision later = s.decide(f.navigator, elsewhere, over);
    EXPECT_EQ(later.looking, lost_again) << later.why;
    EXPECT_EQ(later.why.find("turning back") != std::string::npos, lost_again) << later.why;
  }
}
