// Depth inside a region of interest, optionally at a reduced resolution: the people detector
// needs only a depth histogram and silhouettes, which half the resolution gives at a quarter of
// the pixels and half the disparities. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/perception/obstacle_pose.h"
#include "rfid_stereo_nav/core/perception/region_of_interest.h"
#include "rfid_stereo_nav/core/perception/stereo_matcher.h"

#include <opencv2/core.hpp>

namespace rfid_stereo_nav::core
{

/// A depth image and the camera that sees it (both at the reduced resolution).
struct RoiDepth
{
  cv::Mat depth_m;       ///< CV_32FC1 along the optical axis [m], NaN outside roi / unknown
  PinholeCamera camera;  ///< intrinsics at this resolution [px]
  cv::Rect roi;          ///< the region at this resolution [px]
  int downscale = 1;     ///< full-resolution pixels per pixel here
};

/// @p camera's intrinsics for images shrunk by @p downscale (pixel centres kept).
PinholeCamera scaledCamera(const PinholeCamera& camera, int downscale);
/// @p roi of a full image in pixels of one shrunk by @p downscale (rounded outwards).
cv::Rect scaledRoi(const cv::Rect& roi, int downscale);

/**
 * Depth inside @p roi of the rectified pair @p left / @p right (full resolution, BGR or grey),
 * searching @p range (full-resolution disparities) with @p matcher's other settings, on the
 * pair shrunk by @p downscale (1, 2 or 4; area averaging). Throws std::invalid_argument for a
 * downscale out of range, and as StereoMatcher does for bad images.
 */
RoiDepth depthInRoi(const cv::Mat& left, const cv::Mat& right, const cv::Rect& roi,
                    const PinholeCamera& camera, double baseline_m, const DisparityRange& range,
                    const StereoMatcherParams& matcher, int downscale);

/// @p depth_m (CV_32FC1 [m]) as a BGR picture: 0 to @p max_range_m in false colour (jet),
/// black where there is no estimate. For debug images.
cv::Mat falseColourDepth(const cv::Mat& depth_m, double max_range_m);

}  // namespace rfid_stereo_nav::core
