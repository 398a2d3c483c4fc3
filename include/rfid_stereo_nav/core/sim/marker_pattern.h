// The cells of a printed AprilTag 36h11 marker, as the renderer paints them.
#pragma once

#include <cstdint>

namespace rfid_stereo_nav::core
{

/// Cells across the black square of an AprilTag 36h11 marker: 6 data bits and a border of one.
constexpr int kMarkerCells = 8;

/**
 * The 8 x 8 cells of AprilTag 36h11 marker @p id (0-586) as OpenCV's aruco dictionary draws
 * it: bit (row * 8 + col) set for a black cell, row 0 at the top, col 0 at the left, seen from
 * the front. Thread-safe; the table is built once on first use. Throws std::invalid_argument
 * for an id outside the dictionary.
 */
std::uint64_t aprilTag36h11Cells(int id);

}  // namespace rfid_stereo_nav::core
