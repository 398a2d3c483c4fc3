#include "rfid_stereo_nav/ros/conversions.h"

#include <tf2/LinearMath/Matrix3x3.h>
#include <tf2/LinearMath/Quaternion.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace rfid_stereo_nav
{

nav_msgs::OccupancyGrid toOccupancyGrid(const core::TagPosterior& posterior,
                                        const std::string& frame, const ros::Time& stamp)
{
  const core::LogGrid& g = posterior.grid();
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(g.getResolution());
  msg.info.width = static_cast<std::uint32_t>(g.getSizeX());
  msg.info.height = static_cast<std::uint32_t>(g.getSizeY());
  msg.info.origin.position.x = g.getXMin();
  msg.info.origin.position.y = g.getYMin();
  msg.info.origin.orientation.w = 1.0;
  // Both layouts are row-major with x fastest from the (x_min, y_min) corner.
  const std::vector<float> p = posterior.probabilities();
  const float peak = *std::max_element(p.begin(), p.end());
  msg.data.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    msg.data[i] = static_cast<std::int8_t>(std::lround(100.0f * p[i] / peak));
  }
  return msg;
}

TagEstimate toMsg(const core::TagEstimate& e, const std::string& map_frame, const ros::Time& stamp)
{
  TagEstimate m;
  m.header.frame_id = map_frame;
  m.header.stamp = stamp;
  m.tag_id = e.tag_id;
  m.kind = static_cast<std::uint8_t>(e.description.kind);
  m.object_class = static_cast<std::uint8_t>(e.description.object_class);
  m.label = e.description.label;
  m.pose.pose.position.x = e.x_m;
  m.pose.pose.position.y = e.y_m;
  m.pose.pose.orientation.w = 1.0;
  m.pose.covariance.fill(0.0);
  // Quantisation of the cell adds res^2 / 12 to the posterior's own spread.
  const double res = e.posterior.cell_size_m;
  m.pose.covariance[0] = e.posterior.cov_xx_m2 + res * res / 12.0;
  m.pose.covariance[1] = m.pose.covariance[6] = e.posterior.cov_xy_m2;
  m.pose.covariance[7] = e.posterior.cov_yy_m2 + res * res / 12.0;
  for (const int i : {14, 21, 28, 35}) m.pose.covariance[static_cast<std::size_t>(i)] = 1e6;
  m.area90_m2 = static_cast<float>(e.posterior.credible_area_m2);
  m.updates = static_cast<std::uint32_t>(e.updates);
  m.detections = static_cast<std::uint32_t>(e.detections);
  m.detection_rate = static_cast<float>(e.detection_rate);
  switch (e.state) {
    case core::TagState::kTracking:
      m.state = TagEstimate::STATE_TRACKING;
      break;
    case core::TagState::kConverged:
      m.state = TagEstimate::STATE_CONVERGED;
      break;
    case core::TagState::kLost:
      m.state = TagEstimate::STATE_LOST;
      break;
  }
  m.last_seen = ros::Time(std::max(0.0, e.last_seen_s));
  return m;
}

void appendTagMarkers(const core::TagEstimate& e, const core::TagPosterior& posterior,
                      const std::string& frame, const ros::Time& stamp, int id_base,
                      visualization_msgs::MarkerArray& markers)
{
  visualization_msgs::Marker base;
  base.header.frame_id = frame;
  base.header.stamp = stamp;
  base.ns = "tags";
  base.action = visualization_msgs::Marker::ADD;
  base.pose.orientation.w = 1.0;
  const bool converged = e.state == core::TagState::kConverged;
  const bool lost = e.state == core::TagState::kLost;
  base.color.r = lost ? 0.6f : (converged ? 0.1f : 1.0f);
  base.color.g = lost ? 0.6f : (converged ? 0.9f : 0.6f);
  base.color.b = lost ? 0.6f : 0.1f;
  base.color.a = 1.0f;

  visualization_msgs::Marker sphere = base;
  sphere.id = id_base;
  sphere.type = visualization_msgs::Marker::SPHERE;
  sphere.pose.position.x = e.x_m;
  sphere.pose.position.y = e.y_m;
  sphere.pose.position.z = 0.05;
  sphere.scale.x = sphere.scale.y = sphere.scale.z = 0.08;
  markers.markers.push_back(sphere);

  // Outline: every edge between a region cell and a cell outside it (or the grid's border).
  visualization_msgs::Marker outline = base;
  outline.id = id_base + 1;
  outline.type = visualization_msgs::Marker::LINE_LIST;
  outline.scale.x = 0.01;
  const core::LogGrid& g = posterior.grid();
  const std::vector<std::uint8_t> mask = posterior.credibleMask(e.posterior);
  const int nx = static_cast<int>(g.getSizeX()), ny = static_cast<int>(g.getSizeY());
  const double res = g.getResolution();
  auto in = [&](int cx, int cy) {
    return cx >= 0 && cy >= 0 && cx < nx && cy < ny &&
           mask[static_cast<std::size_t>(cy * nx + cx)] != 0;
  };
  auto edge = [&](double x0, double y0, double x1, double y1) {
    geometry_msgs::Point a, b;
    a.x = x0;
    a.y = y0;
    b.x = x1;
    b.y = y1;
    a.z = b.z = 0.02;
    outline.points.push_back(a);
    outline.points.push_back(b);
  };
  for (int cy = e.posterior.region_cy_min; cy <= e.posterior.region_cy_max; ++cy) {
    for (int cx = e.posterior.region_cx_min; cx <= e.posterior.region_cx_max; ++cx) {
      if (!in(cx, cy)) continue;
      const double x0 = g.getXMin() + cx * res, y0 = g.getYMin() + cy * res;
      if (!in(cx - 1, cy)) edge(x0, y0, x0, y0 + res);
      if (!in(cx + 1, cy)) edge(x0 + res, y0, x0 + res, y0 + res);
      if (!in(cx, cy - 1)) edge(x0, y0, x0 + res, y0);
      if (!in(cx, cy + 1)) edge(x0, y0 + res, x0 + res, y0 + res);
    }
  }
  if (!outline.points.empty()) markers.markers.push_back(outline);

  visualization_msgs::Marker text = base;
  text.id = id_base + 2;
  text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  text.pose.position.x = e.x_m;
  text.pose.position.y = e.y_m;
  text.pose.position.z = 0.4;
  text.scale.z = 0.22;
  text.color.r = text.color.g = text.color.b = 1.0f;
  const std::string name = e.description.label.empty() ? e.tag_id : e.description.label;
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%s (%s)\n%.3f m2 %s", name.c_str(),
                core::toString(e.description.object_class), e.posterior.credible_area_m2,
                core::toString(e.state));
  text.text = buf;
  markers.markers.push_back(text);
}

std::string rosNameForTag(const std::string& tag_id)
{
  std::string out;
  for (const char c : tag_id) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || !std::isalpha(static_cast<unsigned char>(out.front()))) out = "tag_" + out;
  return out;
}

mrpt::math::TPose2D toPose2D(const geometry_msgs::Transform& t)
{
  const tf2::Quaternion q(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w);
  double roll = 0.0, pitch = 0.0, yaw = 0.0;
  tf2::Matrix3x3(q).getRPY(roll, pitch, yaw);
  return mrpt::math::TPose2D(t.translation.x, t.translation.y, yaw);
}

geometry_msgs::Pose toPoseMsg(double x_m, double y_m, double yaw_rad)
{
  geometry_msgs::Pose p;
  p.position.x = x_m;
  p.position.y = y_m;
  p.orientation.z = std::sin(0.5 * yaw_rad);
  p.orientation.w = std::cos(0.5 * yaw_rad);
  return p;
}

geometry_msgs::PoseWithCovariance::_covariance_type planarCovariance(const std::array<double, 9>& c)
{
  geometry_msgs::PoseWithCovariance::_covariance_type out{};
  const int index[3] = {0, 1, 5};  // x, y, yaw in the 6-D order
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      out[static_cast<std::size_t>(index[i] * 6 + index[j])] =
          c[static_cast<std::size_t>(i * 3 + j)];
    }
  }
  for (const int k : {2, 3, 4}) out[static_cast<std::size_t>(k * 6 + k)] = 1e6;
  return out;
}

mrpt::math::TPose2D toPose2D(const geometry_msgs::Pose& pose)
{
  const geometry_msgs::Quaternion& q = pose.orientation;
  return mrpt::math::TPose2D(
      pose.position.x, pose.position.y,
      std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z)));
}

Eigen::Matrix3d xyYawCovariance(const geometry_msgs::PoseWithCovariance::_covariance_type& c)
{
  Eigen::Matrix3d out;
  out << c[0], c[1], c[5], c[6], c[7], c[11], c[30], c[31], c[35];
  return out;
}

geometry_msgs::PoseWithCovariance toPoseWithCovariance(const mrpt::math::TPose2D& pose,
                                                       const Eigen::Matrix3d& c)
{
  geometry_msgs::PoseWithCovariance out;
  out.pose = toPoseMsg(pose.x, pose.y, pose.phi);
  out.covariance = planarCovariance(
      {c(0, 0), c(0, 1), c(0, 2), c(1, 0), c(1, 1), c(1, 2), c(2, 0), c(2, 1), c(2, 2)});
  return out;
}

geometry_msgs::PoseWithCovarianceStamped toPoseWithCovarianceStamped(
    const mrpt::math::TPose2D& pose, const Eigen::Matrix3d& xy_yaw_cov, const std::string& frame,
    const ros::Time& stamp)
{
  geometry_msgs::PoseWithCovarianceStamped out;
  out.header.stamp = stamp;
  out.header.frame_id = frame;
  out.pose = toPoseWithCovariance(pose, xy_yaw_cov);
  return out;
}

geometry_msgs::PoseStamped toPoseStamped(const mrpt::math::TPose2D& pose, const std::string& frame,
                                         const ros::Time& stamp)
{
  geometry_msgs::PoseStamped out;
  out.header.stamp = stamp;
  out.header.frame_id = frame;
  out.pose = toPoseMsg(pose.x, pose.y, pose.phi);
  return out;
}

visualization_msgs::Marker makeMarker(const std::string& ns, int id, int type,
                                      const std::string& frame, const ros::Time& stamp, float r,
                                      float g, float b, float a)
{
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = a;
  m.pose.orientation.w = 1.0;
  return m;
}

}  // namespace rfid_stereo_nav
