#include "rfid_stereo_nav/core/perception/person_detector.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace rfid_stereo_nav::core
{
namespace
{

double percentile(std::vector<float>& v, double q)
{
  if (v.empty()) return std::nan("");
  const std::size_t k =
      std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

/// First and last non-zero column of a mask row, or {-1, -1}.
std::pair<int, int> rowSpan(const cv::Mat& mask, int row)
{
  const std::uint8_t* p = mask.ptr<std::uint8_t>(row);
  int first = -1, last = -1;
  for (int x = 0; x < mask.cols; ++x) {
    if (p[x]) {
      if (first < 0) first = x;
      last = x;
    }
  }
  return {first, last};
}

int medianSpan(const cv::Mat& mask, int row_begin, int row_end)
{
  std::vector<int> spans;
  for (int r = std::max(0, row_begin); r < std::min(mask.rows, row_end); ++r) {
    const auto [first, last] = rowSpan(mask, r);
    if (first >= 0) spans.push_back(last - first + 1);
  }
  if (spans.empty()) return 0;
  std::nth_element(spans.begin(), spans.begin() + static_cast<std::ptrdiff_t>(spans.size() / 2),
                   spans.end());
  return spans[spans.size() / 2];
}

/// Whether column @p u of @p depth_m holds no finite depth in @p rows' rows (outside the image:
/// none).
bool noDepthIn(const cv::Mat& depth_m, int u, const cv::Rect& rows)
{
  if (u < 0 || u >= depth_m.cols) return true;
  for (int v = std::max(0, rows.y); v < std::min(depth_m.rows, rows.br().y); ++v)
    if (std::isfinite(depth_m.at<float>(v, u))) return false;
  return true;
}

double iou(const cv::Rect& a, const cv::Rect& b)
{
  const double inter = (a & b).area();
  const double uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

}  // namespace

void PersonModel::validate() const
{
  for (const double s : hu_stddev) {
    if (!(s > 0.0)) throw ConfigError("person model: hu_stddev must be > 0");
  }
  if (!(distance_threshold > 0.0))
    throw ConfigError("person model: distance_threshold must be > 0");
}

PersonModel loadPersonModel(const std::string& path)
{
  const YamlParams y = YamlParams::loadFile(path);
  PersonModel m;
  const std::vector<double> mean = y.requireNumbers("hu_mean");
  const std::vector<double> sd = y.requireNumbers("hu_stddev");
  if (mean.size() != 7) y.fail("hu_mean", "must have 7 numbers");
  if (sd.size() != 7) y.fail("hu_stddev", "must have 7 numbers");
  std::copy(mean.begin(), mean.end(), m.hu_mean.begin());
  std::copy(sd.begin(), sd.end(), m.hu_stddev.begin());
  y.require("distance_threshold", m.distance_threshold);
  y.get("samples", m.samples);
  y.finish();
  try {
    m.validate();
  } catch (const ConfigError& e) {
    throw ConfigError(path + ": " + e.what());
  }
  return m;
}

void savePersonModel(const std::string& path, const PersonModel& model, const std::string& comment)
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.precision(9);
  out << "# " << comment << "\n";
  out << "# Hu invariants of the head-shoulder part, each -log10|h|.\n";
  auto list = [&](const std::array<double, 7>& v) {
    out << "[";
    for (std::size_t i = 0; i < v.size(); ++i) out << (i ? ", " : "") << v[i];
    out << "]\n";
  };
  out << "hu_mean: ";
  list(model.hu_mean);
  out << "hu_stddev: ";
  list(model.hu_stddev);
  out << "distance_threshold: " << model.distance_threshold << "\n";
  out << "samples: " << model.samples << "\n";
  if (!out) throw std::runtime_error("cannot write " + path);
}

void PersonDetectorParams::validate() const
{
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0)) throw ConfigError(std::string("person detector: ") + name + " must be > 0");
  };
  positive(histogram_bin_m, "histogram_bin_m");
  positive(segment_half_depth_m, "segment_half_depth_m");
  positive(min_range_m, "min_range_m");
  positive(head_band_m, "head_band_m");
  positive(head_shoulder_head_widths, "head_shoulder_head_widths");
  if (!(max_range_m > min_range_m))
    throw ConfigError("person detector: max_range_m must be > min_range_m");
  if (!(max_height_m > min_height_m))
    throw ConfigError("person detector: max_height_m must be > min_height_m");
  if (!(max_width_m > min_width_m))
    throw ConfigError("person detector: max_width_m must be > min_width_m");
  if (!(max_head_width_m > min_head_width_m))
    throw ConfigError("person detector: max_head_width_m must be > min_head_width_m");
  if (downscale != 1 && downscale != 2 && downscale != 4)
    throw ConfigError("person detector: downscale must be 1, 2 or 4");
  stereo.validate();
  positive(max_body_head_widths, "max_body_head_widths");
  if (!(head_cut_max_range_m >= 0.0))
    throw ConfigError("person detector: head_cut_max_range_m must be >= 0 (0: never)");
  positive(min_cut_visible_height_m, "min_cut_visible_height_m");
  positive(side_cut_half_width_m, "side_cut_half_width_m");
  if (max_peaks < 1) throw ConfigError("person detector: max_peaks must be >= 1");
  if (min_pixels < 1) throw ConfigError("person detector: min_pixels must be >= 1");
  if (open_px < 1 || open_px % 2 == 0 || close_px < 1 || close_px % 2 == 0)
    throw ConfigError("person detector: open_px and close_px must be odd and positive");
}

namespace
{

/// The run of set pixels of @p row that contains column @p c, or the nearest to it:
/// [first, last], or {-1, -1} for an empty row.
std::pair<int, int> runAt(const cv::Mat& mask, int row, int c)
{
  const std::uint8_t* p = mask.ptr<std::uint8_t>(row);
  int best_first = -1, best_last = -1, best_gap = mask.cols;
  for (int x = 0; x < mask.cols;) {
    if (!p[x]) {
      ++x;
      continue;
    }
    int end = x;
    while (end + 1 < mask.cols && p[end + 1]) ++end;
    const int gap = c < x ? x - c : c > end ? c - end : 0;
    if (gap < best_gap) best_first = x, best_last = end, best_gap = gap;
    x = end + 1;
  }
  return {best_first, best_last};
}

}  // namespace

HeadShoulder analyseHeadShoulder(const cv::Mat& mask, const cv::Rect& bbox, double depth_m,
                                 const PinholeCamera& camera, const PersonDetectorParams& params)
{
  HeadShoulder hs;
  const double px_per_m_x = camera.fx / depth_m, px_per_m_y = camera.fy / depth_m;
  // Horizontal projection: the top of the head is the first row with a few pixels (single
  // stray pixels of a noisy depth edge do not count).
  const int min_row_px = std::max(2, static_cast<int>(std::lround(0.03 * px_per_m_x)));
  int top = -1;
  for (int r = 0; r < mask.rows && top < 0; ++r) {
    if (cv::countNonZero(mask.row(r)) >= min_row_px) top = r;
  }
  if (top < 0) {
    hs.reject_reason = "no head row";
    return hs;
  }
  // Vertical projection of the band below the top: the head is around its median column, its
  // width the typical run there (what stands beside the person is another run).
  const int band = std::max(2, static_cast<int>(std::lround(params.head_band_m * px_per_m_y)));
  const int band_end = std::min(mask.rows, top + band);
  std::vector<int> columns;
  for (int r = top; r < band_end; ++r) {
    const std::uint8_t* p = mask.ptr<std::uint8_t>(r);
    for (int x = 0; x < mask.cols; ++x) {
      if (p[x]) columns.push_back(x);
    }
  }
  std::nth_element(columns.begin(),
                   columns.begin() + static_cast<std::ptrdiff_t>(columns.size() / 2),
                   columns.end());
  const int centre = columns[columns.size() / 2];
  std::vector<int> widths;
  for (int r = top; r < band_end; ++r) {
    const auto [first, last] = runAt(mask, r, centre);
    if (first >= 0) widths.push_back(last - first + 1);
  }
  std::nth_element(widths.begin(), widths.begin() + static_cast<std::ptrdiff_t>(widths.size() / 2),
                   widths.end());
  hs.head_width_px = widths[widths.size() / 2];
  const double head_width_m = hs.head_width_px / px_per_m_x;
  if (head_width_m < params.min_head_width_m || head_width_m > params.max_head_width_m) {
    hs.reject_reason = "head width " + std::to_string(head_width_m) + " m";
    return hs;
  }
  const int part_rows =
      static_cast<int>(std::lround(params.head_shoulder_head_widths * hs.head_width_px));
  if (top + part_rows > mask.rows) {
    hs.reject_reason = "segment shorter than its head-shoulder part";
    return hs;
  }
  // The body below this head: the columns a person's width around the head's centre (what
  // stands beside them at the same depth is cut off).
  const int reach =
      static_cast<int>(std::lround(params.max_body_head_widths * 0.5 * hs.head_width_px));
  const int x0 = std::max(0, centre - reach), x1 = std::min(mask.cols, centre + reach + 1);
  const cv::Mat part = mask(cv::Rect(x0, top, x1 - x0, part_rows));
  // The shoulders: the widest the lower half of the part gets (a row median, so that a
  // stray streak does not count).
  const int half = part_rows / 2, step = std::max(2, part_rows / 8);
  hs.shoulder_width_px = 0;
  for (int r = half; r + step <= part_rows; r += std::max(1, step / 2))
    hs.shoulder_width_px = std::max(hs.shoulder_width_px, medianSpan(part, r, r + step));
  if (hs.shoulder_width_px < params.min_shoulder_head_ratio * hs.head_width_px) {
    hs.reject_reason = "no shoulders below the head";
    return hs;
  }
  const cv::Moments m = cv::moments(part, true);
  double hu[7];
  cv::HuMoments(m, hu);
  for (int i = 0; i < 7; ++i) {
    // Magnitudes only: the sign of the last invariants flips with a mirror image, and a
    // person seen mirrored is still a person.
    hs.hu[static_cast<std::size_t>(i)] = -std::log10(std::max(std::abs(hu[i]), 1e-30));
  }
  hs.part = cv::Rect(bbox.x + x0, bbox.y + top, x1 - x0, part_rows);
  hs.valid = true;
  return hs;
}

double huDistance(const std::array<double, 7>& hu, const PersonModel& model)
{
  double sum = 0.0;
  for (std::size_t i = 0; i < 7; ++i) {
    const double z = (hu[i] - model.hu_mean[i]) / model.hu_stddev[i];
    sum += z * z;
  }
  return std::sqrt(sum / 7.0);
}

namespace
{

/// Heights above the floor of an ROI's points (NaN: no depth in range, or below the floor
/// cut), and the histogram of their depths.
struct RoiHeights
{
  cv::Mat height;  ///< CV_32FC1, the ROI's size [m]
  std::vector<double> histogram;
};

RoiHeights roiHeights(const cv::Mat& depth_m, const cv::Rect& roi, const PinholeCamera& camera,
                      const Eigen::Isometry3d& optical_in_frame, const PersonDetectorParams& params)
{
  const int bins = static_cast<int>(
      std::ceil((params.max_range_m - params.min_range_m) / params.histogram_bin_m));
  RoiHeights out;
  out.histogram.assign(static_cast<std::size_t>(bins), 0.0);
  out.height = cv::Mat(roi.size(), CV_32FC1, cv::Scalar(std::nanf("")));
  std::vector<double>& histogram = out.histogram;
  const Eigen::Matrix3d rot = optical_in_frame.linear();
  const Eigen::Vector3d origin = optical_in_frame.translation();
  for (int v = 0; v < roi.height; ++v) {
    const float* z_row = depth_m.ptr<float>(roi.y + v);
    float* h_row = out.height.ptr<float>(v);
    const double ry = (roi.y + v - camera.cy) / camera.fy;
    for (int u = 0; u < roi.width; ++u) {
      const double z = z_row[roi.x + u];
      if (!(z >= params.min_range_m && z < params.max_range_m)) continue;
      const double rx = (roi.x + u - camera.cx) / camera.fx;
      const double h = origin.z() + z * (rot(2, 0) * rx + rot(2, 1) * ry + rot(2, 2));
      if (h < params.floor_cut_m) continue;
      h_row[u] = static_cast<float>(h);
      histogram[static_cast<std::size_t>((z - params.min_range_m) / params.histogram_bin_m)] += 1;
    }
  }
  return out;
}

/// Peaks of the smoothed @p histogram, most populated first, none within a segment of a
/// stronger one (a person is one segment, not two), at most max_peaks: their depths [m].
std::vector<double> peakDepths(const std::vector<double>& histogram,
                               const PersonDetectorParams& params)
{
  const int bins = static_cast<int>(histogram.size());
  std::vector<double> smooth(histogram.size(), 0.0);
  for (int i = 0; i < bins; ++i) {
    const double l = i > 0 ? histogram[static_cast<std::size_t>(i - 1)] : 0.0;
    const double r = i + 1 < bins ? histogram[static_cast<std::size_t>(i + 1)] : 0.0;
    smooth[static_cast<std::size_t>(i)] =
        0.25 * l + 0.5 * histogram[static_cast<std::size_t>(i)] + 0.25 * r;
  }
  std::vector<int> peaks;
  for (int i = 0; i < bins; ++i) {
    const double c = smooth[static_cast<std::size_t>(i)];
    if (c < params.min_pixels / 4.0) continue;
    bool is_peak = true;
    for (int j = std::max(0, i - 2); j <= std::min(bins - 1, i + 2) && is_peak; ++j) {
      const double o = smooth[static_cast<std::size_t>(j)];
      if (o > c || (o == c && j < i)) is_peak = false;
    }
    if (is_peak) peaks.push_back(i);
  }
  std::sort(peaks.begin(), peaks.end(), [&](int a, int b) {
    return smooth[static_cast<std::size_t>(a)] > smooth[static_cast<std::size_t>(b)];
  });
  std::vector<double> peak_depths;
  for (const int i : peaks) {
    const double z = params.min_range_m + (i + 0.5) * params.histogram_bin_m;
    const bool near_stronger = std::any_of(peak_depths.begin(), peak_depths.end(), [&](double o) {
      return std::abs(o - z) < params.segment_half_depth_m;
    });
    if (!near_stronger) peak_depths.push_back(z);
    if (static_cast<int>(peak_depths.size()) >= params.max_peaks) break;
  }
  return peak_depths;
}

/// The ROI's pixels within segment_half_depth_m of @p z0 that have a height, opened and
/// closed.
cv::Mat slabMask(const cv::Mat& roi_depth, const cv::Mat& height, double z0,
                 const PersonDetectorParams& params)
{
  cv::Mat mask = (cv::abs(roi_depth - z0) <= params.segment_half_depth_m) & (height == height);
  cv::morphologyEx(
      mask, mask, cv::MORPH_OPEN,
      cv::getStructuringElement(cv::MORPH_RECT, cv::Size(params.open_px, params.open_px)));
  cv::morphologyEx(
      mask, mask, cv::MORPH_CLOSE,
      cv::getStructuringElement(cv::MORPH_RECT, cv::Size(params.close_px, params.close_px)));
  return mask;
}

/// Depth, top, visible height, width and depth slope of segment @p s (its mask and the ROI's
/// @p local box of it set); false when fewer than min_pixels of its pixels have a height.
bool measureSegment(DepthSegment& s, const cv::Rect& local, const cv::Mat& height,
                    const cv::Mat& roi_depth, const PinholeCamera& camera,
                    const PersonDetectorParams& params)
{
  std::vector<float> heights, depths, left_depths, right_depths;
  for (int v = 0; v < local.height; ++v) {
    const std::uint8_t* m_row = s.mask.ptr<std::uint8_t>(v);
    const float* h_row = height.ptr<float>(local.y + v);
    const float* z_row = roi_depth.ptr<float>(local.y + v);
    for (int u = 0; u < local.width; ++u) {
      if (!m_row[u] || !std::isfinite(h_row[local.x + u])) continue;
      heights.push_back(h_row[local.x + u]);
      depths.push_back(z_row[local.x + u]);
      if (3 * u < local.width) left_depths.push_back(z_row[local.x + u]);
      if (3 * u >= 2 * local.width) right_depths.push_back(z_row[local.x + u]);
    }
  }
  if (heights.size() < static_cast<std::size_t>(params.min_pixels)) return false;
  s.depth_m = percentile(depths, 0.5);
  s.top_m = percentile(heights, 0.995);
  s.visible_height_m = s.top_m - percentile(heights, 0.005);
  // The width of its typical row: a bbox would take in what touches the segment low down
  // (a chair, a box at the same depth).
  s.width_m = medianSpan(s.mask, 0, s.mask.rows) * s.depth_m / camera.fx;
  // At one depth: a wall seen at an angle also gives a slab's worth of columns, but its
  // depth runs away across them.
  const double third_m = local.width * s.depth_m / camera.fx / 1.5;
  s.depth_slope = left_depths.empty() || right_depths.empty()
                      ? 0.0
                      : std::abs(percentile(right_depths, 0.5) - percentile(left_depths, 0.5)) /
                            std::max(third_m, 1e-3);
  return true;
}

/// Whether segment @p s (at @p local in @p roi) is cut by the image's top or a side, and why
/// it is not a person (empty: it may be one).
void judgeSegment(DepthSegment& s, const cv::Rect& local, const cv::Rect& roi,
                  const cv::Mat& depth_m, const PersonDetectorParams& params)
{
  // The matcher's window leaves the image's top rows without depth: a segment that starts
  // there reaches the top.
  s.head_cut = s.bbox.y <= params.stereo.block_size / 2;
  if (local.x == 0 || noDepthIn(depth_m, s.bbox.x - 1, s.bbox)) {
    s.side_cut = -1;
  } else if (local.x + local.width == roi.width || noDepthIn(depth_m, s.bbox.br().x, s.bbox)) {
    s.side_cut = 1;
  }
  if (!s.head_cut && local.y == 0) {
    s.reject_reason = "cut by the region's top";
  } else if (s.head_cut && !(s.depth_m <= params.head_cut_max_range_m)) {
    s.reject_reason = "cut by the image's top";
  } else if (!s.head_cut && (s.top_m < params.min_height_m || s.top_m > params.max_height_m)) {
    s.reject_reason = "height " + std::to_string(s.top_m) + " m";
  } else if (s.width_m < params.min_width_m || s.width_m > params.max_width_m) {
    s.reject_reason = "width " + std::to_string(s.width_m) + " m";
  } else if (s.head_cut && s.visible_height_m < params.min_cut_visible_height_m) {
    s.reject_reason = "cut, visible height " + std::to_string(s.visible_height_m) + " m";
  } else if (!s.head_cut && s.visible_height_m < params.min_aspect * s.width_m) {
    s.reject_reason = "aspect " + std::to_string(s.visible_height_m / s.width_m);
  } else if (s.depth_slope > params.max_depth_slope) {
    s.reject_reason = "slanted (depth runs " + std::to_string(s.depth_slope) + " m per m)";
  }
}

}  // namespace

std::vector<DepthSegment> depthSegments(const cv::Mat& depth_m, const cv::Rect& roi_in,
                                        const PinholeCamera& camera,
                                        const Eigen::Isometry3d& optical_in_frame,
                                        const PersonDetectorParams& params)
{
  if (depth_m.type() != CV_32FC1)
    throw std::invalid_argument("person detector: the depth image must be CV_32FC1");
  const cv::Rect roi = roi_in & cv::Rect(0, 0, depth_m.cols, depth_m.rows);
  if (roi.empty()) return {};
  const RoiHeights heights = roiHeights(depth_m, roi, camera, optical_in_frame, params);
  std::vector<DepthSegment> segments;
  const cv::Mat roi_depth = depth_m(roi);
  for (const double z0 : peakDepths(heights.histogram, params)) {
    cv::Mat labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(slabMask(roi_depth, heights.height, z0, params),
                                                   labels, stats, centroids, 8, CV_32S);
    for (int c = 1; c < n; ++c) {
      if (stats.at<int>(c, cv::CC_STAT_AREA) < params.min_pixels) continue;
      DepthSegment s;
      const cv::Rect local(stats.at<int>(c, cv::CC_STAT_LEFT), stats.at<int>(c, cv::CC_STAT_TOP),
                           stats.at<int>(c, cv::CC_STAT_WIDTH),
                           stats.at<int>(c, cv::CC_STAT_HEIGHT));
      s.bbox = local + roi.tl();
      s.mask = (labels(local) == c);
      if (!measureSegment(s, local, heights.height, roi_depth, camera, params)) continue;
      judgeSegment(s, local, roi, depth_m, params);
      segments.push_back(std::move(s));
    }
  }
  return segments;
}

std::vector<PersonDetection> detectPeople(const cv::Mat& depth_m, const cv::Rect& roi,
                                          const PinholeCamera& camera,
                                          const Eigen::Isometry3d& optical_in_frame,
                                          const PersonModel& model,
                                          const PersonDetectorParams& params)
{
  std::vector<PersonDetection> found;
  for (const DepthSegment& s : depthSegments(depth_m, roi, camera, optical_in_frame, params)) {
    if (!s.reject_reason.empty()) continue;
    PersonDetection d;
    if (s.head_cut) {
      d.head_seen = false;
      d.head_shoulder.reject_reason = "head above the image";
      d.hu_distance = std::numeric_limits<double>::infinity();
    } else {
      d.head_shoulder = analyseHeadShoulder(s.mask, s.bbox, s.depth_m, camera, params);
      if (!d.head_shoulder.valid) continue;
      d.hu_distance = huDistance(d.head_shoulder.hu, model);
      if (d.hu_distance > model.distance_threshold) continue;
    }
    d.bbox = s.bbox;
    d.range_m = s.depth_m;
    d.height_m = s.top_m;
    d.width_m = s.width_m;
    // Where the person stands: the segment's centre at its depth, half a body depth (0.1 m)
    // behind the seen surface, seen from the camera; beyond the seen edge when cut at a side.
    const double half_px =
        std::max(0.5 * s.bbox.width, params.side_cut_half_width_m * camera.fx / s.depth_m);
    const double centre_u = s.side_cut < 0   ? s.bbox.br().x - half_px
                            : s.side_cut > 0 ? s.bbox.x + half_px
                                             : s.bbox.x + 0.5 * s.bbox.width;
    const Eigen::Vector3d ray((centre_u - camera.cx) / camera.fx,
                              (s.bbox.y + 0.5 * s.bbox.height - camera.cy) / camera.fy, 1.0);
    const Eigen::Vector3d surface = optical_in_frame * (s.depth_m * ray);
    Eigen::Vector2d away = (surface - optical_in_frame.translation()).head<2>();
    if (away.norm() > 1e-6) away.normalize();
    d.x_m = surface.x() + 0.1 * away.x();
    d.y_m = surface.y() + 0.1 * away.y();
    found.push_back(std::move(d));
  }
  std::sort(found.begin(), found.end(), [](const PersonDetection& a, const PersonDetection& b) {
    return a.hu_distance < b.hu_distance;
  });
  std::vector<PersonDetection> kept;
  for (PersonDetection& d : found) {
    const bool overlaps = std::any_of(kept.begin(), kept.end(), [&](const PersonDetection& k) {
      return iou(k.bbox, d.bbox) > 0.3;
    });
    if (!overlaps) kept.push_back(std::move(d));
  }
  return kept;
}

}  // namespace rfid_stereo_nav::core
