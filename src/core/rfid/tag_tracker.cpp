#include "rfid_stereo_nav/core/rfid/tag_tracker.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace rfid_stereo_nav::core
{
namespace
{

bool finitePose(const mrpt::math::TPose2D& p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.phi);
}

void note(std::vector<std::string>* problems, const std::string& what)
{
  if (problems) problems->push_back(what);
}

/// Counts and describes a cycle whose stamp is not finite or does not follow @p last_stamp_s
/// [s]; otherwise takes the stamp as the last one. True when the cycle is accepted.
bool acceptStamp(double stamp_s, double& last_stamp_s, InputCounters& counters,
                 std::vector<std::string>* problems)
{
  if (!std::isfinite(stamp_s)) {
    ++counters.cycles_bad_stamp;
    note(problems, "cycle dropped: stamp is not finite");
    return false;
  }
  if (!(stamp_s > last_stamp_s)) {
    ++counters.cycles_stamp_backwards;
    note(problems, "cycle dropped: stamp " + std::to_string(stamp_s) +
                       " s does not follow the previous " + std::to_string(last_stamp_s) + " s");
    return false;
  }
  last_stamp_s = stamp_s;
  ++counters.cycles_accepted;
  return true;
}

/// The antennas of a cycle that have a model in @p models and a finite pose, each once (its
/// first entry); the others counted and described.
std::vector<CycleAntenna> usableAntennas(const std::vector<CycleAntenna>& listed,
                                         const std::map<int, SensorModelPtr>& models,
                                         InputCounters& counters,
                                         std::vector<std::string>* problems)
{
  std::vector<CycleAntenna> antennas;
  for (const CycleAntenna& a : listed) {
    if (!models.count(a.antenna)) {
      ++counters.antennas_unknown;
      note(problems, "antenna " + std::to_string(a.antenna) + " has no sensor model: ignored");
      continue;
    }
    if (!finitePose(a.pose_in_map)) {
      ++counters.antennas_bad_pose;
      note(problems, "antenna " + std::to_string(a.antenna) + " pose is not finite: ignored");
      continue;
    }
    const bool duplicate =
        std::any_of(antennas.begin(), antennas.end(),
                    [&](const CycleAntenna& b) { return b.antenna == a.antenna; });
    if (!duplicate) antennas.push_back(a);
  }
  return antennas;
}

/// A cycle's reads by tag id: which usable antennas saw the tag, and its memory when read
/// (decoded; status and description).
struct CycleReads
{
  std::map<std::string, std::set<int>> seen_by;
  std::map<std::string, std::pair<TagMemoryStatus, TagDescription>> memories;
};

/// Sorts @p reads by tag; reads without an id or by an antenna not in @p antennas are dropped,
/// bad signal strengths and memories noted (counted and described).
CycleReads sortReads(const std::vector<TagRead>& reads, const std::vector<CycleAntenna>& antennas,
                     InputCounters& counters, std::vector<std::string>* problems)
{
  auto usable = [&](int antenna) {
    return std::any_of(antennas.begin(), antennas.end(),
                       [&](const CycleAntenna& a) { return a.antenna == antenna; });
  };
  CycleReads out;
  for (const TagRead& r : reads) {
    if (r.tag_id.empty()) {
      ++counters.reads_empty_id;
      note(problems, "read without a tag id dropped");
      continue;
    }
    if (!usable(r.antenna)) {
      ++counters.reads_unknown_antenna;
      note(problems, "read of tag " + r.tag_id + " by antenna " + std::to_string(r.antenna) +
                         ", not usable in this cycle: dropped");
      continue;
    }
    if (r.rssi_valid && !std::isfinite(r.rssi_dbm)) {
      ++counters.reads_bad_rssi;
      note(problems, "tag " + r.tag_id + ": signal strength is not finite, ignored");
    }
    if (!r.memory.empty()) {
      TagDescription d;
      const TagMemoryStatus status = decodeTagMemory(r.memory, d);
      if (status != TagMemoryStatus::kOk && status != TagMemoryStatus::kBlank) {
        ++counters.reads_bad_memory;
        note(problems, "tag " + r.tag_id + ": memory " + toString(status) + ", ignored");
      }
      out.memories[r.tag_id] = {status, d};
    }
    out.seen_by[r.tag_id].insert(r.antenna);
  }
  return out;
}

}  // namespace

void TrackerParams::validate() const
{
  posterior.validate();
  auto bad = [](const std::string& what) { throw ConfigError("tracker: " + what); };
  if (!(pre_detection_history_s >= 0.0)) bad("pre_detection_history_s must be >= 0");
  if (max_tracked_tags < 1) bad("max_tracked_tags must be >= 1");
  if (!(lost_timeout_s > 0.0)) bad("lost_timeout_s must be > 0");
  if (!(converged_area_m2 > 0.0)) bad("converged_area_m2 must be > 0");
  if (!(position_min_interval_s >= 0.0)) bad("position_min_interval_s must be >= 0");
  if (detection_buffer_cycles < 1) bad("detection_buffer_cycles must be >= 1");
}

const char* toString(TagState state)
{
  switch (state) {
    case TagState::kTracking:
      return "tracking";
    case TagState::kConverged:
      return "converged";
    case TagState::kLost:
      return "lost";
  }
  return "?";
}

std::uint64_t InputCounters::dropped() const
{
  return cycles_bad_stamp + cycles_stamp_backwards + antennas_bad_pose + antennas_unknown +
         reads_unknown_antenna + reads_empty_id + reads_bad_rssi + reads_bad_memory +
         tags_refused_capacity + positions_rejected;
}

TagTracker::TagTracker(const TrackerParams& params, std::map<int, SensorModelPtr> antenna_models)
    : params_(params), models_(std::move(antenna_models))
{
  params_.validate();
  if (models_.empty()) throw ConfigError("tracker: at least one antenna needs a sensor model");
  for (const auto& [id, model] : models_) {
    if (!model) throw ConfigError("tracker: antenna " + std::to_string(id) + " has no model");
  }
}

AntennaObservation TagTracker::observation(const CycleAntenna& a, bool seen) const
{
  return AntennaObservation{a.pose_in_map, models_.at(a.antenna), seen};
}

bool TagTracker::applyPosition(const std::string& tag_id, const PositionMeasurement& measurement,
                               double stamp_s, std::vector<std::string>* problems)
{
  const auto it = tags_.find(tag_id);
  const auto reject = [&](const std::string& why) {
    ++counters_.positions_rejected;
    if (problems) problems->push_back("position of tag " + tag_id + ": " + why);
    return false;
  };
  if (it == tags_.end()) return reject("tag not tracked");
  Track& track = it->second;
  if (stamp_s - track.last_position_s < params_.position_min_interval_s &&
      stamp_s >= track.last_position_s) {
    return false;
  }
  if (!track.posterior->updatePosition(measurement)) {
    return reject("not finite or covariance not positive definite");
  }
  track.last_position_s = stamp_s;
  track.estimate.updates = track.posterior->updates();
  track.dirty = true;
  ++counters_.positions_applied;
  return true;
}

void TagTracker::process(const InventoryCycle& cycle, std::vector<std::string>* problems)
{
  if (!acceptStamp(cycle.stamp_s, last_stamp_s_, counters_, problems)) return;
  const std::vector<CycleAntenna> antennas =
      usableAntennas(cycle.antennas, models_, counters_, problems);
  const CycleReads reads = sortReads(cycle.reads, antennas, counters_, problems);
  updateTracks(reads.seen_by, antennas, cycle.stamp_s);
  trackNewTags(reads.seen_by, antennas, cycle.stamp_s, problems);
  applyMemories(reads.memories);
  rememberCycle(antennas, cycle.stamp_s);
}

void TagTracker::updateTracks(const std::map<std::string, std::set<int>>& seen_by,
                              const std::vector<CycleAntenna>& antennas, double stamp_s)
{
  for (auto& [id, track] : tags_) {
    const auto it = seen_by.find(id);
    const bool seen_any = it != seen_by.end();
    for (const CycleAntenna& a : antennas) {
      const bool seen = seen_any && it->second.count(a.antenna);
      if (!seen && !params_.use_negative_information) continue;
      if (track.posterior->update(observation(a, seen))) {
        track.estimate.updates = track.posterior->updates();
        track.dirty = true;
      }
    }
    track.buffer.push(seen_any);
    if (seen_any) {
      ++track.estimate.detections;
      track.estimate.last_seen_s = stamp_s;
    }
  }
}

void TagTracker::trackNewTags(const std::map<std::string, std::set<int>>& seen_by,
                              const std::vector<CycleAntenna>& antennas, double stamp_s,
                              std::vector<std::string>* problems)
{
  for (const auto& [id, antennas_seeing] : seen_by) {
    if (tags_.count(id)) continue;
    if (static_cast<int>(tags_.size()) >= params_.max_tracked_tags && !makeRoom(problems)) {
      ++counters_.tags_refused_capacity;
      note(problems, "new tag " + id + " not tracked: " + std::to_string(params_.max_tracked_tags) +
                         " tags tracked, none lost");
      continue;
    }
    createTrack(id, std::vector<int>(antennas_seeing.begin(), antennas_seeing.end()), antennas,
                stamp_s);
  }
}

void TagTracker::applyMemories(
    const std::map<std::string, std::pair<TagMemoryStatus, TagDescription>>& memories)
{
  for (const auto& [id, memory] : memories) {
    const auto it = tags_.find(id);
    if (it == tags_.end()) continue;
    TagEstimate& e = it->second.estimate;
    e.memory_status = memory.first;
    if (memory.first == TagMemoryStatus::kOk) {
      e.description = memory.second;
      e.has_description = true;
      e.description_from_registry = false;
    }
  }
}

void TagTracker::rememberCycle(const std::vector<CycleAntenna>& antennas, double stamp_s)
{
  if (!params_.use_negative_information || !(params_.pre_detection_history_s > 0.0)) return;
  recent_.push_back(PastCycle{stamp_s, antennas});
  while (!recent_.empty() && recent_.front().stamp_s < stamp_s - params_.pre_detection_history_s) {
    recent_.pop_front();
  }
}

void TagTracker::createTrack(const std::string& tag_id, const std::vector<int>& seen_by,
                             const std::vector<CycleAntenna>& antennas, double stamp_s)
{
  const auto first = std::find_if(antennas.begin(), antennas.end(), [&](const CycleAntenna& a) {
    return a.antenna == seen_by.front();
  });
  Track track{
      std::make_unique<TagPosterior>(params_.posterior, observation(*first, true), free_space_),
      DetectionBuffer(static_cast<std::size_t>(params_.detection_buffer_cycles)), TagEstimate{},
      true};
  for (const CycleAntenna& a : antennas) {
    if (a.antenna == first->antenna) continue;
    const bool seen = std::count(seen_by.begin(), seen_by.end(), a.antenna) > 0;
    if (seen || params_.use_negative_information) track.posterior->update(observation(a, seen));
  }
  // Earlier cycles did not list this tag: misses, known only now that it is tracked.
  for (const PastCycle& past : recent_) {
    for (const CycleAntenna& a : past.antennas) track.posterior->update(observation(a, false));
  }
  track.buffer.push(true);
  track.estimate.tag_id = tag_id;
  if (const TagDescription* registered = registry_.find(tag_id)) {
    track.estimate.description = *registered;
    track.estimate.has_description = true;
    track.estimate.description_from_registry = true;
  }
  track.estimate.detections = 1;
  track.estimate.updates = track.posterior->updates();
  track.estimate.first_seen_s = track.estimate.last_seen_s = stamp_s;
  tags_.emplace(tag_id, std::move(track));
}

bool TagTracker::makeRoom(std::vector<std::string>* problems)
{
  auto oldest = tags_.end();
  for (auto it = tags_.begin(); it != tags_.end(); ++it) {
    if (last_stamp_s_ - it->second.estimate.last_seen_s <= params_.lost_timeout_s) continue;
    if (oldest == tags_.end() ||
        it->second.estimate.last_seen_s < oldest->second.estimate.last_seen_s) {
      oldest = it;
    }
  }
  if (oldest == tags_.end()) return false;
  note(problems, "lost tag " + oldest->first + " evicted to make room");
  ++counters_.tags_evicted;
  tags_.erase(oldest);
  return true;
}

std::vector<TagEstimate> TagTracker::estimates(double now_s)
{
  std::vector<TagEstimate> out;
  out.reserve(tags_.size());
  for (auto& [id, track] : tags_) {
    TagEstimate& e = track.estimate;
    if (track.dirty) {
      e.posterior = track.posterior->summarize();
      const bool mean = params_.estimate_point == EstimatePoint::kMean;
      e.x_m = mean ? e.posterior.mean_x_m : e.posterior.argmax_x_m;
      e.y_m = mean ? e.posterior.mean_y_m : e.posterior.argmax_y_m;
      track.dirty = false;
    }
    e.detection_rate = track.buffer.fraction();
    if (now_s - e.last_seen_s > params_.lost_timeout_s) {
      e.state = TagState::kLost;
    } else if (e.posterior.credible_area_m2 <= params_.converged_area_m2) {
      e.state = TagState::kConverged;
    } else {
      e.state = TagState::kTracking;
    }
    out.push_back(e);
  }
  return out;
}

const TagPosterior* TagTracker::posterior(const std::string& tag_id) const
{
  const auto it = tags_.find(tag_id);
  return it == tags_.end() ? nullptr : it->second.posterior.get();
}

}  // namespace rfid_stereo_nav::core
