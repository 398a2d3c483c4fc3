// What the robot knows it must avoid, and what to do about it (paper section 5): obstacles from
// their tags' Bayes posteriors (R = r + r_err, once the posterior has narrowed) or from stereo,
// people from stereo with a velocity fitted to their recent sightings; every planning tick it
// checks the path ahead and keeps it, plans a detour with OMPL, returns to the route, or, when
// no safe route exists, makes way for walkers coming (yield_planner.h) or stops. ROS-free; the
// navigator nodelet and the navigation trial use it alike.
#pragma once

#include "rfid_stereo_nav/core/nav/route_navigator.h"
#include "rfid_stereo_nav/core/planning/navigator_config.h"

#include <mrpt/math/TPose2D.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// A position and its covariance in the map frame [m, m^2].
struct PositionEstimate
{
  double x_m = 0.0, y_m = 0.0;
  double cov_xx_m2 = 0.0, cov_xy_m2 = 0.0, cov_yy_m2 = 0.0;
};

/// The paper's r_err of @p e [m]: radiusError (core/common/covariance.h) of its covariance.
double radiusError(const PositionEstimate& e);

struct AvoidanceDecision
{
  enum Action
  {
    kKeep,         ///< the path being followed is still clear
    kDetour,       ///< follow `path` (a local route around an obstacle, then the route)
    kBackToRoute,  ///< the route ahead is clear again: leave the detour
    kStop,         ///< no safe route now: stand still (why says why)
    /// Making way backwards: drive `path` (a straight line to a spot behind the robot) in
    /// reverse, so that the forward camera keeps the walker in view (turning round would lose
    /// them, and they walk on while unseen).
    kReverse,
  };
  Action action = kKeep;
  /// Making way for a walker: the detour leads to a spot beside the route, or the robot
  /// waits there (kStop), until a route exists again.
  bool yielding = false;
  /// Standing (kStop): the heading to turn to on the spot [rad, map frame]. With a walker near,
  /// facing the nearest, so that the forward camera keeps them in view (a walker not seen is
  /// only predicted, with an error that grows); else facing an obstacle the reads alone place
  /// (the camera measures it), or a heading from which a route passes.
  std::optional<double> face_yaw_rad;
  /// Standing (kStop) to look for a walker it lost, not for want of a route.
  bool looking = false;
  std::vector<PathPoint> path;
  double error_fraction = 1.0;  ///< of r_err the detour keeps clear of (1: R = r + r_err)
  std::string why;
};

/// "keep", "detour", "back to route", "stop".
const char* toString(AvoidanceDecision::Action action);

/// A person's circumscribed radius r from the width the camera saw of them [m]: half of it,
/// but at least 0.25 m (a walker seen edge-on looks narrower than the circle they sweep).
double personRadiusM(double seen_width_m);

class AvoidanceSupervisor
{
 public:
  /// @p strips: the corridors the robot may use (the topological map's).
  AvoidanceSupervisor(const NavigatorConfig& config, std::vector<CorridorStrip> strips);

  /**
   * An obstacle tag's posterior at @p time_s: position, covariance and 90 % credible area
   * [m^2]; @p radius_m is r from its memory, @p half_width_m half the narrower side of its
   * footprint (0: unknown). Not planned around while the area exceeds max_obstacle_area_m2 or
   * its r_err max_obstacle_error_m. A mean nearer a wall than @p half_width_m (or beyond
   * one) is moved to that distance from it, its r_err kept: the obstacle stands in the
   * corridor. A stereo sighting of the same tag takes precedence.
   */
  void onPosterior(const std::string& tag_id, const PositionEstimate& e, double area90_m2,
                   double radius_m, double half_width_m, double time_s);
  /// An obstacle measured by stereo (fused with its posterior) at @p time_s.
  void onObstacleSeen(const std::string& tag_id, const PositionEstimate& e, double radius_m,
                      double time_s);
  /// A person seen by stereo at @p time_s (nearer a wall than kMinPersonWallClearanceM, or
  /// outside the corridors: ignored, returns false); their position and velocity are a
  /// straight-line fit to their sightings of the last kVelocityWindowS (a single sighting's
  /// stereo error would make a walking pace of it).
  bool onPersonSeen(const std::string& tag_id, const PositionEstimate& e, double radius_m,
                    double time_s);

  /**
   * The camera looked for people in @p searched (map frame, convex, counter-clockwise: where
   * a frame surely looked, surelySearched() of core/perception/search_region.h) in a frame
   * taken at @p time_s, after everyone it found there came through onPersonSeen(). A walker's
   * track predicted inside that this frame did not find counts a miss; after kMissesToDrop
   * misses in a row it is dropped: they are not where predicted (a walker who turned back
   * while unseen), and their next sighting starts their track again. Returns how many tracks
   * were dropped.
   */
  int onPeopleSearched(const std::vector<PathPoint>& searched, double time_s);
  /**
   * A person tag read at @p time_s by an antenna whose boresight points @p bearing_rad from
   * the robot's heading (base_link, counter-clockwise). While the tag is read and its person,
   * seen within kPersonLookMemoryS, was not seen for kPersonSeenFreshS, someone the robot
   * knew is near and lost: decide() stops and turns the camera to that antenna's side for
   * kPersonLookS (a walker who stood aside for the robot, or turned back while unseen, stands
   * where the side antennas read and the 43 deg view does not reach), then goes on for
   * kPersonLookCooldownS before it looks for them again. A look that ran its course turns the
   * robot back to the heading it had before it drives on (within kResumeToleranceRad, for
   * kPersonLookS at most): from the side it looked to, pure pursuit would arc back to its way
   * through what stands there. A look that a sighting ended is not turned back from. A person
   * not seen lately is not looked for: their tag may be read through a wall, from another
   * corridor.
   */
  void onPersonTagRead(const std::string& tag_id, double bearing_rad, double time_s);
  static constexpr double kPersonReadFreshS = 1.0;    ///< a read this recent says "near" [s]
  static constexpr double kPersonSeenFreshS = 1.0;    ///< five frames of the 5 Hz camera [s]
  static constexpr double kPersonLookMemoryS = 10.0;  ///< a person seen this lately is known [s]
  /// A look: the turn (up to 45 deg at 1 rad/s) and five frames [s].
  static constexpr double kPersonLookS = 2.0;
  static constexpr double kPersonLookCooldownS = 8.0;  ///< after a look, before the next [s]
  static constexpr double kResumeToleranceRad = 0.15;  ///< back to its heading within this [rad]
  /// Looks for people whose tag was read but who were not seen, since construction.
  int personLooks() const { return person_looks_; }

  /// Frames in a row that must miss a predicted walker before their track goes (0.6 s of the
  /// 5 Hz camera: the detector finds 94 % of people it looks at, eval perception).
  static constexpr int kMissesToDrop = 3;
  /// Tracks dropped by onPeopleSearched() since construction.
  int tracksDroppedUnseen() const { return dropped_unseen_; }

  /// What is avoided at @p time_s: obstacles, and people predicted to then (their circle
  /// growing with the time since they were seen, moved on for person_prediction_s at most
  /// and stopped before a wall); people unseen for person_timeout_s are not.
  std::vector<CircularObstacle> obstacles(double time_s) const;

  /// One planning tick for @p navigator (following its route or a detour) at @p pose.
  AvoidanceDecision decide(const RouteNavigator& navigator, const mrpt::math::TPose2D& pose,
                           double time_s);
  /// A robot this near the end of its way to a yield spot waits [m].
  static constexpr double kAtSpotM = 0.25;

  const std::vector<CorridorStrip>& strips() const { return strips_; }
  /// The largest speed two sightings of one person may imply [m/s]; beyond, they are taken
  /// for two different things and the older sightings are dropped.
  static constexpr double kMaxPersonSpeedMps = 1.5;
  /// Sightings of a person this recent make their track [s].
  static constexpr double kVelocityWindowS = 1.5;
  /// A person's centre is at least this far from a wall (half a body's depth) [m]: what the
  /// detector places nearer is something on the wall (a landmark's sign), and taken for the
  /// person's tag it would replace their true track.
  static constexpr double kMinPersonWallClearanceM = 0.15;
  /// A person's track is continued by sightings a walker at this pace reaches [m/s] ...
  static constexpr double kGateSpeedMps = 1.0;
  /// ... with this much more for the detector's placement [m].
  static constexpr double kGateMarginM = 0.3;
  /// A tag's track seen this recently (and still predicted: person_timeout_s) is not replaced
  /// by a sighting it cannot reach [s].
  static constexpr double kTrackHoldS = 3.0;
  /// The id of the track of someone else found in a tag's search region: the tag's id and
  /// this.
  static constexpr const char* kOtherPersonSuffix = "/other";
  /// Stopped with no walker near, standing obstacles whose r_err exceeds kLookErrorM within
  /// kLookRangeM are looked at (toLookAt) until within kInViewRad of the heading for
  /// kLookDwellS.
  static constexpr double kLookErrorM = 0.25;  ///< stereo-measured chairs: 0.05-0.1 m [m]
  static constexpr double kLookRangeM = 5.0;   ///< the perception's reach [m]
  static constexpr double kInViewRad = 0.3;    ///< inside the camera's 0.375 rad half view [rad]
  static constexpr double kLookDwellS = 1.0;   ///< five frames of the 5 Hz camera [s]

 private:
  struct Sighting
  {
    double t_s, x_m, y_m;
  };
  struct Known
  {
    CircularObstacle circle;
    double seen_s = 0.0;
    bool by_stereo = false;
    bool person = false;
    std::vector<Sighting> track;  // people: the sightings of the last kVelocityWindowS
    int misses = 0;               // people: frames in a row that looked where predicted
  };

  /// Where @p k's person is predicted at @p time_s (see obstacles()).
  CircularObstacle predicted(const Known& k, double time_s) const;
  /// The track a sighting under @p tag_id at @p time_s continues: the tag's own, or that of
  /// another person its search region held (tag_id + kOtherPersonSuffix), whichever predicts
  /// it nearer within what a walker reaches (kGateSpeedMps since that track was seen, both
  /// errors, kGateMarginM); a sighting neither reaches starts the other person's track while
  /// the tag's own was seen within kTrackHoldS, else restarts the tag's.
  std::string trackFor(const std::string& tag_id, const PositionEstimate& e, double time_s) const;
  /// No route (@p why, the plan's @p status): the way to a spot beside the route for walkers
  /// within yield_range_m (or waiting there), else a stop; without walkers, facing
  /// (face_yaw_rad) what toLookAt gives, else with kNoRoute the first of kTurnProbesRad from
  /// which a route passes, if any.
  AvoidanceDecision yieldOrStop(const RouteNavigator& navigator, const mrpt::math::TPose2D& pose,
                                const std::vector<CircularObstacle>& obstacles, double time_s,
                                LocalPlanResult::Status status, const std::string& why);
  /// Stopped with no walker to make way for: the nearest standing obstacle within
  /// kLookRangeM whose r_err exceeds kLookErrorM and that the camera has not yet had within
  /// kInViewRad of the heading for kLookDwellS in this stop, if any. Until the camera
  /// measures it, a posterior from reads alone may close the corridor for good; turned
  /// elsewhere (the probes), the camera would never see it.
  const CircularObstacle* toLookAt(const mrpt::math::TPose2D& pose,
                                   const std::vector<CircularObstacle>& obstacles, double time_s);
  /// A person whose tag was read lately and who was not seen lately, to look for now: the
  /// decision (a stop facing the antenna's side), if any.
  std::optional<AvoidanceDecision> lookForUnseenPerson(const mrpt::math::TPose2D& pose,
                                                       double time_s);
  /// Turns on the spot to try when no route passes from the robot's heading [rad].
  static constexpr double kTurnProbesRad[] = {M_PI / 4, -M_PI / 4, M_PI / 2, -M_PI / 2};

  NavigatorConfig config_;
  std::vector<CorridorStrip> strips_;
  std::vector<mrpt::math::TPose2D> yield_path_;  // to the spot while yielding; else empty
  std::map<std::string, Known> known_;
  std::map<std::string, double> in_view_since_;  // this stop: when each was first in view [s]
  double error_fraction_ = 1.0;                  // of r_err the current detour keeps clear of
  double yield_fraction_ = 1.0;  // of r_err the way to the yield spot keeps clear of
  int dropped_unseen_ = 0;
  struct PersonRead
  {
    double time_s = 0.0;
    double bearing_rad = 0.0;  // base_link
  };
  struct PersonLook
  {
    double began_s = 0.0;
    double yaw_rad = 0.0;         // map frame
    double bearing_rad = 0.0;     // base_link, of the read that began it
    double resume_yaw_rad = 0.0;  // map frame: the heading it had, turned back to after
    bool looked_last = false;     // it looked on its course's last tick (not ended by a sighting)
    bool resumed = false;
  };
  /// What the robot knows of a person tag for its looks (lookForUnseenPerson).
  struct PersonTag
  {
    std::optional<PersonRead> read;  // the latest read
    std::optional<double> seen_s;    // the latest sighting [s]
    std::optional<PersonLook> look;  // the latest look for them
  };
  std::map<std::string, PersonTag> person_tags_;
  int person_looks_ = 0;
};

/// @p obstacles with the standing ones' r_err scaled by @p fraction (walkers keep theirs).
std::vector<CircularObstacle> withErrorFraction(std::vector<CircularObstacle> obstacles,
                                                double fraction);

}  // namespace rfid_stereo_nav::core
