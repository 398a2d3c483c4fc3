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

FootprintBox footprintBetweenWalls(double half_length_m, double half_width_m, double x_m,
                                   double y_m, double offset_m,
                                   const std::vector<CorridorStrip>& strips)
{
  const double l = half_length_m, w = half_width_m;
  if (!(l > 0.0) || !(w > 0.0) || strips.empty()) return {};
  const CorridorStrip* deepest = &strips.front();
  double deepest_m = -std::numeric_limits<double>::infinity();
  for (const CorridorStrip& s : strips) {
    const double c = wallClearance(x_m, y_m, {s});
    if (c > deepest_m) {
      deepest_m = c;
      deepest = &s;
    }
  }
  const double frame =
      std::atan2(deepest->to.y_m - deepest->from.y_m, deepest->to.x_m - deepest->from.x_m);
  constexpr int kSteps = 180;  // orientations over half a turn (the footprint is symmetric)
  const double step = M_PI / kSteps;
  // A corner moves at most r per radian: every orientation that fits lies within half a step of
  // a sample that passes with this much more room, and reaches at most this much further.
  const double slack = 0.5 * step * std::hypot(l, w);
  double along = 0.0, across = 0.0;
  int fitting = 0;
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * step;  // relative to the strip
    const double c = std::cos(frame + t), s = std::sin(frame + t);
    bool fits = true;
    for (const double su : {-1.0, 1.0})
      for (const double sv : {-1.0, 1.0})
        fits = fits && wallClearance(x_m + su * l * c - sv * w * s, y_m + su * l * s + sv * w * c,
                                     strips) >= -offset_m - slack;
    if (!fits) continue;
    ++fitting;
    along = std::max(along, l * std::abs(std::cos(t)) + w * std::abs(std::sin(t)));
    across = std::max(across, l * std::abs(std::sin(t)) + w * std::abs(std::cos(t)));
  }
  // Nothing fits: the centre is off by more than offset_m; the circle alone bounds it.
  if (fitting == 0 || fitting == kSteps) return {};
  return FootprintBox{along + slack, across + slack, frame};
}

}  // namespace rfid_stereo_nav::core
