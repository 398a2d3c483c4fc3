#include "rfid_stereo_nav/core/perception/landmark_detector.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace rfid_stereo_nav::core
{
namespace
{

const std::map<std::string, int>& dictionaries()
{
  static const std::map<std::string, int> names{
      {"apriltag_36h11", cv::aruco::DICT_APRILTAG_36h11},
      {"apriltag_36h10", cv::aruco::DICT_APRILTAG_36h10},
      {"apriltag_25h9", cv::aruco::DICT_APRILTAG_25h9},
      {"apriltag_16h5", cv::aruco::DICT_APRILTAG_16h5},
  };
  return names;
}

/// The dictionary, built once per name: detection only reads it, so threads can share it.
cv::Ptr<cv::aruco::Dictionary> dictionary(const std::string& name)
{
  static const std::map<std::string, cv::Ptr<cv::aruco::Dictionary>> built = [] {
    std::map<std::string, cv::Ptr<cv::aruco::Dictionary>> d;
    for (const auto& [n, id] : dictionaries()) d[n] = cv::aruco::getPredefinedDictionary(id);
    return d;
  }();
  return built.at(name);
}

cv::Mat grey(const cv::Mat& image, const char* which)
{
  if (image.empty()) throw std::invalid_argument(std::string("landmark detector: ") + which +
                                                 " image is empty");
  if (image.type() == CV_8UC1) return image;
  if (image.type() == CV_8UC3) {
    cv::Mat g;
    cv::cvtColor(image, g, cv::COLOR_BGR2GRAY);
    return g;
  }
  throw std::invalid_argument(std::string("landmark detector: ") + which +
                              " image must be CV_8UC1 or CV_8UC3 (BGR)");
}

struct Found
{
  int id;
  std::array<cv::Point2d, 4> corners;
};

double perimeter(const Found& f)
{
  double p = 0.0;
  for (std::size_t k = 0; k < 4; ++k) p += cv::norm(f.corners[k] - f.corners[(k + 1) % 4]);
  return p;
}

std::vector<Found> find(const cv::Mat& image, const LandmarkDetectorParams& params)
{
  cv::Ptr<cv::aruco::DetectorParameters> p = cv::aruco::DetectorParameters::create();
  p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  // Small markers (3 px per cell at 4 m): a refinement window of 5 px would reach into the
  // data cells and pull the corner inwards.
  p->cornerRefinementWinSize = 2;
  p->cornerRefinementMinAccuracy = 0.01;
  p->cornerRefinementMaxIterations = 50;
  // The contour of a large white data region lies about one cell inside the black border;
  // at the default 0.05 of the perimeter aruco keeps only one of the two close candidates and
  // may keep the inner one, which decodes to nothing (AprilTag 36h11 ids 13, 26, 65 ... were
  // missed so). Keep both and let decoding choose.
  p->minMarkerDistanceRate = 0.02;
  // Read each cell from its central half, resampled at 8 px: at 2-3 image pixels per cell
  // (15 cm prints at 4-5 m, or nearer and oblique) the default 4 px with 13 % margins mixes
  // the neighbouring cells' blur into the bit.
  p->perspectiveRemovePixelPerCell = 8;
  p->perspectiveRemoveIgnoredMarginPerCell = 0.25;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(image, dictionary(params.dictionary), corners, ids, p);
  std::vector<Found> out;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    Found f{ids[i], {}};
    for (std::size_t k = 0; k < 4; ++k) {
      f.corners[k] = cv::Point2d(corners[i][k].x, corners[i][k].y);
    }
    // Two candidates of one print (see above) that both decode: keep the larger, the outer.
    const auto same = std::find_if(out.begin(), out.end(), [&](const Found& o) {
      return o.id == f.id && cv::norm(markerCentre(o.corners) - markerCentre(f.corners)) <
                                 0.5 * std::max(perimeter(o), perimeter(f)) / 4.0;
    });
    if (same == out.end()) {
      out.push_back(f);
    } else if (perimeter(f) > perimeter(*same)) {
      *same = f;
    }
  }
  return out;
}

cv::Vec4d quaternionXyzw(const cv::Matx33d& r)
{
  // Shepperd's method: divide by the largest of the four candidates, for accuracy.
  const double tr = r(0, 0) + r(1, 1) + r(2, 2);
  double x, y, z, w;
  if (tr > 0.0) {
    const double s = 2.0 * std::sqrt(1.0 + tr);
    w = 0.25 * s;
    x = (r(2, 1) - r(1, 2)) / s;
    y = (r(0, 2) - r(2, 0)) / s;
    z = (r(1, 0) - r(0, 1)) / s;
  } else if (r(0, 0) > r(1, 1) && r(0, 0) > r(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + r(0, 0) - r(1, 1) - r(2, 2));
    w = (r(2, 1) - r(1, 2)) / s;
    x = 0.25 * s;
    y = (r(0, 1) + r(1, 0)) / s;
    z = (r(0, 2) + r(2, 0)) / s;
  } else if (r(1, 1) > r(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + r(1, 1) - r(0, 0) - r(2, 2));
    w = (r(0, 2) - r(2, 0)) / s;
    x = (r(0, 1) + r(1, 0)) / s;
    y = 0.25 * s;
    z = (r(1, 2) + r(2, 1)) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + r(2, 2) - r(0, 0) - r(1, 1));
    w = (r(1, 0) - r(0, 1)) / s;
    x = (r(0, 2) + r(2, 0)) / s;
    y = (r(1, 2) + r(2, 1)) / s;
    z = 0.25 * s;
  }
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  return cv::Vec4d(x / n, y / n, z / n, w / n);
}

/// Horizontal range of the marker centre from the corners' disparities, or NaN.
double stereoRange(const Found& l, const Found& r, const PinholeIntrinsics& k,
                   const LandmarkDetectorParams& params)
{
  // Each corner triangulated alone; a square's centre is the mean of its corners in 3-D.
  double sx = 0.0, sz = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double d = l.corners[i].x - r.corners[i].x;
    if (std::abs(l.corners[i].y - r.corners[i].y) > params.max_row_difference_px ||
        !(d >= params.min_disparity_px)) {
      return std::numeric_limits<double>::quiet_NaN();
    }
    const double z = k.fx * k.baseline_m / d;
    sx += 0.25 * (l.corners[i].x - k.cx) * z / k.fx;
    sz += 0.25 * z;
  }
  return std::hypot(sx, sz);
}

}  // namespace

void LandmarkDetectorParams::validate() const
{
  if (!dictionaries().count(dictionary)) {
    throw ConfigError("landmark detector: dictionary '" + dictionary +
                      "' is not one of apriltag_36h11, apriltag_36h10, apriltag_25h9, "
                      "apriltag_16h5");
  }
  if (!(marker_size_m > 0.0) || !std::isfinite(marker_size_m)) {
    throw ConfigError("landmark detector: marker_size_m must be > 0");
  }
  if (!(max_row_difference_px > 0.0) || !std::isfinite(max_row_difference_px)) {
    throw ConfigError("landmark detector: max_row_difference_px must be > 0");
  }
  if (!(min_disparity_px > 0.0) || !std::isfinite(min_disparity_px)) {
    throw ConfigError("landmark detector: min_disparity_px must be > 0");
  }
}

cv::Point2d markerCentre(const std::array<cv::Point2d, 4>& c)
{
  // Diagonals 0-2 and 1-3: c0 + t (c2 - c0) = c1 + s (c3 - c1).
  const cv::Point2d d1 = c[2] - c[0], d2 = c[3] - c[1], w = c[1] - c[0];
  const double den = d1.x * d2.y - d1.y * d2.x;
  if (std::abs(den) < 1e-12) return 0.25 * (c[0] + c[1] + c[2] + c[3]);
  const double t = (w.x * d2.y - w.y * d2.x) / den;
  return c[0] + t * d1;
}

MarkerDetections detectMarkers(const cv::Mat& left, const cv::Mat* right,
                               const PinholeIntrinsics& k, const LandmarkDetectorParams& params,
                               const std::vector<int>* expected_ids)
{
  params.validate();
  if (!(k.fx > 0.0) || !(k.fy > 0.0) || !std::isfinite(k.fx) || !std::isfinite(k.fy)) {
    throw std::invalid_argument("landmark detector: fx and fy must be > 0");
  }
  if (!std::isfinite(k.cx) || !std::isfinite(k.cy)) {
    throw std::invalid_argument("landmark detector: cx and cy must be finite");
  }
  const cv::Mat left_grey = grey(left, "left");
  cv::Mat right_grey;
  if (right) {
    right_grey = grey(*right, "right");
    if (right->size() != left.size() || right->type() != left.type()) {
      throw std::invalid_argument("landmark detector: the right image must have the left's size "
                                  "and type");
    }
    if (!(k.baseline_m > 0.0) || !std::isfinite(k.baseline_m)) {
      throw std::invalid_argument("landmark detector: a stereo pair needs baseline_m > 0");
    }
  }

  MarkerDetections out;
  std::vector<Found> found = find(left_grey, params);
  std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) { return a.id < b.id; });
  std::vector<Found> found_right;
  if (right) found_right = find(right_grey, params);

  const double h = 0.5 * params.marker_size_m;
  const std::vector<cv::Point3d> object{{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  const cv::Matx33d camera(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  for (const Found& f : found) {
    if (expected_ids &&
        std::find(expected_ids->begin(), expected_ids->end(), f.id) == expected_ids->end()) {
      ++out.rejected_not_expected;
      continue;
    }
    const std::vector<cv::Point2d> image(f.corners.begin(), f.corners.end());
    cv::Vec3d rvec, tvec;
    cv::solvePnP(object, image, camera, cv::noArray(), rvec, tvec, false,
                 cv::SOLVEPNP_IPPE_SQUARE);
    if (!(tvec[2] > 0.0)) {
      ++out.rejected_behind_camera;
      continue;
    }
    MarkerDetection m;
    m.id = f.id;
    m.corners_px = f.corners;
    // The bearing from the image centre of the square, not the PnP translation: the ray is as
    // good as the corners; the PnP depth along it is not needed for the angle.
    const cv::Point2d c = markerCentre(f.corners);
    const double rx = (c.x - k.cx) / k.fx, ry = (c.y - k.cy) / k.fy;
    m.bearing_rad = std::atan2(-rx, 1.0);
    m.elevation_rad = std::atan2(-ry, std::hypot(rx, 1.0));
    m.position_m = tvec;
    cv::Matx33d rotation;
    cv::Rodrigues(rvec, rotation);
    m.orientation_xyzw = quaternionXyzw(rotation);
    if (right) {
      const auto match = std::find_if(found_right.begin(), found_right.end(),
                                      [&](const Found& r) { return r.id == f.id; });
      if (match != found_right.end()) m.stereo_range_m = stereoRange(f, *match, k, params);
      if (!std::isfinite(m.stereo_range_m)) ++out.without_stereo_match;
    }
    out.markers.push_back(m);
  }
  return out;
}

}  // namespace rfid_stereo_nav::core
