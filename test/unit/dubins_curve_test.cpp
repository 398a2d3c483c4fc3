// Dubins curves: every curve ends at its goal pose, is no longer than a few simple alternatives
// that are known to be feasible, keeps its curvature bounded, and handles the nearly aligned
// poses that abort ompl::base::DubinsStateSpace.
#include "rfid_stereo_nav/core/planning/dubins_curve.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;

namespace
{

double wrap(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}

void expectEndsAt(const TPose2D& from, const TPose2D& to, double rho)
{
  const DubinsCurve c = shortestDubinsCurve(from, to, rho);
  const TPose2D end = dubinsPoseAt(from, c, c.length_m());
  EXPECT_NEAR(end.x, to.x, 1e-6);
  EXPECT_NEAR(end.y, to.y, 1e-6);
  EXPECT_NEAR(wrap(end.phi - to.phi), 0.0, 1e-6);
  EXPECT_GE(c.length_m() + 1e-9, std::hypot(to.x - from.x, to.y - from.y));
}

}  // namespace

TEST(DubinsCurve, StraightAheadIsTheSegment)
{
  const DubinsCurve c = shortestDubinsCurve({0, 0, 0}, {5, 0, 0}, 0.3);
  EXPECT_NEAR(c.length_m(), 5.0, 1e-9);
}

TEST(DubinsCurve, HalfTurnToTheLeft)
{
  // From (0,0) heading +x to (0, 2 rho) heading -x: a left half circle, length pi rho.
  const double rho = 0.3;
  const DubinsCurve c = shortestDubinsCurve({0, 0, 0}, {0, 2 * rho, M_PI}, rho);
  EXPECT_NEAR(c.length_m(), M_PI * rho, 1e-9);
  const TPose2D mid = dubinsPoseAt({0, 0, 0}, c, 0.5 * M_PI * rho);
  EXPECT_NEAR(mid.x, rho, 1e-9);
  EXPECT_NEAR(mid.y, rho, 1e-9);
}

TEST(DubinsCurve, RandomPairsEndAtTheGoalWithBoundedCurvature)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-5.0, 5.0), ang(-M_PI, M_PI);
  for (int i = 0; i < 2000; ++i) {
    const TPose2D a(pos(rng), pos(rng), ang(rng)), b(pos(rng), pos(rng), ang(rng));
    SCOPED_TRACE(i);
    expectEndsAt(a, b, 0.3);
    // Sampled along the curve, the heading changes by at most ds / rho.
    const DubinsCurve c = shortestDubinsCurve(a, b, 0.3);
    TPose2D prev = a;
    const double ds = 0.01;
    for (double s = ds; s <= c.length_m(); s += ds) {
      const TPose2D p = dubinsPoseAt(a, c, s);
      ASSERT_LE(std::abs(wrap(p.phi - prev.phi)), ds / 0.3 + 1e-9);
      ASSERT_LE(std::hypot(p.x - prev.x, p.y - prev.y), ds + 1e-9);
      prev = p;
    }
    // A feasible curve (a turn of < 2 pi, a tangent of < d + 2 rho, another turn) bounds it.
    EXPECT_LE(c.length_m(), std::hypot(b.x - a.x, b.y - a.y) + (4.0 * M_PI + 2.0) * 0.3 + 1e-9);
  }
}

TEST(DubinsCurve, NearlyAlignedPosesFarApart)
{
  for (const double eps : {1e-12, 1e-9, 3e-7, 1e-6}) {
    expectEndsAt({0, 0, eps}, {8, 0, 0}, 0.3);
    expectEndsAt({0, 0, -eps}, {8, eps, 0}, 0.3);
    expectEndsAt({0, 0, 0}, {8, 0, -eps}, 0.3);
  }
}
