// The baseline a user would pick instead of the paper's people detector: OpenCV's HOG people
// detector with its default linear SVM (Dalal and Triggs), on the whole frame. ROS-free.
#pragma once

#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>

#include <vector>

namespace rfid_stereo_nav::core
{

class HogPeopleDetector
{
 public:
  /// OpenCV's defaults for people: 8 px window stride, 16 px padding, scale step 1.05, the
  /// SVM's own threshold (0), overlapping windows grouped.
  HogPeopleDetector();

  /// The people in @p bgr (CV_8UC3 or CV_8UC1), as image rectangles [px].
  std::vector<cv::Rect> detect(const cv::Mat& bgr) const;

 private:
  cv::HOGDescriptor hog_;
};

}  // namespace rfid_stereo_nav::core
