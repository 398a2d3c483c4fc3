#include "rfid_stereo_nav/core/perception/obstacle_pose.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rfid_stereo_nav::core
{

namespace
{

/// Unit principal direction of @p points (x, y), and their mean.
Eigen::Vector2d principalAxis(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d& mean)
{
  mean.setZero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  return eig.eigenvectors().col(1).normalized();  // largest eigenvalue last
}

/// The middle of @p points' extent along @p axis, as an offset from @p mean. The extent runs
/// from the 5th to the 95th percentile: edge pixels take depth from what is behind them.
double extentMiddle(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& mean,
                    const Eigen::Vector2d& axis)
{
  std::vector<double> t;
  t.reserve(points.size());
  for (const auto& p : points) t.push_back((p - mean).dot(axis));
  const auto at = [&](double q) {
    auto it = t.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(t.size() - 1));
    std::nth_element(t.begin(), it, t.end());
    return *it;
  };
  return 0.5 * (at(0.05) + at(0.95));
}

}  // namespace

std::optional<std::size_t> pickBlobBySize(const std::vector<ColourBlob>& blobs,
                                          const cv::Mat& depth_m, const PinholeCamera& camera,
                                          const TagDescription& d)
{
  const double want_w =
      std::hypot(std::max(0.2, d.footprint_length_m), std::max(0.2, d.footprint_width_m));
  const double want_h = d.height_m > 0.1 ? d.height_m : 0.8;
  std::optional<std::size_t> best;
  double best_score = 1e9;
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    const ColourBlob& b = blobs[i];
    std::vector<float> z;
    for (int v = 0; v < b.bbox.height; ++v) {
      for (int u = 0; u < b.bbox.width; ++u) {
        if (!b.mask.at<std::uint8_t>(v, u)) continue;
        const float value = depth_m.at<float>(b.bbox.y + v, b.bbox.x + u);
        if (std::isfinite(value) && value > 0.05f) z.push_back(value);
      }
    }
    if (z.size() < 30) continue;
    std::nth_element(z.begin(), z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2), z.end());
    const double range = z[z.size() / 2];
    const double w = b.bbox.width * range / camera.fx, h = b.bbox.height * range / camera.fy;
    const double rw = std::abs(std::log(w / want_w)), rh = std::abs(std::log(h / want_h));
    if (rw > std::log(2.0) || rh > std::log(2.0)) continue;
    if (rw + rh < best_score) {
      best_score = rw + rh;
      best = i;
    }
  }
  return best;
}

std::optional<ObstaclePose> estimateObstaclePose(const ColourBlob& blob, const cv::Mat& depth_m,
                                                 const PinholeCamera& camera,
                                                 const Eigen::Isometry3d& camera_in_frame,
                                                 const TagDescription& d)
{
  if (depth_m.type() != CV_32FC1 || blob.mask.empty() || camera.fx <= 0.0 || camera.fy <= 0.0)
    return std::nullopt;
  std::vector<Eigen::Vector3d> points;
  std::vector<double> ranges;
  for (int v = 0; v < blob.bbox.height; ++v) {
    for (int u = 0; u < blob.bbox.width; ++u) {
      if (!blob.mask.at<std::uint8_t>(v, u)) continue;
      const int x = blob.bbox.x + u, y = blob.bbox.y + v;
      if (x < 0 || y < 0 || x >= depth_m.cols || y >= depth_m.rows) continue;
      const float z = depth_m.at<float>(y, x);
      if (!std::isfinite(z) || z <= 0.05f) continue;
      const Eigen::Vector3d optical((x - camera.cx) * z / camera.fx,
                                    (y - camera.cy) * z / camera.fy, z);
      points.push_back(camera_in_frame * optical);
      ranges.push_back(optical.norm());
    }
  }
  if (points.size() < 30) return std::nullopt;
  ObstaclePose pose;
  pose.points = static_cast<int>(points.size());
  std::nth_element(ranges.begin(), ranges.begin() + static_cast<std::ptrdiff_t>(ranges.size() / 2),
                   ranges.end());
  pose.range_m = ranges[ranges.size() / 2];

  const double height = d.height_m > 0.1 ? d.height_m : 0.8;
  const double length = std::max(0.2, d.footprint_length_m);
  // A blob of the object's colour whose points spread over the floor much farther than the
  // footprint is not the object (a wall of the same colour): 10th to 90th percentile along
  // the points' principal axis against the footprint's diagonal.
  {
    std::vector<Eigen::Vector2d> floor;
    floor.reserve(points.size());
    for (const auto& p : points) floor.push_back(p.head<2>());
    Eigen::Vector2d mean;
    const Eigen::Vector2d axis = principalAxis(floor, mean);
    std::vector<double> along;
    along.reserve(floor.size());
    for (const auto& f : floor) along.push_back((f - mean).dot(axis));
    std::sort(along.begin(), along.end());
    const double spread = along[along.size() * 9 / 10] - along[along.size() / 10];
    const double diagonal = std::hypot(length, std::max(0.2, d.footprint_width_m));
    if (spread > 1.5 * diagonal) return std::nullopt;
  }
  if (d.object_class == ObjectClass::kChair) {
    std::vector<Eigen::Vector2d> back, seat;
    for (const auto& p : points) {
      (p.z() > 0.65 * height ? back : seat).push_back(p.head<2>());
    }
    if (back.size() < 15 || seat.size() < 15) return std::nullopt;
    Eigen::Vector2d back_mean;
    const Eigen::Vector2d along = principalAxis(back, back_mean);
    Eigen::Vector2d normal(-along.y(), along.x());
    Eigen::Vector2d seat_mean = Eigen::Vector2d::Zero();
    for (const auto& p : seat) seat_mean += p;
    seat_mean /= static_cast<double>(seat.size());
    if ((seat_mean - back_mean).dot(normal) < 0.0) normal = -normal;
    const Eigen::Vector2d back_middle = back_mean + along * extentMiddle(back, back_mean, along);
    const Eigen::Vector2d centre = back_middle + normal * (0.5 * length);

    pose.x_m = centre.x();
    pose.y_m = centre.y();
    pose.theta_rad = std::atan2(normal.y(), normal.x());
    return pose;
  }
  std::vector<Eigen::Vector2d> top;
  for (const auto& p : points) {
    if (p.z() > 0.8 * height) top.push_back(p.head<2>());
  }
  if (top.size() < 30) return std::nullopt;
  Eigen::Vector2d mean;
  const Eigen::Vector2d axis = principalAxis(top, mean);
  const Eigen::Vector2d other(-axis.y(), axis.x());
  const Eigen::Vector2d centre =
      mean + axis * extentMiddle(top, mean, axis) + other * extentMiddle(top, mean, other);
  pose.x_m = centre.x();
  pose.y_m = centre.y();
  pose.theta_rad = std::atan2(axis.y(), axis.x());
  return pose;
}

}  // namespace rfid_stereo_nav::core
