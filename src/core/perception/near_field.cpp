#include "rfid_stereo_nav/core/perception/near_field.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace rfid_stereo_nav::core
{
namespace
{

StereoMatcherParams matcherParams(const NearFieldParams& p)
{
  StereoMatcherParams m;
  m.num_disparities = p.num_disparities;
  // The defaults fill holes over 40 px of the full-size pair; the same share of the shrunk one.
  m.fill_holes_max_px = std::max(1, m.fill_holes_max_px / std::max(1, p.downscale));
  return m;
}

}  // namespace

void NearFieldParams::validate() const
{
  if (downscale < 1) throw ConfigError("near_field downscale must be >= 1");
  if (num_disparities <= 0 || num_disparities % 16 != 0)
    throw ConfigError("near_field num_disparities must be a positive multiple of 16");
  if (!(half_width_m > 0.0)) throw ConfigError("near_field half_width_m must be > 0");
  if (!(min_height_m >= 0.0 && max_height_m > min_height_m))
    throw ConfigError("near_field heights: need 0 <= min_height_m < max_height_m");
  if (!(max_range_m > 0.0)) throw ConfigError("near_field max_range_m must be > 0");
  if (min_points < 1) throw ConfigError("near_field min_points must be >= 1");
}

NearField::NearField(const NearFieldParams& params)
    : params_((params.validate(), params)), matcher_(matcherParams(params))
{}

NearFieldReading NearField::measure(const cv::Mat& left, const cv::Mat& right,
                                    const PinholeCamera& camera, double baseline_m,
                                    const Eigen::Isometry3d& optical_in_base,
                                    const std::function<bool(const Eigen::Vector3d&)>& known) const
{
  if (left.empty() || left.size() != right.size() || left.type() != right.type())
    throw std::invalid_argument("near field: the two images differ in size or type, or are empty");
  if (!(camera.fx > 0.0 && camera.fy > 0.0) || !(baseline_m > 0.0))
    throw std::invalid_argument("near field: the focal lengths and the baseline must be > 0");
  const int ds = params_.downscale;
  const double s = 1.0 / ds;
  // Matching leaves the left num_disparities columns without a full search, and at 160
  // columns that would blind the near field to the robot's left ahead. Both images get that
  // many black columns on the left (the shrunk images are written beside them, not copied
  // there); what the right camera sees is then matched in every column, and the black is
  // taken away again.
  const int pad = params_.num_disparities;
  const cv::Size shrunk(left.cols / ds, left.rows / ds);
  cv::Mat l = cv::Mat::zeros(shrunk.height, shrunk.width + pad, left.type());
  cv::Mat r = cv::Mat::zeros(l.size(), l.type());
  const cv::Rect image(pad, 0, shrunk.width, shrunk.height);
  cv::Mat l_image = l(image), r_image = r(image);
  cv::resize(left, l_image, shrunk, 0, 0, cv::INTER_AREA);
  cv::resize(right, r_image, shrunk, 0, 0, cv::INTER_AREA);
  const cv::Mat disparity = matcher_.compute(l, r)(image);
  // The shrunk camera: pixel centres move with the scale.
  const double fx = camera.fx * s, fy = camera.fy * s;
  const double cx = (camera.cx + 0.5) * s - 0.5, cy = (camera.cy + 0.5) * s - 0.5;
  std::vector<double> ahead;
  for (int v = 0; v < disparity.rows; ++v) {
    const float* row = disparity.ptr<float>(v);
    for (int u = 0; u < disparity.cols; ++u) {
      const double d = row[u];
      if (!(d > 0.0)) continue;  // NaN: no match
      const double z = fx * baseline_m / d;
      const Eigen::Vector3d p =
          optical_in_base * Eigen::Vector3d((u - cx) / fx * z, (v - cy) / fy * z, z);
      if (p.x() <= 0.0 || p.x() > params_.max_range_m || std::abs(p.y()) > params_.half_width_m ||
          p.z() < params_.min_height_m || p.z() > params_.max_height_m)
        continue;
      if (known && known(p)) continue;
      ahead.push_back(p.x());
    }
  }
  NearFieldReading reading;
  reading.points = static_cast<int>(ahead.size());
  if (reading.points < params_.min_points) {
    reading.ahead_m = std::numeric_limits<double>::infinity();
    return reading;
  }
  const auto nth = ahead.begin() + (params_.min_points - 1);
  std::nth_element(ahead.begin(), nth, ahead.end());
  reading.ahead_m = *nth;
  return reading;
}

}  // namespace rfid_stereo_nav::core
