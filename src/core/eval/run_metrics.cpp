#include "rfid_stereo_nav/core/eval/run_metrics.h"

#include "rfid_stereo_nav/core/common/json.h"
#include "rfid_stereo_nav/core/eval/contact.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace rfid_stereo_nav::core
{
namespace
{

constexpr int kSchemaVersion = 2;
// The navigator's states and circles are kept this long behind the newest [s]: contacts are
// settled at most people_wait_s after they happen.
constexpr double kNavigatorHistoryS = 10.0;
// A person's velocity is the difference of their track over this interval before the time [s].
constexpr double kVelocityWindowS = 0.2;
constexpr double kRadToDeg = 180.0 / M_PI;
// Decimals per unit: 0.1 mm, 1 ms, 0.001 deg are below anything the stack resolves.
constexpr int kMetres = 4;
constexpr int kSquareMetres = 4;
constexpr int kSeconds = 3;
constexpr int kDegrees = 3;
constexpr int kMilliseconds = 3;
constexpr int kHertz = 3;
constexpr int kRatio = 4;

bool finite(const PlanarPose& p)
{
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad);
}

double mean(const std::vector<double>& values)
{
  if (values.empty()) return std::nan("");
  double sum = 0.0;
  for (const double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double maximum(const std::vector<double>& values)
{
  return values.empty() ? std::nan("") : *std::max_element(values.begin(), values.end());
}

/// Linear interpolation of a track sorted by t_s at @p t_s; the nearest end outside it.
template <class Sample, class Lerp>
auto interpolate(const std::vector<Sample>& track, double t_s, Lerp lerp)
{
  if (t_s <= track.front().t_s) return lerp(track.front(), track.front(), 0.0);
  if (t_s >= track.back().t_s) return lerp(track.back(), track.back(), 0.0);
  const auto b = std::upper_bound(track.begin(), track.end(), t_s,
                                  [](double t, const Sample& s) { return t < s.t_s; });
  const auto a = b - 1;
  return lerp(*a, *b, (t_s - a->t_s) / (b->t_s - a->t_s));
}

/// Drops all but the last sample stamped at or before @p history_s behind the newest one.
template <class Sample>
void trimHistory(std::deque<Sample>& samples, double history_s)
{
  while (samples.size() >= 2 && samples[1].stamp_s <= samples.back().stamp_s - history_s)
    samples.pop_front();
}

/// The last sample of @p samples stamped at or before @p t_s; nullptr when there is none.
template <class Sample>
const Sample* latestAt(const std::deque<Sample>& samples, double t_s)
{
  const Sample* found = nullptr;
  for (const Sample& s : samples) {
    if (s.stamp_s > t_s) break;
    found = &s;
  }
  return found;
}

}  // namespace

/// JSON with two-space indentation; an object opened compact stays on one line (one array
/// entry per line keeps long lists of tags and fixes readable).
class RunMetrics::JsonWriter
{
 public:
  std::string str() const { return out_.str() + "\n"; }

  void beginObject(const std::string& key = "", bool compact = false) { open(key, '{', compact); }
  void endObject() { close('}'); }
  void beginArray(const std::string& key) { open(key, '[', false); }
  void endArray() { close(']'); }

  void number(const std::string& key, double value, int decimals)
  {
    prefix(key);
    if (!std::isfinite(value)) {
      out_ << "null";
      return;
    }
    // Rounds to zero: print "0.000", not "-0.000".
    if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
    out_ << std::fixed << std::setprecision(decimals) << value;
  }
  void integer(const std::string& key, std::int64_t value)
  {
    prefix(key);
    out_ << value;
  }
  void boolean(const std::string& key, bool value)
  {
    prefix(key);
    out_ << (value ? "true" : "false");
  }
  void null(const std::string& key)
  {
    prefix(key);
    out_ << "null";
  }
  void string(const std::string& key, const std::string& value)
  {
    prefix(key);
    out_ << '"' << jsonEscape(value) << '"';
  }

 private:
  struct Level
  {
    bool first = true;
    bool compact = false;
  };

  void prefix(const std::string& key)
  {
    if (!levels_.empty()) {
      Level& level = levels_.back();
      if (!level.first) out_ << (level.compact ? ", " : ",");
      if (!level.compact) out_ << '\n' << std::string(2 * levels_.size(), ' ');
      level.first = false;
    }
    if (!key.empty()) out_ << '"' << jsonEscape(key) << "\": ";
  }
  void open(const std::string& key, char bracket, bool compact)
  {
    prefix(key);
    out_ << bracket;
    levels_.push_back({true, compact || (!levels_.empty() && levels_.back().compact)});
  }
  void close(char bracket)
  {
    const Level level = levels_.back();
    levels_.pop_back();
    if (!level.compact && !level.first) out_ << '\n' << std::string(2 * levels_.size(), ' ');
    out_ << bracket;
  }

  std::ostringstream out_;
  std::vector<Level> levels_;
};

double percentile(std::vector<double> values, double p)
{
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double position = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(position));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (position - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

void writeFileAtomically(const std::string& path, const std::string& text)
{
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + why);
  }
}

void RunMetricsParams::validate() const
{
  const auto nonNegative = [](double v, const char* name) {
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument(std::string(name) + " must be a finite number >= 0");
    }
  };
  nonNegative(robot_radius_m, "robot_radius_m");
  nonNegative(person_radius_m, "person_radius_m");
  nonNegative(collision_release_m, "collision_release_m");
  nonNegative(max_truth_gap_s, "max_truth_gap_s");
  nonNegative(people_wait_s, "people_wait_s");
  nonNegative(known_match_m, "known_match_m");
  if (!std::isfinite(goal_tolerance_m) || goal_tolerance_m <= 0.0) {
    throw std::invalid_argument("goal_tolerance_m must be a finite number > 0");
  }
  if (goal && (!std::isfinite(goal->x_m) || !std::isfinite(goal->y_m))) {
    throw std::invalid_argument("goal must be finite");
  }
}

RunMetrics::RunMetrics(World world, const RunMetricsParams& params)
    : world_(std::move(world)), params_(params)
{
  params_.validate();
}

void RunMetrics::addTruthPose(double stamp_s, double wall_s, const PlanarPose& pose_in_map,
                              double linear_mps)
{
  if (!std::isfinite(stamp_s) || !std::isfinite(wall_s) || !finite(pose_in_map)) return;
  if (!std::isfinite(linear_mps)) linear_mps = 0.0;
  if (!truth_.empty() && stamp_s <= truth_.back().t_s) return;
  if (truth_.empty()) {
    first_wall_s_ = wall_s;
  } else {
    distance_travelled_m_ += std::hypot(pose_in_map.x_m - truth_.back().pose.x_m,
                                        pose_in_map.y_m - truth_.back().pose.y_m);
  }
  last_wall_s_ = wall_s;
  truth_.push_back({stamp_s, pose_in_map, linear_mps});
  if (params_.goal) {
    const double d =
        std::hypot(pose_in_map.x_m - params_.goal->x_m, pose_in_map.y_m - params_.goal->y_m);
    goal_min_distance_m_ = std::min(goal_min_distance_m_, d);
    if (d <= params_.goal_tolerance_m && !goal_reached_t_s_) goal_reached_t_s_ = stamp_s;
  }
  pending_clearance_.push_back(truth_.back());
  settleDrift();
  settleClearance();
}

void RunMetrics::addObjects(double stamp_s, const std::vector<TruthObject>& objects)
{
  if (!std::isfinite(stamp_s)) return;
  if (objects_latest_s_ && stamp_s <= *objects_latest_s_) return;
  ++object_messages_;
  objects_latest_s_ = stamp_s;
  for (const TruthObject& o : objects) {
    if (!std::isfinite(o.x_m) || !std::isfinite(o.y_m)) continue;
    ObjectTrack& track = objects_[o.tag_id.empty() ? o.id : o.tag_id];
    track.object = o;
    std::vector<TimedPoint>& points = track.points;
    const Point2 p{o.x_m, o.y_m};
    const auto same = [&p](const TimedPoint& q) { return q.p.x_m == p.x_m && q.p.y_m == p.y_m; };
    // A thing standing still is kept as the two ends of its rest, not one point per message
    // (most of the world's tags never move).
    if (points.size() >= 2 && same(points.back()) && same(points[points.size() - 2])) {
      points.back().t_s = stamp_s;
    } else {
      points.push_back({stamp_s, p});
    }
  }
  settleClearance();
}

void RunMetrics::addTagEstimate(const TagEstimateSample& estimate)
{
  if (estimate.tag_id.empty() || !std::isfinite(estimate.stamp_s)) return;
  TagRecord& record = tags_[estimate.tag_id];
  if (record.estimates == 0) record.first_stamp_s = estimate.stamp_s;
  ++record.estimates;
  record.last = estimate;
}

void RunMetrics::addOdometry(double stamp_s, const PlanarPose& pose_in_odom)
{
  if (!std::isfinite(stamp_s) || !finite(pose_in_odom)) return;
  // map->odom is the start pose: the odometry starts at the origin of odom.
  const double c = std::cos(world_.start_yaw_rad), s = std::sin(world_.start_yaw_rad);
  const PlanarPose in_map{world_.start_x_m + c * pose_in_odom.x_m - s * pose_in_odom.y_m,
                          world_.start_y_m + s * pose_in_odom.x_m + c * pose_in_odom.y_m,
                          wrapAngle(world_.start_yaw_rad + pose_in_odom.yaw_rad)};
  pending_odometry_.push_back({stamp_s, in_map});
  settleDrift();
}

void RunMetrics::addLocalizationFix(double stamp_s, const PlanarPose& pose_in_map)
{
  if (!std::isfinite(stamp_s) || !finite(pose_in_map)) return;
  fixes_.push_back({stamp_s, pose_in_map});
}

void RunMetrics::addNavigatorState(double stamp_s, const std::string& state)
{
  if (!std::isfinite(stamp_s)) return;
  if (!navigator_states_.empty() && stamp_s < navigator_states_.back().stamp_s) return;
  navigator_states_.push_back({stamp_s, state});
  trimHistory(navigator_states_, kNavigatorHistoryS);
}

void RunMetrics::addNavigatorObstacles(double stamp_s, const std::vector<KnownObstacle>& obstacles)
{
  if (!std::isfinite(stamp_s)) return;
  if (!navigator_obstacles_.empty() && stamp_s < navigator_obstacles_.back().stamp_s) return;
  navigator_obstacles_.push_back({stamp_s, obstacles});
  trimHistory(navigator_obstacles_, kNavigatorHistoryS);
}

void RunMetrics::declareStage(const std::string& stage, const std::string& topic)
{
  for (Stage& s : stages_) {
    if (s.name == stage) {
      s.topic = topic;
      return;
    }
  }
  stages_.push_back(Stage{stage, topic, 0, 0.0, 0.0, {}});
}

void RunMetrics::addStageMessage(const std::string& stage, double receive_s, double stamp_s)
{
  if (!std::isfinite(receive_s)) return;
  auto it = std::find_if(stages_.begin(), stages_.end(),
                         [&stage](const Stage& s) { return s.name == stage; });
  if (it == stages_.end()) {
    declareStage(stage, "");
    it = stages_.end() - 1;
  }
  if (it->count++ == 0) it->first_receive_s = receive_s;
  it->last_receive_s = receive_s;
  if (std::isfinite(stamp_s)) it->latencies_ms.push_back(1000.0 * (receive_s - stamp_s));
}

double RunMetrics::simDurationS() const
{
  return truth_.size() < 2 ? 0.0 : truth_.back().t_s - truth_.front().t_s;
}

bool RunMetrics::truthAt(double t_s, PlanarPose& pose) const
{
  if (truth_.empty()) return false;
  if (t_s < truth_.front().t_s - params_.max_truth_gap_s) return false;
  if (t_s > truth_.back().t_s + params_.max_truth_gap_s) return false;
  pose = interpolate(truth_, t_s, [](const TimedPose& a, const TimedPose& b, double f) {
    return PlanarPose{a.pose.x_m + f * (b.pose.x_m - a.pose.x_m),
                      a.pose.y_m + f * (b.pose.y_m - a.pose.y_m),
                      wrapAngle(a.pose.yaw_rad + f * wrapAngle(b.pose.yaw_rad - a.pose.yaw_rad))};
  });
  return true;
}

bool RunMetrics::objectAt(const std::string& tag_id, double t_s, Point2& p) const
{
  const auto it = objects_.find(tag_id);
  if (it == objects_.end() || it->second.points.empty()) return false;
  p = interpolate(it->second.points, t_s, [](const TimedPoint& a, const TimedPoint& b, double f) {
    return Point2{a.p.x_m + f * (b.p.x_m - a.p.x_m), a.p.y_m + f * (b.p.y_m - a.p.y_m)};
  });
  return true;
}

bool RunMetrics::applyDrift(const TimedPose& odom_in_map, DriftState& state) const
{
  PlanarPose truth;
  if (!truthAt(odom_in_map.t_s, truth)) return false;
  const double d = std::hypot(odom_in_map.pose.x_m - truth.x_m, odom_in_map.pose.y_m - truth.y_m);
  const double heading_deg = kRadToDeg * wrapAngle(odom_in_map.pose.yaw_rad - truth.yaw_rad);
  ++state.samples;
  state.final_m = d;
  state.final_heading_deg = heading_deg;
  state.max_m = std::max(state.max_m, d);
  state.max_abs_heading_deg = std::max(state.max_abs_heading_deg, std::abs(heading_deg));
  return true;
}

void RunMetrics::applyClearance(const TimedPose& truth, ClearanceState& state) const
{
  const Point2 centre{truth.pose.x_m, truth.pose.y_m};
  NearestThing nearest = nearestStatic(world_, centre);
  std::string person_key;
  for (const auto& [key, track] : objects_) {
    if (track.object.kind != TagKind::kPerson) continue;
    Point2 person;
    if (!objectAt(key, truth.t_s, person)) continue;
    const double d = pointCircleDistance(centre, person, params_.person_radius_m);
    if (d < nearest.distance_m) {
      nearest.distance_m = d;
      nearest.target = ClearanceTarget::kPerson;
      nearest.id = track.object.id;
      person_key = key;
    }
  }
  if (nearest.target != ClearanceTarget::kPerson) person_key.clear();
  const double clearance_m = nearest.distance_m - params_.robot_radius_m;
  if (clearance_m < state.min_m) {
    state.min_m = clearance_m;
    state.min_t_s = truth.t_s;
    state.min_against = nearest;
  }
  if (state.in_collision && std::isfinite(state.last_t_s)) {
    state.collision_time_s += truth.t_s - state.last_t_s;
  }
  if (!state.in_collision && clearance_m < 0.0) {
    state.in_collision = true;
    state.contacts.push_back(contactAt(truth, nearest, person_key));
    if (state.contacts.back().struck) {
      ++state.struck_by_people;
    } else {
      ++state.collisions;
    }
  } else if (state.in_collision && clearance_m >= params_.collision_release_m) {
    state.in_collision = false;
  }
  state.last_t_s = truth.t_s;
  ++state.samples;
}

ContactRecord RunMetrics::contactAt(const TimedPose& truth, const NearestThing& nearest,
                                    const std::string& person_key) const
{
  ContactRecord c;
  c.t_s = truth.t_s;
  c.against = nearest;
  c.robot = truth.pose;
  c.robot_linear_mps = truth.linear_mps;
  c.thing = Point2{kNaN, kNaN};
  const Point2 robot{truth.pose.x_m, truth.pose.y_m};
  if (!person_key.empty()) {
    Point2 before;
    if (objectAt(person_key, truth.t_s, c.thing) &&
        objectAt(person_key, truth.t_s - kVelocityWindowS, before)) {
      c.thing_vx_mps = (c.thing.x_m - before.x_m) / kVelocityWindowS;
      c.thing_vy_mps = (c.thing.y_m - before.y_m) / kVelocityWindowS;
    }
  } else if (nearest.target == ClearanceTarget::kObstacle) {
    for (const WorldObstacle& o : world_.obstacles) {
      if (o.id == nearest.id) c.thing = Point2{o.x_m, o.y_m};
    }
  }
  if (std::isfinite(c.thing.x_m)) {
    c.approach_mps = approachSpeedMps(robot, truth.pose.yaw_rad, truth.linear_mps, c.thing);
  }
  c.struck = !person_key.empty() &&
             !robotDroveIntoPerson(robot, truth.pose.yaw_rad, truth.linear_mps, c.thing);
  if (const NavigatorState* s = latestAt(navigator_states_, truth.t_s))
    c.navigator_state = s->state;
  const NavigatorObstacles* known = latestAt(navigator_obstacles_, truth.t_s);
  if (known && std::isfinite(c.thing.x_m)) {
    double best = params_.known_match_m;
    for (const KnownObstacle& k : known->obstacles) {
      const double dt = truth.t_s - known->stamp_s;
      KnownObstacle moved = k;
      moved.x_m += k.vx_mps * dt;
      moved.y_m += k.vy_mps * dt;
      const double d = std::hypot(moved.x_m - c.thing.x_m, moved.y_m - c.thing.y_m);
      if (d <= best) {
        best = d;
        c.known = moved;
      }
    }
  }
  return c;
}

void RunMetrics::settleDrift()
{
  while (!pending_odometry_.empty() && !truth_.empty() &&
         pending_odometry_.front().t_s <= truth_.back().t_s) {
    if (!applyDrift(pending_odometry_.front(), drift_)) ++odometry_not_compared_;
    pending_odometry_.pop_front();
  }
}

void RunMetrics::settleClearance()
{
  while (!pending_clearance_.empty()) {
    const double t_s = pending_clearance_.front().t_s;
    const bool people_known = objects_latest_s_ && *objects_latest_s_ >= t_s;
    const bool waited_enough = truth_.back().t_s - t_s >= params_.people_wait_s;
    if (!people_known && !waited_enough) break;
    applyClearance(pending_clearance_.front(), clearance_);
    pending_clearance_.pop_front();
  }
}

std::string RunMetrics::toJson(const std::string& status) const
{
  const double start_s = truth_.empty() ? std::nan("") : truth_.front().t_s;
  JsonWriter json;
  json.beginObject();
  json.integer("schema_version", kSchemaVersion);
  json.string("status", status);
  json.string("world", world_.name);
  json.string("world_file", world_.file);
  if (params_.seed) {
    json.integer("seed", *params_.seed);
  } else {
    json.null("seed");
  }
  writeRun(json, start_s);
  writeTags(json, start_s);
  writeLocalization(json, start_s);
  writeOdometry(json);
  writeClearance(json, start_s);
  writeGoal(json, start_s);
  writeStages(json);
  json.endObject();
  return json.str();
}

void RunMetrics::writeRun(JsonWriter& json, double start_s) const
{
  json.beginObject("run");
  json.number("start_stamp_s", start_s, kSeconds);
  const double wall_s = last_wall_s_ - first_wall_s_;
  json.number("sim_duration_s", simDurationS(), kSeconds);
  json.number("wall_duration_s", truth_.empty() ? std::nan("") : wall_s, kSeconds);
  json.number("real_time_factor", wall_s > 0.0 ? simDurationS() / wall_s : std::nan(""), kRatio);
  json.integer("ground_truth_poses", static_cast<std::int64_t>(truth_.size()));
  json.integer("ground_truth_object_messages", static_cast<std::int64_t>(object_messages_));
  json.endObject();
}

void RunMetrics::writeTags(JsonWriter& json, double start_s) const
{
  // The final estimate of each tag against the truth at its stamp.
  struct Kind
  {
    const char* name;
    std::vector<double> errors_m, areas_m2;
  };
  std::vector<Kind> kinds{{"all", {}, {}},
                          {toString(TagKind::kLandmark), {}, {}},
                          {toString(TagKind::kObstacle), {}, {}},
                          {toString(TagKind::kPerson), {}, {}}};
  json.beginObject("tags");
  json.beginArray("per_tag");
  for (const auto& [tag_id, record] : tags_) {
    const auto object = objects_.find(tag_id);
    const bool known = object != objects_.end();
    Point2 truth{std::nan(""), std::nan("")};
    if (known) objectAt(tag_id, record.last.stamp_s, truth);
    const double error_m = std::hypot(record.last.x_m - truth.x_m, record.last.y_m - truth.y_m);
    const TagKind kind = known ? object->second.object.kind : TagKind::kUnknown;
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      if (i > 0 && std::strcmp(kinds[i].name, toString(kind)) != 0) continue;
      if (std::isfinite(error_m)) kinds[i].errors_m.push_back(error_m);
      kinds[i].areas_m2.push_back(record.last.area90_m2);
    }
    json.beginObject("", true);
    json.string("tag_id", tag_id);
    if (known) {
      json.string("object_id", object->second.object.id);
    } else {
      json.null("object_id");
    }
    json.string("kind", toString(kind));
    json.string("object_class",
                toString(known ? object->second.object.object_class : ObjectClass::kUnknown));
    json.string("state", toString(record.last.state));
    json.integer("estimates", static_cast<std::int64_t>(record.estimates));
    json.integer("updates", record.last.updates);
    json.number("first_estimate_t_s", record.first_stamp_s - start_s, kSeconds);
    json.number("final_estimate_t_s", record.last.stamp_s - start_s, kSeconds);
    json.number("final_x_m", record.last.x_m, kMetres);
    json.number("final_y_m", record.last.y_m, kMetres);
    json.number("true_x_m", truth.x_m, kMetres);
    json.number("true_y_m", truth.y_m, kMetres);
    json.number("final_error_m", error_m, kMetres);
    json.number("final_area90_m2", record.last.area90_m2, kSquareMetres);
    json.endObject();
  }
  json.endArray();
  json.beginObject("summary");
  for (const Kind& k : kinds) {
    json.beginObject(k.name, true);
    json.integer("tags", static_cast<std::int64_t>(k.areas_m2.size()));
    json.integer("tags_with_truth", static_cast<std::int64_t>(k.errors_m.size()));
    json.number("median_error_m", percentile(k.errors_m, 0.5), kMetres);
    json.number("p90_error_m", percentile(k.errors_m, 0.9), kMetres);
    json.number("max_error_m", maximum(k.errors_m), kMetres);
    json.number("median_area90_m2", percentile(k.areas_m2, 0.5), kSquareMetres);
    json.endObject();
  }
  json.endObject();
  json.endObject();
}

void RunMetrics::writeLocalization(JsonWriter& json, double start_s) const
{
  std::vector<double> errors_m, abs_headings_deg;
  json.beginObject("localization");
  json.beginArray("fixes");
  for (const Fix& fix : fixes_) {
    PlanarPose truth;
    double error_m = std::nan(""), heading_deg = std::nan("");
    if (truthAt(fix.stamp_s, truth)) {
      error_m = std::hypot(fix.pose.x_m - truth.x_m, fix.pose.y_m - truth.y_m);
      heading_deg = kRadToDeg * wrapAngle(fix.pose.yaw_rad - truth.yaw_rad);
      errors_m.push_back(error_m);
      abs_headings_deg.push_back(std::abs(heading_deg));
    }
    json.beginObject("", true);
    json.number("stamp_s", fix.stamp_s, kSeconds);
    json.number("t_s", fix.stamp_s - start_s, kSeconds);
    json.number("error_m", error_m, kMetres);
    json.number("heading_error_deg", heading_deg, kDegrees);
    json.endObject();
  }
  json.endArray();
  json.beginObject("summary");
  json.integer("fixes", static_cast<std::int64_t>(fixes_.size()));
  json.integer("fixes_compared", static_cast<std::int64_t>(errors_m.size()));
  json.number("mean_error_m", mean(errors_m), kMetres);
  json.number("median_error_m", percentile(errors_m, 0.5), kMetres);
  json.number("max_error_m", maximum(errors_m), kMetres);
  json.number("mean_abs_heading_error_deg", mean(abs_headings_deg), kDegrees);
  json.number("max_abs_heading_error_deg", maximum(abs_headings_deg), kDegrees);
  json.endObject();
  json.endObject();
}

void RunMetrics::writeOdometry(JsonWriter& json) const
{
  DriftState drift = drift_;
  std::size_t not_compared = odometry_not_compared_;
  for (const TimedPose& odom : pending_odometry_) {
    if (!applyDrift(odom, drift)) ++not_compared;
  }
  json.beginObject("odometry");
  json.integer("samples_compared", static_cast<std::int64_t>(drift.samples));
  json.integer("samples_not_compared", static_cast<std::int64_t>(not_compared));
  json.number("final_drift_m", drift.final_m, kMetres);
  json.number("max_drift_m", drift.samples ? drift.max_m : std::nan(""), kMetres);
  json.number("final_heading_drift_deg", drift.final_heading_deg, kDegrees);
  json.number("max_abs_heading_drift_deg", drift.samples ? drift.max_abs_heading_deg : std::nan(""),
              kDegrees);
  json.number("distance_travelled_m", truth_.empty() ? std::nan("") : distance_travelled_m_,
              kMetres);
  json.endObject();
}

void RunMetrics::writeClearance(JsonWriter& json, double start_s) const
{
  ClearanceState clearance = clearance_;
  for (const TimedPose& truth : pending_clearance_) applyClearance(truth, clearance);
  json.beginObject("clearance");
  json.number("robot_radius_m", params_.robot_radius_m, kMetres);
  json.number("person_radius_m", params_.person_radius_m, kMetres);
  json.integer("samples", static_cast<std::int64_t>(clearance.samples));
  json.number("min_clearance_m", clearance.min_m, kMetres);
  json.number("min_t_s", clearance.min_t_s - start_s, kSeconds);
  json.beginObject("min_against", true);
  json.string("type", toString(clearance.min_against.target));
  if (clearance.min_against.target == ClearanceTarget::kNone) {
    json.null("id");
  } else {
    json.string("id", clearance.min_against.id);
  }
  json.endObject();
  json.integer("collisions", static_cast<std::int64_t>(clearance.collisions));
  json.integer("struck_by_people", static_cast<std::int64_t>(clearance.struck_by_people));
  json.number("collision_time_s", clearance.collision_time_s, kSeconds);
  json.beginArray("contacts");
  for (const ContactRecord& c : clearance.contacts) {
    json.beginObject("", true);
    json.number("t_s", c.t_s - start_s, kSeconds);
    json.string("type", toString(c.against.target));
    json.string("id", c.against.id);
    json.boolean("struck", c.struck);
    json.number("robot_x_m", c.robot.x_m, kMetres);
    json.number("robot_y_m", c.robot.y_m, kMetres);
    json.number("robot_yaw_deg", c.robot.yaw_rad * kRadToDeg, kDegrees);
    json.number("robot_linear_mps", c.robot_linear_mps, kMetres);
    json.number("approach_mps", c.approach_mps, kMetres);
    json.number("thing_x_m", c.thing.x_m, kMetres);
    json.number("thing_y_m", c.thing.y_m, kMetres);
    json.number("thing_vx_mps", c.thing_vx_mps, kMetres);
    json.number("thing_vy_mps", c.thing_vy_mps, kMetres);
    json.string("navigator_state", c.navigator_state);
    json.boolean("known", c.known.has_value());
    const KnownObstacle k = c.known.value_or(KnownObstacle{kNaN, kNaN, kNaN, kNaN, kNaN});
    json.number("known_x_m", k.x_m, kMetres);
    json.number("known_y_m", k.y_m, kMetres);
    json.number("known_radius_m", k.radius_m, kMetres);
    json.number("known_vx_mps", k.vx_mps, kMetres);
    json.number("known_vy_mps", k.vy_mps, kMetres);
    json.endObject();
  }
  json.endArray();
  json.endObject();
}

void RunMetrics::writeGoal(JsonWriter& json, double start_s) const
{
  json.beginObject("goal");
  json.boolean("set", params_.goal.has_value());
  if (!params_.goal) {
    for (const char* key : {"x_m", "y_m", "tolerance_m", "reached", "reached_t_s",
                            "final_distance_m", "min_distance_m"}) {
      json.null(key);
    }
    json.endObject();
    return;
  }
  json.number("x_m", params_.goal->x_m, kMetres);
  json.number("y_m", params_.goal->y_m, kMetres);
  json.number("tolerance_m", params_.goal_tolerance_m, kMetres);
  json.boolean("reached", goal_reached_t_s_.has_value());
  json.number("reached_t_s", goal_reached_t_s_ ? *goal_reached_t_s_ - start_s : std::nan(""),
              kSeconds);
  const double final_m = truth_.empty() ? std::nan("")
                                        : std::hypot(truth_.back().pose.x_m - params_.goal->x_m,
                                                     truth_.back().pose.y_m - params_.goal->y_m);
  json.number("final_distance_m", final_m, kMetres);
  json.number("min_distance_m", goal_min_distance_m_, kMetres);
  json.endObject();
}

void RunMetrics::writeStages(JsonWriter& json) const
{
  json.beginObject("stages");
  for (const Stage& stage : stages_) {
    const double span_s = stage.last_receive_s - stage.first_receive_s;
    json.beginObject(stage.name, true);
    json.string("topic", stage.topic);
    json.integer("count", static_cast<std::int64_t>(stage.count));
    json.number("rate_hz",
                stage.count >= 2 && span_s > 0.0 ? static_cast<double>(stage.count - 1) / span_s
                                                 : std::nan(""),
                kHertz);
    json.number("latency_mean_ms", mean(stage.latencies_ms), kMilliseconds);
    json.number("latency_p95_ms", percentile(stage.latencies_ms, 0.95), kMilliseconds);
    json.endObject();
  }
  json.endObject();
}

}  // namespace rfid_stereo_nav::core
