// Simulated robot passes by tagged objects, and calibration runs for the table model.
#pragma once

#include "rfid_stereo_nav/core/rfid/detection_trajectory.h"
#include "rfid_stereo_nav/core/rfid/tag_tracker.h"
#include "rfid_stereo_nav/core/sim/rfid_truth_model.h"

#include <cmath>
#include <cstdint>
#include <ostream>
#include <vector>

namespace rfid_stereo_nav::core
{

/// One simulated inventory cycle: what the filter gets, and the truth beside it.
struct RecordedCycle
{
  InventoryCycle cycle;                ///< antenna poses as the robot believes them
  mrpt::math::TPose2D true_robot;      ///< base_link in the map frame, true
  mrpt::math::TPose2D reported_robot;  ///< base_link in the map frame, as localised
};

struct RfidRecording
{
  std::vector<TruthTag> tags;
  /// Antenna id -> pose of the antenna in base_link (index = id).
  std::vector<mrpt::math::TPose2D> antenna_mounts;
  std::vector<RecordedCycle> cycles;
};

/// The paper's experiment: a robot drives down a corridor past a chair with a tag.
struct PassScenario
{
  double speed_mps = 0.3;
  double cycle_rate_hz = 10.0;
  /// Standard deviation of the cycle period [s].
  double cycle_jitter_s = 0.005;
  /// The robot starts at (0, 0) heading +x; the tag is at x in [tag_x_min_m, tag_x_max_m] and
  /// |y| in [tag_lateral_min_m, tag_lateral_max_m], on a random side.
  double tag_x_min_m = 5.5;
  double tag_x_max_m = 6.5;
  double tag_lateral_min_m = 0.4;
  double tag_lateral_max_m = 1.0;
  /// The pass ends when the robot is this far beyond the tag along x [m].
  double end_past_tag_m = 2.5;
  /// Run the detection trajectory after the first detection (else drive straight on).
  bool use_detection_trajectory = true;
  DetectionTrajectoryParams trajectory;
  /// Antenna mounting poses in base_link (x, y [m], yaw [rad]); default two antennas looking
  /// 45 deg to the left and to the right of the heading (robot_frames.launch: rfid_antenna_left,
  /// rfid_antenna_right; why two: docs/tag_localization.md, the detection trajectory).
  std::vector<mrpt::math::TPose2D> antenna_mounts{mrpt::math::TPose2D(0.25, 0.10, M_PI / 4),
                                                  mrpt::math::TPose2D(0.25, -0.10, -M_PI / 4)};
  /// Localisation error of the robot: a constant offset per run plus per-cycle jitter.
  double pose_bias_sigma_m = 0.02;
  double pose_bias_sigma_rad = 0.01;
  double pose_jitter_sigma_m = 0.005;
  double pose_jitter_sigma_rad = 0.003;
  /// Memory bytes of the tag, attached to every memory_every-th read (empty: none).
  std::vector<std::uint8_t> tag_memory;
  int memory_every = 10;
};

/// The default pass with the detection trajectory at @p alpha_deg [deg] (0: straight on).
PassScenario passWithAlpha(double alpha_deg);

/// One pass; everything random is drawn from @p seed.
RfidRecording simulatePass(const PassScenario& scenario, const RfidTruthModel& truth,
                           std::uint64_t seed);

/// The paper's calibration: one tag at a known place, the robot driving many straight lines
/// past it at different lateral offsets, in both directions.
struct CalibrationScenario
{
  double speed_mps = 0.3;
  double cycle_rate_hz = 10.0;
  /// Lateral offsets of the lines from the tag [m]: from -max to +max in steps.
  double lateral_max_m = 3.0;
  double lateral_step_m = 0.1;
  /// Each line runs from this far before the tag to as far beyond it [m].
  double half_length_m = 7.0;
  /// Lines driven per offset and direction.
  int repeats = 1;
  /// The whole set of lines is driven once per tag orientation, evenly spread over 360 deg,
  /// so that the table averages over how tags face the reader.
  int tag_facings = 8;
  mrpt::math::TPose2D antenna_mount{0.25, 0.0, 0.0};
};

RfidRecording simulateCalibration(const CalibrationScenario& scenario, const RfidTruthModel& truth,
                                  std::uint64_t seed);

/// The true tag positions as JSON: [{"tag_id": ..., "x": ..., "y": ...}] (map frame, m).
void writeTruthJson(const std::vector<TruthTag>& tags, std::ostream& out);

}  // namespace rfid_stereo_nav::core
