// Standing obstacles on their own: a posterior is avoided only once narrow and forgotten when
// it widens again, stereo takes precedence over later posteriors, an obstacle not
// re-estimated for obstacle_timeout_s is forgotten; and the look at an obstacle the reads
// alone place (ObstacleLooks): the nearest uncertain one in range, once per halt.
#include "rfid_stereo_nav/core/planning/obstacle_memory.h"
#include "rfid_stereo_nav/core/planning/obstacle_looks.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;

namespace
{

/// A stereo yaw so uncertain that it bounds no orientation: the footprint is its circle.
constexpr double kUnknownYawSigmaRad = M_PI;

const std::vector<CorridorStrip> kCorridor{CorridorStrip{{0.0, 0.0}, {16.0, 0.0}, 1.165}};

PositionEstimate at(double x, double y, double sigma_m)
{
  return PositionEstimate{x, y, sigma_m * sigma_m, 0.0, sigma_m * sigma_m};
}

CircularObstacle standing(const std::string& id, double x, double y, double r_err)
{
  return CircularObstacle{id, x, y, 0.3, r_err, 0.0, 0.0, {}};
}

}  // namespace

TEST(ObstacleMemory, ANarrowPosteriorIsAvoidedAWidenedOneForgotten)
{
  NavigatorConfig config;
  ObstacleMemory memory(config, kCorridor);
  memory.onPosterior("chair", at(5.0, 0.5, 0.1), 0.2, ObstacleSize{0.32}, 0.0);
  ASSERT_EQ(memory.obstacles(0.0).size(), 1u);
  EXPECT_NEAR(memory.obstacles(0.0)[0].position_error_m, 0.2, 1e-9) << "2 sigma";
  memory.onPosterior("chair", at(5.0, 0.5, 0.1), config.max_obstacle_area_m2 + 0.1,
                     ObstacleSize{0.32}, 1.0);
  EXPECT_TRUE(memory.obstacles(1.0).empty()) << "wider than max_obstacle_area_m2";
  memory.onPosterior("chair", at(5.0, 0.5, 0.6), 0.2, ObstacleSize{0.32}, 2.0);
  EXPECT_TRUE(memory.obstacles(2.0).empty()) << "r_err above max_obstacle_error_m";
}

TEST(ObstacleMemory, StereoTakesPrecedenceAndAnObstacleNotReestimatedIsForgotten)
{
  NavigatorConfig config;
  ObstacleMemory memory(config, kCorridor);
  memory.onObstacleSeen("chair", at(5.1, 0.45, 0.02), ObstacleSize{0.32}, 0.0, kUnknownYawSigmaRad,
                        0.0);
  memory.onPosterior("chair", at(5.0, 0.5, 0.1), 0.2, ObstacleSize{0.32}, 10.0);
  ASSERT_EQ(memory.obstacles(10.0).size(), 1u);
  EXPECT_DOUBLE_EQ(memory.obstacles(10.0)[0].x_m, 5.1) << "the posterior only refreshes it";
  EXPECT_EQ(memory.obstacles(10.0 + config.obstacle_timeout_s).size(), 1u);
  EXPECT_TRUE(memory.obstacles(10.0 + config.obstacle_timeout_s + 0.1).empty());
}

TEST(ObstacleLooks, TheNearestUncertainObstacleInRangeIsLookedAtOncePerHalt)
{
  ObstacleLookParams p;
  ObstacleLooks looks(p);
  const TPose2D pose(0.0, 0.0, M_PI / 2);  // facing away from both
  const std::vector<CircularObstacle> obstacles{
      standing("far", p.range_m + 0.5, 0.0, 0.5), standing("measured", 1.0, 0.0, 0.1),
      standing("uncertain", 3.0, 1.5, 0.5), standing("nearer", 2.0, -0.5, 0.5)};
  const CircularObstacle* o = looks.toLookAt(pose, obstacles, 0.0);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->id, "nearer");
  // In view from now on: looked at for dwell_s, then the next one.
  const TPose2D facing(0.0, 0.0, std::atan2(-0.5, 2.0));
  EXPECT_EQ(looks.toLookAt(facing, obstacles, 1.0)->id, "nearer");
  o = looks.toLookAt(facing, obstacles, 1.0 + p.dwell_s);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->id, "uncertain");
  // A new halt looks at each again.
  looks.reset();
  EXPECT_EQ(looks.toLookAt(pose, obstacles, 5.0)->id, "nearer");
  p.in_view_rad = 0.0;
  EXPECT_THROW(ObstacleLooks{p}, ConfigError);
}
