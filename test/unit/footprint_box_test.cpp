// The boxes a footprint lies in: every orientation a stereo spread or the walls allow stays
// inside its box (checked with the test's own rotation of the corners, over many random
// footprints), the box is no larger than those orientations reach, a table along a wall is
// bounded nearly along it, and the region avoided is where the circle and the box overlap.
#include "rfid_stereo_nav/core/planning/footprint_box.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

using namespace rfid_stereo_nav::core;

namespace
{

struct Corner
{
  double x, y;
};

/// The four corners of a footprint of half sides (l, w) turned by @p yaw about (cx, cy).
std::array<Corner, 4> corners(double cx, double cy, double l, double w, double yaw)
{
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::array<Corner, 4> out{};
  int k = 0;
  for (const double su : {-1.0, 1.0})
    for (const double sv : {-1.0, 1.0})
      out[k++] = Corner{cx + su * l * c - sv * w * s, cy + su * l * s + sv * w * c};
  return out;
}

/// How far @p p reaches along and across @p box's axes from (cx, cy) [m].
std::pair<double, double> reach(const Corner& p, double cx, double cy, const FootprintBox& box)
{
  const double c = std::cos(box.yaw_rad), s = std::sin(box.yaw_rad);
  return {std::abs((p.x - cx) * c + (p.y - cy) * s), std::abs(-(p.x - cx) * s + (p.y - cy) * c)};
}

}  // namespace

TEST(FootprintBox, EveryOrientationWithinTheSpreadStaysInsideTheBoxAndReachesIt)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> side(0.1, 0.8), yaw(-M_PI, M_PI), spread(0.0, 1.5);
  for (int trial = 0; trial < 200; ++trial) {
    const double l = side(rng), w = side(rng), y0 = yaw(rng), s = spread(rng);
    const FootprintBox box = footprintWithin(l, w, y0, s);
    ASSERT_TRUE(box.known()) << "spread " << s;
    double along = 0.0, across = 0.0;
    for (int k = 0; k <= 400; ++k) {
      const double t = -s + 2.0 * s * k / 400.0;
      for (const Corner& p : corners(0.0, 0.0, l, w, y0 + t)) {
        const auto [u, v] = reach(p, 0.0, 0.0, box);
        EXPECT_LE(u, box.half_length_m + 1e-9);
        EXPECT_LE(v, box.half_width_m + 1e-9);
        along = std::max(along, u);
        across = std::max(across, v);
      }
    }
    // No larger than the orientations reach (sampled every 2 spread / 400).
    EXPECT_NEAR(box.half_length_m, along, 2e-3) << l << " x " << w << " spread " << s;
    EXPECT_NEAR(box.half_width_m, across, 2e-3) << l << " x " << w << " spread " << s;
  }
  EXPECT_FALSE(footprintWithin(0.6, 0.3, 0.0, 0.5 * M_PI).known());
  EXPECT_FALSE(footprintWithin(0.6, 0.0, 0.0, 0.1).known());
}

TEST(FootprintBox, EveryOrientationThatFitsBetweenTheWallsStaysInsideTheGrownBox)
{
  const std::vector<CorridorStrip> corridor{{PathPoint{-5.0, 0.0}, PathPoint{5.0, 0.0}, 1.0}};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> side(0.15, 0.7), unit(0.0, 1.0), angle(0.0, M_PI);
  int boxed = 0, checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double l = side(rng), w = side(rng), r = std::hypot(l, w);
    // A posterior's 2-sigma ellipse, often long along the corridor: sigmas up to 0.2 and
    // 0.1 m, turned by up to 30 degrees.
    const double sa = 0.2 * unit(rng), sb = 0.1 * unit(rng), tilt = (unit(rng) - 0.5) * M_PI / 3;
    const double ct = std::cos(tilt), st = std::sin(tilt);
    // The estimate between its narrower half side and r + 0.1 from the right-hand wall.
    const double from_wall = std::min(l, w) + (r + 0.1 - std::min(l, w)) * unit(rng);
    PositionEstimate e{0.0, -1.0 + from_wall, 0.0, 0.0, 0.0};
    e.cov_xx_m2 = sa * sa * ct * ct + sb * sb * st * st;
    e.cov_yy_m2 = sa * sa * st * st + sb * sb * ct * ct;
    e.cov_xy_m2 = (sa * sa - sb * sb) * ct * st;
    const FootprintBox box = footprintBetweenWalls(l, w, e, corridor);
    if (!box.known()) continue;
    ++boxed;
    for (int k = 0; k < 200; ++k) {
      // A true centre inside the 2-sigma ellipse.
      const double rho = std::sqrt(unit(rng)), a = 2.0 * M_PI * unit(rng);
      const double da = 2.0 * sa * rho * std::cos(a), db = 2.0 * sb * rho * std::sin(a);
      const double cx = e.x_m + da * ct - db * st, cy = e.y_m + da * st + db * ct;
      const std::array<Corner, 4> c = corners(cx, cy, l, w, angle(rng));
      const bool fits =
          std::all_of(c.begin(), c.end(), [](const Corner& p) { return std::abs(p.y) <= 1.0; });
      if (!fits) continue;
      ++checked;
      for (const Corner& p : c) {
        const auto [u, v] = reach(p, e.x_m, e.y_m, box);
        EXPECT_LE(u, box.half_length_m + box.error_length_m + 1e-9) << l << " x " << w;
        EXPECT_LE(v, box.half_width_m + box.error_width_m + 1e-9) << l << " x " << w;
      }
    }
  }
  EXPECT_GT(boxed, 60);
  EXPECT_GT(checked, 1000);
}

TEST(FootprintBox, ATableNearAWallIsBoundedNearlyAlongItAChairMidCorridorByItsCircle)
{
  const std::vector<CorridorStrip> corridor{{PathPoint{-1.0, 0.0}, PathPoint{16.0, 0.0}, 1.165}};
  // maps/corridor.world.yaml's table, 1.2 x 0.6 m, its centre 0.415 m from the wall, +-0.1 m:
  // only orientations whose reach across is at most 0.515 m fit.
  const FootprintBox table =
      footprintBetweenWalls(0.6, 0.3, PositionEstimate{2.5, -0.75, 0.0025, 0.0, 0.0025}, corridor);
  ASSERT_TRUE(table.known());
  EXPECT_NEAR(table.yaw_rad, 0.0, 1e-12);
  EXPECT_GE(table.half_width_m, 0.515);
  EXPECT_LE(table.half_width_m, 0.53);
  EXPECT_LE(table.half_length_m, std::hypot(0.6, 0.3) + 0.01);
  // A 0.45 m chair in the middle fits at every orientation: no box.
  EXPECT_FALSE(
      footprintBetweenWalls(0.225, 0.225, PositionEstimate{6.0, 0.0, 0.0025, 0.0, 0.0025}, corridor)
          .known());
  // Known +-0.4 m along the corridor but +-0.04 m across it, the table still stands along the
  // wall, and its box grows little across.
  const FootprintBox long_posterior =
      footprintBetweenWalls(0.6, 0.3, PositionEstimate{2.5, -0.75, 0.04, 0.0, 0.0004}, corridor);
  ASSERT_TRUE(long_posterior.known());
  EXPECT_NEAR(long_posterior.error_length_m, 0.4, 1e-9);
  EXPECT_NEAR(long_posterior.error_width_m, 0.04, 1e-9);
  EXPECT_LE(long_posterior.half_width_m, 0.415 + 0.04 + 0.01);
}

TEST(FootprintBox, TheRegionAvoidedIsWhereTheCircleAndTheBoxOverlap)
{
  CircularObstacle table;
  table.radius_m = std::hypot(0.6, 0.3);
  table.position_error_m = 0.1;
  table.box = FootprintBox{0.6, 0.3, 0.0, 0.1, 0.1};
  // Beside the long side: the box is nearer the truth than the circle.
  EXPECT_NEAR(footprintDistance(0.0, 0.5, table, 0.0), 0.2, 1e-12);
  EXPECT_NEAR(obstacleClearance(0.0, 0.5, table, 0.0), 0.1, 1e-12);
  // The footprint's own box lies inside its circle; off its corner the box is the nearer too.
  EXPECT_NEAR(footprintDistance(0.7, 0.4, table, 0.0), std::hypot(0.1, 0.1), 1e-12);
  // A box from a wide spread reaches beyond the circle: off its corner the circle bounds.
  CircularObstacle spread = table;
  spread.box = FootprintBox{table.radius_m, table.radius_m, 0.0};
  EXPECT_NEAR(footprintDistance(0.8, 0.8, spread, 0.0), std::hypot(0.8, 0.8) - table.radius_m,
              1e-12);
  EXPECT_LT(footprintDistance(0.1, 0.1, table, 0.0), 0.0);
  // A walker is a disc: a box given to something that moves is not used.
  table.vx_mps = 0.5;
  EXPECT_NEAR(footprintDistance(0.0, 0.5, table, 0.0), 0.5 - table.radius_m, 1e-12);
}
