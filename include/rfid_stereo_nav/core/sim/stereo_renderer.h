// A software renderer of the stereo camera (the Bumblebee's geometry): left and right images
// with texture, shading and noise, ground-truth depth and object labels. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/sim/scene.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace rfid_stereo_nav::core
{

struct StereoCameraModel
{
  int width = 640;
  int height = 480;
  /// Horizontal field of view [rad] (Bumblebee, 6 mm lens: 43 deg).
  double horizontal_fov_rad = 43.0 * M_PI / 180.0;
  /// Distance between the two optical centres, along the left camera's x axis [m].
  double baseline_m = 0.12;
  /// Radial distortion coefficients of both lenses (0 = ideal pinhole images).
  double k1 = 0.0, k2 = 0.0;

  double fx() const { return 0.5 * width / std::tan(0.5 * horizontal_fov_rad); }
  double fy() const { return fx(); }
  double cx() const { return 0.5 * (width - 1); }
  double cy() const { return 0.5 * (height - 1); }
  /// Throws ConfigError for sizes or angles that make no camera.
  void validate() const;
};

struct RenderOptions
{
  /// Standard deviation of the image noise per channel [grey levels].
  double noise_sigma = 2.0;
  double near_m = 0.05;  ///< nothing closer is drawn [m]
  std::uint32_t seed = 1;
};

/// One rendered stereo pair.
struct StereoFrame
{
  cv::Mat left, right;  ///< CV_8UC3, BGR
  /// CV_32FC1: distance along the left camera's optical axis [m]; NaN where nothing was hit.
  cv::Mat depth;
  /// CV_16SC1: index into Scene::objects of the surface seen by the left camera, -1 building.
  cv::Mat labels;
};

class StereoRenderer
{
 public:
  StereoRenderer(const StereoCameraModel& camera, const RenderOptions& options);

  /**
   * Renders @p scene from the left optical frame @p left_in_map (REP 103 optical: z forward,
   * x right, y down; map frame [m]); the right camera is baseline_m along its x axis.
   */
  void render(const Scene& scene, const Eigen::Isometry3d& left_in_map, StereoFrame& frame);

  /// One view: colour (CV_8UC3) and, when not null, depth and labels as in StereoFrame.
  void renderView(const Scene& scene, const Eigen::Isometry3d& optical_in_map, cv::Mat& bgr,
                  cv::Mat* depth, cv::Mat* labels);

  const StereoCameraModel& camera() const { return camera_; }

 private:
  void rasterize(const Scene& scene, const Eigen::Isometry3d& optical_in_map);
  void shade(const Scene& scene, const Eigen::Isometry3d& optical_in_map, cv::Mat& bgr);

  StereoCameraModel camera_;
  RenderOptions options_;
  std::vector<float> zbuffer_;
  std::vector<std::int32_t> ids_;
  std::vector<float> noise_;
  std::uint32_t frame_counter_ = 0;
  cv::Mat distort_x_, distort_y_;  // remap tables when the lenses distort
};

}  // namespace rfid_stereo_nav::core
