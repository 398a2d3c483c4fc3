#include "rfid_stereo_nav/core/eval/navigation_trial.h"

#include "rfid_stereo_nav/core/base/base_driver_config.h"
#include "rfid_stereo_nav/core/base/odometry.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/eval/contact.h"
#include "rfid_stereo_nav/core/localization/landmark_localizer_config.h"
#include "rfid_stereo_nav/core/perception/near_field_config.h"
#include "rfid_stereo_nav/core/perception/perception_config.h"
#include "rfid_stereo_nav/core/perception/perception_pipeline.h"
#include "rfid_stereo_nav/core/perception/search_region.h"
#include "rfid_stereo_nav/core/planning/avoidance_executor.h"
#include "rfid_stereo_nav/core/planning/avoidance_supervisor.h"
#include "rfid_stereo_nav/core/planning/command_safety.h"
#include "rfid_stereo_nav/core/planning/navigator_config.h"
#include "rfid_stereo_nav/core/rfid/tracker_config.h"
#include "rfid_stereo_nav/core/sim/camera_mount.h"
#include "rfid_stereo_nav/core/sim/clearance.h"
#include "rfid_stereo_nav/core/sim/rfid_scene.h"
#include "rfid_stereo_nav/core/sim/scene.h"
#include "rfid_stereo_nav/core/sim/sim_base.h"
#include "rfid_stereo_nav/core/sim/simulator_config.h"
#include "rfid_stereo_nav/core/sim/stereo_renderer.h"

#include <Eigen/Eigenvalues>

#include <algorithm>

#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <optional>

namespace rfid_stereo_nav::core
{

namespace
{

constexpr double kTrackPeriodS = 0.5;
/// The antennas' mounts in base_link, as launch/include/robot_frames.launch has them.
const std::vector<AntennaMount> kAntennas{{0, mrpt::math::TPose2D(0.25, 0.10, M_PI / 4)},
                                          {1, mrpt::math::TPose2D(0.25, -0.10, -M_PI / 4)}};

mrpt::math::TPose2D toTPose(const OdometryPose& p)
{
  return mrpt::math::TPose2D(p.x_m, p.y_m, p.yaw_rad);
}

PositionEstimate positionOf(const PlanarGaussian& g)
{
  return PositionEstimate{g.mean_m.x(), g.mean_m.y(), g.cov_m2(0, 0), g.cov_m2(0, 1),
                          g.cov_m2(1, 1)};
}

class Trial
{
 public:
  Trial(const NavigationTrialParams& p, std::uint64_t seed)
      : p_(p),
        world_(loadWorld(p.world_file)),
        sim_(loadSimulatorConfig(p.simulator_config_file)),
        driver_(loadBaseDriverConfig(sim_.base_driver_config_file)),
        drive_(driver_.controller.drive),
        odometry_(drive_, driver_.controller.odometry),
        base_(sim_.robot.base,
              mrpt::math::TPose2D(world_.start_x_m, world_.start_y_m, world_.start_yaw_rad), seed),
        rfid_(world_, sim_.robot.rfid, kAntennas, seed + 1),
        tag_config_(loadTagLocalizerConfig(p.localizer_config_file)),
        tracker_(tag_config_.tracker, tag_config_.models()),
        perception_(loadPerceptionConfig(p.perception_config_file)),
        pipeline_(perception_.pipeline, perception_.person_model),
        renderer_(sim_.camera.model, renderOptions(seed)),
        nav_config_(loadNavigatorConfig(p.navigator_config_file)),
        landmark_config_(loadLandmarkLocalizerConfig(p.landmark_config_file)),
        navigator_(loadTopologicalMap(p.topo_file), nav_config_.route),
        localizer_(landmark_config_.localizer, base_.state().pose,
                   Eigen::Vector3d(std::pow(landmark_config_.initial_sigma_m, 2),
                                   std::pow(landmark_config_.initial_sigma_m, 2),
                                   std::pow(landmark_config_.initial_sigma_rad, 2))
                       .asDiagonal())
  {
    if (!(p.reader_rate_hz > 0 && p.camera_rate_hz > 0 && p.max_time_s > 0))
      throw ConfigError("navigation trial: rates and times must be > 0");
    if (!(p.frame_latency_s >= 0 && p.command_latency_s >= 0))
      throw ConfigError("navigation trial: latencies must be >= 0");
    nav_config_.planner.seed = static_cast<unsigned>(seed);
    nav_config_.planner.planning_iterations = p.planning_iterations;
    if (p.planning_time_s > 0.0) {
      nav_config_.planner.planning_time_s = p.planning_time_s;
    } else if (p.planning_iterations > 0) {
      nav_config_.planner.planning_time_s = kWorkBudgetClockS;
    }
    if (sim_.robot.walkers_give_way && !p.blind_walkers)
      walkers_.emplace(world_, sim_.robot.walkers);
    supervisor_ = std::make_unique<AvoidanceSupervisor>(nav_config_, stripsOf(navigator_.map()));
    // As the tag localizer with the map given (~map_file): tags stand in the corridors.
    tracker_.setFreeSpace(insideStrips(stripsOf(navigator_.map())));
    for (const auto& [tag_id, bytes] : world_.tagMemories()) {
      TagDescription d;
      if (decodeTagMemory(std::vector<std::uint8_t>(bytes.begin(), bytes.end()), d) ==
          TagMemoryStatus::kOk) {
        memories_[tag_id] = std::vector<std::uint8_t>(bytes.begin(), bytes.end());
        descriptions_[tag_id] = d;
      }
    }
    odometry_.update(0, 0, 0.0);
    localizer_.onOdometry(toTPose(odometry_.pose()), 0.0);
  }

  NavigationTrialResult run()
  {
    const double dt = 1.0 / nav_config_.rate_hz;
    std::string detail;
    const RouteStatus status = navigator_.start(p_.goal_node, localizer_.pose(), &detail);
    if (status != RouteStatus::kOk) {
      result_.outcome = std::string(toString(status)) + ": " + detail;
      return result_;
    }
    double next_reader = 0.0, next_camera = 0.0, next_plan = 0.0, next_track = 0.0;
    bool in_collision = false;
    BodyTwist current;
    double t = 0.0;
    for (; t < p_.max_time_s && navigator_.active(); t += dt) {
      if (t >= next_reader) {
        readerCycle(t);
        next_reader += 1.0 / p_.reader_rate_hz;
      }
      if (t >= next_camera) {
        cameraFrame(t);
        next_camera += 1.0 / p_.camera_rate_hz;
      }
      deliverFrames(t);
      if (t >= next_plan) {
        next_plan += 1.0 / nav_config_.planning_rate_hz;
        if (!plan(t)) {
          result_.outcome = executor_.abortReason();
          break;
        }
      }
      const SafeCommand c = safety_.apply(executor_.command(navigator_, localizer_.pose()), current,
                                          localizer_.pose(), supervisor_->obstacles(t), t);
      if (c.guard_cut) result_.command_guard_cut_s += dt;
      if (c.hold != NearFieldHold::kNone) result_.near_field_stop_s += dt;
      if (!c.abort_reason.empty()) {
        result_.outcome = c.abort_reason;
        break;
      }
      current = drive_.rampTowards(current, drive_.clampVelocity(c.twist), dt);
      commands_.push_back({t + p_.command_latency_s, current});
      while (commands_.size() > 1 && commands_[1].due_s <= t + 1e-9) commands_.pop_front();
      step(commands_.front().due_s <= t + 1e-9 ? commands_.front().twist : BodyTwist{}, t, dt);
      if (walkers_) walkers_->step(world_, dt, base_.state().pose, sim_.robot.robot_radius_m);
      in_collision = measure(t + dt, in_collision);
      if (t >= next_track) {
        result_.track.push_back(
            TrackSample{t, base_.state().pose, localizer_.pose(), toTPose(odometry_.pose())});
        next_track += kTrackPeriodS;
      }
    }
    result_.time_s = t;
    result_.robot_radius_m = sim_.robot.robot_radius_m;
    result_.tracks_dropped_unseen = supervisor_->tracksDroppedUnseen();
    result_.person_looks = supervisor_->personLooks();
    result_.near_field_back_offs = safety_.backOffs();
    result_.walkers_gave_way = walkers_.has_value();
    if (walkers_) {
      result_.walker_stops = walkers_->stops();
      result_.walker_turnbacks = walkers_->turnbacks();
    }
    const TopoNode* goal = navigator_.map().node(p_.goal_node);
    result_.final_error_m =
        std::hypot(base_.state().pose.x - goal->x_m, base_.state().pose.y - goal->y_m);
    if (navigator_.arrived()) {
      // Arrived by the robot's own estimate; the truth must agree within the tolerance the
      // evaluator allows (odometry between fixes drifts).
      result_.success = result_.final_error_m <= 0.3;
      result_.outcome = result_.success
                            ? "arrived"
                            : "arrived by its estimate, " + std::to_string(result_.final_error_m) +
                                  " m from the goal in truth";
    } else if (result_.outcome.empty()) {
      result_.outcome = "time out after " + std::to_string(p_.max_time_s) + " s";
    }
    return result_;
  }

 private:
  static RenderOptions renderOptions(std::uint64_t seed)
  {
    RenderOptions o;
    o.seed = static_cast<std::uint32_t>(seed);
    return o;
  }

  /// Drives the true base with @p twist for @p dt_s; the encoders see the motors' turns.
  void step(const BodyTwist& twist, double t, double dt_s)
  {
    const MotorRpm rpm = drive_.toMotorRpm(twist);
    base_.step(dt_s, rpm.left_rpm, rpm.right_rpm);
    const double counts_per_s = drive_.params().encoder_counts_per_rev / 60.0;
    left_counts_ += rpm.left_rpm * counts_per_s * dt_s;
    right_counts_ += rpm.right_rpm * counts_per_s * dt_s;
    odometry_.update(static_cast<std::int32_t>(std::llround(left_counts_)),
                     static_cast<std::int32_t>(std::llround(right_counts_)), t + dt_s);
    localizer_.onOdometry(toTPose(odometry_.pose()), t + dt_s);
  }

  /// One inventory cycle at the true pose; the filter gets the antennas where the robot
  /// believes they are.
  void readerCycle(double t)
  {
    InventoryCycle cycle;
    cycle.stamp_s = t;
    for (const AntennaMount& a : kAntennas) {
      cycle.antennas.push_back(CycleAntenna{a.antenna, localizer_.pose() + a.pose});
      for (const RfidSighting& s : rfid_.sight(a.antenna, base_.state().pose, t)) {
        TagRead r;
        r.tag_id = s.tag_id;
        r.antenna = a.antenna;
        const auto m = memories_.find(s.tag_id);
        if (m != memories_.end()) r.memory = m->second;
        cycle.reads.push_back(r);
        const auto d = descriptions_.find(s.tag_id);
        if (d != descriptions_.end()) {
          localizer_.onTagRead(s.tag_id, d->second, t);
          if (d->second.kind == TagKind::kPerson)
            supervisor_->onPersonTagRead(s.tag_id, a.pose.phi, t);
        }
      }
    }
    tracker_.process(cycle);
    estimates_ = tracker_.estimates(t);
    for (const TagEstimate& e : estimates_) {
      if (!e.has_description || e.description.kind != TagKind::kObstacle ||
          e.state == TagState::kLost)
        continue;
      const PositionEstimate p{e.x_m, e.y_m, e.posterior.cov_xx_m2, e.posterior.cov_xy_m2,
                               e.posterior.cov_yy_m2};
      const TagDescription& m = e.description;
      supervisor_->onPosterior(e.tag_id, p, e.posterior.credible_area_m2, sizeFromMemory(m), t);
    }
  }

  /// What one frame yields, waiting for frame_latency_s before it is delivered.
  struct PendingFrame
  {
    double stamp_s = 0.0;
    mrpt::math::TPose2D truth;
    std::optional<double> near_field_ahead_m;
    bool landmarks = false;
    std::vector<int> expected_markers;
    MarkerDetections markers;
    mrpt::math::TPose2D odom_at_image;
    std::vector<TrackedTag> tags;
    PerceptionResult perception;
    std::vector<PathPoint> searched;
  };

  /// A rendered frame at the true camera pose: the landmark markers the reader said are near,
  /// and the perception of the tracked obstacles and people. What it yields is delivered by
  /// deliverFrames() once frame_latency_s has passed.
  void cameraFrame(double t)
  {
    const bool landmarks = p_.use_landmarks && !localizer_.expectedMarkers(t).empty();
    std::vector<KnownTag> known;
    for (const TagEstimate& e : estimates_) {
      if (!e.has_description || e.state == TagState::kLost) continue;
      KnownTag k{e.tag_id, e.description, {}, e.posterior.credible_area_m2, t - e.last_seen_s};
      k.posterior.mean_m = Eigen::Vector2d(e.x_m, e.y_m);
      k.posterior.cov_m2 << e.posterior.cov_xx_m2, e.posterior.cov_xy_m2, e.posterior.cov_xy_m2,
          e.posterior.cov_yy_m2;
      known.push_back(std::move(k));
    }
    const mrpt::math::TPose2D me = localizer_.pose();
    PendingFrame f;
    f.stamp_s = t;
    f.tags = tagsToLookFor(known, BaseInMap{me.x, me.y, me.phi}, perception_.person_search);
    if (!landmarks && f.tags.empty() && !p_.use_near_field) return;
    f.truth = base_.state().pose;
    const Scene scene = buildScene(world_, t);
    StereoFrame frame;
    renderer_.render(scene, leftOpticalInMap(f.truth.x, f.truth.y, f.truth.phi), frame);
    const StereoCameraModel& cam = sim_.camera.model;
    if (p_.use_near_field) {
      const auto wall = mapWalls(strips_, localizer_.pose(), near_config_.wall_margin_m);
      f.near_field_ahead_m = near_field_
                                 .measure(frame.left, frame.right,
                                          PinholeCamera{cam.fx(), cam.fy(), cam.cx(), cam.cy()},
                                          cam.baseline_m, leftOpticalInMap(0.0, 0.0, 0.0), wall)
                                 .ahead_m;
    }
    if (landmarks) {
      f.landmarks = true;
      f.expected_markers = localizer_.expectedMarkers(t);
      f.markers = detectMarkers(frame.left, &frame.right, intrinsics(), localizer_.markerParams(),
                                &f.expected_markers);
      f.odom_at_image = toTPose(odometry_.pose());
    }
    if (!f.tags.empty()) {
      // The robot knows its camera only where it believes itself to be.
      const mrpt::math::TPose2D believed = localizer_.pose();
      StereoInput input{frame.left, frame.right,
                        PinholeCamera{cam.fx(), cam.fy(), cam.cx(), cam.cy()}, cam.baseline_m,
                        leftOpticalInMap(believed.x, believed.y, believed.phi)};
      f.perception = pipeline_.process(input, f.tags);
      for (const Eigen::Vector2d& q :
           peopleSearched(f.tags, BaseInMap{believed.x, believed.y, believed.phi}, cam.fx(),
                          cam.cx(), frame.left.cols, perception_.person_search))
        f.searched.push_back(PathPoint{q.x(), q.y()});
    }
    frames_.push_back(std::move(f));
  }

  /// Hands what the frames taken at least frame_latency_s before @p t yielded to the near
  /// field, the localizer and the avoidance, at the frames' stamps.
  void deliverFrames(double t)
  {
    while (!frames_.empty() && frames_.front().stamp_s + p_.frame_latency_s <= t + 1e-9) {
      const PendingFrame& f = frames_.front();
      if (f.near_field_ahead_m) safety_.onNearField(*f.near_field_ahead_m, f.stamp_s);
      if (f.landmarks) localize(f);
      for (const ObstacleDetection& d : f.perception.obstacles) {
        const auto m = descriptions_.find(d.tag_id);
        if (m != descriptions_.end() && agreesWithPosterior(d, f.tags))
          supervisor_->onObstacleSeen(d.tag_id, positionOf(d.fused), sizeFromMemory(m->second),
                                      d.pose.theta_rad, d.theta_sigma_rad, f.stamp_s);
      }
      // People by stereo alone: the search region's "posterior" is no information to fuse.
      for (const ObstacleDetection& d : f.perception.people)
        supervisor_->onPersonSeen(d.tag_id, positionOf(d.stereo), personRadiusM(d.width_m),
                                  f.stamp_s);
      if (!f.searched.empty()) supervisor_->onPeopleSearched(f.searched, f.stamp_s);
      frames_.pop_front();
    }
  }

  PinholeIntrinsics intrinsics() const
  {
    const StereoCameraModel& cam = sim_.camera.model;
    return PinholeIntrinsics{cam.fx(), cam.fy(), cam.cx(), cam.cy(), cam.baseline_m};
  }

  void localize(const PendingFrame& frame)
  {
    const CameraMount2D mount{CameraMount{}.x_m, CameraMount{}.half_baseline_m, 0.0};
    const double t = frame.stamp_s;
    const mrpt::math::TPose2D truth = frame.truth;
    const LandmarkFix f = localizer_.onMarkers(frame.markers, frame.expected_markers, intrinsics(),
                                               mount, frame.odom_at_image, t);
    if (f.measured.observations.size() < 2 && !f.closed_form) return;
    LocalizationFix fix;
    fix.time_s = t;
    fix.truth = truth;
    fix.markers = static_cast<int>(f.measured.observations.size());
    fix.least_squares = f.least_squares.pose;
    fix.least_squares_ok = f.least_squares.status == PoseStatus::kOk;
    if (f.closed_form) {
      fix.closed_form = f.closed_form->pose;
      fix.closed_form_ok = f.closed_form->status == PoseStatus::kOk;
      fix.closed_form_status = toString(f.closed_form->status);
      fix.closed_form_carried = f.closed_form_carried;
    }
    fix.accepted = f.used;
    result_.fixes.push_back(fix);
  }

  /// Checks the path ahead and plans around what blocks it, or stops. False: blocked for too
  /// long, the goal given up.
  bool plan(double t)
  {
    const AvoidanceDecision d = supervisor_->decide(navigator_, localizer_.pose(), t);
    last_action_ = d.action;
    last_yielding_ = d.yielding;
    last_why_ = d.why;
    DecisionSample sample;
    sample.time_s = t;
    sample.robot = base_.state().pose;
    sample.linear_mps = base_.state().linear_mps;
    for (const WorldPerson& person : world_.people) {
      const Point2 q = personPosition(person, t);
      sample.people.push_back(PathPoint{q.x_m, q.y_m});
    }
    sample.decision = decisionText();
    sample.avoided = supervisor_->obstacles(t);
    result_.decisions.push_back(std::move(sample));
    if (d.yielding && !was_yielding_) ++result_.yields;
    was_yielding_ = d.yielding;
    const AvoidanceStep s = executor_.apply(d, navigator_, localizer_.pose(), t);
    result_.stops += s.block_began;
    if (d.action == AvoidanceDecision::kReverse) result_.local_plans.push_back(d.path);
    if (d.action == AvoidanceDecision::kDetour) {
      result_.replans += s.replanned;
      ++result_.detours;
      result_.local_plans.push_back(d.path);
    }
    return !s.gave_up;
  }

  /// A contact the robot did not drive into: a walking person reached a robot that was
  /// standing or moving away from them (core/eval/contact.h).
  bool struckByPerson(const std::string& thing_id, double wall, double thing, double t) const
  {
    if (wall < thing) return false;
    for (const WorldPerson& person : world_.people) {
      if (person.id != thing_id) continue;
      const SimBaseState& b = base_.state();
      return !robotDroveIntoPerson(Point2{b.pose.x, b.pose.y}, b.pose.phi, b.linear_mps,
                                   personPosition(person, t));
    }
    return false;
  }

  /// Truth: clearances and collisions of the robot's disc. Returns whether it overlaps now.
  bool measure(double t, bool was_in_collision)
  {
    const mrpt::math::TPose2D pose = base_.state().pose;
    const Point2 p{pose.x, pose.y};
    double wall = 1e9, thing = 1e9;
    std::string thing_id;
    for (std::size_t i = 0; i < world_.walls.size(); ++i)
      wall = std::min(wall, pointSegmentDistance(p, world_.walls[i].from, world_.walls[i].to));
    for (const WorldObstacle& o : world_.obstacles) {
      const double d = obstacleDistance(p, o);
      if (d < thing) {
        thing = d;
        thing_id = o.id;
      }
    }
    for (const WorldPerson& person : world_.people) {
      const double d = pointCircleDistance(p, personPosition(person, t), 0.25 * person.width_scale);
      if (d < thing) {
        thing = d;
        thing_id = person.id;
      }
    }
    result_.min_wall_clearance_m = std::min(result_.min_wall_clearance_m, wall);
    if (thing < result_.min_clearance_m) {
      result_.min_clearance_m = thing;
      result_.min_clearance_to = thing_id;
    }
    const bool overlap = std::min(wall, thing) < sim_.robot.robot_radius_m;
    if (overlap && !was_in_collision) {
      const bool struck = struckByPerson(thing_id, wall, thing, t);
      if (struck) {
        ++result_.struck_by_people;
      } else {
        ++result_.collisions;
      }
      result_.contacts.push_back(contact(wall < thing ? "wall" : thing_id, struck, t));
    }
    return overlap;
  }

  /// The last planning tick's decision in words: "detour (yielding): making way for ...".
  std::string decisionText() const
  {
    return std::string(toString(last_action_)) + (last_yielding_ ? " (yielding)" : "") +
           (last_why_.empty() ? "" : ": " + last_why_);
  }

  /// The record of a contact with @p thing_id beginning at @p t: the truth, and what the
  /// avoidance believed of the thing then.
  ContactEvent contact(const std::string& thing_id, bool struck, double t) const
  {
    ContactEvent c;
    c.time_s = t;
    c.thing_id = thing_id;
    c.struck = struck;
    c.robot = base_.state().pose;
    c.linear_mps = base_.state().linear_mps;
    c.decision = decisionText();
    std::string tag_id;
    for (const WorldObstacle& o : world_.obstacles) {
      if (o.id != thing_id) continue;
      tag_id = o.tag_id;
      c.thing_x_m = o.x_m;
      c.thing_y_m = o.y_m;
    }
    for (const WorldPerson& person : world_.people) {
      if (person.id != thing_id) continue;
      tag_id = person.tag_id;
      const Point2 q = personPosition(person, t);
      c.thing_x_m = q.x_m;
      c.thing_y_m = q.y_m;
    }
    // The tag's own track, or another person's its search region held: the nearer one.
    double nearest_m = std::numeric_limits<double>::infinity();
    for (const CircularObstacle& o : supervisor_->obstacles(t)) {
      if (tag_id.empty() ||
          (o.id != tag_id && o.id != tag_id + AvoidanceSupervisor::kOtherPersonSuffix))
        continue;
      const double d = std::hypot(o.x_m - c.thing_x_m, o.y_m - c.thing_y_m);
      if (d >= nearest_m) continue;
      nearest_m = d;
      c.known = true;
      c.known_x_m = o.x_m;
      c.known_y_m = o.y_m;
      c.known_radius_m = o.avoidanceRadius();
      c.known_vx_mps = o.vx_mps;
      c.known_vy_mps = o.vy_mps;
    }
    return c;
  }

  NavigationTrialParams p_;
  World world_;  // its walkers placed by walkers_, when they give way
  std::optional<GivingWayWalkers> walkers_;
  SimulatorConfig sim_;
  BaseDriverConfig driver_;
  DiffDrive drive_;
  Odometry odometry_;
  double left_counts_ = 0.0, right_counts_ = 0.0;
  SimBase base_;
  RfidScene rfid_;
  TagLocalizerConfig tag_config_;
  TagTracker tracker_;
  PerceptionConfig perception_;
  PerceptionPipeline pipeline_;
  StereoRenderer renderer_;
  NavigatorConfig nav_config_;
  LandmarkLocalizerConfig landmark_config_;
  RouteNavigator navigator_;
  LandmarkLocalizer localizer_;
  std::unique_ptr<AvoidanceSupervisor> supervisor_;
  AvoidanceExecutor executor_{nav_config_.max_blocked_s,
                              nav_config_.route.tracker.max_angular_radps,
                              nav_config_.yield.reverse_speed_mps};
  NearFieldConfig near_config_ = loadNearFieldConfig(p_.near_field_config_file);
  NearField near_field_{near_config_.near_field};
  std::vector<CorridorStrip> strips_ = stripsOf(navigator_.map());
  CommandSafety safety_{nav_config_, p_.use_near_field};
  std::map<std::string, std::vector<std::uint8_t>> memories_;
  std::map<std::string, TagDescription> descriptions_;
  std::vector<TagEstimate> estimates_;
  std::deque<PendingFrame> frames_;
  struct PendingCommand
  {
    double due_s;
    BodyTwist twist;
  };
  std::deque<PendingCommand> commands_;
  // The last planning tick's decision, for the contact records.
  AvoidanceDecision::Action last_action_ = AvoidanceDecision::kKeep;
  bool last_yielding_ = false;
  std::string last_why_;
  bool was_yielding_ = false;
  NavigationTrialResult result_;
};

}  // namespace

NavigationTrialResult runNavigationTrial(const NavigationTrialParams& params, std::uint64_t seed)
{
  Trial trial(params, seed);
  return trial.run();
}

}  // namespace rfid_stereo_nav::core
