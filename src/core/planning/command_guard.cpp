#include "rfid_stereo_nav/core/planning/command_guard.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfid_stereo_nav::core
{

void CommandGuardParams::validate() const
{
  if (!(horizon_s > 0.0)) throw ConfigError("command_guard.horizon_s must be > 0");
  if (!(step_s > 0.0 && step_s <= horizon_s))
    throw ConfigError("command_guard.step_s must be in (0, horizon_s]");
  if (!(gap_m >= 0.0)) throw ConfigError("command_guard.gap_m must be >= 0");
  if (!(linear_accel_mps2 > 0.0)) throw ConfigError("command_guard.linear_accel_mps2 must be > 0");
  if (!(angular_accel_radps2 > 0.0))
    throw ConfigError("command_guard.angular_accel_radps2 must be > 0");
}

namespace
{

/// The gap [m] between a disc of @p radius_m at (@p x, @p y) and @p o where it is now: its
/// footprint without r_err for a standing obstacle (footprintDistance), R for a walker.
double gapTo(double x, double y, double radius_m, const CircularObstacle& o)
{
  if (o.moving()) return std::hypot(x - o.x_m, y - o.y_m) - o.avoidanceRadius() - radius_m;
  return footprintDistance(x, y, o, 0.0) - radius_m;
}

/// Per obstacle, the least gap [m] between the disc and its circle over the horizon while the
/// base ramps from @p twist towards @p target (@p ramped), or drives @p target from the start.
std::vector<double> leastGaps(const BodyTwist& target, BodyTwist twist, mrpt::math::TPose2D pose,
                              const std::vector<CircularObstacle>& obstacles, double robot_radius_m,
                              const CommandGuardParams& p, bool ramped)
{
  std::vector<double> least(obstacles.size(), std::numeric_limits<double>::infinity());
  const int steps = static_cast<int>(std::ceil(p.horizon_s / p.step_s - 1e-9));
  for (int i = 1; i <= steps; ++i) {
    twist = ramped ? appliedAfter(twist, target, p.step_s, p) : target;
    // The mid-step heading: near enough the arc for steps of 2 cm (0.4 m/s x 0.05 s).
    const double mid = pose.phi + 0.5 * twist.angular_radps * p.step_s;
    pose.x += twist.linear_mps * p.step_s * std::cos(mid);
    pose.y += twist.linear_mps * p.step_s * std::sin(mid);
    pose.phi += twist.angular_radps * p.step_s;
    for (std::size_t k = 0; k < obstacles.size(); ++k)
      least[k] = std::min(least[k], gapTo(pose.x, pose.y, robot_radius_m, obstacles[k]));
  }
  return least;
}

}  // namespace

BodyTwist appliedAfter(const BodyTwist& current, const BodyTwist& sent, double dt_s,
                       const CommandGuardParams& params)
{
  return rampTwist(current, sent, dt_s, params.linear_accel_mps2, params.angular_accel_radps2);
}

GuardedCommand guardCommand(const BodyTwist& command, const BodyTwist& current,
                            const mrpt::math::TPose2D& pose,
                            const std::vector<CircularObstacle>& obstacles, double robot_radius_m,
                            const CommandGuardParams& params)
{
  params.validate();
  if (!(robot_radius_m > 0.0)) throw ConfigError("the robot's radius must be > 0");
  GuardedCommand guarded{command, false};
  if (command.linear_mps == 0.0 || obstacles.empty()) return guarded;
  // What the tracker meant: the command as if the base followed it at once.
  const std::vector<double> meant =
      leastGaps(command, command, pose, obstacles, robot_radius_m, params, false);
  constexpr double kToleranceM = 1e-3;
  for (const double scale : {1.0, 0.5, 0.25}) {
    const BodyTwist scaled{scale * command.linear_mps, command.angular_radps};
    const std::vector<double> gaps =
        leastGaps(scaled, current, pose, obstacles, robot_radius_m, params, true);
    bool passes = true;
    for (std::size_t k = 0; k < obstacles.size() && passes; ++k)
      passes = gaps[k] >= std::min(params.gap_m, meant[k]) - kToleranceM;
    if (passes) {
      guarded.twist = scaled;
      guarded.cut = scale < 1.0;
      return guarded;
    }
  }
  guarded.twist = BodyTwist{0.0, command.angular_radps};
  guarded.cut = true;
  return guarded;
}

BaseRampModel::BaseRampModel(const CommandGuardParams& params) : params_(params)
{
  params_.validate();
}

}  // namespace rfid_stereo_nav::core
