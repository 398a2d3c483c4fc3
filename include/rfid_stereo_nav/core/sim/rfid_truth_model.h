// How simulated RFID reads are generated: P(read | tag, antenna pose in the map frame) from a
// soft-edged lobe whose range falls off the antenna axis, the tag's orientation and
// sensitivity, multipath fades that last several cycles, a back lobe and spurious reads. It is
// not the tag localizer's sensor model (core/rfid/sensor_model.h); the formulas and how the
// two differ: docs/simulator.md. Map frame [m, rad]; ROS-free. The const methods may run in
// several threads, each with its own random generator.
#pragma once

#include <mrpt/math/TPose2D.h>

#include <random>
#include <string>

namespace rfid_stereo_nav::core
{

struct RfidTruthParams
{
  /// Read range on the boresight of a tag facing the antenna, sensitivity 1 [m].
  double range_m = 4.3;
  /// The range falls as cos(off-axis angle)^lobe_exponent: 7 gives a lobe about 1.8 m wide.
  double lobe_exponent = 7.0;
  /// Width of the logistic edge of the lobe [m].
  double edge_width_m = 0.2;
  /// Detection probability well inside the lobe.
  double p_max = 0.93;
  /// Range of the back lobe (reads of tags behind the antenna) [m], and its peak probability.
  double back_range_m = 1.0;
  double back_p = 0.15;
  /// Probability of a spurious read (reflections) of a tag anywhere within spurious_range_m.
  double spurious_p = 0.005;
  double spurious_range_m = 6.0;
  /// Range factor of a tag seen edge-on; face-on is 1 (the range scales with sqrt(gain)).
  double tag_gain_min = 0.45;
  /// Per-tag relative standard deviation of the read range (manufacturing, mounting).
  double sensitivity_sigma = 0.08;
  /// Multipath fades, a two-state Markov chain per tag advanced once per cycle.
  double fade_enter_p = 0.04;
  double fade_exit_p = 0.25;
  /// Detection probability factor while faded.
  double fade_factor = 0.2;
};

/// A simulated tag and its hidden state.
struct TruthTag
{
  std::string id;
  double x_m = 0.0, y_m = 0.0;  ///< map frame [m]
  double facing_rad = 0.0;      ///< direction of the tag antenna's normal, map frame [rad]
  double sensitivity = 1.0;     ///< relative read range
  bool faded = false;
};

class YamlParams;
/// Reads the keys of RfidTruthParams (all optional) from @p yaml; unknown keys are errors.
RfidTruthParams loadRfidTruthParams(const YamlParams& yaml);

class RfidTruthModel
{
 public:
  explicit RfidTruthModel(const RfidTruthParams& params);

  /// A tag at (x_m, y_m) with random facing and sensitivity.
  TruthTag makeTag(const std::string& id, double x_m, double y_m, std::mt19937_64& rng) const;
  /// P(read | tag, antenna pose in the map frame), fading included.
  double detectionProbability(const TruthTag& tag, const mrpt::math::TPose2D& antenna) const;
  /// Advances the tag's fading state by one inventory cycle.
  void advanceCycle(TruthTag& tag, std::mt19937_64& rng) const;
  /// Draws one read.
  bool sample(const TruthTag& tag, const mrpt::math::TPose2D& antenna, std::mt19937_64& rng) const;

  const RfidTruthParams& params() const { return params_; }

 private:
  RfidTruthParams params_;
};

}  // namespace rfid_stereo_nav::core
