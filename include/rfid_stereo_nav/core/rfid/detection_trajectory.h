// The paper's detection trajectory (its Fig. 8): after a tag's first detection the robot
// leaves its straight line at an angle alpha and comes back, so that the antenna's detection
// area sweeps the tag from changing directions and tells left from right.
#pragma once

#include <mrpt/math/TPose2D.h>

#include <vector>

namespace rfid_stereo_nav::core
{

struct DetectionTrajectoryParams
{
  /// Angle between the detour legs and the original heading [rad] (paper's best: 30 deg).
  double alpha_rad = 0.5235987755982988;
  /// Length of each of the two straight detour legs [m].
  double leg_length_m = 1.5;
  /// Radius of the arcs joining the legs [m] (0 = turn on the spot).
  double turn_radius_m = 0.4;
  /// Straight run after the detour, along the original heading [m].
  double run_out_m = 2.0;
  /// +1 detours to the left of the heading, -1 to the right.
  int side = 1;
  /// Spacing of the generated poses along the path [m].
  double spacing_m = 0.02;

  /// Throws ConfigError unless alpha in [0, 90) deg, lengths >= 0, spacing > 0, side +-1.
  void validate() const;
};

/// A pose of a path and its arc length from the start [m].
struct PathPose
{
  mrpt::math::TPose2D pose;  ///< x, y [m], phi [rad], map frame
  double s_m = 0.0;
};

/**
 * The detection trajectory from @p start (the robot pose at the first detection, map frame):
 * turn by +alpha, leg, turn by -2 alpha, leg, turn by +alpha, run out. The detour is
 * symmetric, so the path ends on the line through @p start along its heading. Poses are
 * spaced spacing_m apart (the last one may be closer), headings tangent to the path.
 * alpha = 0 gives the straight line of the same length.
 */
std::vector<PathPose> detectionTrajectory(const mrpt::math::TPose2D& start,
                                          const DetectionTrajectoryParams& params);

}  // namespace rfid_stereo_nav::core
