#include "rfid_stereo_nav/core/perception/search_region.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>

namespace rfid_stereo_nav::core
{

void SearchRegionParams::validate() const
{
  if (!(near_m >= 0.0 && far_m > near_m))
    throw ConfigError("search region: need 0 <= near_m < far_m");
  if (!(half_width_m > 0.0)) throw ConfigError("search region: half_width_m must be > 0");
  if (!(recent_s > 0.0)) throw ConfigError("search region: recent_s must be > 0");
  if (!(sure_margin_m >= 0.0)) throw ConfigError("search region: sure_margin_m must be >= 0");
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

std::vector<Eigen::Vector2d> surelySearched(const BaseInMap& base, double half_view_rad,
                                            const SearchRegionParams& params)
{
  params.validate();
  if (!(half_view_rad > 0.0 && half_view_rad < M_PI / 2)) return {};
  const double m = params.sure_margin_m, tan_h = std::tan(half_view_rad);
  // The view's edge moved inwards by m: |y| <= x tan h - m / cos h (base frame).
  const double edge_offset = m / std::cos(half_view_rad);
  const auto half = [&](double x) {
    return std::min(params.half_width_m - m, x * tan_h - edge_offset);
  };
  const double x_far = params.far_m - m;
  const double x_near = std::max(params.near_m + m, edge_offset / tan_h);  // the view opens
  if (!(x_near < x_far) || !(half(x_far) > 0.0)) return {};
  std::vector<double> xs{x_near};
  const double x_corner = (params.half_width_m - m + edge_offset) / tan_h;
  if (x_corner > x_near && x_corner < x_far) xs.push_back(x_corner);
  xs.push_back(x_far);
  const Eigen::Vector2d origin(base.x_m, base.y_m);
  const Eigen::Vector2d ahead(std::cos(base.yaw_rad), std::sin(base.yaw_rad));
  const Eigen::Vector2d left(-ahead.y(), ahead.x());
  // The right-hand boundary outwards, then the left-hand one back; at the view's apex the two
  // meet in one point.
  std::vector<Eigen::Vector2d> polygon;
  for (const double x : xs) polygon.push_back(origin + x * ahead - std::max(0.0, half(x)) * left);
  for (auto x = xs.rbegin(); x != xs.rend(); ++x)
    polygon.push_back(origin + *x * ahead + std::max(0.0, half(*x)) * left);
  if ((polygon.front() - polygon.back()).norm() < 1e-9) polygon.pop_back();
  return polygon;
}

std::vector<Eigen::Vector2d> peopleSearched(const std::vector<TrackedTag>& tags,
                                            const BaseInMap& base, double fx_px, double cx_px,
                                            int width_px, const SearchRegionParams& params)
{
  const bool ahead = std::any_of(tags.begin(), tags.end(), [](const TrackedTag& t) {
    return t.search_region && t.description.kind == TagKind::kPerson;
  });
  if (!ahead || !(fx_px > 0.0)) return {};
  const double half_view_rad = std::atan2(std::min(cx_px, width_px - cx_px), fx_px);
  return surelySearched(base, half_view_rad, params);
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
