// The near field from rendered stereo pairs: the renderer's ray-cast depth is the truth, the
// near field sees only the two images.
#include "rfid_stereo_nav/core/perception/near_field.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/sim/camera_mount.h"
#include "rfid_stereo_nav/core/sim/scene.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

using namespace rfid_stereo_nav::core;

namespace
{

/// The corridor without its people, chairs and table, and with one person standing at
/// (@p x_m, @p y_m) facing the robot's way (-x), when @p with_person.
World corridorWith(bool with_person, double x_m = 0.0, double y_m = 0.0)
{
  World w = loadWorld(std::string(RSN_SOURCE_DIR) + "/maps/corridor.world.yaml");
  w.obstacles.clear();
  WorldPerson visitor = w.people.front();
  w.people.clear();
  if (with_person) {
    visitor.path = {{x_m, y_m}};
    visitor.speed_mps = 0.0;
    visitor.facing_rad = M_PI;
    w.people.push_back(visitor);
  }
  return w;
}

struct View
{
  StereoFrame frame;
  NearFieldReading reading;
  double true_ahead_m = std::numeric_limits<double>::infinity();
};

/// The robot at (@p x_m, 0) facing +x in @p world: the near field's reading, and the truth
/// from the renderer's depth of the left image (nearest point in the same band).
View look(const World& world, double x_m, const NearFieldParams& params = {})
{
  const StereoCameraModel model;
  StereoRenderer renderer(model, RenderOptions{});
  View v;
  renderer.render(buildScene(world, 0.0), leftOpticalInMap(x_m, 0.0, 0.0), v.frame);
  const Eigen::Isometry3d optical_in_base = leftOpticalInMap(0.0, 0.0, 0.0);
  const NearField near(params);
  v.reading = near.measure(v.frame.left, v.frame.right,
                           PinholeCamera{model.fx(), model.fy(), model.cx(), model.cy()},
                           model.baseline_m, optical_in_base);
  for (int row = 0; row < v.frame.depth.rows; ++row) {
    for (int col = 0; col < v.frame.depth.cols; ++col) {
      const double z = v.frame.depth.at<float>(row, col);
      if (!std::isfinite(z)) continue;
      const Eigen::Vector3d p =
          optical_in_base * Eigen::Vector3d((col - model.cx()) / model.fx() * z,
                                            (row - model.cy()) / model.fy() * z, z);
      if (std::abs(p.y()) <= params.half_width_m && p.z() >= params.min_height_m &&
          p.z() <= params.max_height_m && p.x() > 0.0)
        v.true_ahead_m = std::min(v.true_ahead_m, p.x());
    }
  }
  return v;
}

}  // namespace

TEST(NearField, FindsAPersonStandingAheadAtTheirDistance)
{
  // Nearer than the disparity search reaches, the reading stays at that nearest depth: the
  // person is at least that near, never further.
  const NearFieldParams params;
  const StereoCameraModel model;
  const double nearest_m =
      CameraMount{}.x_m + model.fx() / params.downscale * model.baseline_m / params.num_disparities;
  for (const double gap_m : {0.15, 0.25, 0.35, 0.45, 0.6, 0.8, 1.1, 1.5, 2.0}) {
    // The person's centre this far beyond the camera (0.2 m ahead of base_link).
    const double robot_x = 8.0;
    const View v = look(corridorWith(true, robot_x + CameraMount{}.x_m + gap_m, 0.05), robot_x);
    ASSERT_TRUE(std::isfinite(v.true_ahead_m)) << gap_m;
    std::printf("person %.2f m beyond the camera: truth %.3f m ahead, near field %.3f m\n", gap_m,
                v.true_ahead_m, v.reading.ahead_m);
    if (v.true_ahead_m < nearest_m) {
      EXPECT_GE(v.reading.ahead_m, v.true_ahead_m - 0.03) << gap_m;
      EXPECT_LE(v.reading.ahead_m, nearest_m + 0.03) << gap_m;
    } else {
      EXPECT_NEAR(v.reading.ahead_m, v.true_ahead_m, 0.03 + 0.03 * v.true_ahead_m)
          << "person " << gap_m << " m beyond the camera, " << v.reading.points << " points";
    }
  }
}

TEST(NearField, SeesBothFrontCornersOfTheBand)
{
  // A person whose near edge reaches 0.1-0.15 m into the band at either side. On the left the
  // left image's first num_disparities columns are matched too (without a full search there,
  // the left 40 % of the shrunk pair would be blind).
  const double robot_x = 8.0;
  for (const double y_m : {-0.45, 0.45}) {
    const View v = look(corridorWith(true, robot_x + 1.3, y_m), robot_x);
    ASSERT_TRUE(std::isfinite(v.true_ahead_m)) << y_m;
    EXPECT_NEAR(v.reading.ahead_m, v.true_ahead_m, 0.03 + 0.03 * v.true_ahead_m)
        << "person at y " << y_m << ", " << v.reading.points << " points";
  }
}

TEST(NearField, AnEmptyCorridorAheadIsClear)
{
  // The side walls lie outside the band, the floor below it, the end wall beyond the range.
  const View v = look(corridorWith(false), 4.0);
  EXPECT_TRUE(std::isinf(v.reading.ahead_m))
      << v.reading.ahead_m << " m, " << v.reading.points << " points";
  EXPECT_GT(v.true_ahead_m, NearFieldParams{}.max_range_m);
}

TEST(NearField, APersonBesideTheBandIsNotAhead)
{
  const View v = look(corridorWith(true, 9.0, 0.75), 8.0);
  EXPECT_TRUE(std::isinf(v.reading.ahead_m)) << v.reading.ahead_m << " m";
}

TEST(NearField, SeesTheEndWallItDrivesAt)
{
  // The end wall at x 16: 1.2 m ahead of base_link.
  const View v = look(corridorWith(false), 14.8);
  EXPECT_NEAR(v.reading.ahead_m, 1.2, 0.06);
  EXPECT_NEAR(v.true_ahead_m, 1.2, 0.01);
}

TEST(NearField, LeavesOutThePointsTheCallerKnows)
{
  // The end wall 1.2 m ahead, and a person 0.9 m ahead in front of it: with the wall's points
  // left out (as the trial leaves out the map's walls) the person is still seen, and without
  // the person nothing is near.
  const double robot_x = 14.8;
  const auto end_wall = [](const Eigen::Vector3d& p) { return p.x() > 1.1; };
  const StereoCameraModel model;
  StereoRenderer renderer(model, RenderOptions{});
  const NearField near{NearFieldParams{}};
  const PinholeCamera camera{model.fx(), model.fy(), model.cx(), model.cy()};
  for (const bool person : {false, true}) {
    StereoFrame f;
    renderer.render(buildScene(corridorWith(person, robot_x + 0.9 + 0.15, 0.0), 0.0),
                    leftOpticalInMap(robot_x, 0.0, 0.0), f);
    const NearFieldReading all =
        near.measure(f.left, f.right, camera, model.baseline_m, leftOpticalInMap(0.0, 0.0, 0.0));
    const NearFieldReading unknown = near.measure(f.left, f.right, camera, model.baseline_m,
                                                  leftOpticalInMap(0.0, 0.0, 0.0), end_wall);
    if (person) {
      EXPECT_LT(all.ahead_m, 1.05);
      EXPECT_NEAR(unknown.ahead_m, all.ahead_m, 1e-9) << "the person is nearer than the wall";
    } else {
      EXPECT_NEAR(all.ahead_m, 1.2, 0.06);
      EXPECT_TRUE(std::isinf(unknown.ahead_m)) << unknown.ahead_m;
    }
  }
}

TEST(NearField, RejectsBadParametersAndImages)
{
  NearFieldParams p;
  p.num_disparities = 40;
  EXPECT_THROW(NearField{p}, ConfigError);
  p = NearFieldParams{};
  p.max_height_m = p.min_height_m;
  EXPECT_THROW(NearField{p}, ConfigError);
  p = NearFieldParams{};
  p.downscale = 0;
  EXPECT_THROW(NearField{p}, ConfigError);
  const NearField near{NearFieldParams{}};
  const cv::Mat a(480, 640, CV_8UC3, cv::Scalar(0)), b(240, 320, CV_8UC3, cv::Scalar(0));
  const PinholeCamera camera{810.0, 810.0, 319.5, 239.5};
  EXPECT_THROW(near.measure(a, b, camera, 0.12, Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(near.measure(a, a, camera, 0.0, Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(near.measure(a, a, PinholeCamera{}, 0.12, Eigen::Isometry3d::Identity()),
               std::invalid_argument);
}
