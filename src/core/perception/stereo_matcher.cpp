#include "rfid_stereo_nav/core/perception/stereo_matcher.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace rfid_stereo_nav::core
{

namespace
{

constexpr float kNoDisparity = std::numeric_limits<float>::quiet_NaN();

/// Pixels beyond half a window that a result still depends on: the x-Sobel pre-filter (SGBM)
/// or the normalized-response pre-filter of 9 pixels (BM).
int prefilterRadius(StereoMatcherParams::Algorithm a)
{
  return a == StereoMatcherParams::Algorithm::kBm ? 5 : 2;
}

}  // namespace

void StereoMatcherParams::validate() const
{
  if (num_disparities <= 0 || num_disparities % 16 != 0)
    throw ConfigError("stereo matcher: num_disparities must be a positive multiple of 16");
  const int min_block = algorithm == Algorithm::kBm ? 5 : 1;
  if (block_size < min_block || block_size > 51 || block_size % 2 == 0)
    throw ConfigError("stereo matcher: block_size must be odd, " + std::to_string(min_block) +
                      " to 51");
  if (p1_per_pixel <= 0 || p2_per_pixel <= p1_per_pixel)
    throw ConfigError("stereo matcher: need 0 < p1_per_pixel < p2_per_pixel");
  if (uniqueness_ratio < 0 || uniqueness_ratio > 100)
    throw ConfigError("stereo matcher: uniqueness_ratio must be 0-100 [%]");
  if (fill_holes_max_px < 0) throw ConfigError("stereo matcher: fill_holes_max_px must be >= 0");
  if (median_px != 0 && median_px != 3 && median_px != 5)
    throw ConfigError("stereo matcher: median_px must be 0, 3 or 5");
}

StereoMatcherParams::Algorithm stereoAlgorithmFromString(const std::string& name)
{
  if (name == "sgbm") return StereoMatcherParams::Algorithm::kSgbm;
  if (name == "bm") return StereoMatcherParams::Algorithm::kBm;
  throw ConfigError("stereo matcher: algorithm '" + name + "' is not sgbm or bm");
}

cv::Mat depthFromDisparity(const cv::Mat& disparity, double focal_px, double baseline_m,
                           double doffs_px)
{
  cv::Mat depth(disparity.size(), CV_32FC1);
  for (int y = 0; y < depth.rows; ++y) {
    const auto* d = disparity.ptr<float>(y);
    auto* z = depth.ptr<float>(y);
    for (int x = 0; x < depth.cols; ++x) {
      const double shifted = static_cast<double>(d[x]) + doffs_px;
      z[x] = std::isfinite(d[x]) && shifted > 0.0
                 ? static_cast<float>(focal_px * baseline_m / shifted)
                 : kNoDisparity;
    }
  }
  return depth;
}

StereoMatcher::StereoMatcher(const StereoMatcherParams& params) : params_(params)
{
  params_.validate();
}

cv::Mat StereoMatcher::match(const cv::Mat& left, const cv::Mat& right) const
{
  const StereoMatcherParams& p = params_;
  cv::Mat fixed;
  if (p.algorithm == StereoMatcherParams::Algorithm::kSgbm) {
    const int area = left.channels() * p.block_size * p.block_size;
    // No speckle filter: its regions reach beyond any region of interest.
    auto sgbm = cv::StereoSGBM::create(p.min_disparity, p.num_disparities, p.block_size,
                                       p.p1_per_pixel * area, p.p2_per_pixel * area,
                                       p.max_left_right_diff_px, 63, p.uniqueness_ratio, 0, 0,
                                       cv::StereoSGBM::MODE_SGBM);
    sgbm->compute(left, right, fixed);
  } else {
    cv::Mat l = left, r = right;
    if (left.channels() == 3) {
      cv::cvtColor(left, l, cv::COLOR_BGR2GRAY);
      cv::cvtColor(right, r, cv::COLOR_BGR2GRAY);
    }
    auto bm = cv::StereoBM::create(p.num_disparities, p.block_size);
    bm->setMinDisparity(p.min_disparity);
    bm->setUniquenessRatio(p.uniqueness_ratio);
    bm->setDisp12MaxDiff(p.max_left_right_diff_px);
    bm->setSpeckleWindowSize(0);
    bm->compute(l, r, fixed);
  }
  // Fixed point with 4 fractional bits; anything below min_disparity means "none".
  cv::Mat disparity(fixed.size(), CV_32FC1);
  for (int y = 0; y < fixed.rows; ++y) {
    const auto* in = fixed.ptr<std::int16_t>(y);
    auto* out = disparity.ptr<float>(y);
    for (int x = 0; x < fixed.cols; ++x) {
      out[x] = in[x] < p.min_disparity * 16 ? kNoDisparity : static_cast<float>(in[x]) / 16.0f;
    }
  }
  return disparity;
}

void StereoMatcher::postFilter(cv::Mat& disparity, int x_begin, int x_end) const
{
  fillHoles(disparity, x_begin, x_end);
  if (params_.median_px == 0) return;
  // cv::medianBlur knows no NaN: run it on a copy where "none" is -1, then restore.
  cv::Mat m = disparity.clone();
  cv::patchNaNs(m, -1.0);
  cv::Mat filtered;
  cv::medianBlur(m, filtered, params_.median_px);
  for (int y = 0; y < disparity.rows; ++y) {
    auto* out = disparity.ptr<float>(y);
    const auto* f = filtered.ptr<float>(y);
    for (int x = x_begin; x < x_end; ++x) {
      if (!std::isnan(out[x])) out[x] = f[x] < 0.0f ? kNoDisparity : f[x];
    }
  }
}

void StereoMatcher::fillHoles(cv::Mat& disparity, int x_begin, int x_end) const
{
  const int reach = params_.fill_holes_max_px;
  if (reach == 0) return;
  const cv::Mat raw = disparity.clone();
  for (int y = 0; y < raw.rows; ++y) {
    const auto* in = raw.ptr<float>(y);
    auto* out = disparity.ptr<float>(y);
    for (int x = x_begin; x < x_end; ++x) {
      if (!std::isnan(in[x])) continue;
      float best = kNoDisparity;
      for (int dx = 1; dx <= reach && x - dx >= 0; ++dx) {
        if (!std::isnan(in[x - dx])) {
          best = in[x - dx];
          break;
        }
      }
      for (int dx = 1; dx <= reach && x + dx < raw.cols; ++dx) {
        if (!std::isnan(in[x + dx])) {
          best = std::isnan(best) ? in[x + dx] : std::min(best, in[x + dx]);
          break;
        }
      }
      out[x] = best;
    }
  }
}

namespace
{

void checkPair(const cv::Mat& left, const cv::Mat& right, const StereoMatcherParams& p)
{
  if (left.empty() || left.size() != right.size() || left.type() != right.type())
    throw std::invalid_argument("stereo matcher: left and right must have the same size and type");
  if (left.type() != CV_8UC1 && left.type() != CV_8UC3)
    throw std::invalid_argument("stereo matcher: images must be 8-bit grey or BGR");
  if (left.cols <= p.min_disparity + p.num_disparities + p.block_size || left.rows < p.block_size)
    throw std::invalid_argument("stereo matcher: images too small for the disparity search");
}

}  // namespace

cv::Mat StereoMatcher::compute(const cv::Mat& left, const cv::Mat& right) const
{
  checkPair(left, right, params_);
  cv::Mat d = match(left, right);
  postFilter(d, 0, d.cols);
  return d;
}

cv::Rect StereoMatcher::supportOf(const cv::Rect& roi, const cv::Size& size) const
{
  const cv::Rect r = roi & cv::Rect(0, 0, size.width, size.height);
  if (r.empty()) return {};
  const int margin =
      params_.block_size / 2 + prefilterRadius(params_.algorithm) + params_.median_px / 2;
  if (params_.algorithm == StereoMatcherParams::Algorithm::kSgbm) {
    // Whole rows (the horizontal paths), from the top (the paths from above).
    const int bottom = std::min(size.height, r.y + r.height + margin);
    return cv::Rect(0, 0, size.width, bottom);
  }
  // The hole filling reads raw matches up to fill_holes_max_px beyond the region, each of
  // which needs the search range and a window to its left.
  const int left_reach =
      params_.min_disparity + params_.num_disparities + 2 * margin + params_.fill_holes_max_px;
  const int x0 = std::max(0, r.x - left_reach);
  const int x1 = std::min(size.width, r.x + r.width + 2 * margin + params_.fill_holes_max_px);
  const int y0 = std::max(0, r.y - margin);
  const int y1 = std::min(size.height, r.y + r.height + margin);
  return cv::Rect(x0, y0, x1 - x0, y1 - y0);
}

cv::Mat StereoMatcher::computeInRoi(const cv::Mat& left, const cv::Mat& right,
                                    const cv::Rect& roi) const
{
  checkPair(left, right, params_);
  cv::Mat out(left.size(), CV_32FC1, cv::Scalar(kNoDisparity));
  const cv::Rect r = roi & cv::Rect(0, 0, left.cols, left.rows);
  if (r.empty()) return out;
  const cv::Rect s = supportOf(r, left.size());
  // A crop at the image's left edge keeps its columns; elsewhere the search needs room on the
  // left of the support, which supportOf() gave it.
  cv::Mat d = match(left(s), right(s));
  // Filtered around the region too: the median there reads the filled neighbours.
  const int around = params_.fill_holes_max_px + params_.median_px / 2;
  const int fx0 = std::max(0, r.x - s.x - around);
  const int fx1 = std::min(d.cols, r.x - s.x + r.width + around);
  postFilter(d, fx0, fx1);
  d(cv::Rect(r.x - s.x, r.y - s.y, r.width, r.height)).copyTo(out(r));
  return out;
}

}  // namespace rfid_stereo_nav::core
