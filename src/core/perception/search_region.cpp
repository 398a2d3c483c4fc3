#include "rfid_stereo_nav/core/perception/search_region.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <cmath>

namespace rfid_stereo_nav::core
{

void SearchRegionParams::validate() const
{
  if (!(near_m >= 0.0 && far_m > near_m))
    throw ConfigError("search region: need 0 <= near_m < far_m");
  if (!(half_width_m > 0.0)) throw ConfigError("search region: half_width_m must be > 0");
  if (!(recent_s > 0.0)) throw ConfigError("search region: recent_s must be > 0");
}

TrackedTag searchAhead(const std::string& tag_id, const TagDescription& description, double x_m,
                       double y_m, double yaw_rad, const SearchRegionParams& params)
{
  params.validate();
  const Eigen::Vector2d origin(x_m, y_m);
  const Eigen::Vector2d ahead(std::cos(yaw_rad), std::sin(yaw_rad));
  const Eigen::Vector2d left(-ahead.y(), ahead.x());
  TrackedTag t;
  t.tag_id = tag_id;
  t.description = description;
  const double w = params.half_width_m;
  for (const auto& [along, across] : {std::pair{params.near_m, -w}, std::pair{params.far_m, -w},
                                      std::pair{params.far_m, w}, std::pair{params.near_m, w}})
    t.region_map.push_back(origin + along * ahead + across * left);
  const double length = params.far_m - params.near_m;
  t.region_area_m2 = length * 2.0 * w;
  t.search_region = true;
  t.posterior.mean_m = origin + 0.5 * (params.near_m + params.far_m) * ahead;
  // A uniform distribution's spread (side / sqrt(12)) along and across: the gate (2 sigma
  // beyond person_gate_m) then reaches the region's far corners.
  const Eigen::Matrix2d axes = (Eigen::Matrix2d() << ahead, left).finished();
  const Eigen::Vector2d var(length * length / 12.0, 4.0 * w * w / 12.0);
  t.posterior.cov_m2 = axes * var.asDiagonal() * axes.transpose();
  return t;
}

std::vector<TrackedTag> tagsToLookFor(const std::vector<KnownTag>& tags,
                                      const std::optional<BaseInMap>& base,
                                      const SearchRegionParams& params)
{
  params.validate();
  std::vector<TrackedTag> out;
  for (const KnownTag& k : tags) {
    const TagKind kind = k.description.kind;
    if (kind == TagKind::kPerson) {
      if (!(k.since_read_s <= params.recent_s)) continue;
      if (base) {
        out.push_back(
            searchAhead(k.tag_id, k.description, base->x_m, base->y_m, base->yaw_rad, params));
        continue;
      }
    } else if (kind != TagKind::kObstacle) {
      continue;
    }
    TrackedTag t;
    t.tag_id = k.tag_id;
    t.description = k.description;
    t.posterior = k.posterior;
    t.region_area_m2 = k.area90_m2;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace rfid_stereo_nav::core
