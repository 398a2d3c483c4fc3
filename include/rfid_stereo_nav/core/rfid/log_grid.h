// The posterior grid type and the scanline rasteriser the sensor models share.
#pragma once

#include <mrpt/containers/CDynamicGrid.h>
#include <mrpt/math/TPose2D.h>

namespace rfid_stereo_nav::core
{

/**
 * Unnormalised log-probability per cell (natural log) of a tag's position in the map frame.
 * Cell (cx, cy) covers [x_min + cx*res, x_min + (cx+1)*res) x [y_min + cy*res, ...) [m];
 * storage is row-major with x fastest, so a row of cells is contiguous.
 */
using LogGrid = mrpt::containers::CDynamicGrid<float>;

/// An axis-aligned box in the antenna frame (x along the boresight, y to the left) [m].
struct AntennaBox
{
  double x_min_m = 0.0;
  double x_max_m = 0.0;
  double y_min_m = 0.0;
  double y_max_m = 0.0;
};

/**
 * Calls @p row_fn(cy, cx_begin, cx_end) for every grid row that has cell centres inside
 * @p box placed at @p antenna_in_map; cells cx_begin <= cx < cx_end of row cy have their
 * centre inside the box. Rows and columns are clipped to the grid. O(rows + calls).
 */
template <class RowFn>
void forEachRowSpanInBox(const LogGrid& grid, const mrpt::math::TPose2D& antenna_in_map,
                         const AntennaBox& box, RowFn&& row_fn);

}  // namespace rfid_stereo_nav::core

#include "rfid_stereo_nav/core/rfid/log_grid_impl.h"
