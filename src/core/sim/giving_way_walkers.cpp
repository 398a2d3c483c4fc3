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

/// One walker's step: the robot in the frame of their way (ahead along it, and to its left),
/// the moves open to them, and what they do in each situation.
struct GivingWayWalkers::Encounter
{
  Encounter(GivingWayWalkers& walkers, Walker& walker, double dt, const mrpt::math::TPose2D& r,
            double robot_radius_m)
      : self(walkers), p(walkers.p_), w(walker), s(walker.script), robot(r), dt_s(dt)
  {
    contact = robot_radius_m + p.person_radius_m * s.width_scale;
    radius = p.person_radius_m * s.width_scale;
    line = personPosition(s, w.script_s);
    const double h = personHeading(s, w.script_s);
    ux = std::cos(h);
    uy = std::sin(h);
    ahead = (robot.x - line.x_m) * ux + (robot.y - line.y_m) * uy;
    left = -(robot.x - line.x_m) * uy + (robot.y - line.y_m) * ux;
    heeds = ahead > -contact && ahead < p.heed_ahead_m + contact;
    band = contact + p.pass_gap_m;
    on_way = heeds && std::abs(left - w.offset_m) < band;
    gap_now = gap(onWay(s, w.script_s, w.offset_m));
    side_step = p.side_speed_mps * dt_s;
    room_now = self.room(onWay(s, w.script_s, w.offset_m), radius);
    period = periodS(s);
    forward = std::fmod(w.script_s + dt_s, period);
  }

  /// Gap between the robot and a walker at @p q, surface to surface [m].
  double gap(const Point2& q) const
  {
    return std::hypot(q.x_m - robot.x, q.y_m - robot.y) - contact;
  }

  /// The offset that passes the robot with @p gap_m on the side that needs the shorter step,
  /// clear of walls and furniture here and (with @p beside_robot) beside the robot.
  std::optional<double> passing(double gap_m, bool beside_robot) const
  {
    std::optional<double> best;
    for (const double c : {left + contact + gap_m, left - contact - gap_m}) {
      if (!self.clear(onWay(s, w.script_s, c), radius)) continue;
      const Point2 there{line.x_m + std::max(ahead, 0.0) * ux - uy * c,
                         line.y_m + std::max(ahead, 0.0) * uy + ux * c};
      if (beside_robot && !self.clear(there, radius)) continue;
      if (!best || std::abs(c - w.offset_m) < std::abs(*best - w.offset_m)) best = c;
    }
    return best;
  }

  /// passing() with pass_gap_m, else with squeeze_gap_m; @p gap_kept is the gap it keeps.
  std::optional<double> wayPast(bool beside_robot, double* gap_kept) const
  {
    for (const double g : {p.pass_gap_m, p.squeeze_gap_m}) {
      if (const std::optional<double> c = passing(g, beside_robot)) {
        *gap_kept = g;
        return c;
      }
    }
    return std::nullopt;
  }

  /// A move is taken when it keeps clear of walls and furniture (a path that runs closer to
  /// them than wall_gap_m is walked, but not made closer), and keeps @p least_gap_m to the robot
  /// or goes no nearer to it.
  bool moves(double script_s, double offset_m, double least_gap_m) const
  {
    const Point2 q = onWay(s, script_s, offset_m);
    const double g = gap(q), r = self.room(q, radius);
    return (r >= p.wall_gap_m || r >= room_now) && (g >= least_gap_m || g >= gap_now);
  }

  /// Walks to @p to_s along the way if moves() allows it there; true when they did.
  bool walkOn(double to_s, double least_gap_m)
  {
    const double offset = carriedOffset(s, w.script_s, w.offset_m, to_s);
    if (!moves(to_s, offset, least_gap_m)) return false;
    w.script_s = to_s;
    w.offset_m = offset;
    return true;
  }

  /// The robot is not on their way: they walk on, and back to their line unless that puts
  /// the robot on their way again.
  void walkFree()
  {
    w.backing = false;
    w.waiting_aside = false;
    w.waited_s = 0.0;
    const double back_to_line = stepTowards(w.offset_m, 0.0, side_step);
    if ((!heeds || std::abs(left - back_to_line) >= band) &&
        moves(w.script_s, back_to_line, p.pass_gap_m))
      w.offset_m = back_to_line;
    walkOn(forward, p.squeeze_gap_m);
    w.stopped = false;
  }

  /// Going back: back along their way until they can stand aside here and the robot pass
  /// them, then waiting aside. True when they walked back (their step is done).
  bool walkBack(double* gap_kept)
  {
    if (const std::optional<double> c = wayPast(false, gap_kept)) {
      w.backing = false;
      w.waiting_aside = true;
      w.aside_m = *c;
      w.waited_s = 0.0;
      return false;
    }
    walkOn(std::fmod(w.script_s - dt_s + period, period), p.squeeze_gap_m);
    return true;
  }

  /// Standing aside; a robot that does not come past in three times their patience: they
  /// try their way again.
  void waitAside()
  {
    w.waited_s += dt_s;
    if (w.waited_s > 3.0 * p.patience_s) {
      w.waiting_aside = false;
      w.waited_s = 0.0;
    }
    const double to = stepTowards(w.offset_m, w.aside_m, side_step);
    if (moves(w.script_s, to, p.squeeze_gap_m)) w.offset_m = to;
  }

  /// Stepping aside to pass the robot as they walk on, or stopped short of it; kept
  /// waiting past their patience, they turn back.
  void passOrStop(double gap_kept)
  {
    const std::optional<double> target = wayPast(true, &gap_kept);
    if (target) {
      const double to = stepTowards(w.offset_m, *target, side_step);
      if (moves(w.script_s, to, p.squeeze_gap_m)) w.offset_m = to;
    }
    if (walkOn(forward, target ? gap_kept : p.wait_gap_m)) {
      w.waited_s = 0.0;
      w.stopped = false;
      return;
    }
    if (!w.stopped) ++self.stops_;
    w.stopped = true;
    w.waited_s += dt_s;
    if (w.waited_s > p.patience_s) {
      ++self.turnbacks_;
      w.backing = true;
      w.waited_s = 0.0;
    }
  }

  GivingWayWalkers& self;
  const GivingWayParams& p;
  Walker& w;
  const WorldPerson& s;
  const mrpt::math::TPose2D& robot;
  double dt_s;
  double contact = 0.0, radius = 0.0;
  Point2 line;
  double ux = 0.0, uy = 0.0, ahead = 0.0, left = 0.0;
  bool heeds = false;
  double band = 0.0;
  bool on_way = false;
  double gap_now = 0.0, side_step = 0.0, room_now = 0.0, period = 0.0, forward = 0.0;
};

void GivingWayWalkers::stepWalker(Walker& w, double dt_s, const mrpt::math::TPose2D& robot,
                                  double robot_radius_m)
{
  Encounter e(*this, w, dt_s, robot, robot_radius_m);
  if (!e.on_way) {
    e.walkFree();
    return;
  }
  double gap_kept = p_.pass_gap_m;
  if (w.backing && e.walkBack(&gap_kept)) return;
  if (w.waiting_aside) {
    e.waitAside();
    return;
  }
  e.passOrStop(gap_kept);
}

}  // namespace rfid_stereo_nav::core
