#include "rfid_stereo_nav/core/perception/hog_people.h"

namespace rfid_stereo_nav::core
{

HogPeopleDetector::HogPeopleDetector()
{
  hog_.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
}

std::vector<cv::Rect> HogPeopleDetector::detect(const cv::Mat& bgr) const
{
  std::vector<cv::Rect> found;
  std::vector<double> weights;
  hog_.detectMultiScale(bgr, found, weights, 0.0, cv::Size(8, 8), cv::Size(16, 16), 1.05, 2.0);
  return found;
}

}  // namespace rfid_stereo_nav::core
