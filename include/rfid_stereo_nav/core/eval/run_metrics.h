// The evaluator's accumulator: one simulated run's ground truth against the stack's estimates,
// summarized as metrics.json (schema and units: docs/metrics.md). ROS-free: every stamp is a
// simulated time in seconds (the messages' header stamps, or the sim time of reception); only
// the real-time factor also takes wall-clock seconds. Poses and points are in the map frame
// except the odometry's (odom frame, mapped into the map with the world's start pose).
#pragma once

#include "rfid_stereo_nav/core/common/angles.h"
#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/rfid/tag_tracker.h"
#include "rfid_stereo_nav/core/sim/clearance.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// A planar pose: x, y [m], yaw [rad] (frame as the function says).
struct PlanarPose
{
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

struct RunMetricsParams
{
  /// The robot as a circle around its centre (base_link): clearance = distance - this [m].
  double robot_radius_m = 0.30;
  /// A person as a circle around their ground-truth tag position [m].
  double person_radius_m = 0.25;
  /// A collision episode (clearance < 0) ends only once the clearance is back to at least this
  /// [m], so that grazing an obstacle does not count as many collisions.
  double collision_release_m = 0.01;
  /// The goal, map frame [m]; none: the goal metrics are null.
  std::optional<Point2> goal;
  /// The goal counts as reached when the true position comes this close to it [m].
  double goal_tolerance_m = 0.30;
  /// The run's random seed, reported as is (none: null).
  std::optional<std::int64_t> seed;
  /// An odometry sample or fix stamped up to this far before the first or after the last
  /// ground-truth pose is compared with that pose; further out it is not compared [s].
  double max_truth_gap_s = 0.5;
  /// Longest a ground-truth pose waits for people's positions at its stamp (they come at a
  /// lower rate) before its clearance is taken against their latest known positions [s].
  double people_wait_s = 1.0;
  /// An avoided circle whose centre is this close to a touched thing's true centre is taken as
  /// the navigator's knowledge of that thing [m].
  double known_match_m = 1.0;

  /// Throws std::invalid_argument naming the field for negative or non-finite values.
  void validate() const;
};

/// One tagged thing of the world as it really is (from the simulator's ground truth).
struct TruthObject
{
  std::string id;
  std::string tag_id;
  TagKind kind = TagKind::kUnknown;
  ObjectClass object_class = ObjectClass::kUnknown;
  double x_m = 0.0, y_m = 0.0;  ///< tag position, map frame [m]
};

/// One tag estimate of the tag localizer.
struct TagEstimateSample
{
  std::string tag_id;
  double stamp_s = 0.0;         ///< time of the estimate's last update (header stamp) [s]
  double x_m = 0.0, y_m = 0.0;  ///< map frame [m]
  double area90_m2 = 0.0;       ///< area of the 90% credible region [m^2]
  std::uint32_t updates = 0;    ///< posterior updates so far
  TagState state = TagState::kTracking;
};

/// One circle the navigator kept the robot's disc out of (its navigation/obstacles): R = r +
/// r_err around a centre predicted at the stamp it came with, moving at a constant velocity.
struct KnownObstacle
{
  double x_m = 0.0, y_m = 0.0;        ///< centre at the stamp, map frame [m]
  double radius_m = 0.0;              ///< R [m]
  double vx_mps = 0.0, vy_mps = 0.0;  ///< predicted velocity (0 for furniture) [m/s, map]
};

/// The start of a contact of the robot's disc with a wall, an obstacle or a person: the truth
/// and what the navigator believed at the time, to find out how it came about.
struct ContactRecord
{
  double t_s = 0.0;      ///< simulated time since the run's start [s]
  NearestThing against;  ///< what was touched (distance: of the robot's centre to its surface)
  /// A person walked into a robot that stood or moved away (core/eval/contact.h): counted in
  /// struck_by_people, not in collisions.
  bool struck = false;
  PlanarPose robot;               ///< true pose, map frame
  double robot_linear_mps = 0.0;  ///< true forward speed [m/s]
  double approach_mps = 0.0;      ///< the robot's speed towards the thing's centre [m/s]
  /// True centre of the obstacle or person [m, map]; NaN for a wall.
  Point2 thing{0.0, 0.0};
  double thing_vx_mps = 0.0, thing_vy_mps = 0.0;  ///< true velocity of a person [m/s, map]
  std::string navigator_state;  ///< the navigator's last feedback state ("" before any)
  /// The navigator's avoided circle nearest to the thing's true centre, moved to the contact's
  /// time with its velocity; none when no circle was within known_match_m of it.
  std::optional<KnownObstacle> known;
};

/// Value at fraction @p p (0-1) of @p values, linear between order statistics (p = 0.5: the
/// median); NaN when empty.
double percentile(std::vector<double> values, double p);

/// Writes @p text to @p path through a temporary file in the same folder and a rename, so a
/// reader never sees half a file. Throws std::runtime_error naming the file.
void writeFileAtomically(const std::string& path, const std::string& text);

class RunMetrics
{
 public:
  /// @p world gives the walls and obstacles (clearance) and the start pose (map->odom).
  /// Throws std::invalid_argument when @p params do not validate.
  RunMetrics(World world, const RunMetricsParams& params);

  /**
   * The robot's true pose at @p stamp_s (map frame), received at wall-clock time @p wall_s [s].
   * The first one starts the run (all times t_s are counted from its stamp). Stamps that do not
   * advance are ignored. @p linear_mps is the robot's true forward speed [m/s] (who made a
   * contact with a person).
   */
  void addTruthPose(double stamp_s, double wall_s, const PlanarPose& pose_in_map,
                    double linear_mps = 0.0);
  /// Every tagged object's true position at @p stamp_s [s] (people move).
  void addObjects(double stamp_s, const std::vector<TruthObject>& objects);
  /// One estimate of one tag; the last one per tag is the tag's final estimate.
  void addTagEstimate(const TagEstimateSample& estimate);
  /// The wheel odometry's pose at @p stamp_s, in the odom frame.
  void addOdometry(double stamp_s, const PlanarPose& pose_in_odom);
  /// A localization fix at @p stamp_s, map frame.
  void addLocalizationFix(double stamp_s, const PlanarPose& pose_in_map);
  /// What the navigator said it was doing at @p stamp_s (its go_to_node feedback state).
  void addNavigatorState(double stamp_s, const std::string& state);
  /// The circles the navigator avoided at @p stamp_s (all of them: a later call replaces them).
  void addNavigatorObstacles(double stamp_s, const std::vector<KnownObstacle>& obstacles);

  /// Makes @p stage (read from @p topic) appear in the output even without messages; stages
  /// are written in the order they were declared or first seen.
  void declareStage(const std::string& stage, const std::string& topic);
  /// A message of @p stage stamped @p stamp_s and received at sim time @p receive_s [s].
  void addStageMessage(const std::string& stage, double receive_s, double stamp_s);

  bool hasTruth() const { return !truth_.empty(); }
  /// Simulated time between the first and the last ground-truth pose [s] (0 before two).
  double simDurationS() const;

  /**
   * The metrics as a JSON document (docs/metrics.md); @p status is written as is ("running"
   * for intermediate writes). Samples still waiting for ground truth are included, compared
   * with the truth known so far, without changing the accumulated state.
   */
  std::string toJson(const std::string& status) const;

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  struct TimedPose
  {
    double t_s;
    PlanarPose pose;
    double linear_mps = 0.0;
  };
  struct TimedPoint
  {
    double t_s;
    Point2 p;
  };
  struct ObjectTrack
  {
    TruthObject object;  ///< the latest sample
    std::vector<TimedPoint> points;
  };
  struct TagRecord
  {
    TagEstimateSample last;
    std::size_t estimates = 0;
    double first_stamp_s = 0.0;
  };
  struct Fix
  {
    double stamp_s;
    PlanarPose pose;
  };
  struct Stage
  {
    std::string name, topic;
    std::size_t count = 0;
    double first_receive_s = 0.0, last_receive_s = 0.0;
    std::vector<double> latencies_ms;
  };
  struct DriftState
  {
    std::size_t samples = 0;
    double final_m = kNaN, final_heading_deg = kNaN;
    double max_m = 0.0, max_abs_heading_deg = 0.0;
  };
  struct ClearanceState
  {
    std::size_t samples = 0;
    double min_m = std::numeric_limits<double>::infinity(), min_t_s = kNaN;
    NearestThing min_against;
    std::size_t collisions = 0;
    std::size_t struck_by_people = 0;
    std::vector<ContactRecord> contacts;
    bool in_collision = false;
    double collision_time_s = 0.0;
    double last_t_s = kNaN;
  };

  /// The true pose at @p t_s: interpolated inside the track, the nearest end up to
  /// max_truth_gap_s outside it; false further out.
  bool truthAt(double t_s, PlanarPose& pose) const;
  /// Where the object with @p tag_id was at @p t_s (interpolated, the nearest end outside).
  bool objectAt(const std::string& tag_id, double t_s, Point2& p) const;
  /// The record of a contact beginning at @p truth against @p nearest (a person's tag id:
  /// @p person_key, else empty).
  ContactRecord contactAt(const TimedPose& truth, const NearestThing& nearest,
                          const std::string& person_key) const;
  /// False when the truth does not cover the sample (then nothing changes).
  bool applyDrift(const TimedPose& odom_in_map, DriftState& state) const;
  void applyClearance(const TimedPose& truth, ClearanceState& state) const;
  void settleDrift();
  void settleClearance();

  class JsonWriter;
  void writeRun(JsonWriter& json, double start_s) const;
  void writeTags(JsonWriter& json, double start_s) const;
  void writeLocalization(JsonWriter& json, double start_s) const;
  void writeOdometry(JsonWriter& json) const;
  void writeClearance(JsonWriter& json, double start_s) const;
  void writeGoal(JsonWriter& json, double start_s) const;
  void writeStages(JsonWriter& json) const;

  World world_;
  RunMetricsParams params_;
  std::vector<TimedPose> truth_;
  double first_wall_s_ = 0.0, last_wall_s_ = 0.0;
  double distance_travelled_m_ = 0.0;
  std::optional<double> goal_reached_t_s_;
  double goal_min_distance_m_ = std::numeric_limits<double>::infinity();
  std::size_t object_messages_ = 0;
  std::optional<double> objects_latest_s_;
  std::map<std::string, ObjectTrack> objects_;  ///< by tag id
  std::map<std::string, TagRecord> tags_;       ///< by tag id
  std::vector<Fix> fixes_;
  struct NavigatorState
  {
    double stamp_s;
    std::string state;
  };
  struct NavigatorObstacles
  {
    double stamp_s;
    std::vector<KnownObstacle> obstacles;
  };
  /// The navigator's last few seconds (contacts are settled up to people_wait_s late).
  std::deque<NavigatorState> navigator_states_;
  std::deque<NavigatorObstacles> navigator_obstacles_;
  std::vector<Stage> stages_;
  std::deque<TimedPose> pending_odometry_;   ///< map frame, stamped after the last truth pose
  std::deque<TimedPose> pending_clearance_;  ///< truth poses waiting for people's positions
  DriftState drift_;
  ClearanceState clearance_;
  std::size_t odometry_not_compared_ = 0;
};

}  // namespace rfid_stereo_nav::core
