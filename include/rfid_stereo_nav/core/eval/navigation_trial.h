// One closed-loop run of the whole method in the simulated world, without ROS and in simulated
// time (scripts/eval navigation): the robot drives to a goal node of the topological map while
//  - its true motion (core::SimBase: wheels that are not what the driver believes, slip) is
//    measured only by encoder odometry;
//  - the reader reads tags through the simulator's RFID truth model (core::RfidScene), not the
//    filter's sensor model;
//  - obstacle and person tags are localized by the Bayes posterior grids (core::TagTracker)
//    and refined by the stereo perception (core::PerceptionPipeline) on rendered frames;
//  - landmark markers are found in the rendered frames (core::detectMarkers), the pose is
//    computed by least squares (and, for comparison, by the paper's closed form) and fused
//    with odometry (core::LandmarkLocalizer, as the landmark_localizer nodelet does);
//  - the route is followed and obstacles avoided (core::RouteNavigator,
//    core::AvoidanceSupervisor, core::AvoidanceExecutor), every command through
//    core::CommandSafety, as the navigator nodelet does.
// Everything the robot decides on comes from its estimates; collisions and clearances are
// measured against the truth. Map frame [m, rad], simulated time [s]. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/nav/waypoint_tracker.h"
#include "rfid_stereo_nav/core/planning/avoidance_geometry.h"

#include <mrpt/math/TPose2D.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// The wall-clock budget of one local plan when a work budget bounds it [s]: far beyond what
/// kEvaluationPlanningIterations take, so that the clock never cuts a search short.
constexpr double kWorkBudgetClockS = 1.0;
/// The work budget the evaluation and its tests plan with (NavigationTrialParams::
/// planning_iterations, RRT iterations per search): about what the robot's 50 ms allow a
/// search (docs/navigation.md, repeatable trials).
constexpr unsigned kEvaluationPlanningIterations = 2000;

/// What a camera frame yields reaches the navigator this long after the frame in the shipped
/// stack, and a command the motors (medians measured in `scripts/eval stack` runs,
/// docs/evaluation.md): the trial's defaults [s].
constexpr double kStackFrameLatencyS = 0.08;
constexpr double kStackCommandLatencyS = 0.02;

struct NavigationTrialParams
{
  std::string world_file;              ///< maps/*.world.yaml
  std::string topo_file;               ///< maps/*.topo.yaml
  std::string simulator_config_file;   ///< launch/config/simulator.yaml (robot, camera)
  std::string localizer_config_file;   ///< launch/config/tag_localizer.yaml (filter, models)
  std::string perception_config_file;  ///< launch/config/perception.yaml
  std::string navigator_config_file;   ///< launch/config/navigator.yaml (route, avoidance)
  std::string landmark_config_file;    ///< launch/config/landmark_localizer.yaml
  std::string near_field_config_file;  ///< launch/config/near_field.yaml
  std::string goal_node = "F";
  double reader_rate_hz = 10.0;  ///< inventory cycles [Hz]
  double camera_rate_hz = 5.0;   ///< frames processed (landmarks and perception) [Hz]
  double max_time_s = 180.0;     ///< the run fails when the goal is not reached by then [s]
  /// The local planner's wall-clock budget [s]; <= 0: navigator.yaml's, or kWorkBudgetClockS
  /// with planning_iterations.
  double planning_time_s = 0.0;
  /// > 0: each OMPL search and shortening stops after this many iterations
  /// (LocalPlannerParams::planning_iterations), and the wall clock only at planning_time_s,
  /// so that a run repeats exactly however busy the machine is. 0: the robot's wall clock.
  unsigned planning_iterations = 0;
  /// What a camera frame yields (its landmark fix, the obstacles and people found, the near
  /// field) reaches the localizer and the navigator this long after the frame was taken, as in
  /// the shipped stack, where the image's transport and the perception's processing delay them
  /// (docs/evaluation.md measures it) [s]; they keep the frame's stamp. 0: at once.
  double frame_latency_s = kStackFrameLatencyS;
  /// A command reaches the motors this long after the navigator computed it (the base driver's
  /// control period and the serial exchange) [s]. 0: at once.
  double command_latency_s = kStackCommandLatencyS;
  /// Use the landmark fixes (false: odometry only, for comparison).
  bool use_landmarks = true;
  /// Limit the forward speed by the near field of every frame (core/perception/near_field.h;
  /// false: the detectors alone, for comparison).
  bool use_near_field = true;
  /// The walkers walk their paths whatever stands on them, into a robot that waits (the stress
  /// test), whatever simulator.yaml's walkers.give_way says.
  bool blind_walkers = false;
};

/// One landmark pose fix, with the truth at that moment.
struct LocalizationFix
{
  double time_s = 0.0;
  mrpt::math::TPose2D truth;
  mrpt::math::TPose2D least_squares;
  bool least_squares_ok = false;
  mrpt::math::TPose2D closed_form;
  bool closed_form_ok = false;  ///< all four tags of one node seen and the closed form valid
  int closed_form_carried = 0;  ///< of the four, measured in earlier frames (see LandmarkFix)
  std::string closed_form_status;
  int markers = 0;
  bool accepted = false;  ///< by the EKF's gate
};

/// The state every 0.5 s, for the figures.
struct TrackSample
{
  double time_s = 0.0;
  mrpt::math::TPose2D truth, estimate, odometry;  ///< base_link in the map
};

/// The start of a contact with a person or obstacle, with what the robot believed then: the
/// record to find out why it happened.
struct ContactEvent
{
  double time_s = 0.0;
  std::string thing_id;                     ///< the world's id of what was touched, or "wall"
  bool struck = false;                      ///< a walker reached the robot (see struck_by_people)
  mrpt::math::TPose2D robot;                ///< true pose [m, rad, map]
  double linear_mps = 0.0;                  ///< true forward speed [m/s]
  double thing_x_m = 0.0, thing_y_m = 0.0;  ///< true centre [m, map]
  /// What the avoidance knew of it: false when it was not among the obstacles avoided. For a
  /// person, the nearer of their tag's track and the other person's its search region held.
  bool known = false;
  double known_x_m = 0.0, known_y_m = 0.0;        ///< its predicted centre [m, map]
  double known_radius_m = 0.0;                    ///< R = r + r_err as avoided [m]
  double known_vx_mps = 0.0, known_vy_mps = 0.0;  ///< its velocity as predicted [m/s, map]
  std::string decision;                           ///< the last planning tick's action, and why
};

/// One planning tick beside the truth: what the avoidance knew and decided, to follow how a
/// contact came about.
struct DecisionSample
{
  double time_s = 0.0;
  mrpt::math::TPose2D robot;              ///< true pose [m, rad, map]
  double linear_mps = 0.0;                ///< true forward speed [m/s]
  std::vector<PathPoint> people;          ///< each world person's true centre, in the world's order
  std::string decision;                   ///< the action, and why (as ContactEvent::decision)
  std::vector<CircularObstacle> avoided;  ///< what the avoidance kept clear of, as predicted
};

struct NavigationTrialResult
{
  bool success = false;
  std::string outcome;  ///< "arrived", or why not
  double time_s = 0.0;
  /// Episodes in which the robot drove its true disc into a wall, an obstacle or a person.
  int collisions = 0;
  /// Episodes in which a walking person reached the robot while it stood or moved away from
  /// them: contacts the robot did not drive into (not counted in `collisions`).
  int struck_by_people = 0;
  /// The robot's disc, as simulator.yaml has it [m].
  double robot_radius_m = 0.0;
  /// Smallest distance from the robot's true centre to an obstacle's or person's surface [m].
  double min_clearance_m = 1e9;
  std::string min_clearance_to;
  double min_wall_clearance_m = 1e9;  ///< the same for walls [m]
  double final_error_m = 0.0;         ///< truth to the goal node at the end [m]
  int detours = 0, replans = 0, stops = 0;
  int yields = 0;  ///< times it made way for a walker (moved aside or waited)
  /// Walkers' tracks dropped because the camera looked where they were predicted and did not
  /// find them (AvoidanceSupervisor::onPeopleSearched).
  int tracks_dropped_unseen = 0;
  /// Times it stopped to look for a person whose tag was read but who was not seen
  /// (AvoidanceSupervisor::onPersonTagRead).
  int person_looks = 0;
  /// The walkers gave way to the robot (core/sim/giving_way_walkers.h); false: blind walkers.
  bool walkers_gave_way = false;
  int walker_stops = 0;      ///< times a giving-way walker stopped for the robot
  int walker_turnbacks = 0;  ///< times one went back along their way to let it past
  /// Time the near field held the robot back from driving forwards as commanded [s].
  double near_field_stop_s = 0.0;
  /// Times it backed off from what the near field held it back from (NearFieldGate).
  int near_field_back_offs = 0;
  /// Time the command guard cut the speed commanded, lest the robot close in on an obstacle
  /// it knows (core/planning/command_guard.h) [s].
  double command_guard_cut_s = 0.0;
  std::vector<LocalizationFix> fixes;
  std::vector<TrackSample> track;
  std::vector<std::vector<PathPoint>> local_plans;  ///< every detour planned
  std::vector<ContactEvent> contacts;               ///< every collision and strike, as it began
  std::vector<DecisionSample> decisions;            ///< every planning tick
};

/// Runs one trial with every random process seeded from @p seed. Throws ConfigError for bad
/// files or parameters.
NavigationTrialResult runNavigationTrial(const NavigationTrialParams& params, std::uint64_t seed);

}  // namespace rfid_stereo_nav::core
