#include "rfid_stereo_nav/core/planning/near_field_limit.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rfid_stereo_nav::core
{

void NearFieldLimitParams::validate() const
{
  if (!(stop_gap_m >= 0.0)) throw ConfigError("near_field.stop_gap_m must be >= 0");
  if (!(slow_gap_m > stop_gap_m)) throw ConfigError("near_field.slow_gap_m must be > stop_gap_m");
  if (!(max_age_s > 0.0)) throw ConfigError("near_field.max_age_s must be > 0");
  if (!(release_gap_m >= 0.0)) throw ConfigError("near_field.release_gap_m must be >= 0");
  if (!(back_off_after_s >= 0.0)) throw ConfigError("near_field.back_off_after_s must be >= 0");
  if (!(back_off_m > 0.0)) throw ConfigError("near_field.back_off_m must be > 0");
  if (!(back_off_speed_mps > 0.0)) throw ConfigError("near_field.back_off_speed_mps must be > 0");
}

const char* toString(NearFieldHold hold)
{
  switch (hold) {
    case NearFieldHold::kNone:
      return "none";
    case NearFieldHold::kNoReading:
      return "no_reading";
    case NearFieldHold::kTooClose:
      return "too_close";
    case NearFieldHold::kBackingOff:
      return "backing_off";
  }
  return "unknown";
}

NearFieldLimited limitForNearField(const BodyTwist& command, double ahead_m, double age_s,
                                   double robot_radius_m, const NearFieldLimitParams& params)
{
  if (!(command.linear_mps > 0.0)) return {command, NearFieldHold::kNone};
  NearFieldLimited limited{command, NearFieldHold::kNone};
  if (!(age_s >= 0.0 && age_s <= params.max_age_s) || std::isnan(ahead_m)) {
    limited.twist.linear_mps = 0.0;
    limited.hold = NearFieldHold::kNoReading;
    return limited;
  }
  const double gap_m = ahead_m - robot_radius_m;
  const double scale =
      std::clamp((gap_m - params.stop_gap_m) / (params.slow_gap_m - params.stop_gap_m), 0.0, 1.0);
  limited.twist.linear_mps = command.linear_mps * scale;
  if (scale <= 0.0) limited.hold = NearFieldHold::kTooClose;
  return limited;
}

NearFieldGate::NearFieldGate(double robot_radius_m, const NearFieldLimitParams& params)
    : robot_radius_m_(robot_radius_m), params_(params)
{
  params_.validate();
  if (!(robot_radius_m > 0.0)) throw ConfigError("the robot's radius must be > 0");
}

void NearFieldGate::onReading(double ahead_m, double stamp_s)
{
  ahead_m_ = ahead_m;
  stamp_s_ = stamp_s;
}

NearFieldLimited NearFieldGate::limit(const BodyTwist& command, double now_s)
{
  NearFieldLimited limited = now_s < backing_until_s_ ? backingOff() : limitHeld(command, now_s);
  if (limited.hold == NearFieldHold::kTooClose) {
    if (too_close_since_s_ < 0.0) too_close_since_s_ = now_s;
    if (params_.back_off_after_s > 0.0 && now_s - too_close_since_s_ >= params_.back_off_after_s)
      limited = startBackOff(now_s);
  } else if (limited.hold == NearFieldHold::kNone) {
    too_close_since_s_ = -1.0;
  }
  countHold(limited.hold != NearFieldHold::kNone, now_s);
  return limited;
}

NearFieldLimited NearFieldGate::backingOff() const
{
  return {BodyTwist{-params_.back_off_speed_mps, 0.0}, NearFieldHold::kBackingOff};
}

NearFieldLimited NearFieldGate::limitHeld(const BodyTwist& command, double now_s) const
{
  const double age_s = stamp_s_ < 0.0 ? -1.0 : now_s - stamp_s_;
  NearFieldLimited limited = limitForNearField(command, ahead_m_, age_s, robot_radius_m_, params_);
  if (limited.hold == NearFieldHold::kNone && too_close_since_s_ >= 0.0 &&
      command.linear_mps > 0.0 &&
      ahead_m_ - robot_radius_m_ < params_.stop_gap_m + params_.release_gap_m) {
    limited.twist.linear_mps = 0.0;
    limited.hold = NearFieldHold::kTooClose;
  }
  return limited;
}

NearFieldLimited NearFieldGate::startBackOff(double now_s)
{
  backing_until_s_ = now_s + params_.back_off_m / params_.back_off_speed_mps;
  too_close_since_s_ = -1.0;
  backed_off_ = true;
  ++back_offs_;
  return backingOff();
}

void NearFieldGate::countHold(bool held, double now_s)
{
  if (held) {
    // Held, backing off and driving back into the hold by turns stays one hold; any other
    // break ends it, as does one longer than back_off_after_s after a back-off.
    const bool resumed = backed_off_ && now_s - last_held_s_ <= params_.back_off_after_s;
    if (held_since_s_ < 0.0 || (!heldAtLastLimit() && !resumed)) {
      held_since_s_ = now_s;
      backed_off_ = false;
    }
    last_held_s_ = now_s;
  }
  last_limit_s_ = now_s;
}

void NearFieldGate::reset()
{
  held_since_s_ = last_held_s_ = too_close_since_s_ = backing_until_s_ = -1.0;
  backed_off_ = false;
}

std::string NearFieldGate::describe(NearFieldHold hold) const
{
  char text[96];
  switch (hold) {
    case NearFieldHold::kNone:
      return "";
    case NearFieldHold::kNoReading:
      std::snprintf(text, sizeof(text),
                    "held: no near-field reading in %.1f s (is near_field running?)",
                    params_.max_age_s);
      return text;
    case NearFieldHold::kTooClose:
      std::snprintf(text, sizeof(text), "held: something %.2f m ahead", ahead_m_);
      return text;
    case NearFieldHold::kBackingOff:
      std::snprintf(text, sizeof(text), "held: backing off %.2f m from something %.2f m ahead",
                    params_.back_off_m, ahead_m_);
      return text;
  }
  return "";
}

std::string NearFieldGate::abortReason(NearFieldHold hold, double max_blocked_s) const
{
  char text[64];
  std::snprintf(text, sizeof(text), "held by the near field for %g s: ", max_blocked_s);
  return text + describe(hold);
}

std::function<bool(const Eigen::Vector3d&)> mapWalls(const std::vector<CorridorStrip>& strips,
                                                     const mrpt::math::TPose2D& base_in_map,
                                                     double margin_m)
{
  if (margin_m < 0.0) return [](const Eigen::Vector3d&) { return false; };
  const double c = std::cos(base_in_map.phi), s = std::sin(base_in_map.phi);
  return [&strips, base_in_map, margin_m, c, s](const Eigen::Vector3d& p) {
    return wallClearance(base_in_map.x + c * p.x() - s * p.y(),
                         base_in_map.y + s * p.x() + c * p.y(), strips) < margin_m;
  };
}

}  // namespace rfid_stereo_nav::core
