// eval_perception: chairs located by the stereo camera inside a region of interest, on
// rendered frames of the corridor (the renderer is the truth model: its own geometry, textures,
// shading and noise; the estimator sees only the two images and the tag's description).
//
//   eval_perception --world maps/corridor.world.yaml [--seeds N]
//
// Per seed: one of the world's chairs at a random yaw, the robot 1.4-2.6 m from it at a random
// bearing, looking at it with a pointing error; the region of interest is the chair's
// footprint and height from its tag, around a position off by the posterior's typical error
// (0.15 m), projected into the left image. Then stereo in the ROI, the colour blobs, the pose.
// Prints a line per seed and, last, a JSON object with chair_median_error_m,
// chair_median_theta_deg, chair_detected and frame_ms (median).

#include "rfid_stereo_nav/core/perception/colour_blobs.h"
#include "rfid_stereo_nav/core/perception/obstacle_pose.h"
#include "rfid_stereo_nav/core/perception/region_of_interest.h"
#include "rfid_stereo_nav/core/perception/stereo_matcher.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

using namespace rfid_stereo_nav::core;

namespace
{

double median(std::vector<double> v)
{
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

/// The left optical frame in the map for a robot at (x, y, yaw): the mount of
/// launch/include/robot_frames.launch (0.20 m ahead, 1.0 m up, 8 deg down, 6 cm left).
Eigen::Isometry3d leftOpticalInMap(double x, double y, double yaw)
{
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(x, y, 0.0);
  base.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  camera.translation() = Eigen::Vector3d(0.20, 0.0, 1.0);
  camera.linear() = Eigen::AngleAxisd(0.139626, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Isometry3d optical = Eigen::Isometry3d::Identity();
  optical.translation() = Eigen::Vector3d(0.0, 0.06, 0.0);
  optical.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return base * camera * optical;
}

}  // namespace

int main(int argc, char** argv)
{
  std::string world_path;
  int seeds = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--world")
      world_path = v;
    else if (a == "--seeds")
      seeds = std::atoi(v.c_str());
    else {
      std::cerr << "usage: eval_perception --world W [--seeds N]\n";
      return 2;
    }
  }
  if (world_path.empty() || seeds < 1) {
    std::cerr << "usage: eval_perception --world W [--seeds N]\n";
    return 2;
  }
  World world = loadWorld(world_path);
  std::vector<std::size_t> chairs;
  for (std::size_t i = 0; i < world.obstacles.size(); ++i) {
    if (world.obstacles[i].description.object_class == ObjectClass::kChair) chairs.push_back(i);
  }
  if (chairs.empty()) {
    std::cerr << "eval_perception: " << world_path << " has no chair\n";
    return 2;
  }
  world.people.clear();  // people are issue 5's other half; here nothing walks in front
  const StereoCameraModel cam;
  const PinholeCamera pinhole{cam.fx(), cam.fy(), cam.cx(), cam.cy()};
  const StereoMatcherParams base_params;
  std::vector<double> errors, thetas, times;
  int detected = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    WorldObstacle& chair = world.obstacles[chairs[static_cast<std::size_t>(seed) % chairs.size()]];
    chair.yaw_rad = (2.0 * uni(rng) - 1.0) * M_PI;
    // The robot in the corridor, 1.4-2.6 m from the chair, looking at it within 5 deg.
    double rx = 0, ry = 0;
    for (int tries = 0; tries < 100; ++tries) {
      const double range = 1.4 + 1.2 * uni(rng),
                   bearing = (uni(rng) < 0.5 ? 0.0 : M_PI) + (2.0 * uni(rng) - 1.0) * 0.6;
      rx = chair.x_m - range * std::cos(bearing);
      ry = chair.y_m - range * std::sin(bearing);
      if (std::abs(ry) < 0.8) break;
    }
    const double yaw = std::atan2(chair.y_m - ry, chair.x_m - rx) + 0.087 * gauss(rng);
    const Eigen::Isometry3d optical = leftOpticalInMap(rx, ry, yaw);
    StereoRenderer renderer(cam, RenderOptions{2.0, 0.05, static_cast<std::uint32_t>(seed)});
    StereoFrame frame;
    renderer.render(buildScene(world, 0.0), optical, frame);

    const auto start = std::chrono::steady_clock::now();
    const TagDescription& d = chair.description;
    const double off_x = 0.15 * gauss(rng), off_y = 0.15 * gauss(rng);
    // The posterior's 90% region: a square of 0.6 m around its estimate (corners).
    const Eigen::Vector2d centre(chair.x_m + off_x, chair.y_m + off_y);
    std::vector<Eigen::Vector2d> region;
    for (const double sx : {-0.3, 0.3}) {
      for (const double sy : {-0.3, 0.3}) region.push_back(centre + Eigen::Vector2d(sx, sy));
    }
    const cv::Rect roi = regionOfInterest(region, d.radius_m, d.height_m + 0.1, optical, pinhole,
                                          cv::Size(cam.width, cam.height), 10);
    // Search only the disparities the object can have.
    const DisparityRange range = disparityRangeFor(region, d.radius_m, d.height_m + 0.1, optical,
                                                   cam.fx(), cam.baseline_m, 4, 128);
    StereoMatcherParams sp = base_params;
    sp.min_disparity = range.min_disparity;
    sp.num_disparities = range.num_disparities;
    const cv::Mat disparity = StereoMatcher(sp).computeInRoi(frame.left, frame.right, roi);
    const cv::Mat depth = depthFromDisparity(disparity, cam.fx(), cam.baseline_m);
    const auto blobs = findColourBlobs(frame.left, roi, d);
    std::optional<ObstaclePose> pose;
    const auto pick = pickBlobBySize(blobs, depth, pinhole, d);
    if (pick) pose = estimateObstaclePose(blobs[*pick], depth, pinhole, optical, d);
    times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    if (!pose) {
      std::printf("seed %2d %-10s not found (roi %dx%d, %zu blobs)\n", seed, chair.id.c_str(),
                  roi.width, roi.height, blobs.size());
      continue;
    }
    ++detected;
    const double err = std::hypot(pose->x_m - chair.x_m, pose->y_m - chair.y_m);
    const double dtheta =
        std::abs(std::remainder(pose->theta_rad - chair.yaw_rad, 2.0 * M_PI)) * 180.0 / M_PI;
    errors.push_back(err);
    thetas.push_back(dtheta);
    std::printf(
        "seed %2d %-10s range %.2f m: error %.3f m, theta error %.1f deg, %d points, %.1f ms\n",
        seed, chair.id.c_str(), pose->range_m, err, dtheta, pose->points, times.back());
  }
  std::printf(
      "{\"chairs\": %d, \"chair_detected\": %.3f, \"chair_median_error_m\": %.4f, "
      "\"chair_median_theta_deg\": %.2f, \"frame_ms\": %.1f}\n",
      seeds, static_cast<double>(detected) / seeds, median(errors), median(thetas), median(times));
  return 0;
}
