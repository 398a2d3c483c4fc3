// Pure pursuit along waypoints, on an ideal unicycle: it reaches the goal, stays near the
// path, turns in place towards a goal behind it, and refuses an empty path.
#include "rfid_stereo_nav/core/nav/waypoint_tracker.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

/// Distance from (x, y) to the polyline @p path.
double distanceToPath(const std::vector<PathPoint>& path, double x, double y)
{
  double best = 1e9;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double dx = path[i + 1].x_m - path[i].x_m, dy = path[i + 1].y_m - path[i].y_m;
    const double u = std::clamp(
        ((x - path[i].x_m) * dx + (y - path[i].y_m) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(x - path[i].x_m - u * dx, y - path[i].y_m - u * dy));
  }
  return best;
}

struct Drive
{
  bool reached = false;
  double max_deviation_m = 0.0;
  double time_s = 0.0;
};

Drive follow(const std::vector<PathPoint>& path, mrpt::math::TPose2D pose,
             const WaypointTrackerParams& params = {})
{
  WaypointTracker tracker(params, path);
  Drive run;
  const double dt = 0.05;
  for (int i = 0; i < 4000 && !tracker.done(); ++i) {
    const BodyTwist t = tracker.command(pose);
    pose.x += t.linear_mps * dt * std::cos(pose.phi);
    pose.y += t.linear_mps * dt * std::sin(pose.phi);
    pose.phi += t.angular_radps * dt;
    run.max_deviation_m = std::max(run.max_deviation_m, distanceToPath(path, pose.x, pose.y));
    run.time_s += dt;
  }
  run.reached = tracker.done() && std::hypot(pose.x - path.back().x_m, pose.y - path.back().y_m) <=
                                      params.goal_tolerance_m;
  return run;
}

}  // namespace

TEST(WaypointTracker, FollowsAStraightLineToTheGoal)
{
  const Drive r = follow({{0, 0}, {5, 0}}, mrpt::math::TPose2D(0, 0.2, 0));
  EXPECT_TRUE(r.reached);
  EXPECT_LT(r.max_deviation_m, 0.21);
  // 5 m at 0.4 m/s plus the slow-down: well under twice the cruising time.
  EXPECT_LT(r.time_s, 2.0 * 5.0 / 0.4);
}

TEST(WaypointTracker, CutsCornersByLessThanItsLookahead)
{
  const std::vector<PathPoint> path{{0, 0}, {3, 0}, {3, 3}, {0, 3}};
  const Drive r = follow(path, mrpt::math::TPose2D(0, 0, 0));
  EXPECT_TRUE(r.reached);
  EXPECT_LT(r.max_deviation_m, 0.6);
}

TEST(WaypointTracker, TurnsInPlaceTowardsAGoalBehind)
{
  WaypointTracker tracker(WaypointTrackerParams{}, {{-3, 0}});
  const BodyTwist t = tracker.command(mrpt::math::TPose2D(0, 0, 0));
  EXPECT_EQ(t.linear_mps, 0.0);
  EXPECT_NE(t.angular_radps, 0.0);
  EXPECT_TRUE(follow({{-3, 0}}, mrpt::math::TPose2D(0, 0, 0)).reached);
}

TEST(WaypointTracker, StopsOnceDone)
{
  WaypointTracker tracker(WaypointTrackerParams{}, {{0, 0}, {1, 0}});
  EXPECT_GT(tracker.command(mrpt::math::TPose2D(0, 0, 0)).linear_mps, 0.0);
  const BodyTwist at_goal = tracker.command(mrpt::math::TPose2D(0.95, 0, 0));
  EXPECT_TRUE(tracker.done());
  EXPECT_EQ(at_goal.linear_mps, 0.0);
  EXPECT_EQ(tracker.command(mrpt::math::TPose2D(0, 0, 0)).linear_mps, 0.0);
}

TEST(WaypointTracker, RejectsAnEmptyPathAndBadParameters)
{
  EXPECT_THROW(WaypointTracker(WaypointTrackerParams{}, {}), ConfigError);
  WaypointTrackerParams p;
  p.speed_mps = 0.0;
  EXPECT_THROW(WaypointTracker(p, {{1, 0}}), ConfigError);
}
