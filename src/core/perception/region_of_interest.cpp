#include "rfid_stereo_nav/core/perception/region_of_interest.h"

#include <algorithm>
#include <cmath>

namespace rfid_stereo_nav::core
{

cv::Rect regionOfInterest(const std::vector<Eigen::Vector2d>& region_map, double radius_m,
                          double height_m, const Eigen::Isometry3d& optical_in_map,
                          const PinholeCamera& camera, const cv::Size& image_size, int margin_px)
{
  const Eigen::Isometry3d map_to_optical = optical_in_map.inverse();
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  for (const Eigen::Vector2d& c : region_map) {
    for (const double dx : {-radius_m, radius_m}) {
      for (const double dy : {-radius_m, radius_m}) {
        for (const double z : {0.0, height_m}) {
          const Eigen::Vector3d p = map_to_optical * Eigen::Vector3d(c.x() + dx, c.y() + dy, z);
          if (p.z() < 0.1) continue;
          const double u = camera.fx * p.x() / p.z() + camera.cx;
          const double v = camera.fy * p.y() / p.z() + camera.cy;
          u0 = std::min(u0, u);
          v0 = std::min(v0, v);
          u1 = std::max(u1, u);
          v1 = std::max(v1, v);
        }
      }
    }
  }
  if (u1 < u0) return {};
  // Far outside the image the doubles would overflow an int: clip first.
  const double w = image_size.width, h = image_size.height;
  u0 = std::clamp(u0 - margin_px, -1.0, w + 1.0);
  u1 = std::clamp(u1 + margin_px, -1.0, w + 1.0);
  v0 = std::clamp(v0 - margin_px, -1.0, h + 1.0);
  v1 = std::clamp(v1 + margin_px, -1.0, h + 1.0);
  const cv::Rect r(static_cast<int>(std::floor(u0)), static_cast<int>(std::floor(v0)),
                   static_cast<int>(std::ceil(u1) - std::floor(u0)),
                   static_cast<int>(std::ceil(v1) - std::floor(v0)));
  return r & cv::Rect(0, 0, image_size.width, image_size.height);
}

DisparityRange disparityRangeFor(const std::vector<Eigen::Vector2d>& region_map, double radius_m,
                                 double height_m, const Eigen::Isometry3d& optical_in_map,
                                 double focal_px, double baseline_m, int margin_px,
                                 int max_num_disparities)
{
  const Eigen::Isometry3d map_to_optical = optical_in_map.inverse();
  double z_near = 1e9, z_far = -1e9;
  for (const Eigen::Vector2d& c : region_map) {
    for (const double dx : {-radius_m, radius_m}) {
      for (const double dy : {-radius_m, radius_m}) {
        for (const double z : {0.0, height_m}) {
          const double depth = (map_to_optical * Eigen::Vector3d(c.x() + dx, c.y() + dy, z)).z();
          z_near = std::min(z_near, depth);
          z_far = std::max(z_far, depth);
        }
      }
    }
  }
  const int max_num = std::max(16, max_num_disparities / 16 * 16);
  if (z_far <= 0.1) return DisparityRange{0, max_num};
  const double d_max = focal_px * baseline_m / std::max(0.1, z_near);
  const double d_min = focal_px * baseline_m / z_far;
  DisparityRange r;
  r.min_disparity = std::max(0, static_cast<int>(std::floor(d_min)) - margin_px);
  const int span = static_cast<int>(std::ceil(d_max)) + margin_px - r.min_disparity;
  r.num_disparities = std::clamp((span + 15) / 16 * 16, 16, max_num);
  return r;
}

}  // namespace rfid_stereo_nav::core
