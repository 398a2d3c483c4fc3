#include "rfid_stereo_nav/core/planning/near_field_limit.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>

namespace rfid_stereo_nav::core
{

void NearFieldLimitParams::validate() const
{
  if (!(stop_gap_m >= 0.0)) throw ConfigError("near_field.stop_gap_m must be >= 0");
  if (!(slow_gap_m > stop_gap_m)) throw ConfigError("near_field.slow_gap_m must be > stop_gap_m");
  if (!(max_age_s > 0.0)) throw ConfigError("near_field.max_age_s must be > 0");
}

BodyTwist limitForNearField(const BodyTwist& command, double ahead_m, double age_s,
                            double robot_radius_m, const NearFieldLimitParams& params)
{
  if (!(command.linear_mps > 0.0)) return command;
  BodyTwist limited = command;
  if (!(age_s >= 0.0 && age_s <= params.max_age_s) || std::isnan(ahead_m)) {
    limited.linear_mps = 0.0;
    return limited;
  }
  const double gap_m = ahead_m - robot_radius_m;
  const double scale =
      std::clamp((gap_m - params.stop_gap_m) / (params.slow_gap_m - params.stop_gap_m), 0.0, 1.0);
  limited.linear_mps = command.linear_mps * scale;
  return limited;
}

std::function<bool(const Eigen::Vector3d&)> mapWalls(const std::vector<CorridorStrip>& strips,
                                                     const mrpt::math::TPose2D& base_in_map,
                                                     double margin_m)
{
  if (margin_m < 0.0) return [](const Eigen::Vector3d&) { return false; };
  const double c = std::cos(base_in_map.phi), s = std::sin(base_in_map.phi);
  return [strips, base_in_map, margin_m, c, s](const Eigen::Vector3d& p) {
    return wallClearance(base_in_map.x + c * p.x() - s * p.y(),
                         base_in_map.y + s * p.x() + c * p.y(), strips) < margin_m;
  };
}

}  // namespace rfid_stereo_nav::core
