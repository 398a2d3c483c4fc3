// The evaluator's metrics: clearance geometry, collision episodes, fix and drift errors against
// an interpolated truth, tag errors against moving people, stage timing, and the JSON document
// (parsed back with yaml-cpp: JSON is YAML). Expected values are worked out by hand in the
// comments.
#include "rfid_stereo_nav/core/eval/run_metrics.h"
#include "rfid_stereo_nav/core/eval/contact.h"
#include "rfid_stereo_nav/core/sim/clearance.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace rfid_stereo_nav::core;

namespace
{

constexpr double kDeg = 180.0 / M_PI;

YAML::Node parse(const RunMetrics& metrics)
{
  return YAML::Load(metrics.toJson("test"));
}

World emptyWorld()
{
  World w;
  w.name = "test";
  return w;
}

WorldObstacle obstacle(const std::string& id, double x_m, double y_m, double yaw_rad,
                       double radius_m, double length_m = 0.0, double width_m = 0.0)
{
  WorldObstacle o;
  o.id = id;
  o.tag_id = id + "_tag";
  o.x_m = x_m;
  o.y_m = y_m;
  o.yaw_rad = yaw_rad;
  o.description.kind = TagKind::kObstacle;
  o.description.object_class = ObjectClass::kChair;
  o.description.radius_m = radius_m;
  o.description.footprint_length_m = length_m;
  o.description.footprint_width_m = width_m;
  return o;
}

TruthObject object(const std::string& id, const std::string& tag_id, TagKind kind, double x_m,
                   double y_m)
{
  TruthObject o;
  o.id = id;
  o.tag_id = tag_id;
  o.kind = kind;
  o.object_class = kind == TagKind::kPerson ? ObjectClass::kPerson : ObjectClass::kWallLandmark;
  o.x_m = x_m;
  o.y_m = y_m;
  return o;
}

TagEstimateSample estimate(const std::string& tag_id, double stamp_s, double x_m, double y_m,
                           double area90_m2)
{
  TagEstimateSample e;
  e.tag_id = tag_id;
  e.stamp_s = stamp_s;
  e.x_m = x_m;
  e.y_m = y_m;
  e.area90_m2 = area90_m2;
  e.state = TagState::kConverged;
  return e;
}

}  // namespace

TEST(Clearance, PointToSegment)
{
  // Perpendicular foot inside the segment, then beyond each end (distance to the end point).
  EXPECT_NEAR(pointSegmentDistance({2, 1}, {0, 0}, {4, 0}), 1.0, 1e-12);
  EXPECT_NEAR(pointSegmentDistance({7, 4}, {0, 0}, {4, 0}), 5.0, 1e-12);  // 3-4-5 from (4, 0)
  EXPECT_NEAR(pointSegmentDistance({-1, -1}, {0, 0}, {4, 0}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(pointSegmentDistance({3, 4}, {0, 0}, {0, 0}), 5.0, 1e-12);
}

TEST(Clearance, RotatedRectangleIsSigned)
{
  // 1.0 x 0.4 turned by 90 deg: it spans x in [-0.2, 0.2], y in [-0.5, 0.5].
  const double yaw = M_PI / 2;
  EXPECT_NEAR(pointRectangleDistance({0.5, 0.0}, {0, 0}, yaw, 1.0, 0.4), 0.3, 1e-12);
  EXPECT_NEAR(pointRectangleDistance({0.5, 0.8}, {0, 0}, yaw, 1.0, 0.4), std::hypot(0.3, 0.3),
              1e-12);
  EXPECT_NEAR(pointRectangleDistance({0.1, 0.0}, {0, 0}, yaw, 1.0, 0.4), -0.1, 1e-12);
  EXPECT_NEAR(pointCircleDistance({3, 4}, {0, 0}, 1.0), 4.0, 1e-12);
  // An obstacle without footprint sides is its circle.
  EXPECT_NEAR(obstacleDistance({1, 0}, obstacle("c", 0, 0, 0, 0.3)), 0.7, 1e-12);
  EXPECT_NEAR(obstacleDistance({1, 0}, obstacle("r", 0, 0, yaw, 0.6, 1.0, 0.4)), 0.8, 1e-12);
}

TEST(RunMetrics, RobotOneMetreFromAWallHasClearanceOfSevenTenths)
{
  World w = emptyWorld();
  w.walls.push_back({{-5, 5}, {5, 5}});  // far: 5 m
  w.walls.push_back({{-5, 1}, {5, 1}});  // 1 m from the robot
  RunMetricsParams p;
  p.robot_radius_m = 0.3;
  RunMetrics m(w, p);
  m.addTruthPose(0.0, 0.0, {0, 0, 0});
  m.addTruthPose(1.0, 1.0, {0, 0, 0});
  const YAML::Node c = parse(m)["clearance"];
  EXPECT_NEAR(c["min_clearance_m"].as<double>(), 0.7, 1e-4);
  EXPECT_EQ(c["min_against"]["type"].as<std::string>(), "wall");
  EXPECT_EQ(c["min_against"]["id"].as<std::string>(), "walls[1]");
  EXPECT_EQ(c["collisions"].as<int>(), 0);
  EXPECT_EQ(c["samples"].as<int>(), 2);
}

TEST(RunMetrics, APathThroughAnObstacleIsOneCollisionEpisode)
{
  World w = emptyWorld();
  w.obstacles.push_back(obstacle("stool", 5.0, 0.0, 0.0, 0.2));
  RunMetrics m(w, RunMetricsParams{});
  // Along y = 0 at 1 m/s: clearance = |x - 5| - 0.2 - 0.3 < 0 for x in (4.5, 5.5).
  for (int i = 0; i <= 100; ++i) m.addTruthPose(0.1 * i, 0.1 * i, {0.1 * i, 0.0, 0.0});
  const YAML::Node c = parse(m)["clearance"];
  EXPECT_EQ(c["collisions"].as<int>(), 1);
  EXPECT_NEAR(c["min_clearance_m"].as<double>(), -0.5, 1e-4);  // centre on the stool's
  EXPECT_NEAR(c["min_t_s"].as<double>(), 5.0, 1e-3);
  EXPECT_EQ(c["min_against"]["type"].as<std::string>(), "obstacle");
  EXPECT_EQ(c["min_against"]["id"].as<std::string>(), "stool");
  // In collision from x = 4.6 until released at 5.6 (clearance 0.1 >= 0.01): about 1 s.
  EXPECT_NEAR(c["collision_time_s"].as<double>(), 1.0, 0.11);
}

TEST(RunMetrics, CrossingTwiceIsTwoEpisodesAndGrazingIsOne)
{
  World w = emptyWorld();
  w.walls.push_back({{-10, 1}, {10, 1}});
  RunMetrics m(w, RunMetricsParams{});
  double t = 0.0;
  // Clearance = 1 - y - 0.3. Grazing: 0.701 / 0.695 alternate (clearance -0.001 / 0.005,
  // never back to the 0.01 release), then away, then into the wall again.
  for (const double y : {0.0, 0.701, 0.695, 0.701, 0.695, 0.701, 0.0, 0.8, 0.0}) {
    m.addTruthPose(t, t, {0.0, y, 0.0});
    t += 1.0;
  }
  EXPECT_EQ(parse(m)["clearance"]["collisions"].as<int>(), 2);
}

TEST(RunMetrics, PeopleAreTakenWhereTheyWereAtThePosesTime)
{
  RunMetrics m(emptyWorld(), RunMetricsParams{});
  m.addObjects(0.0, {object("visitor", "p1", TagKind::kPerson, 3.0, 0.0)});
  m.addTruthPose(0.5, 0.0, {0, 0, 0});
  // Only the person's position at t = 0 is known yet: 3 - 0.25 - 0.3.
  EXPECT_NEAR(parse(m)["clearance"]["min_clearance_m"].as<double>(), 2.45, 1e-4);
  // At t = 1 the person is at x = 1: at t = 0.5 they were at x = 2, so 2 - 0.25 - 0.3.
  m.addObjects(1.0, {object("visitor", "p1", TagKind::kPerson, 1.0, 0.0)});
  const YAML::Node c = parse(m)["clearance"];
  EXPECT_NEAR(c["min_clearance_m"].as<double>(), 1.45, 1e-4);
  EXPECT_EQ(c["min_against"]["type"].as<std::string>(), "person");
  EXPECT_EQ(c["min_against"]["id"].as<std::string>(), "visitor");
}

TEST(Contact, TheRobotDroveIntoAPersonOnlyWhenItApproachedThem)
{
  const Point2 robot{0.0, 0.0}, ahead{1.0, 0.0}, aside{0.0, 1.0};
  // Heading along x at 0.5 m/s: towards the person ahead at 0.5, the one aside at 0.
  EXPECT_NEAR(approachSpeedMps(robot, 0.0, 0.5, ahead), 0.5, 1e-12);
  EXPECT_NEAR(approachSpeedMps(robot, 0.0, 0.5, aside), 0.0, 1e-12);
  EXPECT_TRUE(robotDroveIntoPerson(robot, 0.0, 0.5, ahead));
  EXPECT_FALSE(robotDroveIntoPerson(robot, 0.0, 0.5, aside)) << "passing them, not into them";
  EXPECT_FALSE(robotDroveIntoPerson(robot, 0.0, -0.2, ahead)) << "backing away";
  EXPECT_FALSE(robotDroveIntoPerson(robot, 0.0, 0.0, ahead)) << "standing";
  // 45 deg off at 0.1 m/s: 0.0707 m/s towards, above the 0.05 m/s of a near stop.
  EXPECT_TRUE(robotDroveIntoPerson(robot, M_PI / 4, 0.1, ahead));
  EXPECT_FALSE(robotDroveIntoPerson(robot, M_PI / 4, 0.06, ahead));
}

TEST(RunMetrics, APersonWalkingIntoAStandingRobotIsAStrikeNotACollision)
{
  RunMetrics m(emptyWorld(), RunMetricsParams{});
  // The robot stands at the origin; a walker comes at it along x from x = 2 at 0.5 m/s and
  // touches it when 0.55 m away (0.3 + 0.25): at t = 2.9.
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.1 * i;
    if (i == 25) {
      m.addNavigatorState(t, "waiting: making way for visitor");
      m.addNavigatorObstacles(t, {KnownObstacle{0.9, 0.0, 0.4, -0.5, 0.0}});
    }
    m.addObjects(t, {object("visitor", "p1", TagKind::kPerson, 2.0 - 0.5 * t, 0.0)});
    m.addTruthPose(t, t, {0, 0, 0}, 0.0);
  }
  const YAML::Node c = parse(m)["clearance"];
  EXPECT_EQ(c["collisions"].as<int>(), 0);
  EXPECT_EQ(c["struck_by_people"].as<int>(), 1);
  ASSERT_EQ(c["contacts"].size(), 1u);
  const YAML::Node k = c["contacts"][0];
  EXPECT_TRUE(k["struck"].as<bool>());
  EXPECT_EQ(k["type"].as<std::string>(), "person");
  EXPECT_EQ(k["id"].as<std::string>(), "visitor");
  EXPECT_NEAR(k["t_s"].as<double>(), 2.9, 0.051);
  EXPECT_NEAR(k["thing_vx_mps"].as<double>(), -0.5, 1e-3);
  EXPECT_NEAR(k["thing_vy_mps"].as<double>(), 0.0, 1e-3);
  EXPECT_EQ(k["navigator_state"].as<std::string>(), "waiting: making way for visitor");
  // The circle known at 2.5, moved on to the contact's 2.9 with its velocity: x = 0.9 - 0.2.
  EXPECT_TRUE(k["known"].as<bool>());
  EXPECT_NEAR(k["known_x_m"].as<double>(), 0.7, 0.03);
  EXPECT_NEAR(k["known_radius_m"].as<double>(), 0.4, 1e-4);
}

TEST(RunMetrics, DrivingIntoAStandingPersonIsACollisionWithWhatTheNavigatorKnew)
{
  RunMetrics m(emptyWorld(), RunMetricsParams{});
  // The robot drives along x at 0.4 m/s at a person standing at x = 3 (contact at x = 2.45),
  // whom the navigator never had among its circles (its only circle is a chair 2 m away).
  m.addNavigatorObstacles(0.0, {KnownObstacle{3.0, 2.0, 0.5, 0.0, 0.0}});
  for (int i = 0; i <= 80; ++i) {
    const double t = 0.1 * i;
    m.addObjects(t, {object("visitor", "p1", TagKind::kPerson, 3.0, 0.0)});
    m.addTruthPose(t, t, {0.4 * t, 0, 0}, 0.4);
  }
  const YAML::Node c = parse(m)["clearance"];
  EXPECT_EQ(c["collisions"].as<int>(), 1);
  EXPECT_EQ(c["struck_by_people"].as<int>(), 0);
  ASSERT_EQ(c["contacts"].size(), 1u);
  const YAML::Node k = c["contacts"][0];
  EXPECT_FALSE(k["struck"].as<bool>());
  EXPECT_NEAR(k["approach_mps"].as<double>(), 0.4, 1e-3);
  EXPECT_NEAR(k["robot_linear_mps"].as<double>(), 0.4, 1e-3);
  EXPECT_FALSE(k["known"].as<bool>()) << "the chair is 2 m from the person";
  EXPECT_TRUE(k["known_x_m"].IsNull());
  EXPECT_EQ(k["navigator_state"].as<std::string>(), "");
}

TEST(RunMetrics, ContactsWithFurnitureAreTheRobotsEvenWhenItStands)
{
  World w = emptyWorld();
  w.obstacles.push_back(obstacle("stool", 1.0, 0.0, 0.0, 0.2));
  RunMetrics m(w, RunMetricsParams{});
  // Standing inside the stool's reach from the first pose: a collision, never a strike.
  m.addTruthPose(0.0, 0.0, {0.6, 0, 0}, 0.0);
  m.addTruthPose(1.0, 1.0, {0.6, 0, 0}, 0.0);
  const YAML::Node c = parse(m)["clearance"];
  EXPECT_EQ(c["collisions"].as<int>(), 1);
  EXPECT_EQ(c["struck_by_people"].as<int>(), 0);
  EXPECT_NEAR(c["contacts"][0]["thing_x_m"].as<double>(), 1.0, 1e-4);
}

TEST(RunMetrics, FixErrorsAreAgainstTheInterpolatedTrack)
{
  RunMetrics m(emptyWorld(), RunMetricsParams{});
  m.addTruthPose(10.0, 0.0, {0.0, 0.0, 0.0});
  m.addTruthPose(11.0, 0.1, {1.0, 0.0, 0.2});
  m.addTruthPose(12.0, 0.2, {2.0, 0.0, 3.1});
  m.addTruthPose(13.0, 0.3, {3.0, 0.0, -3.1});
  // t = 10.25: truth (0.25, 0), yaw 0.05; the fix is 0.3 m to the side and 0.1 rad left of it.
  m.addLocalizationFix(10.25, {0.25, 0.3, 0.15});
  // t = 12.5: the truth's yaw turns through +pi (3.1 -> -3.1 the short way): yaw pi there.
  m.addLocalizationFix(12.5, {2.5, -0.4, -M_PI + 0.05});
  // Long before the track: not compared.
  m.addLocalizationFix(5.0, {0, 0, 0});
  const YAML::Node l = parse(m)["localization"];
  ASSERT_EQ(l["fixes"].size(), 3u);
  EXPECT_NEAR(l["fixes"][0]["error_m"].as<double>(), 0.3, 1e-4);
  EXPECT_NEAR(l["fixes"][0]["heading_error_deg"].as<double>(), 0.1 * kDeg, 1e-3);
  EXPECT_NEAR(l["fixes"][0]["t_s"].as<double>(), 0.25, 1e-3);
  EXPECT_NEAR(l["fixes"][1]["error_m"].as<double>(), 0.4, 1e-4);
  EXPECT_NEAR(l["fixes"][1]["heading_error_deg"].as<double>(), 0.05 * kDeg, 1e-3);
  EXPECT_TRUE(l["fixes"][2]["error_m"].IsNull());
  EXPECT_EQ(l["summary"]["fixes"].as<int>(), 3);
  EXPECT_EQ(l["summary"]["fixes_compared"].as<int>(), 2);
  EXPECT_NEAR(l["summary"]["mean_error_m"].as<double>(), 0.35, 1e-4);
  EXPECT_NEAR(l["summary"]["median_error_m"].as<double>(), 0.35, 1e-4);
  EXPECT_NEAR(l["summary"]["max_error_m"].as<double>(), 0.4, 1e-4);
  EXPECT_NEAR(l["summary"]["max_abs_heading_error_deg"].as<double>(), 0.1 * kDeg, 1e-3);
}

TEST(RunMetrics, DriftMapsOdometryThroughTheStartPose)
{
  World w = emptyWorld();
  w.start_x_m = 2.0;
  w.start_y_m = 1.0;
  w.start_yaw_rad = M_PI / 2;
  RunMetrics m(w, RunMetricsParams{});
  // odom (0.5, 0) is map (2, 1.5); odom (1, 0) is map (2, 2), yaw pi/2 (odom x is map y).
  m.addTruthPose(0.0, 0.0, {2.0, 1.0, M_PI / 2});
  m.addOdometry(1.0, {0.5, 0.0, 0.0});
  m.addTruthPose(1.0, 1.0, {2.8, 1.5, M_PI / 2});  // 0.8 m off
  m.addOdometry(2.0, {1.0, 0.0, 0.0});             // after the last truth: waits
  m.addTruthPose(2.0, 2.0, {2.0, 2.5, M_PI / 2 + 0.1});
  const YAML::Node o = parse(m)["odometry"];
  EXPECT_EQ(o["samples_compared"].as<int>(), 2);
  EXPECT_NEAR(o["final_drift_m"].as<double>(), 0.5, 1e-4);
  EXPECT_NEAR(o["max_drift_m"].as<double>(), 0.8, 1e-4);
  EXPECT_NEAR(o["final_heading_drift_deg"].as<double>(), -0.1 * kDeg, 1e-3);
  // Truth path (2, 1) -> (2.8, 1.5) -> (2, 2.5).
  EXPECT_NEAR(o["distance_travelled_m"].as<double>(), std::hypot(0.8, 0.5) + std::hypot(0.8, 1.0),
              1e-4);
}

TEST(RunMetrics, TagErrorsUseTheTruthAtTheEstimatesStamp)
{
  RunMetrics m(emptyWorld(), RunMetricsParams{});
  m.addTruthPose(100.0, 0.0, {0, 0, 0});
  // A person walking along x at 1 m/s from t = 100; two landmarks; one unknown tag.
  m.addObjects(100.0, {object("walker", "p", TagKind::kPerson, 0.0, 0.0),
                       object("A1", "l1", TagKind::kLandmark, 1.0, 1.0),
                       object("A2", "l2", TagKind::kLandmark, 2.0, 1.0)});
  m.addObjects(110.0, {object("walker", "p", TagKind::kPerson, 10.0, 0.0),
                       object("A1", "l1", TagKind::kLandmark, 1.0, 1.0),
                       object("A2", "l2", TagKind::kLandmark, 2.0, 1.0)});
  m.addTagEstimate(estimate("p", 102.0, 9.0, 9.0, 1.0));
  m.addTagEstimate(estimate("p", 103.0, 3.0, 0.0, 0.9));
  // The person is at x = 4 at t = 104 (not where they end, x = 10): error 0.3.
  m.addTagEstimate(estimate("p", 104.0, 4.0, 0.3, 0.8));
  m.addTagEstimate(estimate("l1", 105.0, 1.1, 1.0, 0.2));
  m.addTagEstimate(estimate("l2", 105.0, 2.0, 1.3, 0.4));
  m.addTagEstimate(estimate("ghost", 105.0, 0.0, 0.0, 0.5));
  const YAML::Node t = parse(m)["tags"];
  ASSERT_EQ(t["per_tag"].size(), 4u);
  // Sorted by tag id: ghost, l1, l2, p.
  const YAML::Node ghost = t["per_tag"][0], l1 = t["per_tag"][1], p = t["per_tag"][3];
  EXPECT_EQ(ghost["tag_id"].as<std::string>(), "ghost");
  EXPECT_TRUE(ghost["final_error_m"].IsNull());
  EXPECT_TRUE(ghost["object_id"].IsNull());
  EXPECT_EQ(ghost["kind"].as<std::string>(), "unknown");
  EXPECT_NEAR(l1["final_error_m"].as<double>(), 0.1, 1e-4);
  EXPECT_EQ(l1["kind"].as<std::string>(), "landmark");
  EXPECT_EQ(p["object_id"].as<std::string>(), "walker");
  EXPECT_EQ(p["kind"].as<std::string>(), "person");
  EXPECT_EQ(p["state"].as<std::string>(), "converged");
  EXPECT_NEAR(p["final_error_m"].as<double>(), 0.3, 1e-4);
  EXPECT_NEAR(p["final_area90_m2"].as<double>(), 0.8, 1e-4);
  EXPECT_EQ(p["estimates"].as<int>(), 3);
  EXPECT_NEAR(p["first_estimate_t_s"].as<double>(), 2.0, 1e-3);
  EXPECT_NEAR(p["final_estimate_t_s"].as<double>(), 4.0, 1e-3);
  // Landmarks: errors 0.1, 0.3 -> median 0.2, p90 0.1 + 0.9 * 0.2; areas 0.2, 0.4 -> 0.3.
  const YAML::Node s = t["summary"];
  EXPECT_EQ(s["landmark"]["tags"].as<int>(), 2);
  EXPECT_NEAR(s["landmark"]["median_error_m"].as<double>(), 0.2, 1e-4);
  EXPECT_NEAR(s["landmark"]["p90_error_m"].as<double>(), 0.28, 1e-4);
  EXPECT_NEAR(s["landmark"]["median_area90_m2"].as<double>(), 0.3, 1e-4);
  EXPECT_EQ(s["person"]["tags"].as<int>(), 1);
  EXPECT_NEAR(s["person"]["median_error_m"].as<double>(), 0.3, 1e-4);
  EXPECT_EQ(s["obstacle"]["tags"].as<int>(), 0);
  EXPECT_TRUE(s["obstacle"]["median_error_m"].IsNull());
  // All: four tags, three with truth (errors 0.1, 0.3, 0.3: median 0.3).
  EXPECT_EQ(s["all"]["tags"].as<int>(), 4);
  EXPECT_EQ(s["all"]["tags_with_truth"].as<int>(), 3);
  EXPECT_NEAR(s["all"]["median_error_m"].as<double>(), 0.3, 1e-4);
}

TEST(RunMetrics, RealTimeFactorIsSimOverWallSeconds)
{
  RunMetrics m(emptyWorld(), RunMetricsParams{});
  // 10 simulated seconds in 5 wall seconds.
  for (int i = 0; i <= 10; ++i) m.addTruthPose(10.0 + i, 100.0 + 0.5 * i, {0, 0, 0});
  EXPECT_NEAR(m.simDurationS(), 10.0, 1e-9);
  const YAML::Node r = parse(m)["run"];
  EXPECT_NEAR(r["sim_duration_s"].as<double>(), 10.0, 1e-3);
  EXPECT_NEAR(r["wall_duration_s"].as<double>(), 5.0, 1e-3);
  EXPECT_NEAR(r["real_time_factor"].as<double>(), 2.0, 1e-4);
  EXPECT_NEAR(r["start_stamp_s"].as<double>(), 10.0, 1e-3);
  EXPECT_EQ(r["ground_truth_poses"].as<int>(), 11);
}

TEST(RunMetrics, StagesRateAndLatency)
{
  RunMetrics m(emptyWorld(), RunMetricsParams{});
  m.declareStage("stereo_left", "stereo/left/image_raw");
  m.declareStage("odom", "odom");
  // 20 messages over 1.9 s (10 Hz), latencies 1, 2, ..., 20 ms: mean 10.5; p95 at rank
  // 0.95 * 19 = 18.05 between 19 and 20 ms: 19.05.
  for (int i = 0; i < 20; ++i) m.addStageMessage("odom", 0.1 * i, 0.1 * i - 0.001 * (i + 1));
  const YAML::Node s = parse(m)["stages"];
  EXPECT_EQ(s["stereo_left"]["count"].as<int>(), 0);
  EXPECT_EQ(s["stereo_left"]["topic"].as<std::string>(), "stereo/left/image_raw");
  EXPECT_TRUE(s["stereo_left"]["rate_hz"].IsNull());
  EXPECT_EQ(s["odom"]["count"].as<int>(), 20);
  EXPECT_NEAR(s["odom"]["rate_hz"].as<double>(), 10.0, 1e-3);
  EXPECT_NEAR(s["odom"]["latency_mean_ms"].as<double>(), 10.5, 1e-3);
  EXPECT_NEAR(s["odom"]["latency_p95_ms"].as<double>(), 19.05, 1e-3);
}

TEST(RunMetrics, GoalReachedAtAnyTimeAndFinalDistance)
{
  RunMetricsParams p;
  p.goal = Point2{5.0, 0.0};
  p.goal_tolerance_m = 0.5;
  RunMetrics m(emptyWorld(), p);
  m.addTruthPose(0.0, 0.0, {0, 0, 0});
  m.addTruthPose(1.0, 0.0, {4.6, 0, 0});  // 0.4 m from the goal
  m.addTruthPose(2.0, 0.0, {0, 3, 0});    // then away: 5 - 0 and 3 -> sqrt(34)
  const YAML::Node g = parse(m)["goal"];
  EXPECT_TRUE(g["set"].as<bool>());
  EXPECT_TRUE(g["reached"].as<bool>());
  EXPECT_NEAR(g["reached_t_s"].as<double>(), 1.0, 1e-3);
  EXPECT_NEAR(g["final_distance_m"].as<double>(), std::sqrt(34.0), 1e-4);
  EXPECT_NEAR(g["min_distance_m"].as<double>(), 0.4, 1e-4);

  const YAML::Node unset = parse(RunMetrics(emptyWorld(), RunMetricsParams{}))["goal"];
  EXPECT_FALSE(unset["set"].as<bool>());
  EXPECT_TRUE(unset["reached"].IsNull());
  EXPECT_TRUE(unset["final_distance_m"].IsNull());
}

TEST(RunMetrics, JsonOfAnEmptyRunParsesWithNulls)
{
  RunMetricsParams p;
  p.seed = 42;
  const RunMetrics m(emptyWorld(), p);
  const std::string text = m.toJson("running");
  const YAML::Node j = YAML::Load(text);
  ASSERT_TRUE(j.IsMap());
  EXPECT_EQ(j["schema_version"].as<int>(), 2);
  EXPECT_EQ(j["status"].as<std::string>(), "running");
  EXPECT_EQ(j["world"].as<std::string>(), "test");
  EXPECT_EQ(j["seed"].as<int>(), 42);
  for (const char* key :
       {"run", "tags", "localization", "odometry", "clearance", "goal", "stages"}) {
    EXPECT_TRUE(j[key].IsMap()) << key;
  }
  EXPECT_TRUE(j["run"]["real_time_factor"].IsNull());
  EXPECT_TRUE(j["tags"]["per_tag"].IsSequence());
  EXPECT_EQ(j["tags"]["per_tag"].size(), 0u);
  EXPECT_TRUE(j["localization"]["fixes"].IsSequence());
  EXPECT_EQ(j["localization"]["fixes"].size(), 0u);
  EXPECT_TRUE(j["localization"]["summary"]["mean_error_m"].IsNull());
  EXPECT_TRUE(j["odometry"]["final_drift_m"].IsNull());
  EXPECT_TRUE(j["clearance"]["min_clearance_m"].IsNull());
  EXPECT_TRUE(j["clearance"]["min_against"]["id"].IsNull());
  EXPECT_TRUE(j["clearance"]["contacts"].IsSequence());
  EXPECT_EQ(j["clearance"]["struck_by_people"].as<int>(), 0);
  // Strict JSON: no NaN/inf spelled out, no YAML-only syntax.
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
  EXPECT_EQ(text.front(), '{');
  EXPECT_EQ(parse(RunMetrics(emptyWorld(), RunMetricsParams{}))["seed"].IsNull(), true);
}

TEST(RunMetrics, BadParamsAreRefusedByName)
{
  RunMetricsParams p;
  p.robot_radius_m = -1.0;
  try {
    RunMetrics m(emptyWorld(), p);
    FAIL() << "accepted a negative radius";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot_radius_m"), std::string::npos);
  }
}

TEST(RunMetrics, FilesAreWrittenAtomically)
{
  const std::string path = testing::TempDir() + "/metrics_test.json";
  writeFileAtomically(path, "{\"a\": 1}\n");
  writeFileAtomically(path, "{\"a\": 2}\n");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "{\"a\": 2}\n");
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());
  try {
    writeFileAtomically("/nonexistent_dir_rsn/metrics.json", "{}");
    FAIL() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_rsn/metrics.json"), std::string::npos);
  }
}

TEST(RunMetrics, PercentileAndAngles)
{
  EXPECT_NEAR(percentile({3, 1, 2}, 0.5), 2.0, 1e-12);
  EXPECT_NEAR(percentile({1, 2, 3, 4}, 0.5), 2.5, 1e-12);
  EXPECT_TRUE(std::isnan(percentile({}, 0.5)));
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
}
