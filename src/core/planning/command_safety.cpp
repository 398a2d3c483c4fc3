#include "rfid_stereo_nav/core/planning/command_safety.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

namespace rfid_stereo_nav::core
{

CommandSafety::CommandSafety(const NavigatorConfig& config, bool use_near_field)
    : robot_radius_m_(config.planner.robot_radius_m),
      guard_(config.command_guard),
      max_blocked_s_(config.max_blocked_s),
      use_near_field_(use_near_field),
      gate_(config.planner.robot_radius_m, config.near_field)
{
  guard_.validate();
  if (!(max_blocked_s_ > 0.0)) throw ConfigError("max_blocked_s must be > 0");
}

SafeCommand CommandSafety::apply(const BodyTwist& planned, const BodyTwist& current,
                                 const mrpt::math::TPose2D& pose,
                                 const std::vector<CircularObstacle>& obstacles, double now_s)
{
  const GuardedCommand guarded =
      guardCommand(planned, current, pose, obstacles, robot_radius_m_, guard_);
  SafeCommand out;
  out.twist = guarded.twist;
  out.guard_cut = guarded.cut;
  if (!use_near_field_) return out;
  const NearFieldLimited limited = gate_.limit(guarded.twist, now_s);
  out.twist = limited.twist;
  out.hold = limited.hold;
  if (limited.hold == NearFieldHold::kNone) return out;
  out.held = gate_.describe(limited.hold);
  if (gate_.heldForS() > max_blocked_s_) {
    out.abort_reason = gate_.abortReason(limited.hold, max_blocked_s_);
    out.twist = BodyTwist{};
  }
  return out;
}

}  // namespace rfid_stereo_nav::core
