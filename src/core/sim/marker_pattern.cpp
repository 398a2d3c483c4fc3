#include "rfid_stereo_nav/core/sim/marker_pattern.h"

#include "rfid_stereo_nav/core/drivers/tag_memory.h"

#include <opencv2/aruco.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{
namespace
{

std::vector<std::uint64_t> buildTable()
{
  const cv::Ptr<cv::aruco::Dictionary> dictionary =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_APRILTAG_36h11);
  std::vector<std::uint64_t> table(static_cast<std::size_t>(kMaxMarkerId + 1), 0);
  for (int id = 0; id <= kMaxMarkerId; ++id) {
    cv::Mat cells;
    // One pixel per cell, border included: the image is the cell grid itself.
    dictionary->drawMarker(id, kMarkerCells, cells, 1);
    std::uint64_t bits = 0;
    for (int r = 0; r < kMarkerCells; ++r) {
      for (int c = 0; c < kMarkerCells; ++c) {
        if (cells.at<std::uint8_t>(r, c) < 128) bits |= std::uint64_t{1} << (r * kMarkerCells + c);
      }
    }
    table[static_cast<std::size_t>(id)] = bits;
  }
  return table;
}

}  // namespace

std::uint64_t aprilTag36h11Cells(int id)
{
  if (id < 0 || id > kMaxMarkerId) {
    throw std::invalid_argument("AprilTag 36h11 has markers 0-586, not " + std::to_string(id));
  }
  // A function-local static is initialised once, thread-safely, by the first caller.
  static const std::vector<std::uint64_t> table = buildTable();
  return table[static_cast<std::size_t>(id)];
}

}  // namespace rfid_stereo_nav::core
