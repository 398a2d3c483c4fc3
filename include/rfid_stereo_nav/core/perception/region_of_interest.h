// Where in the left image to look for a tagged object (the paper's section 4): its posterior's
// credible region on the floor, grown by the object's radius and raised to its height (both
// from the tag's memory), projected through the camera. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/perception/obstacle_pose.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <vector>

namespace rfid_stereo_nav::core
{

/**
 * The image rectangle, clipped to @p image_size, that holds every point of the boxes of
 * @p radius_m [m] around the floor points @p region_map (map frame: the credible region's
 * cells, or its corners) from z = 0 to @p height_m, seen from the left optical frame
 * @p optical_in_map, grown by @p margin_px. Corners less than 0.1 m in front of the camera are
 * left out (an object that close fills the view anyway); empty when nothing is in front of the
 * camera or the rectangle misses the image: then there is nothing to process.
 */
cv::Rect regionOfInterest(const std::vector<Eigen::Vector2d>& region_map, double radius_m,
                          double height_m, const Eigen::Isometry3d& optical_in_map,
                          const PinholeCamera& camera, const cv::Size& image_size, int margin_px);

/// A disparity search range [px]: min_disparity and num_disparities as StereoMatcherParams
/// takes them.
struct DisparityRange
{
  int min_disparity = 0;
  int num_disparities = 16;
};

/**
 * The disparities the object can have (the same boxes as regionOfInterest(), their depths
 * along the optical axis turned into focal_px * baseline_m / z), widened by @p margin_px and
 * rounded out to a multiple of 16, at most @p max_num_disparities. The object's own disparity
 * range is much narrower than the whole scene's: searching only it is the main saving of the
 * region of interest. Nothing in front of the camera gives the full range from 0.
 */
DisparityRange disparityRangeFor(const std::vector<Eigen::Vector2d>& region_map, double radius_m,
                                 double height_m, const Eigen::Isometry3d& optical_in_map,
                                 double focal_px, double baseline_m, int margin_px,
                                 int max_num_disparities);

}  // namespace rfid_stereo_nav::core
