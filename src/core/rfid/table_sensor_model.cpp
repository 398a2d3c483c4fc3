#include "rfid_stereo_nav/core/rfid/table_sensor_model.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rfid_stereo_nav::core
{

void SensorTable::validate(const std::string& context) const
{
  auto bad = [&](const std::string& what) { throw ConfigError(context + ": " + what); };
  if (!(cell_size_m > 0.0)) bad("cell_size_m must be > 0");
  if (size_x <= 0 || size_y <= 0) bad("size_x and size_y must be > 0");
  if (!std::isfinite(x_min_m) || !std::isfinite(y_min_m)) bad("x_min_m, y_min_m must be finite");
  if (p_seen.size() != static_cast<std::size_t>(size_x) * static_cast<std::size_t>(size_y)) {
    bad("p_seen has " + std::to_string(p_seen.size()) +
        " values, size_x * size_y = " + std::to_string(size_x * size_y));
  }
  for (std::size_t i = 0; i < p_seen.size(); ++i) {
    if (!(p_seen[i] > 0.0 && p_seen[i] < 1.0)) {
      bad("p_seen[" + std::to_string(i) + "] = " + std::to_string(p_seen[i]) + " is not in (0, 1)");
    }
  }
  if (!(p_outside > 0.0 && p_outside < 1.0)) bad("p_outside must be in (0, 1)");
}

SensorTable TableSensorModel::tableFromYaml(const YamlParams& yaml)
{
  SensorTable t;
  yaml.require("x_min_m", t.x_min_m);
  yaml.require("y_min_m", t.y_min_m);
  yaml.require("cell_size_m", t.cell_size_m);
  yaml.require("size_x", t.size_x);
  yaml.require("size_y", t.size_y);
  yaml.require("p_outside", t.p_outside);
  t.p_seen = yaml.requireNumbers("p_seen");
  t.validate(yaml.file());
  return t;
}

TableSensorModel::TableSensorModel(SensorTable table) : table_(std::move(table))
{
  table_.validate("table sensor model");
  const double cs = table_.cell_size_m;
  // The support: the cells that differ from the outside level (fitted tables have many equal
  // to it, clamped); elsewhere the log-ratio is exactly 0 and need not be added.
  {
    int lo_x = table_.size_x, hi_x = -1, lo_y = table_.size_y, hi_y = -1;
    for (int iy = 0; iy < table_.size_y; ++iy) {
      for (int ix = 0; ix < table_.size_x; ++ix) {
        if (table_.p_seen[static_cast<std::size_t>(iy * table_.size_x + ix)] == table_.p_outside) {
          continue;
        }
        lo_x = std::min(lo_x, ix);
        hi_x = std::max(hi_x, ix);
        lo_y = std::min(lo_y, iy);
        hi_y = std::max(hi_y, iy);
      }
    }
    if (hi_x < 0) lo_x = lo_y = hi_x = hi_y = 0;  // all outside: an empty support
    box_ = AntennaBox{table_.x_min_m + lo_x * cs, table_.x_min_m + (hi_x + 1) * cs,
                      table_.y_min_m + lo_y * cs, table_.y_min_m + (hi_y + 1) * cs};
    if (hi_x < 0) box_.x_max_m = box_.x_min_m;
  }
  const double p_max = *std::max_element(table_.p_seen.begin(), table_.p_seen.end());
  int ix_lo = table_.size_x, ix_hi = -1, iy_lo = table_.size_y, iy_hi = -1;
  for (int iy = 0; iy < table_.size_y; ++iy) {
    for (int ix = 0; ix < table_.size_x; ++ix) {
      if (table_.p_seen[static_cast<std::size_t>(iy * table_.size_x + ix)] < 0.5 * p_max) continue;
      ix_lo = std::min(ix_lo, ix);
      ix_hi = std::max(ix_hi, ix);
      iy_lo = std::min(iy_lo, iy);
      iy_hi = std::max(iy_hi, iy);
    }
  }
  major_ = AntennaBox{table_.x_min_m + ix_lo * cs, table_.x_min_m + (ix_hi + 1) * cs,
                      table_.y_min_m + iy_lo * cs, table_.y_min_m + (iy_hi + 1) * cs};
  const double log_out_seen = std::log(table_.p_outside);
  const double log_out_missed = std::log(1.0 - table_.p_outside);
  log_ratio_seen_.reserve(table_.p_seen.size());
  log_ratio_missed_.reserve(table_.p_seen.size());
  for (const double p : table_.p_seen) {
    log_ratio_seen_.push_back(static_cast<float>(std::log(p) - log_out_seen));
    log_ratio_missed_.push_back(static_cast<float>(std::log(1.0 - p) - log_out_missed));
    max_abs_log_ratio_ = std::max({max_abs_log_ratio_, std::abs(double(log_ratio_seen_.back())),
                                   std::abs(double(log_ratio_missed_.back()))});
  }
}

int TableSensorModel::cellIndex(double x_m, double y_m) const
{
  const double fx = (x_m - table_.x_min_m) / table_.cell_size_m;
  const double fy = (y_m - table_.y_min_m) / table_.cell_size_m;
  if (!(fx >= 0.0 && fy >= 0.0)) return -1;
  const int ix = static_cast<int>(fx);
  const int iy = static_cast<int>(fy);
  if (ix >= table_.size_x || iy >= table_.size_y) return -1;
  return iy * table_.size_x + ix;
}

double TableSensorModel::detectionProbability(double x_m, double y_m) const
{
  const int i = cellIndex(x_m, y_m);
  return i < 0 ? table_.p_outside : table_.p_seen[static_cast<std::size_t>(i)];
}

void TableSensorModel::addLogLikelihoodRatio(const mrpt::math::TPose2D& antenna_in_map, bool seen,
                                             LogGrid& grid, float weight) const
{
  const std::vector<float>& lut = seen ? log_ratio_seen_ : log_ratio_missed_;
  const double c = std::cos(antenna_in_map.phi);
  const double s = std::sin(antenna_in_map.phi);
  const double res = grid.getResolution();
  const double inv_cell = 1.0 / table_.cell_size_m;
  float* data = grid.cellByIndex(0, 0);
  const int size_x = static_cast<int>(grid.getSizeX());
  forEachRowSpanInBox(grid, antenna_in_map, box_, [&](int cy, int cx_begin, int cx_end) {
    const double dx = grid.idx2x(cx_begin) - antenna_in_map.x;
    const double dy = grid.idx2y(cy) - antenna_in_map.y;
    // Table coordinates advance by a constant step per grid column.
    double fx = (c * dx + s * dy - table_.x_min_m) * inv_cell;
    double fy = (-s * dx + c * dy - table_.y_min_m) * inv_cell;
    const double step_fx = c * res * inv_cell;
    const double step_fy = -s * res * inv_cell;
    float* row = data + static_cast<std::ptrdiff_t>(cy) * size_x;
    for (int cx = cx_begin; cx < cx_end; ++cx, fx += step_fx, fy += step_fy) {
      // The span test is on cell centres in the closed box: clamp the far edge into the table.
      const int ix = std::min(std::max(static_cast<int>(fx), 0), table_.size_x - 1);
      const int iy = std::min(std::max(static_cast<int>(fy), 0), table_.size_y - 1);
      row[cx] += weight * lut[static_cast<std::size_t>(iy * table_.size_x + ix)];
    }
  });
}

std::string TableSensorModel::describe() const
{
  char buf[200];
  std::snprintf(buf, sizeof(buf), "table %d x %d cells of %.2f m from (%.2f, %.2f), %.2f outside",
                table_.size_x, table_.size_y, table_.cell_size_m, table_.x_min_m, table_.y_min_m,
                table_.p_outside);
  return buf;
}

}  // namespace rfid_stereo_nav::core
