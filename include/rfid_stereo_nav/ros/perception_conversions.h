// The perception nodelet's ROS side: camera calibration and images in, detections out. Every
// check of the input returns what is wrong as a sentence naming the field, so the nodelet can
// warn and skip the frame instead of handing core something it would reject or misread.
#pragma once

#include "rfid_stereo_nav/core/perception/perception_pipeline.h"
#include "rfid_stereo_nav/core/perception/search_region.h"

#include <geometry_msgs/PolygonStamped.h>
#include <image_geometry/stereo_camera_model.h>
#include <rfid_stereo_nav/DetectedObjectArray.h>
#include <rfid_stereo_nav/TagEstimate.h>
#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <visualization_msgs/MarkerArray.h>

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace rfid_stereo_nav
{

/// The rectified stereo geometry of a left/right CameraInfo pair.
struct StereoCalibration
{
  core::PinholeCamera camera;  ///< the rectified left camera, from the left P [px]
  double baseline_m = 0.0;     ///< from the right P: Tx = P[3] = -fx * baseline [m]
  cv::Size size;               ///< image size both infos give [px]
  /// D non-zero or R not identity: the images must be rectified with the infos first.
  bool needs_rectification = false;
};

/**
 * The calibration of @p left and @p right, or "" and @p out filled. Otherwise a sentence
 * naming the problem: missing size, non-finite values, fx or fy of K or P not positive, K
 * and P disagreeing for an unrectified-looking (D = 0, R = I) camera, the two sizes
 * differing, the right P without a baseline (P[3] = 0) or with the wrong sign, focal lengths
 * of the two P differing.
 */
std::string stereoCalibrationFromInfo(const sensor_msgs::CameraInfo& left,
                                      const sensor_msgs::CameraInfo& right, StereoCalibration& out);

/// "" when @p image has @p info's size, else a sentence naming both sizes and @p which.
std::string checkImageSize(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                           const std::string& which);

/**
 * @p image as 8-bit BGR (copied or converted by cv_bridge), or "" and @p bgr filled.
 * Accepts bgr8, rgb8 and mono8; any other encoding is refused with a sentence naming it.
 */
std::string imageToBgr(const sensor_msgs::Image& image, cv::Mat& bgr);

/// Rectifies raw stereo images with image_geometry, for cameras whose CameraInfo says they
/// are not rectified yet (StereoCalibration::needs_rectification).
class StereoRectifier
{
 public:
  /// Takes the pair's calibration; returns "" or why image_geometry refused it.
  std::string configure(const sensor_msgs::CameraInfo& left, const sensor_msgs::CameraInfo& right);
  /// Rectifies both images (BGR, the infos' size) in place.
  void rectify(cv::Mat& left, cv::Mat& right) const;

 private:
  image_geometry::StereoCameraModel model_;
};

/// True when a frame at @p stamp comes sooner after the last one processed (@p last; zero:
/// none yet) than @p max_rate_hz [Hz] allows. A stamp that goes back (a bag played again) is
/// processed.
bool aboveRateCap(const ros::Time& stamp, const ros::Time& last, double max_rate_hz);

/**
 * One synchronised stereo message set as a rectified BGR pair (@p left, @p right) and its
 * calibration, or a sentence saying why not (bad infos, image sizes or encodings, a calibration
 * image_geometry refuses). @p rectifier keeps its maps between calls.
 */
std::string stereoPairFromMsgs(const sensor_msgs::Image& left_image,
                               const sensor_msgs::CameraInfo& left_info,
                               const sensor_msgs::Image& right_image,
                               const sensor_msgs::CameraInfo& right_info,
                               StereoRectifier& rectifier, StereoCalibration& calib, cv::Mat& left,
                               cv::Mat& right);

/// What the nodelet knows of a tag from rfid/tag_estimates and the tag's memory, at @p now.
core::KnownTag toKnownTag(const TagEstimate& estimate, const core::TagDescription& description,
                          const ros::Time& now);

/// The message of @p detection, map frame (see msg/DetectedObject.msg for every field).
DetectedObject toMsg(const core::ObstacleDetection& detection);
/// All of @p detections in one array stamped @p stamp in @p frame_id (the map frame).
DetectedObjectArray toMsg(const std::vector<core::ObstacleDetection>& detections,
                          const ros::Time& stamp, const std::string& frame_id);

/// @p polygon (core::peopleSearched, map frame) stamped @p stamp in @p frame_id.
geometry_msgs::PolygonStamped toPolygonMsg(const std::vector<Eigen::Vector2d>& polygon,
                                           const ros::Time& stamp, const std::string& frame_id);

/**
 * Markers of the detections in @p frame, namespace "perception": per object a cylinder of
 * radius r + r_err (translucent) and of radius r (solid) at the fused position, as high as
 * the object, and a text label. The first marker deletes the previous frame's.
 */
visualization_msgs::MarkerArray toMarkers(const DetectedObjectArray& objects);

/**
 * The left image with the result drawn (BGR): each tag's ROI (yellow: looked at, grey: why
 * not, labelled with the outcome), the stereo region (blue), chosen blobs (green) and the
 * detection's range and r_err.
 */
cv::Mat drawDebugImage(const cv::Mat& left_bgr, const core::PerceptionResult& result);

}  // namespace rfid_stereo_nav
