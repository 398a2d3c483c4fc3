// The renderer against analytic geometry: depth of a wall facing the camera and of the floor,
// and a disparity between the two images that the baseline predicts.
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace rfid_stereo_nav::core;

namespace
{

/// A world of one wall across the x axis at x = @p distance_m, and a floor.
World wallAt(double distance_m, const std::string& texture = "brick")
{
  World w;
  w.name = "test";
  WorldWall wall;
  wall.from = Point2{distance_m, 4.0};
  wall.to = Point2{distance_m, -4.0};
  wall.height_m = 3.0;
  wall.texture = texture;
  w.walls.push_back(wall);
  // A wall behind the camera, so that the floor (the walls' extent and 2 m more) is under it.
  wall.from = Point2{-2.0, -4.0};
  wall.to = Point2{-2.0, 4.0};
  w.walls.push_back(wall);
  return w;
}

/// Left optical frame at height @p z_m above the origin, looking along +x.
Eigen::Isometry3d cameraAt(double z_m)
{
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  t.translation() = Eigen::Vector3d(0, 0, z_m);
  return t;
}

}  // namespace

TEST(StereoRenderer, DepthOfAWallFacingTheCameraIsItsDistance)
{
  for (const double d : {1.5, 3.0, 6.0}) {
    StereoRenderer r(StereoCameraModel{}, RenderOptions{});
    StereoFrame f;
    r.render(buildScene(wallAt(d), 0.0), cameraAt(1.0), f);
    // Rows above the floor's horizon: the wall, at depth d everywhere (a fronto-parallel plane).
    int checked = 0;
    for (int y = 40; y < 200; y += 7) {
      for (int x = 20; x < 620; x += 13) {
        const float z = f.depth.at<float>(y, x);
        ASSERT_TRUE(std::isfinite(z));
        EXPECT_NEAR(z, d, 0.01 * d) << "pixel " << x << "," << y;
        ++checked;
      }
    }
    EXPECT_GT(checked, 500);
  }
}

TEST(StereoRenderer, DepthOfTheFloorFollowsTheCameraHeight)
{
  const StereoCameraModel cam;
  StereoRenderer r(cam, RenderOptions{});
  StereoFrame f;
  const double h = 1.0;
  r.render(buildScene(wallAt(30.0), 0.0), cameraAt(h), f);
  // A camera looking level at height h sees the floor at row v at depth fy * h / (v - cy).
  for (int v = 300; v < 480; v += 20) {
    const double expected = cam.fy() * h / (v - cam.cy());
    EXPECT_NEAR(f.depth.at<float>(v, 320), expected, 0.01 * expected) << "row " << v;
  }
}

TEST(StereoRenderer, DisparityMatchesTheBaseline)
{
  const StereoCameraModel cam;
  const double d = 2.5;
  StereoRenderer r(cam, RenderOptions{});
  StereoFrame f;
  // Plaster: aperiodic texture (bricks repeat, and a repeated pattern fools block matching).
  r.render(buildScene(wallAt(d, "plaster"), 0.0), cameraAt(1.0), f);
  cv::Mat left, right;
  cv::cvtColor(f.left, left, cv::COLOR_BGR2GRAY);
  cv::cvtColor(f.right, right, cv::COLOR_BGR2GRAY);
  const double expected = cam.fx() * cam.baseline_m / d;  // about 39 px
  // Block matching over 9 x 9 patches: the shift with the smallest sum of absolute differences.
  int agree = 0, patches = 0;
  for (int y = 60; y < 200; y += 20) {
    for (int x = 150; x < 600; x += 40) {
      int best = -1;
      double best_sad = 1e18;
      for (int disparity = 0; disparity < 80; ++disparity) {
        double sad = 0.0;
        for (int dy = -4; dy <= 4; ++dy) {
          for (int dx = -4; dx <= 4; ++dx) {
            sad += std::abs(left.at<std::uint8_t>(y + dy, x + dx) -
                            right.at<std::uint8_t>(y + dy, x + dx - disparity));
          }
        }
        if (sad < best_sad) {
          best_sad = sad;
          best = disparity;
        }
      }
      ++patches;
      agree += std::abs(best - expected) <= 1.0;
    }
  }
  EXPECT_GE(agree, patches * 9 / 10)
      << agree << " of " << patches << " patches at " << expected << " px";
}

TEST(StereoRenderer, LabelsNameTheObjectsSeen)
{
  World w = wallAt(5.0);
  WorldObstacle chair;
  chair.id = "chair";
  chair.tag_id = "20";
  chair.x_m = 2.0;
  chair.y_m = 0.0;
  chair.description.kind = TagKind::kObstacle;
  chair.description.object_class = ObjectClass::kChair;
  chair.description.footprint_length_m = chair.description.footprint_width_m = 0.45;
  chair.description.radius_m = 0.32;
  chair.description.height_m = 0.9;
  w.obstacles.push_back(chair);
  const Scene scene = buildScene(w, 0.0);
  StereoRenderer r(StereoCameraModel{}, RenderOptions{});
  StereoFrame f;
  r.render(scene, cameraAt(1.0), f);
  // The chair straight ahead, below the horizon: its pixels carry its object index.
  const cv::Mat mask = f.labels == 0;
  EXPECT_GT(cv::countNonZero(mask), 2000);
  EXPECT_EQ(scene.objects[0].object_class, ObjectClass::kChair);
  // Its depth is about 2 m minus half its footprint.
  cv::Scalar mean_depth = cv::mean(f.depth, mask);
  EXPECT_NEAR(mean_depth[0], 2.0 - 0.225, 0.25);
}

TEST(StereoRenderer, NoiseHasTheRequestedSpread)
{
  RenderOptions noisy;
  noisy.noise_sigma = 4.0;
  RenderOptions clean;
  clean.noise_sigma = 0.0;
  StereoRenderer a(StereoCameraModel{}, noisy), b(StereoCameraModel{}, clean);
  const Scene scene = buildScene(wallAt(3.0), 0.0);
  cv::Mat x, y;
  a.renderView(scene, cameraAt(1.0), x, nullptr, nullptr);
  b.renderView(scene, cameraAt(1.0), y, nullptr, nullptr);
  cv::Mat diff;
  cv::subtract(x, y, diff, cv::noArray(), CV_32F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff.reshape(1), mean, stddev);
  EXPECT_NEAR(stddev[0], 4.0, 0.5);  // clamping at 0 and 255 trims it a little
  EXPECT_NEAR(mean[0], 0.0, 0.3);
}

namespace
{

/// Markers found by OpenCV's own detector (default parameters, sub-pixel corners).
std::vector<int> arucoIds(const cv::Mat& bgr, std::vector<std::vector<cv::Point2f>>* corners)
{
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::Ptr<cv::aruco::DetectorParameters> p = cv::aruco::DetectorParameters::create();
  p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  std::vector<std::vector<cv::Point2f>> c;
  std::vector<int> ids;
  cv::aruco::detectMarkers(
      grey, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11), c, ids, p);
  if (corners) *corners = c;
  return ids;
}

}  // namespace

TEST(StereoRenderer, PrintedMarkersAreReadByAruco)
{
  const StereoCameraModel cam;
  for (const double d : {2.0, 3.0, 4.0}) {
    World w = wallAt(d, "plaster");
    // Two prints on the wall facing the camera (towards -x), and a tag without a print.
    const std::vector<std::pair<double, int>> prints{{0.4, 7}, {-0.3, 586}, {0.0, -1}};
    for (const auto& [y, id] : prints) {
      WorldLandmarkTag l;
      l.tag_id = "01" + std::to_string(id + 10);
      l.x_m = d;
      l.y_m = y;
      l.z_m = 1.0;
      l.facing_rad = M_PI;
      l.marker_id = id;
      w.landmarks.push_back(l);
    }
    StereoRenderer r(cam, RenderOptions{});
    StereoFrame f;
    r.render(buildScene(w, 0.0), cameraAt(1.0), f);
    for (const cv::Mat* image : {&f.left, &f.right}) {
      std::vector<std::vector<cv::Point2f>> corners;
      std::vector<int> ids = arucoIds(*image, &corners);
      std::vector<int> sorted = ids;
      std::sort(sorted.begin(), sorted.end());
      EXPECT_EQ(sorted, (std::vector<int>{7, 586})) << "at " << d << " m";
      // The black square (8 of 10 cells of 15 cm) at the distance the geometry says.
      for (const auto& c : corners) {
        const double side = 0.5 * (cv::norm(c[1] - c[0]) + cv::norm(c[2] - c[3]));
        EXPECT_NEAR(side, cam.fx() * 0.12 / d, 0.1 * cam.fx() * 0.12 / d) << "at " << d << " m";
      }
    }
  }
}
