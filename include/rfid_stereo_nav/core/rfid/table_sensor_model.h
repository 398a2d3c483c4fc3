// A sensor model learned from calibration data: detection frequency per antenna-frame cell
// (the paper's Fig. 5), constant over each table cell.
#pragma once

#include "rfid_stereo_nav/core/rfid/sensor_model.h"

#include <vector>

namespace rfid_stereo_nav::core
{

/// The table of a TableSensorModel. Cell (ix, iy) is centred at
/// (x_min_m + (ix + 0.5) * cell_size_m, y_min_m + (iy + 0.5) * cell_size_m), antenna frame.
struct SensorTable
{
  double x_min_m = 0.0;
  double y_min_m = 0.0;
  double cell_size_m = 0.1;
  int size_x = 0;
  int size_y = 0;
  /// P(seen) per cell, row-major with x fastest, each in (0, 1).
  std::vector<double> p_seen;
  /// P(seen) outside the table, in (0, 1).
  double p_outside = 0.05;

  /// Throws ConfigError naming @p context unless sizes agree and probabilities lie in (0, 1).
  void validate(const std::string& context) const;
};

class TableSensorModel : public SensorModel
{
 public:
  explicit TableSensorModel(SensorTable table);
  /// Keys: x_min_m, y_min_m, cell_size_m, size_x, size_y, p_outside, p_seen (list, x fastest).
  static SensorTable tableFromYaml(const YamlParams& yaml);

  double detectionProbability(double x_m, double y_m) const override;
  double outsideProbability() const override { return table_.p_outside; }
  /// Bounding box of the cells whose P(seen) differs from p_outside.
  AntennaBox support() const override { return box_; }
  /// Bounding box of the cells whose P(seen) is at least half the table's largest.
  AntennaBox majorArea() const override { return major_; }
  void addLogLikelihoodRatio(const mrpt::math::TPose2D& antenna_in_map, bool seen, LogGrid& grid,
                             float weight = 1.0f) const override;
  double maxAbsLogRatio() const override { return max_abs_log_ratio_; }
  std::string describe() const override;

  const SensorTable& table() const { return table_; }

 private:
  /// Index of the table cell holding antenna-frame (x_m, y_m), or -1 outside the table.
  int cellIndex(double x_m, double y_m) const;

  SensorTable table_;
  AntennaBox box_;
  AntennaBox major_;
  std::vector<float> log_ratio_seen_;
  std::vector<float> log_ratio_missed_;
  double max_abs_log_ratio_ = 0.0;
};

}  // namespace rfid_stereo_nav::core
