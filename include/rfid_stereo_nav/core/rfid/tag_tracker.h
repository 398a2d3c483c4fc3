// One posterior per tag id, fed by whole inventory cycles; validates its input.
#pragma once

#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/drivers/tag_registry.h"
#include "rfid_stereo_nav/core/rfid/detection_buffer.h"
#include "rfid_stereo_nav/core/rfid/tag_posterior.h"

#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// One antenna interrogated in a cycle, with its pose in the map frame at the cycle's stamp.
struct CycleAntenna
{
  int antenna = 0;
  mrpt::math::TPose2D pose_in_map;  ///< x, y [m], phi [rad] of the boresight
};

/// One tag seen by one antenna in a cycle.
struct TagRead
{
  std::string tag_id;
  int antenna = 0;
  bool rssi_valid = false;
  double rssi_dbm = 0.0;
  /// The tag's 72 memory bytes when they were read in this cycle, otherwise empty.
  std::vector<std::uint8_t> memory;
};

/// One complete reader inventory cycle. A tracked tag that no read of an interrogated antenna
/// lists was NOT seen by that antenna: a miss.
struct InventoryCycle
{
  double stamp_s = 0.0;  ///< end of the cycle [s], strictly increasing
  std::vector<CycleAntenna> antennas;
  std::vector<TagRead> reads;
};

/// Where the reported position of a tag comes from.
enum class EstimatePoint
{
  kArgmax,  ///< centre of the most probable cell (the paper's choice)
  kMean,    ///< posterior mean
};

struct TrackerParams
{
  PosteriorParams posterior;
  /// Update on misses of tracked tags too (false reproduces the paper, which only updates
  /// when the tag is detected).
  bool use_negative_information = true;
  /// Before a new tag's first detection, the cycles of the last this many seconds are applied
  /// to it as misses (0 disables; only with use_negative_information) [s].
  double pre_detection_history_s = 0.0;
  /// At most this many tags have a posterior; a new tag beyond evicts the longest-lost one,
  /// or is refused (counted) when none is lost.
  int max_tracked_tags = 256;
  /// A tag not seen for this long is lost [s].
  double lost_timeout_s = 20.0;
  /// A tag whose credible region is at most this is converged [m^2] (paper's simulation: 0.1).
  double converged_area_m2 = 0.1;
  /// Length of each tag's detection buffer [cycles] (paper: 10).
  int detection_buffer_cycles = 10;
  EstimatePoint estimate_point = EstimatePoint::kArgmax;
  /// A tag takes at most one stereo position measurement per this interval [s]: the camera
  /// sees the same object in consecutive frames with correlated errors, and multiplying
  /// each frame in would make the posterior overconfident.
  double position_min_interval_s = 1.0;

  void validate() const;
};

enum class TagState
{
  kTracking,
  kConverged,
  kLost,
};
const char* toString(TagState state);

/// What is known of one tag, map frame.
struct TagEstimate
{
  std::string tag_id;
  /// From the tag's memory when it was read and decoded; else from the tag registry when the
  /// tag is registered there (blank or unreadable memory); else a default (unknown kind).
  TagDescription description;
  bool has_description = false;
  /// The description came from the registry, not from the tag.
  bool description_from_registry = false;
  /// Status of the last memory read of this tag (kWrongSize when never read).
  TagMemoryStatus memory_status = TagMemoryStatus::kWrongSize;
  double x_m = 0.0, y_m = 0.0;  ///< reported position (argmax or mean) [m]
  PosteriorSummary posterior;
  std::size_t updates = 0;
  std::size_t detections = 0;
  double detection_rate = 0.0;  ///< fraction of the last detection_buffer_cycles cycles seen
  TagState state = TagState::kTracking;
  double first_seen_s = 0.0;
  double last_seen_s = 0.0;
};

/// Counts of every input the tracker dropped or degraded, since construction.
struct InputCounters
{
  std::uint64_t cycles_accepted = 0;
  std::uint64_t cycles_bad_stamp = 0;        ///< NaN/inf stamp: cycle dropped
  std::uint64_t cycles_stamp_backwards = 0;  ///< stamp <= previous: cycle dropped
  std::uint64_t antennas_bad_pose = 0;       ///< NaN/inf pose: antenna treated as silent
  std::uint64_t antennas_unknown = 0;        ///< antenna id without a model: ignored
  std::uint64_t reads_unknown_antenna = 0;   ///< read by an antenna not usable this cycle
  std::uint64_t reads_empty_id = 0;          ///< read without a tag id: dropped
  std::uint64_t reads_bad_rssi = 0;          ///< NaN/inf signal strength: rssi ignored
  std::uint64_t reads_bad_memory = 0;        ///< memory failing its checks: memory ignored
  std::uint64_t tags_refused_capacity = 0;   ///< new tag not tracked: max_tracked_tags
  std::uint64_t tags_evicted = 0;            ///< lost tag dropped to make room
  std::uint64_t positions_applied = 0;       ///< stereo measurements multiplied in
  std::uint64_t positions_rejected = 0;      ///< untracked tag or bad measurement: dropped

  std::uint64_t dropped() const;
};

class TagTracker
{
 public:
  /// @p antenna_models maps each antenna id to its sensor model (non-empty, none null).
  TagTracker(const TrackerParams& params, std::map<int, SensorModelPtr> antenna_models);

  /**
   * Applies one cycle. Bad parts are counted in counters() and described in @p problems
   * (when not null), never applied; the rest of the cycle still is.
   */
  void process(const InventoryCycle& cycle, std::vector<std::string>* problems = nullptr);

  /**
   * Multiplies a position measurement of @p tag_id's object (stereo, map frame) into its
   * posterior, at most once per position_min_interval_s of @p stamp_s [s] (the others return
   * false, not counted). An untracked tag or a measurement the posterior refuses is counted
   * in positions_rejected and described in @p problems.
   */
  bool applyPosition(const std::string& tag_id, const PositionMeasurement& measurement,
                     double stamp_s, std::vector<std::string>* problems = nullptr);

  /// Estimates of all tracked tags at time @p now_s [s], sorted by tag id. Summaries are
  /// cached: only tags updated since the last call cost a pass over their grid.
  std::vector<TagEstimate> estimates(double now_s);

  /// Descriptions for tags whose memory is blank or unreadable (maps/tag_registry.yaml).
  void setRegistry(TagRegistry registry) { registry_ = std::move(registry); }
  /// The map's free space, the prior of the posteriors made from now on (none: uniform).
  void setFreeSpace(TagPosterior::FreeSpace free_space) { free_space_ = std::move(free_space); }

  /// The posterior of @p tag_id, or null when it is not tracked.
  const TagPosterior* posterior(const std::string& tag_id) const;
  std::size_t trackedCount() const { return tags_.size(); }
  const InputCounters& counters() const { return counters_; }
  const TrackerParams& params() const { return params_; }

 private:
  struct Track
  {
    std::unique_ptr<TagPosterior> posterior;
    DetectionBuffer buffer;
    TagEstimate estimate;
    bool dirty = true;
    double last_position_s = -std::numeric_limits<double>::infinity();
  };
  struct PastCycle
  {
    double stamp_s;
    std::vector<CycleAntenna> antennas;
  };

  void createTrack(const std::string& tag_id, const std::vector<int>& seen_by,
                   const std::vector<CycleAntenna>& antennas, double stamp_s);
  bool makeRoom(std::vector<std::string>* problems);
  /// Applies a cycle's sightings (@p seen_by) and misses to every tracked tag, at @p stamp_s [s].
  void updateTracks(const std::map<std::string, std::set<int>>& seen_by,
                    const std::vector<CycleAntenna>& antennas, double stamp_s);
  /// Tracks the tags of @p seen_by not tracked yet (room made or refused, counted).
  void trackNewTags(const std::map<std::string, std::set<int>>& seen_by,
                    const std::vector<CycleAntenna>& antennas, double stamp_s,
                    std::vector<std::string>* problems);
  /// Memory statuses of tracked tags; descriptions from memories that decoded.
  void applyMemories(
      const std::map<std::string, std::pair<TagMemoryStatus, TagDescription>>& memories);
  /// Keeps the cycle in recent_ for pre_detection_history_s (with negative information).
  void rememberCycle(const std::vector<CycleAntenna>& antennas, double stamp_s);
  AntennaObservation observation(const CycleAntenna& a, bool seen) const;

  TrackerParams params_;
  std::map<int, SensorModelPtr> models_;
  std::map<std::string, Track> tags_;
  TagRegistry registry_;
  TagPosterior::FreeSpace free_space_;
  std::deque<PastCycle> recent_;
  InputCounters counters_;
  double last_stamp_s_ = -std::numeric_limits<double>::infinity();
};

}  // namespace rfid_stereo_nav::core
