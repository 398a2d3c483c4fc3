#include "rfid_stereo_nav/core/rfid/simplified_sensor_model.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <cmath>
#include <cstdio>

namespace rfid_stereo_nav::core
{

void SimplifiedSensorModelParams::validate() const
{
  auto bad = [](const std::string& what) { throw ConfigError("simplified sensor model: " + what); };
  if (!(near_m >= 0.0) || !(range_m > near_m)) bad("need 0 <= near_m < range_m");
  if (!(width_m > 0.0)) bad("width_m must be > 0");
  if (!(p_inside > 0.0 && p_inside < 1.0)) bad("p_inside must be in (0, 1)");
  if (!(p_outside > 0.0 && p_outside < 1.0)) bad("p_outside must be in (0, 1)");
}

SimplifiedSensorModelParams SimplifiedSensorModel::paramsFromYaml(const YamlParams& yaml)
{
  SimplifiedSensorModelParams p;
  yaml.get("near_m", p.near_m);
  yaml.get("range_m", p.range_m);
  yaml.get("width_m", p.width_m);
  yaml.get("p_inside", p.p_inside);
  yaml.get("p_outside", p.p_outside);
  validateIn(p, yaml.file());
  return p;
}

SimplifiedSensorModel::SimplifiedSensorModel(const SimplifiedSensorModelParams& params)
    : params_(params)
{
  params_.validate();
  box_ = AntennaBox{params_.near_m, params_.range_m, -0.5 * params_.width_m, 0.5 * params_.width_m};
  log_ratio_seen_ = static_cast<float>(std::log(params_.p_inside / params_.p_outside));
  log_ratio_missed_ =
      static_cast<float>(std::log((1.0 - params_.p_inside) / (1.0 - params_.p_outside)));
}

double SimplifiedSensorModel::detectionProbability(double x_m, double y_m) const
{
  const bool inside =
      x_m >= box_.x_min_m && x_m <= box_.x_max_m && y_m >= box_.y_min_m && y_m <= box_.y_max_m;
  return inside ? params_.p_inside : params_.p_outside;
}

void SimplifiedSensorModel::addLogLikelihoodRatio(const mrpt::math::TPose2D& antenna_in_map,
                                                  bool seen, LogGrid& grid, float weight) const
{
  const float delta = weight * (seen ? log_ratio_seen_ : log_ratio_missed_);
  float* data = grid.cellByIndex(0, 0);
  const int size_x = static_cast<int>(grid.getSizeX());
  forEachRowSpanInBox(grid, antenna_in_map, box_, [&](int cy, int cx_begin, int cx_end) {
    float* row = data + static_cast<std::ptrdiff_t>(cy) * size_x;
    for (int cx = cx_begin; cx < cx_end; ++cx) row[cx] += delta;
  });
}

double SimplifiedSensorModel::maxAbsLogRatio() const
{
  return std::max(std::abs(log_ratio_seen_), std::abs(log_ratio_missed_));
}

std::string SimplifiedSensorModel::describe() const
{
  char buf[160];
  std::snprintf(buf, sizeof(buf), "simplified %.2f-%.2f x %.2f m, %.2f inside / %.2f outside",
                params_.near_m, params_.range_m, params_.width_m, params_.p_inside,
                params_.p_outside);
  return buf;
}

}  // namespace rfid_stereo_nav::core
