#include "rfid_stereo_nav/core/perception/disparity_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace rfid_stereo_nav::core
{

void writePfm(const std::string& path, const cv::Mat& image)
{
  if (image.type() != CV_32FC1) throw std::invalid_argument("writePfm: image must be CV_32FC1");
  std::ofstream f(path, std::ios::binary);
  f << "Pf\n" << image.cols << " " << image.rows << "\n-1.0\n";
  for (int y = image.rows - 1; y >= 0; --y) {
    f.write(reinterpret_cast<const char*>(image.ptr<float>(y)),
            static_cast<std::streamsize>(sizeof(float) * static_cast<std::size_t>(image.cols)));
  }
  if (!f) throw std::runtime_error(path + ": cannot write");
}

cv::Mat readPfm(const std::string& path)
{
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open");
  std::string magic;
  int width = 0, height = 0;
  double scale = 0.0;
  f >> magic >> width >> height >> scale;
  f.get();  // the single whitespace character before the data
  if (magic != "Pf" || width <= 0 || height <= 0 || scale == 0.0 || !f)
    throw std::runtime_error(path + ": not a greyscale PFM");
  cv::Mat image(height, width, CV_32FC1);
  for (int y = height - 1; y >= 0; --y) {
    f.read(reinterpret_cast<char*>(image.ptr<float>(y)),
           static_cast<std::streamsize>(sizeof(float) * static_cast<std::size_t>(width)));
  }
  if (!f) throw std::runtime_error(path + ": shorter than its header says");
  if (scale > 0.0) {  // big-endian data
    for (int y = 0; y < height; ++y) {
      auto* row = reinterpret_cast<std::uint8_t*>(image.ptr<float>(y));
      for (int x = 0; x < width; ++x) std::reverse(row + 4 * x, row + 4 * x + 4);
    }
  }
  return image;
}

DisparityScore scoreDisparity(const cv::Mat& estimate, const cv::Mat& truth, double threshold_px,
                              int skip_left_px)
{
  if (estimate.size() != truth.size() || estimate.type() != CV_32FC1 || truth.type() != CV_32FC1)
    throw std::invalid_argument("scoreDisparity: estimate and truth must be CV_32FC1 of one size");
  DisparityScore s;
  int bad = 0, with_estimate = 0;
  std::vector<float> errors;
  for (int y = 0; y < truth.rows; ++y) {
    const float* t = truth.ptr<float>(y);
    const float* e = estimate.ptr<float>(y);
    for (int x = std::max(0, skip_left_px); x < truth.cols; ++x) {
      if (!std::isfinite(t[x]) || x - t[x] < 0.0f) continue;
      ++s.evaluable;
      if (!std::isfinite(e[x])) {
        ++bad;
        continue;
      }
      ++with_estimate;
      const float err = std::abs(e[x] - t[x]);
      errors.push_back(err);
      if (err > threshold_px) ++bad;
    }
  }
  if (s.evaluable > 0) {
    s.bad_fraction = static_cast<double>(bad) / s.evaluable;
    s.density = static_cast<double>(with_estimate) / s.evaluable;
  }
  if (!errors.empty()) {
    auto mid = errors.begin() + static_cast<std::ptrdiff_t>(errors.size() / 2);
    std::nth_element(errors.begin(), mid, errors.end());
    s.median_error_px = *mid;
  }
  return s;
}

}  // namespace rfid_stereo_nav::core
