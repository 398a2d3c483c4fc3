#include "rfid_stereo_nav/core/planning/person_tracks.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace rfid_stereo_nav::core
{

double personRadiusM(double seen_width_m)
{
  return std::max(kMinPersonRadiusM, 0.5 * seen_width_m);
}

namespace
{

/// Whether (@p x, @p y) lies inside the convex counter-clockwise polygon @p searched.
bool insideConvex(const std::vector<PathPoint>& searched, double x, double y)
{
  if (searched.size() < 3) return false;
  for (std::size_t i = 0; i < searched.size(); ++i) {
    const PathPoint& a = searched[i];
    const PathPoint& b = searched[(i + 1) % searched.size()];
    if ((b.x_m - a.x_m) * (y - a.y_m) - (b.y_m - a.y_m) * (x - a.x_m) < 0.0) return false;
  }
  return true;
}

}  // namespace

PersonTracks::PersonTracks(const NavigatorConfig& config, std::vector<CorridorStrip> strips)
    : params_(config.person_tracks),
      timeout_s_(config.person_timeout_s),
      error_growth_mps_(config.person_error_growth_mps),
      prediction_s_(config.person_prediction_s),
      strips_(std::move(strips))
{
  config.validate();
}

bool PersonTracks::onPersonSeen(const std::string& tag_id, const PositionEstimate& e,
                                double radius_m, double time_s)
{
  // Nobody stands inside a wall, or with their centre against it: what the detector found
  // there is something else (a landmark's sign), which must not replace the person's track.
  if (wallClearance(e.x_m, e.y_m, strips_) < params_.min_wall_clearance_m) return false;
  const std::string id = trackFor(tag_id, e, time_s);
  Track t{
      CircularObstacle{id, e.x_m, e.y_m, radius_m, radiusError(e), 0.0, 0.0, {}}, time_s, {}, 0};
  const auto last = tracks_.find(id);
  if (last != tracks_.end()) t.sightings = recentSightings(last->second, e, time_s);
  t.sightings.push_back(Sighting{time_s, e.x_m, e.y_m});
  fitVelocity(t, time_s);
  tracks_[id] = std::move(t);
  return true;
}

std::vector<PersonTracks::Sighting> PersonTracks::recentSightings(const Track& last,
                                                                  const PositionEstimate& e,
                                                                  double time_s) const
{
  std::vector<Sighting> kept;
  for (const Sighting& s : last.sightings) {
    const double dt = time_s - s.t_s;
    if (dt <= 0.0 || dt > params_.velocity_window_s) continue;
    // Farther than a walker gets: someone else, or a false detection before.
    if (std::hypot(e.x_m - s.x_m, e.y_m - s.y_m) > params_.max_speed_mps * dt) continue;
    kept.push_back(s);
  }
  return kept;
}

void PersonTracks::fitVelocity(Track& t, double time_s) const
{
  // Two sightings close in time would make a walking pace of their stereo error.
  if (t.sightings.size() < 2 || !(time_s - t.sightings.front().t_s >= params_.min_fit_span_s))
    return;
  // Least-squares line through the sightings: velocity, and the position now on it.
  double st = 0, sx = 0, sy = 0, stt = 0, stx = 0, sty = 0;
  for (const Sighting& s : t.sightings) {
    const double dt = s.t_s - time_s;
    st += dt, sx += s.x_m, sy += s.y_m, stt += dt * dt, stx += dt * s.x_m, sty += dt * s.y_m;
  }
  const double n = static_cast<double>(t.sightings.size());
  const double det = n * stt - st * st;
  if (det > 1e-9) {
    t.circle.vx_mps = (n * stx - st * sx) / det;
    t.circle.vy_mps = (n * sty - st * sy) / det;
    t.circle.x_m = (sx - t.circle.vx_mps * st) / n;
    t.circle.y_m = (sy - t.circle.vy_mps * st) / n;
  }
}

int PersonTracks::onPeopleSearched(const std::vector<PathPoint>& searched, double time_s)
{
  int dropped = 0;
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    Track& t = it->second;
    if (t.seen_s >= time_s - 1e-6) {  // seen in this frame
      ++it;
      continue;
    }
    const CircularObstacle at = predicted(t, time_s);
    t.misses = insideConvex(searched, at.x_m, at.y_m) ? t.misses + 1 : 0;
    if (t.misses >= params_.misses_to_drop) {
      it = tracks_.erase(it);
      ++dropped;
    } else {
      ++it;
    }
  }
  dropped_unseen_ += dropped;
  return dropped;
}

std::string PersonTracks::trackFor(const std::string& tag_id, const PositionEstimate& e,
                                   double time_s) const
{
  const std::string other = tag_id + kOtherPersonSuffix;
  // A track still predicted at time_s, if there is one.
  const auto track = [&](const std::string& id) -> const Track* {
    const auto it = tracks_.find(id);
    if (it == tracks_.end()) return nullptr;
    const double age = time_s - it->second.seen_s;
    return age >= 0.0 && age <= timeout_s_ ? &it->second : nullptr;
  };
  // How far the sighting is from where @p t predicts its person, if they could have got
  // there: a walker's pace since the track was last seen, and both positions' errors.
  const auto reach = [&](const Track* t) -> std::optional<double> {
    if (!t) return std::nullopt;
    const CircularObstacle p = predicted(*t, time_s);
    const double distance = std::hypot(e.x_m - p.x_m, e.y_m - p.y_m);
    const double walked_m = params_.gate_speed_mps * (time_s - t->seen_s);
    if (distance > walked_m + p.position_error_m + radiusError(e) + params_.gate_margin_m)
      return std::nullopt;
    return distance;
  };
  const Track* own = track(tag_id);
  const std::optional<double> mine = reach(own), theirs = reach(track(other));
  if (mine && (!theirs || *mine <= *theirs)) return tag_id;
  if (theirs) return other;
  // Someone the tag's recent track cannot have become: another person the search region
  // held (a tag reads only that one of them is near). They are avoided as well, under
  // their own track, and the tag's track goes on being predicted.
  if (own && time_s - own->seen_s <= params_.track_hold_s) return other;
  return tag_id;
}

CircularObstacle PersonTracks::predicted(const Track& t, double time_s) const
{
  // Less certain the longer they are unseen (a walker may turn); walked on no longer than
  // person_prediction_s (a corridor's walker turns back before its end), and only while
  // clear of the walls.
  const double age = std::max(0.0, time_s - t.seen_s);
  CircularObstacle now = t.circle;
  const double horizon_s = std::min(age, prediction_s_);
  const int steps = static_cast<int>(std::ceil(horizon_s / params_.prediction_step_s));
  for (int i = 1; i <= steps; ++i) {
    const PathPoint next = t.circle.centreAt(horizon_s * i / steps);
    if (wallClearance(next.x_m, next.y_m, strips_) < params_.min_wall_clearance_m) break;
    now.x_m = next.x_m;
    now.y_m = next.y_m;
  }
  now.position_error_m += error_growth_mps_ * age;
  return now;
}

std::vector<CircularObstacle> PersonTracks::obstacles(double time_s) const
{
  std::vector<CircularObstacle> out;
  for (const auto& [id, t] : tracks_)
    if (time_s - t.seen_s <= timeout_s_) out.push_back(predicted(t, time_s));
  return out;
}

}  // namespace rfid_stereo_nav::core
