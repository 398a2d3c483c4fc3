// The last two layers between the planner's command and the base, in the one order the navigator
// nodelet and the navigation trial both apply them: the command guard (core/planning/
// command_guard.h: a base still turning the other way must not close in on a known obstacle),
// then the near-field gate (core/planning/near_field_limit.h: nothing seen close ahead is driven
// into). One class, so that what the evaluation measures is what the robot runs. Times [s] on
// any one clock. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/planning/navigator_config.h"

#include <mrpt/math/TPose2D.h>

#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// One control tick's command for the base, and what held it.
struct SafeCommand
{
  BodyTwist twist;         ///< for the base [m/s, rad/s]
  bool guard_cut = false;  ///< the command guard cut the forward speed
  NearFieldHold hold = NearFieldHold::kNone;
  std::string held;  ///< the hold in words ("held: something 0.45 m ahead"); empty: not held
  /// Non-empty: the near field has held the robot for longer than max_blocked_s, and the goal
  /// is to be given up with this reason; the twist is then a stop.
  std::string abort_reason;
};

class CommandSafety
{
 public:
  /// From @p config: the robot's radius, command_guard, near_field and max_blocked_s.
  /// @p use_near_field false: the gate is left out (an evaluation without the near field).
  /// Throws ConfigError for bad parameters.
  explicit CommandSafety(const NavigatorConfig& config, bool use_near_field = true);

  /// A near-field reading: @p ahead_m ahead of base_link [m] (+infinity: nothing near), taken
  /// at @p stamp_s.
  void onNearField(double ahead_m, double stamp_s) { gate_.onReading(ahead_m, stamp_s); }

  /// @p planned (the executor's or the route navigator's command) for a robot at @p pose (map
  /// frame) whose base applies @p current now, among @p obstacles (as
  /// AvoidanceSupervisor::obstacles gives them at @p now_s): guarded, then limited by the near
  /// field's last reading.
  SafeCommand apply(const BodyTwist& planned, const BodyTwist& current,
                    const mrpt::math::TPose2D& pose, const std::vector<CircularObstacle>& obstacles,
                    double now_s);

  /// A new goal: the near field holds nothing, nor backs off.
  void reset() { gate_.reset(); }
  /// The near field's back-offs since construction (reset() keeps the count).
  int backOffs() const { return gate_.backOffs(); }

 private:
  double robot_radius_m_;
  CommandGuardParams guard_;
  double max_blocked_s_;
  bool use_near_field_;
  NearFieldGate gate_;
};

}  // namespace rfid_stereo_nav::core
