// The paper's simplified antenna model (its Fig. 6): a constant likelihood inside a
// rectangular major detection area in front of the antenna, another constant outside.
#pragma once

#include "rfid_stereo_nav/core/rfid/sensor_model.h"

namespace rfid_stereo_nav::core
{

struct SimplifiedSensorModelParams
{
  /// Near edge of the major detection area along the boresight [m] (0 = at the antenna).
  double near_m = 0.0;
  /// Far edge of the major detection area along the boresight [m] (paper: about 4 m).
  double range_m = 4.0;
  /// Full width of the area across the boresight, centred on it [m] (paper: about 1.8 m).
  double width_m = 1.8;
  /// P(seen | tag inside the area) (paper: 0.9).
  double p_inside = 0.9;
  /// P(seen | tag outside the area) (paper: 0.5).
  double p_outside = 0.5;

  /// Throws ConfigError unless 0 <= near < range, width > 0 and both probabilities in (0,1).
  void validate() const;
};

class SimplifiedSensorModel : public SensorModel
{
 public:
  explicit SimplifiedSensorModel(const SimplifiedSensorModelParams& params);
  static SimplifiedSensorModelParams paramsFromYaml(const YamlParams& yaml);

  double detectionProbability(double x_m, double y_m) const override;
  double outsideProbability() const override { return params_.p_outside; }
  AntennaBox support() const override { return box_; }
  AntennaBox majorArea() const override { return box_; }
  void addLogLikelihoodRatio(const mrpt::math::TPose2D& antenna_in_map, bool seen, LogGrid& grid,
                             float weight = 1.0f) const override;
  double maxAbsLogRatio() const override;
  std::string describe() const override;

  const SimplifiedSensorModelParams& params() const { return params_; }

 private:
  SimplifiedSensorModelParams params_;
  AntennaBox box_;
  float log_ratio_seen_;
  float log_ratio_missed_;
};

}  // namespace rfid_stereo_nav::core
