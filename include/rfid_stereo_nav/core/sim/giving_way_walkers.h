// Walkers who give way to the robot, as people in a corridor do: the simulator's and the
// navigation trial's model of the people who walk (the world's path is the line each means to
// walk). A walker who finds the robot on their way steps aside to pass it, as far as walls and
// furniture allow; with no room, they stop short of it; kept waiting by a robot that does not
// come past, they go back along their way to a place where it can pass, and step aside there.
// Once it is behind them, they return to their line. They never dodge a robot that drives at
// them. Without this class the world's people walk their paths whatever stands on them (the
// stress test). Why the walkers differ from the avoidance's model: docs/simulator.md.
// All positions in the map frame [m].
#pragma once

#include "rfid_stereo_nav/core/sim/world.h"

#include <mrpt/math/TPose2D.h>

#include <vector>

namespace rfid_stereo_nav::core
{

struct GivingWayParams
{
  double pass_gap_m = 0.25;       ///< gap a walker keeps passing the robot, surface to surface [m]
  double squeeze_gap_m = 0.08;    ///< least gap to pass with where there is no room for more [m]
  double heed_ahead_m = 3.0;      ///< how far ahead on their way a walker heeds the robot [m]
  double side_speed_mps = 0.3;    ///< how fast a walker steps sideways [m/s]
  double wait_gap_m = 0.5;        ///< a walker with no way past stops this far from the robot [m]
  double patience_s = 4.0;        ///< waited this long, they go back to where it can pass [s]
  double wall_gap_m = 0.05;       ///< least gap to walls and furniture when stepping aside [m]
  double person_radius_m = 0.25;  ///< a body's radius at width_scale 1 (the trial's truth) [m]

  /// Throws ConfigError unless the gaps, speeds and times are > 0 (the gaps >= 0), with
  /// squeeze_gap_m <= pass_gap_m and wait_gap_m >= squeeze_gap_m.
  void validate() const;
};

class GivingWayWalkers
{
 public:
  /// The walkers of @p world, at the start of their paths. Throws ConfigError for bad params.
  GivingWayWalkers(const World& world, const GivingWayParams& params);

  /**
   * Moves every walker on by @p dt_s [s], given the robot's true pose (base_link in the map)
   * and disc radius [m], and places them in @p world's people (WorldPerson::placed).
   * @p world must be the world given at construction. Standing people stay where they are.
   */
  void step(World& world, double dt_s, const mrpt::math::TPose2D& robot, double robot_radius_m);

  int stops() const { return stops_; }          ///< times a walker stopped for the robot
  int turnbacks() const { return turnbacks_; }  ///< times one went back to let it pass

 private:
  struct Walker
  {
    WorldPerson script;     // the person with their path and no placement
    double script_s = 0.0;  // time along the path's back and forth [s]
    double offset_m = 0.0;  // to the left of their way [m]
    double waited_s = 0.0;
    bool backing = false;        // going back along their way for room to let the robot past
    bool waiting_aside = false;  // standing aside there for it
    double aside_m = 0.0;        // the offset they stand aside at [m]
    bool stopped = false;
  };

  /// One walker's step: the robot in their way's frame and their moves (giving_way_walkers.cpp).
  struct Encounter;

  void stepWalker(Walker& w, double dt_s, const mrpt::math::TPose2D& robot, double robot_radius_m);
  /// Gap between a body of @p radius_m at @p q and the nearest wall or furniture [m].
  double room(const Point2& q, double radius_m) const;
  bool clear(const Point2& q, double radius_m) const;

  GivingWayParams p_;
  std::vector<WorldWall> walls_;
  std::vector<WorldObstacle> obstacles_;
  std::vector<Walker> walkers_;  // one per world person, in order
  int stops_ = 0, turnbacks_ = 0;
};

}  // namespace rfid_stereo_nav::core
