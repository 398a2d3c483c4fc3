// Disparity from a rectified stereo pair with OpenCV's semi-global (or block) matching, on the
// whole frame or only where a region of interest needs it, with the same result inside the
// region either way. ROS-free.
#pragma once

#include <opencv2/core.hpp>

#include <string>

namespace rfid_stereo_nav::core
{

/// The defaults are the post-filtered SGBM (block 3, uniqueness 20 %, hole filling over 40 px,
/// a 5 x 5 median); plain SGBM is uniqueness 10, no filling, no median. How they were chosen
/// and what they measure: docs/perception.md, docs/evaluation.md (scripts/eval stereo).
struct StereoMatcherParams
{
  enum class Algorithm
  {
    kSgbm,  ///< cv::StereoSGBM, 5 paths (MODE_SGBM)
    kBm,    ///< cv::StereoBM (grey images)
  };
  Algorithm algorithm = Algorithm::kSgbm;
  int min_disparity = 0;     ///< [px]
  int num_disparities = 64;  ///< search range [px], a positive multiple of 16
  int block_size = 3;        ///< matching window side [px], odd
  /// Smoothness penalties P1 = p1_per_pixel * channels * block_size^2, P2 likewise (SGBM).
  int p1_per_pixel = 8;
  int p2_per_pixel = 32;
  /// A best match must beat the second best by this much [%]; high values reject ambiguous
  /// matches, which the hole filling then replaces from their neighbours.
  int uniqueness_ratio = 20;
  /// Left-right consistency: largest difference between the left and the right disparity
  /// [px]; negative switches the check off.
  int max_left_right_diff_px = 1;
  /// Fill each pixel without an estimate from the nearer-in-depth (smaller) of its row's
  /// nearest valid neighbours to the left and right, when both lie within this many pixels
  /// (0 = no filling). Occlusions lie behind the occluder, hence the smaller disparity.
  int fill_holes_max_px = 40;
  /// Median filter of the (filled) disparity over this window side [px] (0 = none; 3 or 5):
  /// removes isolated wrong matches.
  int median_px = 5;

  /// Throws ConfigError naming the bad field.
  void validate() const;
};

class StereoMatcher
{
 public:
  /// Throws ConfigError for bad params.
  explicit StereoMatcher(const StereoMatcherParams& params);

  /**
   * Disparity of every pixel of @p left (CV_8UC1 or CV_8UC3, the same size and type as
   * @p right): CV_32FC1 [px], subpixel, NaN where there is no estimate. Throws
   * std::invalid_argument for images that do not match or are too small for the search.
   */
  cv::Mat compute(const cv::Mat& left, const cv::Mat& right) const;

  /**
   * The same as compute() inside @p roi (clipped to the image; empty: nothing computed, an
   * all-NaN result), NaN outside, computing only what the region needs: SGBM aggregates
   * along paths that come from the left, the right and above, so it needs the image from the
   * top row down to the region's bottom plus half a window; BM needs the region's rows plus
   * half a window and its columns plus the search range. Exact for SGBM; for BM exact except
   * in the image's last rows, where OpenCV's split of the rows into stripes (which depends on
   * the height of what it is given) moves subpixel values by 1/16 px.
   */
  cv::Mat computeInRoi(const cv::Mat& left, const cv::Mat& right, const cv::Rect& roi) const;

  /// The part of the frame computeInRoi() processes for @p roi in an image of @p size.
  cv::Rect supportOf(const cv::Rect& roi, const cv::Size& size) const;

  const StereoMatcherParams& params() const { return params_; }

 private:
  cv::Mat match(const cv::Mat& left, const cv::Mat& right) const;
  /// Hole filling, then the median, on columns [x_begin, x_end).
  void postFilter(cv::Mat& disparity, int x_begin, int x_end) const;
  void fillHoles(cv::Mat& disparity, int x_begin, int x_end) const;

  StereoMatcherParams params_;
};

/// Depth along the optical axis [m] of a disparity map [px]: focal_px * baseline_m /
/// (d + doffs_px); NaN where the disparity is NaN or d + doffs_px <= 0.
cv::Mat depthFromDisparity(const cv::Mat& disparity, double focal_px, double baseline_m,
                           double doffs_px = 0.0);

/// Parses "sgbm" or "bm"; throws ConfigError otherwise.
StereoMatcherParams::Algorithm stereoAlgorithmFromString(const std::string& name);

}  // namespace rfid_stereo_nav::core
