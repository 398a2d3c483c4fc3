#include "rfid_stereo_nav/core/sim/rfid_scene.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <cmath>
#include <set>

namespace rfid_stereo_nav::core
{

RfidScene::RfidScene(const World& world, const RfidSceneParams& params,
                     std::vector<AntennaMount> mounts, std::uint64_t seed)
    : world_(world), params_(params), model_(params.truth), mounts_(std::move(mounts)), rng_(seed)
{
  if (mounts_.empty()) throw ConfigError("simulated RFID: no antenna is mounted");
  std::set<int> seen;
  for (const AntennaMount& m : mounts_) {
    if (!seen.insert(m.antenna).second) {
      throw ConfigError("simulated RFID: antenna " + std::to_string(m.antenna) +
                        " is mounted twice");
    }
  }
  // Landmarks lie flat on their wall, facing the corridor; objects and people carry their tag
  // at any angle (makeTag draws it), each with its own sensitivity.
  for (const WorldLandmarkTag& l : world.landmarks) {
    TruthTag t = model_.makeTag(l.tag_id, l.x_m, l.y_m, rng_);
    t.facing_rad = l.facing_rad;
    tags_.push_back(t);
  }
  for (const WorldObstacle& o : world.obstacles) {
    tags_.push_back(model_.makeTag(o.tag_id, o.x_m, o.y_m, rng_));
  }
  first_person_ = tags_.size();
  for (const WorldPerson& p : world.people) {
    tags_.push_back(model_.makeTag(p.tag_id, p.path.front().x_m, p.path.front().y_m, rng_));
  }
}

void RfidScene::placePeople(double time_s)
{
  for (std::size_t i = 0; i < world_.people.size(); ++i) {
    const Point2 at = personPosition(world_.people[i], time_s);
    tags_[first_person_ + i].x_m = at.x_m;
    tags_[first_person_ + i].y_m = at.y_m;
  }
}

std::vector<RfidSighting> RfidScene::sight(int antenna, const mrpt::math::TPose2D& robot,
                                           double time_s)
{
  const AntennaMount* mount = nullptr;
  for (const AntennaMount& m : mounts_) {
    if (m.antenna == antenna) mount = &m;
  }
  if (mount == nullptr) return {};
  if (mount == &mounts_.front()) {
    placePeople(time_s);
    for (TruthTag& t : tags_) model_.advanceCycle(t, rng_);
  }
  const mrpt::math::TPose2D pose = robot + mount->pose;
  std::vector<RfidSighting> seen;
  std::normal_distribution<double> spread(0.0, params_.rssi_sigma_db);
  for (const TruthTag& t : tags_) {
    if (!model_.sample(t, pose, rng_)) continue;
    const double d = std::max(0.1, std::hypot(t.x_m - pose.x, t.y_m - pose.y));
    RfidSighting s;
    s.tag_id = t.id;
    s.rssi_dbm = params_.rssi_at_1m_dbm - params_.rssi_db_per_decade * std::log10(d) +
                 20.0 * std::log10(t.sensitivity) + spread(rng_);
    seen.push_back(s);
  }
  return seen;
}

}  // namespace rfid_stereo_nav::core
