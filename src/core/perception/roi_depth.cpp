#include "rfid_stereo_nav/core/perception/roi_depth.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rfid_stereo_nav::core
{

PinholeCamera scaledCamera(const PinholeCamera& camera, int downscale)
{
  const double s = 1.0 / downscale;
  return PinholeCamera{camera.fx * s, camera.fy * s, (camera.cx + 0.5) * s - 0.5,
                       (camera.cy + 0.5) * s - 0.5};
}

cv::Rect scaledRoi(const cv::Rect& roi, int downscale)
{
  if (roi.empty()) return {};
  const int x0 = roi.x / downscale, y0 = roi.y / downscale;
  const int x1 = (roi.x + roi.width + downscale - 1) / downscale;
  const int y1 = (roi.y + roi.height + downscale - 1) / downscale;
  return cv::Rect(x0, y0, x1 - x0, y1 - y0);
}

RoiDepth depthInRoi(const cv::Mat& left, const cv::Mat& right, const cv::Rect& roi,
                    const PinholeCamera& camera, double baseline_m, const DisparityRange& range,
                    const StereoMatcherParams& matcher, int downscale)
{
  if (downscale != 1 && downscale != 2 && downscale != 4)
    throw std::invalid_argument("depthInRoi: downscale must be 1, 2 or 4");
  RoiDepth out;
  out.downscale = downscale;
  out.camera = scaledCamera(camera, downscale);
  StereoMatcherParams p = matcher;
  p.min_disparity = range.min_disparity / downscale;
  // The shrunk search still a multiple of 16, at least 16, covering the range.
  const int top = (range.min_disparity + range.num_disparities + downscale - 1) / downscale;
  p.num_disparities = std::max(16, (top - p.min_disparity + 15) / 16 * 16);
  cv::Mat l = left, r = right;
  if (downscale > 1) {
    cv::resize(left, l, cv::Size(), 1.0 / downscale, 1.0 / downscale, cv::INTER_AREA);
    cv::resize(right, r, cv::Size(), 1.0 / downscale, 1.0 / downscale, cv::INTER_AREA);
  }
  out.roi = scaledRoi(roi, downscale) & cv::Rect(0, 0, l.cols, l.rows);
  // A region reaching very near the camera asks for disparities the image is too narrow to
  // search: search what fits; nearer points get no depth (NaN), as outside the region.
  const int room = l.cols - p.block_size - 1 - p.min_disparity;
  if (room < 16) {
    out.depth_m = cv::Mat(l.size(), CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
    return out;
  }
  p.num_disparities = std::min(p.num_disparities, room / 16 * 16);
  const cv::Mat disparity = StereoMatcher(p).computeInRoi(l, r, out.roi);
  out.depth_m = depthFromDisparity(disparity, out.camera.fx, baseline_m);
  return out;
}

cv::Mat falseColourDepth(const cv::Mat& depth_m, double max_range_m)
{
  cv::Mat grey, coloured;
  depth_m.convertTo(grey, CV_8UC1, 255.0 / max_range_m);
  cv::applyColorMap(grey, coloured, cv::COLORMAP_JET);
  // x == x is false only for NaN (cv::compare's != is not true for NaN).
  coloured.setTo(cv::Scalar(0, 0, 0), ~(depth_m == depth_m));
  return coloured;
}

}  // namespace rfid_stereo_nav::core
