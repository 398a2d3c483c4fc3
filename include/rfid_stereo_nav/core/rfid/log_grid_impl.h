// Implementation of forEachRowSpanInBox (template, header-only).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfid_stereo_nav::core
{
namespace detail
{

/// Intersects [lo, hi] with {x : a*x + b in [v_min, v_max]}.
inline void clipLinear(double a, double b, double v_min, double v_max, double& lo, double& hi)
{
  constexpr double kEps = 1e-12;
  if (std::abs(a) < kEps) {
    if (b < v_min || b > v_max) {
      lo = 1.0;
      hi = 0.0;
    }
    return;
  }
  double x1 = (v_min - b) / a;
  double x2 = (v_max - b) / a;
  if (x1 > x2) std::swap(x1, x2);
  lo = std::max(lo, x1);
  hi = std::min(hi, x2);
}

}  // namespace detail

template <class RowFn>
void forEachRowSpanInBox(const LogGrid& grid, const mrpt::math::TPose2D& antenna_in_map,
                         const AntennaBox& box, RowFn&& row_fn)
{
  const double c = std::cos(antenna_in_map.phi);
  const double s = std::sin(antenna_in_map.phi);
  const double res = grid.getResolution();
  const int size_x = static_cast<int>(grid.getSizeX());
  const int size_y = static_cast<int>(grid.getSizeY());

  // Bounding rows of the rotated box, so rows far outside cost nothing.
  double y_lo = std::numeric_limits<double>::infinity();
  double y_hi = -y_lo;
  for (const double u : {box.x_min_m, box.x_max_m}) {
    for (const double v : {box.y_min_m, box.y_max_m}) {
      const double y = antenna_in_map.y + s * u + c * v;
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
    }
  }
  const int cy_begin =
      std::max(0, static_cast<int>(std::ceil((y_lo - grid.getYMin()) / res - 0.5)));
  const int cy_end =
      std::min(size_y, static_cast<int>(std::floor((y_hi - grid.getYMin()) / res - 0.5)) + 1);

  for (int cy = cy_begin; cy < cy_end; ++cy) {
    const double dy = grid.idx2y(cy) - antenna_in_map.y;
    // Antenna-frame coordinates along the row: u = c*dx + s*dy, v = -s*dx + c*dy.
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    detail::clipLinear(c, s * dy, box.x_min_m, box.x_max_m, lo, hi);
    detail::clipLinear(-s, c * dy, box.y_min_m, box.y_max_m, lo, hi);
    if (!(lo <= hi)) continue;
    const double x_lo = antenna_in_map.x + lo;
    const double x_hi = antenna_in_map.x + hi;
    const int cx_begin =
        std::max(0, static_cast<int>(std::ceil((x_lo - grid.getXMin()) / res - 0.5)));
    const int cx_end =
        std::min(size_x, static_cast<int>(std::floor((x_hi - grid.getXMin()) / res - 0.5)) + 1);
    if (cx_begin < cx_end) row_fn(cy, cx_begin, cx_end);
  }
}

}  // namespace rfid_stereo_nav::core
