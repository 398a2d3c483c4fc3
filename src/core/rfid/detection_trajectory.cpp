#include "rfid_stereo_nav/core/rfid/detection_trajectory.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <cmath>

namespace rfid_stereo_nav::core
{

void DetectionTrajectoryParams::validate() const
{
  auto bad = [](const std::string& what) { throw ConfigError("detection trajectory: " + what); };
  if (!(alpha_rad >= 0.0 && alpha_rad < M_PI / 2)) bad("alpha_rad must be in [0, pi/2)");
  if (!(leg_length_m >= 0.0) || !(turn_radius_m >= 0.0) || !(run_out_m >= 0.0)) {
    bad("lengths must be >= 0");
  }
  if (!(spacing_m > 0.0)) bad("spacing_m must be > 0");
  if (side != 1 && side != -1) bad("side must be +1 or -1");
}

std::vector<PathPose> detectionTrajectory(const mrpt::math::TPose2D& start,
                                          const DetectionTrajectoryParams& params)
{
  params.validate();
  // The path as segments of constant curvature (length [m], curvature [1/m]); a turn on the
  // spot is a zero-length segment with a heading jump.
  struct Segment
  {
    double length_m;
    double curvature;
    double heading_jump_rad;
  };
  const double a = params.alpha_rad * params.side;
  std::vector<Segment> segments;
  auto turn = [&](double angle) {
    if (angle == 0.0) return;
    if (params.turn_radius_m > 0.0) {
      segments.push_back({std::abs(angle) * params.turn_radius_m,
                          (angle > 0 ? 1.0 : -1.0) / params.turn_radius_m, 0.0});
    } else {
      segments.push_back({0.0, 0.0, angle});
    }
  };
  turn(a);
  segments.push_back({params.leg_length_m, 0.0, 0.0});
  turn(-2.0 * a);
  segments.push_back({params.leg_length_m, 0.0, 0.0});
  turn(a);
  segments.push_back({params.run_out_m, 0.0, 0.0});

  std::vector<PathPose> path;
  double x = start.x, y = start.y, phi = start.phi, s = 0.0;
  path.push_back({mrpt::math::TPose2D(x, y, phi), 0.0});
  for (const Segment& seg : segments) {
    phi += seg.heading_jump_rad;
    if (seg.heading_jump_rad != 0.0) path.back().pose.phi = phi;
    const int steps = static_cast<int>(std::ceil(seg.length_m / params.spacing_m));
    for (int i = 0; i < steps; ++i) {
      const double ds = std::min(params.spacing_m, seg.length_m - i * params.spacing_m);
      if (seg.curvature == 0.0) {
        x += ds * std::cos(phi);
        y += ds * std::sin(phi);
      } else {
        // Exact arc: chord at the mid heading.
        const double dphi = ds * seg.curvature;
        const double chord = 2.0 * std::sin(0.5 * dphi) / seg.curvature;
        x += chord * std::cos(phi + 0.5 * dphi);
        y += chord * std::sin(phi + 0.5 * dphi);
        phi += dphi;
      }
      s += ds;
      path.push_back({mrpt::math::TPose2D(x, y, phi), s});
    }
  }
  return path;
}

}  // namespace rfid_stereo_nav::core
