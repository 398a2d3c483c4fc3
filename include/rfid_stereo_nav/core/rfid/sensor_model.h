// RFID sensor models P(seen | tag at a position relative to one antenna).
#pragma once

#include "rfid_stereo_nav/core/rfid/log_grid.h"

#include <memory>
#include <string>

namespace rfid_stereo_nav::core
{

class YamlParams;

/**
 * The likelihood of one antenna's read of one tag in one inventory cycle, as a function of
 * the tag's position (x_m, y_m) in the antenna frame (x along the boresight, y to the left,
 * metres). Outside support() the detection probability is the constant outsideProbability().
 *
 * The posterior only needs the likelihood up to a factor constant over the map, so updates
 * add log(P(o | cell) / P(o | outside)) to the cells inside support(); cells outside get 0.
 */
class SensorModel
{
 public:
  virtual ~SensorModel() = default;

  /// P(seen | tag at (x_m, y_m) in the antenna frame), in (0, 1).
  virtual double detectionProbability(double x_m, double y_m) const = 0;
  /// The detection probability everywhere outside support(), in (0, 1).
  virtual double outsideProbability() const = 0;
  /// The antenna-frame box outside which detectionProbability() == outsideProbability().
  virtual AntennaBox support() const = 0;
  /**
   * Adds @p weight * log(P(seen|cell)/P(seen|outside)) (or the same for a miss when !seen)
   * to every cell of @p grid inside support() placed at @p antenna_in_map (map frame, metres
   * and radians). Must agree with detectionProbability() at cell centres.
   */
  virtual void addLogLikelihoodRatio(const mrpt::math::TPose2D& antenna_in_map, bool seen,
                                     LogGrid& grid, float weight = 1.0f) const = 0;
  /// The antenna-frame box where a detection is likely (the paper's major detection area); a
  /// tag's grid is placed to cover it at the first detection.
  virtual AntennaBox majorArea() const = 0;
  /// Largest absolute value addLogLikelihoodRatio() can add to one cell.
  virtual double maxAbsLogRatio() const = 0;
  /// One line for logs, e.g. "simplified 4.0 x 1.8 m, 0.90 inside / 0.50 outside".
  virtual std::string describe() const = 0;
};

using SensorModelPtr = std::shared_ptr<const SensorModel>;

/**
 * Loads a sensor model YAML file: key `type` is `simplified` or `table`, the remaining keys
 * are those of SimplifiedSensorModelParams or TableSensorModel::fromYaml. Throws ConfigError
 * naming the file and key.
 */
SensorModelPtr loadSensorModel(const std::string& path);
/// The same from an already opened mapping.
SensorModelPtr loadSensorModel(const YamlParams& params);

}  // namespace rfid_stereo_nav::core
