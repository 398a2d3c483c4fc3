// Disparity maps in files (PFM) and their comparison with ground truth (the Middlebury bad-2.0
// figure). ROS-free.
#pragma once

#include <opencv2/core.hpp>

#include <string>

namespace rfid_stereo_nav::core
{

/// Writes @p image (CV_32FC1) as a greyscale PFM (little-endian, rows bottom-up, as the format
/// says). Throws std::runtime_error when the file cannot be written.
void writePfm(const std::string& path, const cv::Mat& image);
/// Reads a greyscale PFM into CV_32FC1. Throws std::runtime_error naming the file when it is
/// missing, not a greyscale PFM, or short.
cv::Mat readPfm(const std::string& path);

struct DisparityScore
{
  int evaluable = 0;             ///< pixels with a finite truth, x - d_true >= 0 and x >= skip
  double bad_fraction = 0.0;     ///< of those: no estimate, or off by more than the threshold
  double density = 0.0;          ///< of those: with an estimate
  double median_error_px = 0.0;  ///< over evaluable pixels with an estimate
};

/**
 * Scores @p estimate against @p truth (both CV_32FC1 [px], non-finite = none). A pixel is
 * evaluable when its truth is finite, x - truth >= 0 and x >= @p skip_left_px (the columns
 * where the search has no room); it is bad when it has no estimate or |estimate - truth| >
 * @p threshold_px. Throws std::invalid_argument for sizes that differ.
 */
DisparityScore scoreDisparity(const cv::Mat& estimate, const cv::Mat& truth, double threshold_px,
                              int skip_left_px);

}  // namespace rfid_stereo_nav::core
