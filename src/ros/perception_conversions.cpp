#include "rfid_stereo_nav/ros/perception_conversions.h"

#include "rfid_stereo_nav/ros/conversions.h"

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rfid_stereo_nav
{
namespace
{

template <class Array>
bool allFinite(const Array& a)
{
  return std::all_of(a.begin(), a.end(), [](double v) { return std::isfinite(v); });
}

bool isRectified(const sensor_msgs::CameraInfo& info)
{
  const bool no_distortion =
      std::all_of(info.D.begin(), info.D.end(), [](double v) { return v == 0.0; });
  const bool identity_r = info.R[0] == 1.0 && info.R[4] == 1.0 && info.R[8] == 1.0 &&
                          info.R[1] == 0.0 && info.R[2] == 0.0 && info.R[3] == 0.0 &&
                          info.R[5] == 0.0 && info.R[6] == 0.0 && info.R[7] == 0.0;
  // All zeros is how a driver says "no rectification set": treat as identity too.
  const bool zero_r = std::all_of(info.R.begin(), info.R.end(), [](double v) { return v == 0.0; });
  return no_distortion && (identity_r || zero_r);
}

std::string checkOne(const sensor_msgs::CameraInfo& info, const std::string& which)
{
  std::ostringstream why;
  if (info.width == 0 || info.height == 0) {
    why << which << " camera_info has no image size (width " << info.width << ", height "
        << info.height << ")";
  } else if (!allFinite(info.K) || !allFinite(info.P) || !allFinite(info.D) || !allFinite(info.R)) {
    why << which << " camera_info has non-finite values in K, D, R or P";
  } else if (!(info.K[0] > 0.0) || !(info.K[4] > 0.0)) {
    why << which << " camera_info K has fx " << info.K[0] << ", fy " << info.K[4]
        << " (must be > 0: not calibrated?)";
  } else if (!(info.P[0] > 0.0) || !(info.P[5] > 0.0)) {
    why << which << " camera_info P has fx " << info.P[0] << ", fy " << info.P[5]
        << " (must be > 0: not calibrated?)";
  } else if (isRectified(info)) {
    const double tol = 1e-3 * info.K[0];
    if (std::abs(info.K[0] - info.P[0]) > tol || std::abs(info.K[4] - info.P[5]) > tol ||
        std::abs(info.K[2] - info.P[2]) > tol || std::abs(info.K[5] - info.P[6]) > tol) {
      why << which << " camera_info K (fx " << info.K[0] << ", cx " << info.K[2] << ") and P (fx "
          << info.P[0] << ", cx " << info.P[2]
          << ") disagree although D = 0 and R = I say the images are rectified";
    }
  }
  return why.str();
}

}  // namespace

std::string stereoCalibrationFromInfo(const sensor_msgs::CameraInfo& left,
                                      const sensor_msgs::CameraInfo& right, StereoCalibration& out)
{
  for (const auto& [info, which] :
       {std::make_pair(&left, "left"), std::make_pair(&right, "right")}) {
    const std::string why = checkOne(*info, which);
    if (!why.empty()) return why;
  }
  std::ostringstream why;
  if (left.width != right.width || left.height != right.height) {
    why << "left and right camera_info sizes differ: " << left.width << "x" << left.height
        << " against " << right.width << "x" << right.height;
    return why.str();
  }
  if (std::abs(left.P[0] - right.P[0]) > 1e-3 * left.P[0]) {
    why << "left and right P have different focal lengths (" << left.P[0] << ", " << right.P[0]
        << "): not a rectified pair";
    return why.str();
  }
  const double baseline_m = -right.P[3] / right.P[0];
  if (right.P[3] == 0.0) {
    return "right camera_info P[3] is 0: no baseline (P[3] = Tx = -fx * baseline)";
  }
  if (!(baseline_m > 0.0)) {
    why << "right camera_info P[3] = " << right.P[3] << " gives a negative baseline " << baseline_m
        << " m (left and right swapped?)";
    return why.str();
  }
  out.camera = core::PinholeCamera{left.P[0], left.P[5], left.P[2], left.P[6]};
  out.baseline_m = baseline_m;
  out.size = cv::Size(static_cast<int>(left.width), static_cast<int>(left.height));
  out.needs_rectification = !isRectified(left) || !isRectified(right);
  return "";
}

std::string checkImageSize(const sensor_msgs::Image& image, const sensor_msgs::CameraInfo& info,
                           const std::string& which)
{
  if (image.width == info.width && image.height == info.height) return "";
  std::ostringstream why;
  why << which << " image is " << image.width << "x" << image.height << " but its camera_info says "
      << info.width << "x" << info.height;
  return why.str();
}

std::string imageToBgr(const sensor_msgs::Image& image, cv::Mat& bgr)
{
  namespace enc = sensor_msgs::image_encodings;
  if (image.encoding != enc::BGR8 && image.encoding != enc::RGB8 && image.encoding != enc::MONO8) {
    return "image encoding '" + image.encoding + "' is not supported (bgr8, rgb8 or mono8)";
  }
  if (image.step < image.width * (image.encoding == enc::MONO8 ? 1u : 3u) ||
      image.data.size() < static_cast<std::size_t>(image.step) * image.height) {
    std::ostringstream why;
    why << "image data (" << image.data.size() << " bytes, step " << image.step
        << ") is too short for " << image.width << "x" << image.height << " " << image.encoding;
    return why.str();
  }
  try {
    bgr = cv_bridge::toCvCopy(image, enc::BGR8)->image;
  } catch (const std::exception& e) {
    return std::string("cv_bridge could not convert the image: ") + e.what();
  }
  return "";
}

std::string StereoRectifier::configure(const sensor_msgs::CameraInfo& left,
                                       const sensor_msgs::CameraInfo& right)
{
  try {
    model_.fromCameraInfo(left, right);
  } catch (const std::exception& e) {
    return std::string("image_geometry refused the camera_info pair: ") + e.what();
  }
  return "";
}

void StereoRectifier::rectify(cv::Mat& left, cv::Mat& right) const
{
  cv::Mat l, r;
  model_.left().rectifyImage(left, l, cv::INTER_LINEAR);
  model_.right().rectifyImage(right, r, cv::INTER_LINEAR);
  left = l;
  right = r;
}

bool aboveRateCap(const ros::Time& stamp, const ros::Time& last, double max_rate_hz)
{
  return !last.isZero() && stamp > last && (stamp - last).toSec() < 1.0 / max_rate_hz;
}

std::string stereoPairFromMsgs(const sensor_msgs::Image& left_image,
                               const sensor_msgs::CameraInfo& left_info,
                               const sensor_msgs::Image& right_image,
                               const sensor_msgs::CameraInfo& right_info,
                               StereoRectifier& rectifier, StereoCalibration& calib, cv::Mat& left,
                               cv::Mat& right)
{
  std::string why = stereoCalibrationFromInfo(left_info, right_info, calib);
  if (why.empty()) why = checkImageSize(left_image, left_info, "left");
  if (why.empty()) why = checkImageSize(right_image, right_info, "right");
  if (why.empty()) why = imageToBgr(left_image, left);
  if (why.empty()) why = imageToBgr(right_image, right);
  if (why.empty() && calib.needs_rectification) {
    why = rectifier.configure(left_info, right_info);
    if (why.empty()) rectifier.rectify(left, right);
  }
  return why;
}

core::KnownTag toKnownTag(const TagEstimate& e, const core::TagDescription& description,
                          const ros::Time& now)
{
  core::KnownTag k;
  k.tag_id = e.tag_id;
  k.description = description;
  k.posterior.mean_m = Eigen::Vector2d(e.pose.pose.position.x, e.pose.pose.position.y);
  const auto& c = e.pose.covariance;
  k.posterior.cov_m2 << c[0], c[1], c[6], c[7];
  k.area90_m2 = e.area90_m2;
  k.since_read_s = (now - e.last_seen).toSec();
  return k;
}

DetectedObject toMsg(const core::ObstacleDetection& d)
{
  DetectedObject m;
  m.tag_id = d.tag_id;
  m.object_class = static_cast<std::uint8_t>(d.object_class);
  const double var_theta = d.theta_sigma_rad * d.theta_sigma_rad;
  const auto planar = [var_theta](const core::PlanarGaussian& g) {
    return planarCovariance({g.cov_m2(0, 0), g.cov_m2(0, 1), 0.0, g.cov_m2(1, 0), g.cov_m2(1, 1),
                             0.0, 0.0, 0.0, var_theta});
  };
  m.pose.pose = toPoseMsg(d.fused.mean_m.x(), d.fused.mean_m.y(), d.pose.theta_rad);
  m.pose.covariance = planar(d.fused);
  m.stereo_pose.pose = toPoseMsg(d.stereo.mean_m.x(), d.stereo.mean_m.y(), d.pose.theta_rad);
  m.stereo_pose.covariance = planar(d.stereo);
  m.radius_m = static_cast<float>(d.radius_m);
  m.radius_err_m = static_cast<float>(d.radius_err_m);
  m.height_m = static_cast<float>(d.height_m);
  m.width_m = static_cast<float>(d.width_m);
  m.range_m = static_cast<float>(d.pose.range_m);
  m.bbox.x_offset = static_cast<std::uint32_t>(std::max(0, d.bbox.x));
  m.bbox.y_offset = static_cast<std::uint32_t>(std::max(0, d.bbox.y));
  m.bbox.width = static_cast<std::uint32_t>(std::max(0, d.bbox.width));
  m.bbox.height = static_cast<std::uint32_t>(std::max(0, d.bbox.height));
  return m;
}

DetectedObjectArray toMsg(const std::vector<core::ObstacleDetection>& detections,
                          const ros::Time& stamp, const std::string& frame_id)
{
  DetectedObjectArray a;
  a.header.stamp = stamp;
  a.header.frame_id = frame_id;
  for (const core::ObstacleDetection& d : detections) a.objects.push_back(toMsg(d));
  return a;
}

geometry_msgs::PolygonStamped toPolygonMsg(const std::vector<Eigen::Vector2d>& polygon,
                                           const ros::Time& stamp, const std::string& frame_id)
{
  geometry_msgs::PolygonStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = frame_id;
  for (const Eigen::Vector2d& q : polygon) {
    geometry_msgs::Point32 p;
    p.x = static_cast<float>(q.x());
    p.y = static_cast<float>(q.y());
    m.polygon.points.push_back(p);
  }
  return m;
}

visualization_msgs::MarkerArray toMarkers(const DetectedObjectArray& objects)
{
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  int id = 0;
  for (const DetectedObject& o : objects.objects) {
    const double height = std::max(0.05f, o.height_m);
    visualization_msgs::Marker m;
    m.header = objects.header;
    m.ns = "perception";
    m.type = visualization_msgs::Marker::CYLINDER;
    m.action = visualization_msgs::Marker::ADD;
    m.pose = o.pose.pose;
    m.pose.position.z = 0.5 * height;
    m.pose.orientation = geometry_msgs::Quaternion();
    m.pose.orientation.w = 1.0;
    m.lifetime = ros::Duration(2.0);
    // R = r + r_err: what the planner keeps clear of.
    m.id = id++;
    m.scale.x = m.scale.y = 2.0 * (o.radius_m + o.radius_err_m);
    m.scale.z = height;
    m.color.r = 1.0f;
    m.color.g = 0.6f;
    m.color.a = 0.3f;
    out.markers.push_back(m);
    m.id = id++;
    m.scale.x = m.scale.y = 2.0 * o.radius_m;
    m.color.r = 0.1f;
    m.color.g = 0.8f;
    m.color.b = 0.2f;
    m.color.a = 0.8f;
    out.markers.push_back(m);
    m.id = id++;
    m.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    m.pose.position.z = height + 0.25;
    m.scale.x = m.scale.y = 0.0;
    m.scale.z = 0.15;
    m.color.r = m.color.g = m.color.b = m.color.a = 1.0f;
    std::ostringstream text;
    text.precision(2);
    text << std::fixed << o.tag_id << " r " << o.radius_m << " + " << o.radius_err_m << " m";
    m.text = text.str();
    out.markers.push_back(m);
  }
  return out;
}

cv::Mat drawDebugImage(const cv::Mat& left_bgr, const core::PerceptionResult& result)
{
  cv::Mat img = left_bgr.clone();
  if (result.stereo_roi.area() > 0) {
    cv::rectangle(img, result.stereo_roi, cv::Scalar(255, 128, 0), 1);
  }
  for (const core::TagReport& t : result.tags) {
    if (t.roi.area() <= 0) continue;
    const bool looked = t.outcome == core::TagOutcome::kDetected;
    const cv::Scalar colour = looked ? cv::Scalar(0, 255, 255) : cv::Scalar(160, 160, 160);
    cv::rectangle(img, t.roi, colour, 2);
    cv::putText(img, t.tag_id + ": " + core::toString(t.outcome),
                cv::Point(t.roi.x + 2, std::max(12, t.roi.y - 4)), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                colour, 1);
    if (t.blob_bbox.area() > 0) cv::rectangle(img, t.blob_bbox, cv::Scalar(0, 220, 0), 2);
  }
  for (const core::ObstacleDetection& d : result.obstacles) {
    std::ostringstream text;
    text.precision(2);
    text << std::fixed << d.pose.range_m << " m, r_err " << d.radius_err_m << " m";
    cv::putText(img, text.str(), cv::Point(d.bbox.x, d.bbox.y + d.bbox.height + 14),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 220, 0), 1);
  }
  return img;
}

}  // namespace rfid_stereo_nav
