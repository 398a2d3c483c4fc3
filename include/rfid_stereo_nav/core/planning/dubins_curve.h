// Shortest forward path of bounded curvature between two poses (Dubins 1957): three pieces,
// each a left arc (L), a straight line (S) or a right arc (R). Map frame (REP 103: angles CCW)
// [m, rad]. Used as the local planner's state space in place of ompl::base::DubinsStateSpace,
// whose Debian build aborts on an assertion for nearly aligned poses far apart.
#pragma once

#include <mrpt/math/TPose2D.h>

#include <array>

namespace rfid_stereo_nav::core
{

struct DubinsCurve
{
  enum Piece : char
  {
    kLeft = 'L',
    kStraight = 'S',
    kRight = 'R'
  };
  std::array<Piece, 3> pieces{kStraight, kStraight, kStraight};
  std::array<double, 3> lengths_m{0.0, 0.0, 0.0};  ///< along the path [m]
  double turning_radius_m = 1.0;

  double length_m() const { return lengths_m[0] + lengths_m[1] + lengths_m[2]; }
};

/// The shortest of the six Dubins words from @p from to @p to for @p turning_radius_m > 0.
DubinsCurve shortestDubinsCurve(const mrpt::math::TPose2D& from, const mrpt::math::TPose2D& to,
                                double turning_radius_m);

/// The pose @p s_m along @p curve started at @p from (s clamped to [0, length]).
mrpt::math::TPose2D dubinsPoseAt(const mrpt::math::TPose2D& from, const DubinsCurve& curve,
                                 double s_m);

}  // namespace rfid_stereo_nav::core
