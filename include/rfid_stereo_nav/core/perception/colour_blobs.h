// The paper's obstacle segmentation (its section 4): HSV conversion, thresholds from the colour
// written in the tag's memory, morphological opening and closing, connected-component
// labelling. Only inside a region of interest. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/drivers/tag_memory.h"

#include <opencv2/core.hpp>

#include <vector>

namespace rfid_stereo_nav::core
{

struct ColourBlobParams
{
  int open_px = 3;      ///< side of the opening's square element [px] (removes specks)
  int close_px = 7;     ///< side of the closing's square element [px] (joins a blob's parts)
  int min_pixels = 40;  ///< smaller components are dropped

  /// Throws ConfigError for element sides that are not odd and positive, or min_pixels < 1.
  void validate() const;
};

struct ColourBlob
{
  cv::Rect bbox;  ///< in full-image pixels
  int pixels = 0;
  /// The blob's own pixels (CV_8UC1, 255 inside), of bbox's size.
  cv::Mat mask;
};

/**
 * The blobs of @p bgr (CV_8UC3) inside @p roi whose colour is within @p description's HSV box
 * (hue_min..hue_max, wrapping past 179 when hue_min > hue_max; saturation >= sat_min, value
 * >= val_min), largest first. An empty or off-image @p roi gives none. Throws
 * std::invalid_argument for an image that is not 8-bit BGR.
 */
std::vector<ColourBlob> findColourBlobs(const cv::Mat& bgr, const cv::Rect& roi,
                                        const TagDescription& description,
                                        const ColourBlobParams& params = {});

}  // namespace rfid_stereo_nav::core
