// Where a segmented obstacle stands, from its blob's 3-D points (the paper's section 4): the
// position (x, y) and orientation theta of its footprint on the floor, using the footprint and
// height written in its tag's memory. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/perception/colour_blobs.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <optional>
#include <vector>

namespace rfid_stereo_nav::core
{

/// Pinhole intrinsics of the rectified left camera [px].
struct PinholeCamera
{
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;
};

struct ObstaclePose
{
  double x_m = 0.0, y_m = 0.0;  ///< centre of the footprint, in the planar frame
  double theta_rad = 0.0;       ///< the object's x axis (a chair: from its back to its front)
  int points = 0;               ///< 3-D points used
  double range_m = 0.0;         ///< median distance of the points from the camera
};

/**
 * Of @p blobs, the one whose size at its measured depth (median of @p depth_m over its pixels)
 * best matches the tag's object: width against the footprint's diagonal, height against its
 * height, each within a factor of 2 (the object may be seen from any side and partly cut by
 * the region). Nothing when no blob fits or none has depth.
 */
std::optional<std::size_t> pickBlobBySize(const std::vector<ColourBlob>& blobs,
                                          const cv::Mat& depth_m, const PinholeCamera& camera,
                                          const TagDescription& description);

/**
 * The pose of the object of @p blob in the frame @p camera_in_frame maps the left optical frame
 * into (z up, floor at z = 0: base_link or map). @p depth_m is CV_32FC1 along the optical axis
 * (NaN: none). Chairs: the points above 65 % of the height are the back, a vertical plank at
 * the rear edge; its line gives theta (the normal towards the seat's points) and the centre
 * lies half a footprint length in front of it. Other objects: the top's points, their
 * principal axis (theta modulo pi) and the middle of their extent. Nothing when fewer than 30
 * points have depth, when they spread over the floor farther than 1.5 footprint diagonals
 * (10th-90th percentile: a wall of the object's colour), or the shape cannot be fitted.
 */
std::optional<ObstaclePose> estimateObstaclePose(const ColourBlob& blob, const cv::Mat& depth_m,
                                                 const PinholeCamera& camera,
                                                 const Eigen::Isometry3d& camera_in_frame,
                                                 const TagDescription& description);

}  // namespace rfid_stereo_nav::core
