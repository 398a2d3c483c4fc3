#include "rfid_stereo_nav/core/planning/avoidance_supervisor.h"

#include <algorithm>
#include <iterator>

namespace rfid_stereo_nav::core
{

AvoidanceSupervisor::AvoidanceSupervisor(const NavigatorConfig& config,
                                         std::vector<CorridorStrip> strips)
    : config_(config),
      strips_(std::move(strips)),
      standing_(config_, strips_),
      people_(config_, strips_),
      looks_(config_.person_looks),
      yield_(config_, strips_)
{}

void AvoidanceSupervisor::onPosterior(const std::string& tag_id, const PositionEstimate& e,
                                      double area90_m2, const ObstacleSize& size, double time_s)
{
  standing_.onPosterior(tag_id, e, area90_m2, size, time_s);
}

void AvoidanceSupervisor::onObstacleSeen(const std::string& tag_id, const PositionEstimate& e,
                                         const ObstacleSize& size, double yaw_rad,
                                         double yaw_sigma_rad, double time_s)
{
  standing_.onObstacleSeen(tag_id, e, size, yaw_rad, yaw_sigma_rad, time_s);
}

bool AvoidanceSupervisor::onPersonSeen(const std::string& tag_id, const PositionEstimate& e,
                                       double radius_m, double time_s)
{
  if (!people_.onPersonSeen(tag_id, e, radius_m, time_s)) return false;
  looks_.onPersonSeen(tag_id, time_s);
  return true;
}

int AvoidanceSupervisor::onPeopleSearched(const std::vector<PathPoint>& searched, double time_s)
{
  return people_.onPeopleSearched(searched, time_s);
}

void AvoidanceSupervisor::onPersonTagRead(const std::string& tag_id, double bearing_rad,
                                          double time_s)
{
  looks_.onPersonTagRead(tag_id, bearing_rad, time_s);
}

std::vector<CircularObstacle> AvoidanceSupervisor::obstacles(double time_s) const
{
  const std::vector<CircularObstacle> standing = standing_.obstacles(time_s);
  const std::vector<CircularObstacle> people = people_.obstacles(time_s);
  std::vector<CircularObstacle> out;
  out.reserve(standing.size() + people.size());
  std::merge(standing.begin(), standing.end(), people.begin(), people.end(),
             std::back_inserter(out),
             [](const CircularObstacle& a, const CircularObstacle& b) { return a.id < b.id; });
  return out;
}

AvoidanceDecision AvoidanceSupervisor::decide(const RouteNavigator& navigator,
                                              const mrpt::math::TPose2D& pose, double time_s)
{
  AvoidanceDecision d;
  const std::vector<CircularObstacle> obs = obstacles(time_s);
  // Someone near whom the robot does not know is looked for before it drives on; the way to
  // a yield spot is for a walker it knows, and goes on.
  if (!yield_.yielding()) {
    if (std::optional<AvoidanceDecision> look = looks_.decide(pose, time_s)) return *look;
  }
  // A detour is kept while it is clear; the way to a yield spot is not a route to keep.
  if (navigator.onDetour() && !yield_.yielding()) {
    std::vector<mrpt::math::TPose2D> ahead{pose};
    for (const PathPoint& q : navigator.remainingPath(pose)) ahead.push_back({q.x_m, q.y_m, 0});
    if (stillValid(ahead, withErrorFraction(obs, error_fraction_), strips_, config_.planner))
      return d;
  }
  const MarginPlanResult m =
      planWithLargestMargin(pose, navigator.remainingRoute(pose), strips_, obs, config_.planner);
  const LocalPlanResult& r = m.plan;
  if (r.status != LocalPlanResult::kDirect && r.status != LocalPlanResult::kPlanned) {
    const std::string why =
        std::string(toString(r.status)) + (r.detail.empty() ? "" : ": " + r.detail);
    return yield_.decide(navigator, pose, obs, time_s, r.status, why);
  }
  yield_.routePassed();
  error_fraction_ = m.error_fraction;
  d.error_fraction = m.error_fraction;
  if (r.status == LocalPlanResult::kDirect) {
    d.action = navigator.onDetour() ? AvoidanceDecision::kBackToRoute : AvoidanceDecision::kKeep;
    return d;
  }
  d.action = AvoidanceDecision::kDetour;
  d.path = toPathPoints(r.path);
  return d;
}

}  // namespace rfid_stereo_nav::core
