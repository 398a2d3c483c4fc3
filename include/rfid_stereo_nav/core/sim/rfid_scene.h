// Which tags of a simulated world each antenna of the robot reads in one inventory cycle:
// every landmark, obstacle and person tag of the world, through the truth model
// (rfid_truth_model.h, not the tag localizer's sensor model). ROS-free; not thread-safe (the
// owner serialises calls).
#pragma once

#include "rfid_stereo_nav/core/sim/rfid_reader_simulator.h"
#include "rfid_stereo_nav/core/sim/rfid_truth_model.h"
#include "rfid_stereo_nav/core/sim/world.h"

#include <mrpt/math/TPose2D.h>

#include <random>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// An antenna fixed on the robot: its index on the reader and its pose in base_link [m, rad].
struct AntennaMount
{
  int antenna = 0;
  mrpt::math::TPose2D pose;
};

struct RfidSceneParams
{
  RfidTruthParams truth;
  /// Received signal strength at 1 m from a face-on tag [dBm], its fall-off with distance
  /// [dB per decade] and the spread of single readings [dB].
  double rssi_at_1m_dbm = -45.0;
  double rssi_db_per_decade = 20.0;
  double rssi_sigma_db = 2.0;
};

class RfidScene
{
 public:
  /// Throws ConfigError when @p mounts is empty or names an antenna twice.
  RfidScene(const World& world, const RfidSceneParams& params, std::vector<AntennaMount> mounts,
            std::uint64_t seed);

  /**
   * The tags antenna @p antenna reads with the robot at @p robot (base_link in the map frame)
   * at @p time_s [s] (people walk). A cycle starts when the first mounted antenna is asked:
   * the tags' fading advances then, once per cycle. An antenna that is not mounted reads
   * nothing.
   */
  std::vector<RfidSighting> sight(int antenna, const mrpt::math::TPose2D& robot, double time_s);

  /// The simulated tags (positions as of the last call to sight()).
  const std::vector<TruthTag>& tags() const { return tags_; }

 private:
  void placePeople(double time_s);

  const World& world_;
  RfidSceneParams params_;
  RfidTruthModel model_;
  std::vector<AntennaMount> mounts_;
  std::mt19937_64 rng_;
  std::vector<TruthTag> tags_;
  std::size_t first_person_ = 0;  // people are the last tags, in world order
};

}  // namespace rfid_stereo_nav::core
