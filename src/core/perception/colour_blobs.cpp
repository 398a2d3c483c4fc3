#include "rfid_stereo_nav/core/perception/colour_blobs.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <stdexcept>

namespace rfid_stereo_nav::core
{

void ColourBlobParams::validate() const
{
  for (const int side : {open_px, close_px}) {
    if (side < 1 || side % 2 == 0)
      throw ConfigError("colour blobs: open_px and close_px must be odd and positive");
  }
  if (min_pixels < 1) throw ConfigError("colour blobs: min_pixels must be >= 1");
}

std::vector<ColourBlob> findColourBlobs(const cv::Mat& bgr, const cv::Rect& roi,
                                        const TagDescription& d, const ColourBlobParams& params)
{
  params.validate();
  if (bgr.type() != CV_8UC3) throw std::invalid_argument("colour blobs: image must be 8-bit BGR");
  const cv::Rect r = roi & cv::Rect(0, 0, bgr.cols, bgr.rows);
  if (r.empty()) return {};
  cv::Mat hsv, mask;
  cv::cvtColor(bgr(r), hsv, cv::COLOR_BGR2HSV);
  if (d.hue_min <= d.hue_max) {
    cv::inRange(hsv, cv::Scalar(d.hue_min, d.sat_min, d.val_min), cv::Scalar(d.hue_max, 255, 255),
                mask);
  } else {  // a red that wraps: [hue_min, 179] and [0, hue_max]
    cv::Mat upper;
    cv::inRange(hsv, cv::Scalar(d.hue_min, d.sat_min, d.val_min), cv::Scalar(179, 255, 255), mask);
    cv::inRange(hsv, cv::Scalar(0, d.sat_min, d.val_min), cv::Scalar(d.hue_max, 255, 255), upper);
    mask |= upper;
  }
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN,
                   cv::getStructuringElement(cv::MORPH_RECT, {params.open_px, params.open_px}));
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE,
                   cv::getStructuringElement(cv::MORPH_RECT, {params.close_px, params.close_px}));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<ColourBlob> blobs;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < params.min_pixels) continue;
    const cv::Rect box(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                       stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
    ColourBlob b;
    b.bbox = box + r.tl();
    b.pixels = area;
    b.mask = (labels(box) == i);
    blobs.push_back(std::move(b));
  }
  std::sort(blobs.begin(), blobs.end(),
            [](const ColourBlob& a, const ColourBlob& b) { return a.pixels > b.pixels; });
  return blobs;
}

}  // namespace rfid_stereo_nav::core
