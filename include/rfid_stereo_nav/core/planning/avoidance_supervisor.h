// What the robot must avoid, and what to do about it each planning tick (paper section 5):
// standing obstacles (ObstacleMemory: tag posteriors once narrow, stereo measurements) and
// people (PersonTracks: stereo sightings with a fitted velocity) make the circles R = r + r_err;
// the path being followed is kept while it clears them, else a detour is planned with OMPL
// (planWithLargestMargin) or the robot returns to its route; when no route passes it makes way
// for walkers or stands (YieldDecider), and it stops to look for a walker it lost whose tag is
// read (PersonLooks). The navigator nodelet and the navigation trial use it alike. Map frame
// (REP 103) [m, rad]; times [s] on any one clock. ROS-free; docs/navigation.md describes the
// rules and their parameters.
#pragma once

#include "rfid_stereo_nav/core/nav/route_navigator.h"
#include "rfid_stereo_nav/core/planning/avoidance_decision.h"
#include "rfid_stereo_nav/core/planning/navigator_config.h"
#include "rfid_stereo_nav/core/planning/obstacle_memory.h"
#include "rfid_stereo_nav/core/planning/person_looks.h"
#include "rfid_stereo_nav/core/planning/person_tracks.h"
#include "rfid_stereo_nav/core/planning/position_estimate.h"
#include "rfid_stereo_nav/core/planning/yield_decider.h"

#include <mrpt/math/TPose2D.h>

#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// Tag ids of obstacles and of people are distinct (a tag's kind is in its memory): an id fed
/// to onPosterior()/onObstacleSeen() is never fed to onPersonSeen().
class AvoidanceSupervisor
{
 public:
  /// The id of the track of someone else found in a tag's search region: the tag's id and
  /// this (PersonTracks).
  static constexpr const char* kOtherPersonSuffix = PersonTracks::kOtherPersonSuffix;

  /// @p strips: the corridors the robot may use (the topological map's). Throws ConfigError
  /// for a bad @p config.
  AvoidanceSupervisor(const NavigatorConfig& config, std::vector<CorridorStrip> strips);

  /// An obstacle tag's posterior (ObstacleMemory::onPosterior).
  void onPosterior(const std::string& tag_id, const PositionEstimate& e, double area90_m2,
                   const ObstacleSize& size, double time_s);
  /// An obstacle measured by stereo (ObstacleMemory::onObstacleSeen).
  void onObstacleSeen(const std::string& tag_id, const PositionEstimate& e,
                      const ObstacleSize& size, double yaw_rad, double yaw_sigma_rad,
                      double time_s);
  /// A person seen by stereo (PersonTracks::onPersonSeen); false: ignored (outside the
  /// corridors, or against a wall). An accepted sighting also tells PersonLooks that the
  /// tag's person is seen.
  bool onPersonSeen(const std::string& tag_id, const PositionEstimate& e, double radius_m,
                    double time_s);
  /// The camera looked for people in @p searched (PersonTracks::onPeopleSearched); returns how
  /// many tracks were dropped.
  int onPeopleSearched(const std::vector<PathPoint>& searched, double time_s);
  /// A person tag read by an antenna whose boresight points @p bearing_rad from the robot's
  /// heading (base_link, counter-clockwise) (PersonLooks::onPersonTagRead).
  void onPersonTagRead(const std::string& tag_id, double bearing_rad, double time_s);

  /// What is avoided at @p time_s, by id: the standing obstacles and the people where
  /// predicted (ObstacleMemory::obstacles, PersonTracks::obstacles).
  std::vector<CircularObstacle> obstacles(double time_s) const;

  /**
   * One planning tick for @p navigator (following its route or a detour) at @p pose:
   *  - unless making way, a look for a lost walker that is due (PersonLooks::decide);
   *  - on a detour (not to a yield spot) that still clears the obstacles, with the share of
   *    r_err it was planned with: kKeep;
   *  - else the plan with the largest margin along the route ahead: kKeep or kBackToRoute
   *    when the route passes directly, kDetour with the planned path (and its error_fraction)
   *    otherwise;
   *  - no plan: YieldDecider::decide (make way, or stand).
   */
  AvoidanceDecision decide(const RouteNavigator& navigator, const mrpt::math::TPose2D& pose,
                           double time_s);

  const std::vector<CorridorStrip>& strips() const { return strips_; }
  /// Looks for people whose tag was read but who were not seen, since construction.
  int personLooks() const { return looks_.looks(); }
  /// Tracks dropped by onPeopleSearched() since construction.
  int tracksDroppedUnseen() const { return people_.tracksDroppedUnseen(); }

 private:
  NavigatorConfig config_;
  std::vector<CorridorStrip> strips_;
  ObstacleMemory standing_;
  PersonTracks people_;
  PersonLooks looks_;
  YieldDecider yield_;
  double error_fraction_ = 1.0;  // of r_err the current detour keeps clear of
};

}  // namespace rfid_stereo_nav::core
