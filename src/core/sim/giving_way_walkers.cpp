#include "rfid_stereo_nav/core/sim/giving_way_walkers.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/sim/clearance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace rfid_stereo_nav::core
{
namespace
{

/// Time of one walk there and back [s].
double periodS(const WorldPerson& s)
{
  double length = 0.0;
  for (std::size_t i = 1; i < s.path.size(); ++i)
    length += std::hypot(s.path[i].x_m - s.path[i - 1].x_m, s.path[i].y_m - s.path[i - 1].y_m);
  return 2.0 * length / s.speed_mps;
}

/// @p offset_m to the left of @p s's way at @p script_s along it.
Point2 onWay(const WorldPerson& s, double script_s, double offset_m)
{
  const Point2 q = personPosition(s, script_s);
  const double h = personHeading(s, script_s);
  return Point2{q.x_m - std::sin(h) * offset_m, q.y_m + std::cos(h) * offset_m};
}

/// The offset at @p to_s along @p s's way of whoever stands @p offset_m to the left of it at
/// @p from_s: the same where the way runs straight on; where it turns (at a corner, or at its
/// end, where they turn back) their place across it is kept, so that they do not jump to the
/// way's other side.
double carriedOffset(const WorldPerson& s, double from_s, double offset_m, double to_s)
{
  const Point2 at = onWay(s, from_s, offset_m);
  const Point2 line = personPosition(s, to_s);
  const double h = personHeading(s, to_s);
  return -(at.x_m - line.x_m) * std::sin(h) + (at.y_m - line.y_m) * std::cos(h);
}

double stepTowards(double from, double to, double max_step)
{
  return from + std::clamp(to - from, -max_step, max_step);
}

}  // namespace

void GivingWayParams::validate() const
{
  if (!(pass_gap_m > 0 && squeeze_gap_m >= 0 && squeeze_gap_m <= pass_gap_m && heed_ahead_m > 0 &&
        side_speed_mps > 0 && wait_gap_m >= squeeze_gap_m && patience_s > 0 && wall_gap_m >= 0 &&
        person_radius_m > 0))
    throw ConfigError(
        "walkers: gaps, speeds and times must be > 0 (wall_gap_m and squeeze_gap_m >= 0), with "
        "squeeze_gap_m <= pass_gap_m and wait_gap_m >= squeeze_gap_m");
}

GivingWayWalkers::GivingWayWalkers(const World& world, const GivingWayParams& params)
    : p_(params), walls_(world.walls), obstacles_(world.obstacles)
{
  p_.validate();
  for (const WorldPerson& person : world.people) {
    Walker w;
    w.script = person;
    w.script.placed.reset();
    walkers_.push_back(w);
  }
}

double GivingWayWalkers::room(const Point2& q, double radius_m) const
{
  double least = std::numeric_limits<double>::infinity();
  for (const WorldWall& wall : walls_)
    least = std::min(least, pointSegmentDistance(q, wall.from, wall.to));
  for (const WorldObstacle& o : obstacles_) least = std::min(least, obstacleDistance(q, o));
  return least - radius_m;
}

bool GivingWayWalkers::clear(const Point2& q, double radius_m) const
{
  return room(q, radius_m) >= p_.wall_gap_m;
}

void GivingWayWalkers::step(World& world, double dt_s, const mrpt::math::TPose2D& robot,
                            double robot_radius_m)
{
  if (world.people.size() != walkers_.size())
    throw ConfigError("giving-way walkers: stepped with another world than they were made for");
  for (std::size_t i = 0; i < walkers_.size(); ++i) {
    Walker& w = walkers_[i];
    if (w.script.path.size() < 2 || w.script.speed_mps <= 0.0) continue;
    stepWalker(w, dt_s, robot, robot_radius_m);
    const double h = personHeading(w.script, w.script_s);
    world.people[i].placed =
        WorldPerson::Placement{onWay(w.script, w.script_s, w.offset_m), w.backing ? h + M_PI : h};
  }
}

void GivingWayWalkers::stepWalker(Walker& w, double dt_s, const mrpt::math::TPose2D& robot,
                                  double robot_radius_m)
{
  const WorldPerson& s = w.script;
  const double contact = robot_radius_m + p_.person_radius_m * s.width_scale;
  const double radius = p_.person_radius_m * s.width_scale;
  const Point2 line = personPosition(s, w.script_s);
  const double h = personHeading(s, w.script_s);
  const double ux = std::cos(h), uy = std::sin(h);
  // The robot in the frame of the walker's way: ahead along it, and to its left.
  const double ahead = (robot.x - line.x_m) * ux + (robot.y - line.y_m) * uy;
  const double left = -(robot.x - line.x_m) * uy + (robot.y - line.y_m) * ux;
  const bool heeds = ahead > -contact && ahead < p_.heed_ahead_m + contact;
  const double band = contact + p_.pass_gap_m;
  const bool on_way = heeds && std::abs(left - w.offset_m) < band;
  auto gap = [&](const Point2& q) {
    return std::hypot(q.x_m - robot.x, q.y_m - robot.y) - contact;
  };
  const double gap_now = gap(onWay(s, w.script_s, w.offset_m));

  // The offset that passes the robot with @p gap_m on the side that needs the shorter step,
  // clear of walls and furniture here and (with @p beside_robot) beside the robot.
  auto passing = [&](double gap_m, bool beside_robot) -> std::optional<double> {
    std::optional<double> best;
    for (const double c : {left + contact + gap_m, left - contact - gap_m}) {
      if (!clear(onWay(s, w.script_s, c), radius)) continue;
      const Point2 there{line.x_m + std::max(ahead, 0.0) * ux - uy * c,
                         line.y_m + std::max(ahead, 0.0) * uy + ux * c};
      if (beside_robot && !clear(there, radius)) continue;
      if (!best || std::abs(c - w.offset_m) < std::abs(*best - w.offset_m)) best = c;
    }
    return best;
  };
  auto way_past = [&](bool beside_robot, double* gap_kept) -> std::optional<double> {
    for (const double g : {p_.pass_gap_m, p_.squeeze_gap_m}) {
      if (const std::optional<double> c = passing(g, beside_robot)) {
        *gap_kept = g;
        return c;
      }
    }
    return std::nullopt;
  };
  const double side_step = p_.side_speed_mps * dt_s;
  const double room_now = room(onWay(s, w.script_s, w.offset_m), radius);
  // A move is taken when it keeps clear of walls and furniture (a path that runs closer to
  // them than wall_gap_m is walked, but not made closer), and keeps @p least_gap_m to the robot
  // or goes no nearer to it.
  auto moves = [&](double script_s, double offset_m, double least_gap_m) {
    const Point2 q = onWay(s, script_s, offset_m);
    const double g = gap(q), r = room(q, radius);
    return (r >= p_.wall_gap_m || r >= room_now) && (g >= least_gap_m || g >= gap_now);
  };
  // Walks to @p to_s along the way if moves() allows it there; true when they did.
  auto walkOn = [&](double to_s, double least_gap_m) {
    const double offset = carriedOffset(s, w.script_s, w.offset_m, to_s);
    if (!moves(to_s, offset, least_gap_m)) return false;
    w.script_s = to_s;
    w.offset_m = offset;
    return true;
  };
  const double period = periodS(s);
  const double forward = std::fmod(w.script_s + dt_s, period);

  if (!on_way) {
    w.backing = false;
    w.waiting_aside = false;
    w.waited_s = 0.0;
    // Back to their line, unless that puts the robot on their way again.
    const double back_to_line = stepTowards(w.offset_m, 0.0, side_step);
    if ((!heeds || std::abs(left - back_to_line) >= band) &&
        moves(w.script_s, back_to_line, p_.pass_gap_m))
      w.offset_m = back_to_line;
    walkOn(forward, p_.squeeze_gap_m);
    w.stopped = false;
    return;
  }

  double gap_kept = p_.pass_gap_m;
  if (w.backing) {
    // Back along their way until they can stand aside here and the robot pass them.
    if (const std::optional<double> c = way_past(false, &gap_kept)) {
      w.backing = false;
      w.waiting_aside = true;
      w.aside_m = *c;
      w.waited_s = 0.0;
    } else {
      walkOn(std::fmod(w.script_s - dt_s + period, period), p_.squeeze_gap_m);
      return;
    }
  }
  if (w.waiting_aside) {
    // A robot that does not come past in three times their patience: they try their way again.
    w.waited_s += dt_s;
    if (w.waited_s > 3.0 * p_.patience_s) {
      w.waiting_aside = false;
      w.waited_s = 0.0;
    }
    const double to = stepTowards(w.offset_m, w.aside_m, side_step);
    if (moves(w.script_s, to, p_.squeeze_gap_m)) w.offset_m = to;
    return;
  }

  const std::optional<double> target = way_past(true, &gap_kept);
  if (target) {
    const double to = stepTowards(w.offset_m, *target, side_step);
    if (moves(w.script_s, to, p_.squeeze_gap_m)) w.offset_m = to;
  }
  if (walkOn(forward, target ? gap_kept : p_.wait_gap_m)) {
    w.waited_s = 0.0;
    w.stopped = false;
    return;
  }
  if (!w.stopped) ++stops_;
  w.stopped = true;
  w.waited_s += dt_s;
  if (w.waited_s > p_.patience_s) {
    ++turnbacks_;
    w.backing = true;
    w.waited_s = 0.0;
  }
}

}  // namespace rfid_stereo_nav::core
