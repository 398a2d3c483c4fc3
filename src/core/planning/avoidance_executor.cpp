#include "rfid_stereo_nav/core/planning/avoidance_executor.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

namespace rfid_stereo_nav::core
{

AvoidanceExecutor::AvoidanceExecutor(double max_blocked_s) : max_blocked_s_(max_blocked_s)
{
  if (!(max_blocked_s > 0.0)) throw ConfigError("avoidance executor: max_blocked_s must be > 0");
}

AvoidanceStep AvoidanceExecutor::apply(const AvoidanceDecision& decision,
                                       RouteNavigator& navigator, const mrpt::math::TPose2D& pose,
                                       double time_s)
{
  AvoidanceStep step;
  yielding_ = decision.yielding;
  why_ = decision.why;
  if (decision.action == AvoidanceDecision::kStop) {
    step.blocked = true;
    if (blocked_since_s_ < 0.0) {
      blocked_since_s_ = time_s;
      step.block_began = true;
    }
    step.gave_up = time_s - blocked_since_s_ > max_blocked_s_;
    return step;
  }
  blocked_since_s_ = -1.0;
  if (decision.action == AvoidanceDecision::kBackToRoute) {
    navigator.followRoute(pose);
    step.new_path = true;
  } else if (decision.action == AvoidanceDecision::kDetour) {
    step.replanned = navigator.onDetour();
    navigator.followDetour(decision.path);
    step.new_path = true;
  }
  return step;
}

std::string AvoidanceExecutor::state(const RouteNavigator& navigator) const
{
  if (blocked()) {
    return yielding_ ? "waiting: " + why_ : "stopped: no safe route (" + why_ + ")";
  }
  if (yielding_) return why_;
  return navigator.onDetour() ? "avoiding" : "following route";
}

}  // namespace rfid_stereo_nav::core
