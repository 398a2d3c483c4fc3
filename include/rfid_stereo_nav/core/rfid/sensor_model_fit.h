// Fits a TableSensorModel from calibration data: reads of tags at known positions.
#pragma once

#include "rfid_stereo_nav/core/rfid/table_sensor_model.h"

#include <mrpt/math/TPose2D.h>

#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

struct TableFitParams
{
  /// Extent of the table in the antenna frame [m] and its cell side [m].
  double x_min_m = -2.0;
  double x_max_m = 6.0;
  double y_min_m = -3.0;
  double y_max_m = 3.0;
  double cell_size_m = 0.1;
  /// Standard deviation of the Gaussian that smooths the counts [cells] (0 = none).
  double smoothing_sigma_cells = 1.0;
  /// Pseudo-observations per cell pulling sparse cells towards the outside probability.
  double prior_strength = 2.0;
  /// Probabilities are clamped into [p_min, p_max] so that no single read is decisive.
  double p_min = 0.02;
  double p_max = 0.97;

  void validate() const;
};

/// Accumulates (antenna pose, tag position, seen) samples; fit() turns them into a table.
class TableModelFitter
{
 public:
  explicit TableModelFitter(const TableFitParams& params);

  /// One cycle's result for one tag at (tag_x_m, tag_y_m), both in the map frame.
  void add(const mrpt::math::TPose2D& antenna_in_map, double tag_x_m, double tag_y_m, bool seen);
  /// Detection frequency per cell, smoothed; outside the table the frequency of the samples
  /// that fell outside it. Throws std::runtime_error when no sample fell inside.
  SensorTable fit() const;
  std::size_t samples() const { return samples_; }

 private:
  TableFitParams params_;
  int size_x_, size_y_;
  std::vector<double> seen_, total_;
  double outside_seen_ = 0.0, outside_total_ = 0.0;
  std::size_t samples_ = 0;
};

/// Writes @p table as a sensor model YAML file (type: table) loadable by loadSensorModel().
void writeTableSensorModel(const SensorTable& table, const std::string& path,
                           const std::string& description);

}  // namespace rfid_stereo_nav::core
