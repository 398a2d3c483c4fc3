// The near field ahead of the robot from the whole stereo pair, shrunk: the distance of the
// nearest thing in the band the robot sweeps, whatever it is, tagged or not (why the detectors
// are not enough: docs/perception.md, near field). base_link [m]. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/perception/obstacle_pose.h"
#include "rfid_stereo_nav/core/perception/stereo_matcher.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <functional>

namespace rfid_stereo_nav::core
{

struct NearFieldParams
{
  /// The pair is shrunk by this factor before matching [-], >= 1: near things are large in
  /// the image.
  int downscale = 4;
  /// Disparity search range of the shrunk pair [px], a positive multiple of 16: with 64 at
  /// downscale 4, depths from about 0.4 m on (the camera's 810 px focal length, 12 cm baseline).
  int num_disparities = 64;
  /// The band the robot sweeps: this far either side of base_link's x axis [m].
  double half_width_m = 0.35;
  /// Points below this height are the floor, above the other the ceiling [m, above the floor].
  double min_height_m = 0.10;
  double max_height_m = 2.00;
  /// Points further ahead of base_link than this are not near [m].
  double max_range_m = 2.5;
  /// The reading is the distance of the this-many-th nearest point in the band [px of the
  /// shrunk pair]: a few wrong matches do not stop the robot.
  int min_points = 20;

  /// Throws ConfigError naming the bad field.
  void validate() const;
};

/// What one stereo pair showed ahead.
struct NearFieldReading
{
  /// Distance ahead of base_link (along its x axis) of the nearest thing in the band [m];
  /// +infinity when nothing is nearer than max_range_m.
  double ahead_m = 0.0;
  int points = 0;  ///< points of the shrunk pair in the band within max_range_m
};

class NearField
{
 public:
  /// Throws ConfigError for bad @p params.
  explicit NearField(const NearFieldParams& params);

  /**
   * The near field of one rectified pair (@p left, @p right: CV_8UC1 or CV_8UC3, the same
   * size) of a camera with @p camera's full-size intrinsics [px] and @p baseline_m [m] > 0,
   * whose left optical frame (z forward, x right, y down) is @p optical_in_base in base_link
   * (x forward, y left, z up from the floor). Points (in base_link) for which @p known is true
   * are left out: the walls of the map, which the planner keeps its clearance from already.
   * Throws std::invalid_argument for images that do not match or a bad camera.
   */
  NearFieldReading measure(const cv::Mat& left, const cv::Mat& right, const PinholeCamera& camera,
                           double baseline_m, const Eigen::Isometry3d& optical_in_base,
                           const std::function<bool(const Eigen::Vector3d&)>& known = {}) const;

  const NearFieldParams& params() const { return params_; }

 private:
  NearFieldParams params_;
  StereoMatcher matcher_;
};

}  // namespace rfid_stereo_nav::core
