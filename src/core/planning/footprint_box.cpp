#include "rfid_stereo_nav/core/planning/footprint_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfid_stereo_nav::core
{

FootprintBox footprintWithin(double half_length_m, double half_width_m, double yaw_rad,
                             double spread_rad)
{
  const double spread = std::abs(spread_rad);
  const double l = std::max(half_length_m, half_width_m), w = std::min(half_length_m, half_width_m);
  if (!(w > 0.0) || !(spread < 0.5 * M_PI)) return {};
  // Turned by |t| <= spread, the footprint reaches l cos t + w sin t along yaw and
  // l sin t + w cos t across: r cos(t - phi) and r sin(t + phi), phi = atan(w / l).
  const double r = std::hypot(l, w), phi = std::atan2(w, l);
  const double along = spread >= phi ? r : r * std::cos(spread - phi);
  const double across = spread >= 0.5 * M_PI - phi ? r : r * std::sin(spread + phi);
  const double yaw = half_length_m >= half_width_m ? yaw_rad : yaw_rad + 0.5 * M_PI;
  return FootprintBox{along, across, yaw};
}

namespace
{

/// Twice the standard deviation of @p e's position along the unit vector (@p ux, @p uy) [m].
double errorAlong(const PositionEstimate& e, double ux, double uy)
{
  const double var = ux * ux * e.cov_xx_m2 + 2.0 * ux * uy * e.cov_xy_m2 + uy * uy * e.cov_yy_m2;
  return 2.0 * std::sqrt(std::max(0.0, var));
}

}  // namespace

FootprintBox withPositionError(FootprintBox box, const PositionEstimate& e)
{
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  box.error_length_m = errorAlong(e, c, s);
  box.error_width_m = errorAlong(e, -s, c);
  return box;
}

FootprintBox footprintBetweenWalls(double half_length_m, double half_width_m,
                                   const PositionEstimate& e,
                                   const std::vector<CorridorStrip>& strips)
{
  const double l = half_length_m, w = half_width_m;
  if (!(l > 0.0) || !(w > 0.0) || strips.empty()) return {};
  const std::size_t deepest = deepestStrip(e.x_m, e.y_m, strips);
  const CorridorStrip& d = strips[deepest];
  const double len = std::hypot(d.to.x_m - d.from.x_m, d.to.y_m - d.from.y_m);
  const double ux = (d.to.x_m - d.from.x_m) / len, uy = (d.to.y_m - d.from.y_m) / len;
  // How far the true centre may lie from the estimate: across and along the deepest strip (its
  // walls are straight), anywhere for the other strips.
  const double across_m = errorAlong(e, -uy, ux), along_m = errorAlong(e, ux, uy);
  const double anywhere_m = radiusError(e);
  constexpr int kSteps = 180;  // orientations over half a turn (the footprint is symmetric)
  const double step = M_PI / kSteps;
  // A corner moves at most r per radian: every orientation that fits lies within half a step of
  // a sample that passes with this much more room, and reaches at most this much further.
  const double slack = 0.5 * step * std::hypot(l, w);
  // Whether a corner at (x, y) is outside the free space wherever the centre truly is.
  const auto outside = [&](double x, double y) {
    const double rx = x - d.from.x_m, ry = y - d.from.y_m;
    const double along = rx * ux + ry * uy, across = std::abs(-rx * uy + ry * ux);
    const double beyond_deepest =
        std::max({across - d.half_width_m - across_m, -along - along_m, along - len - along_m});
    if (beyond_deepest <= slack) return false;
    for (std::size_t i = 0; i < strips.size(); ++i)
      if (i != deepest && stripClearance(x, y, strips[i]) >= -anywhere_m - slack) return false;
    return true;
  };
  const double frame = std::atan2(uy, ux);
  double reach_along = 0.0, reach_across = 0.0;
  int fitting = 0;
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * step;  // relative to the strip
    const double c = std::cos(frame + t), s = std::sin(frame + t);
    bool fits = true;
    for (const double su : {-1.0, 1.0})
      for (const double sv : {-1.0, 1.0})
        fits = fits && !outside(e.x_m + su * l * c - sv * w * s, e.y_m + su * l * s + sv * w * c);
    if (!fits) continue;
    ++fitting;
    reach_along = std::max(reach_along, l * std::abs(std::cos(t)) + w * std::abs(std::sin(t)));
    reach_across = std::max(reach_across, l * std::abs(std::sin(t)) + w * std::abs(std::cos(t)));
  }
  // Nothing fits: the estimate is off by more than its error; the circle alone bounds it.
  if (fitting == 0 || fitting == kSteps) return {};
  return withPositionError(FootprintBox{reach_along + slack, reach_across + slack, frame}, e);
}

}  // namespace rfid_stereo_nav::core
