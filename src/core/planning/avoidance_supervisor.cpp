#include "rfid_stereo_nav/core/planning/avoidance_supervisor.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace rfid_stereo_nav::core
{

double radiusError(const PositionEstimate& e)
{
  Eigen::Matrix2d c;
  c << e.cov_xx_m2, e.cov_xy_m2, e.cov_xy_m2, e.cov_yy_m2;
  const double largest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(c).eigenvalues().maxCoeff();
  return 2.0 * std::sqrt(std::max(0.0, largest));
}

std::vector<CorridorStrip> stripsOf(const TopologicalMap& map)
{
  std::vector<CorridorStrip> strips;
  for (const TopoCorridor& c : map.corridors())
    strips.push_back(CorridorStrip{c.from, c.to, c.half_width_m});
  return strips;
}

AvoidanceSupervisor::AvoidanceSupervisor(const NavigatorConfig& config,
                                         std::vector<CorridorStrip> strips)
    : config_(config), strips_(std::move(strips))
{
  config_.validate();
}

void AvoidanceSupervisor::onPosterior(const std::string& tag_id, const PositionEstimate& e,
                                      double area90_m2, double radius_m, double time_s)
{
  auto it = known_.find(tag_id);
  // Stereo measured it more precisely: the posterior only refreshes it.
  if (it != known_.end() && it->second.by_stereo) {
    it->second.seen_s = std::max(it->second.seen_s, time_s);
    return;
  }
  // A first read says only that the tag is near: not yet where to avoid. (A posterior that
  // widened again, e.g. after reads that contradict it, is not trusted either.)
  if (!(area90_m2 <= config_.max_obstacle_area_m2)) {
    known_.erase(tag_id);
    return;
  }
  known_[tag_id] = Known{CircularObstacle{tag_id, e.x_m, e.y_m, radius_m, radiusError(e), 0, 0},
                         time_s, false, false};
}

void AvoidanceSupervisor::onObstacleSeen(const std::string& tag_id, const PositionEstimate& e,
                                         double radius_m, double time_s)
{
  known_[tag_id] = Known{CircularObstacle{tag_id, e.x_m, e.y_m, radius_m, radiusError(e), 0, 0},
                         time_s, true, false};
}

bool AvoidanceSupervisor::onPersonSeen(const std::string& tag_id, const PositionEstimate& e,
                                       double radius_m, double time_s)
{
  // Nobody stands inside a wall: what the detector found there is something else.
  if (wallClearance(e.x_m, e.y_m, strips_) <= 0.0) return false;
  CircularObstacle o{tag_id, e.x_m, e.y_m, radius_m, radiusError(e), 0.0, 0.0};
  const auto last = known_.find(tag_id);
  if (last != known_.end() && last->second.person) {
    const double dt = time_s - last->second.seen_s;
    if (dt > 0.1 && dt < 2.0) {
      const double vx = (o.x_m - last->second.circle.x_m) / dt;
      const double vy = (o.y_m - last->second.circle.y_m) / dt;
      // Smoothed: a walker's pace changes slowly, a detection's position jitters.
      if (std::hypot(vx, vy) <= kMaxPersonSpeedMps) {
        o.vx_mps = 0.5 * last->second.circle.vx_mps + 0.5 * vx;
        o.vy_mps = 0.5 * last->second.circle.vy_mps + 0.5 * vy;
      }
    }
  }
  known_[tag_id] = Known{o, time_s, true, true};
  return true;
}

std::vector<CircularObstacle> AvoidanceSupervisor::obstacles(double time_s) const
{
  std::vector<CircularObstacle> out;
  for (const auto& [id, k] : known_) {
    const double age = time_s - k.seen_s;
    if (!k.person) {
      if (age <= config_.obstacle_timeout_s) out.push_back(k.circle);
      continue;
    }
    if (age > config_.person_timeout_s) continue;
    // Predicted to now, and less certain the longer they are unseen (a walker may turn).
    CircularObstacle now = k.circle;
    now.x_m += k.circle.vx_mps * age;
    now.y_m += k.circle.vy_mps * age;
    now.position_error_m += 0.3 * age;
    out.push_back(now);
  }
  return out;
}

AvoidanceDecision AvoidanceSupervisor::decide(const RouteNavigator& navigator,
                                              const mrpt::math::TPose2D& pose, double time_s)
{
  AvoidanceDecision d;
  const std::vector<CircularObstacle> obs = obstacles(time_s);
  if (navigator.onDetour()) {
    std::vector<mrpt::math::TPose2D> ahead{pose};
    for (const PathPoint& q : navigator.remainingPath(pose)) ahead.push_back({q.x_m, q.y_m, 0});
    std::vector<CircularObstacle> kept = obs;
    for (CircularObstacle& o : kept) o.position_error_m *= error_fraction_;
    if (stillValid(ahead, kept, strips_, config_.planner)) return d;
  }
  const MarginPlanResult m = planWithLargestMargin(pose, navigator.remainingRoute(pose), strips_,
                                                   obs, config_.planner);
  const LocalPlanResult& r = m.plan;
  error_fraction_ = m.error_fraction;
  d.error_fraction = m.error_fraction;
  if (r.status == LocalPlanResult::kDirect) {
    d.action = navigator.onDetour() ? AvoidanceDecision::kBackToRoute : AvoidanceDecision::kKeep;
    return d;
  }
  if (r.status != LocalPlanResult::kPlanned) {
    d.action = AvoidanceDecision::kStop;
    d.why = std::string(toString(r.status)) + (r.detail.empty() ? "" : ": " + r.detail);
    return d;
  }
  d.action = AvoidanceDecision::kDetour;
  d.path = toPathPoints(r.path);
  return d;
}

}  // namespace rfid_stereo_nav::core
