// The recursive-Bayes posterior of one tag's position on an MRPT grid (paper section 3).
#pragma once

#include "rfid_stereo_nav/core/rfid/log_grid.h"
#include "rfid_stereo_nav/core/rfid/sensor_model.h"

#include <cstdint>
#include <deque>
#include <functional>
#include <vector>

namespace rfid_stereo_nav::core
{

struct PosteriorParams
{
  /// Side of the square grid created at a tag's first detection [m] (paper: 4 m). The grid is
  /// centred on the detecting antenna's detection area and enlarged to cover it entirely.
  double initial_size_m = 4.0;
  /// Cell side [m] (paper: 0.04 m).
  double cell_size_m = 0.04;
  /// The grid never grows beyond this side length [m].
  double max_size_m = 10.0;
  /// How much a side moves out when the credible region reaches it [m].
  double grow_step_m = 1.0;
  /// Width of the border band that triggers growth [cells].
  int border_cells = 2;
  /// Growth is checked every this many updates (one pass over the grid, no exp).
  int growth_check_interval = 10;
  /// A cell holds non-negligible mass when its probability is at least this fraction of the
  /// most probable cell's; the grid grows toward a border where such cells are.
  double growth_relative_probability = 0.01;
  /// Growth is considered only once the cells of non-negligible mass cover less than this
  /// fraction of the grid: before that, the posterior is still the prior's spread.
  double growth_max_region_fraction = 0.5;
  /// Exponent of each observation's likelihood, in (0, 1]: below 1 it discounts cycles that
  /// are not independent (multipath fades last several cycles) and a sensor model that is not
  /// exact; 1 is plain Bayes.
  double likelihood_weight = 1.0;
  /// Probability mass of the credible region reported as area (0.9 = the 90% region).
  double credible_mass = 0.9;
  /// Prior density of a cell outside the free space (TagPosterior::FreeSpace) relative to one
  /// inside, in (0, 1]: tagged things stand in the map's corridors, and a sensor model that
  /// is not exact otherwise puts them beyond a wall as readily as before it. 1: no prior, as
  /// without a free space.
  double outside_free_space_prior = 1.0;
  /// Observations kept to rebuild the grid exactly when it grows; beyond, growth stops.
  int max_history = 3000;

  /// Throws ConfigError for non-positive sizes, initial > max, or mass outside (0, 1).
  void validate() const;
};

/// One antenna's result for one tag in one inventory cycle.
struct AntennaObservation
{
  /// Antenna pose in the map frame (x, y [m], phi [rad] of the boresight).
  mrpt::math::TPose2D antenna_in_map;
  /// The antenna's sensor model (not null).
  SensorModelPtr model;
  /// Whether this antenna saw the tag in this cycle.
  bool seen = false;
};

/// A direct measurement of the tag's position (the stereo camera's, of the tagged object):
/// a Gaussian likelihood on the floor, map frame.
struct PositionMeasurement
{
  double x_m = 0.0, y_m = 0.0;  ///< measured position [m]
  /// Covariance of the measurement alone (not fused with this posterior) [m^2].
  double cov_xx_m2 = 0.0, cov_xy_m2 = 0.0, cov_yy_m2 = 0.0;
};

/// Point estimates and spread of a posterior, all in the map frame.
struct PosteriorSummary
{
  double argmax_x_m = 0.0;  ///< centre of the most probable cell [m]
  double argmax_y_m = 0.0;
  double mean_x_m = 0.0;  ///< posterior mean [m]
  double mean_y_m = 0.0;
  double cov_xx_m2 = 0.0;  ///< posterior covariance of the position [m^2]
  double cov_xy_m2 = 0.0;
  double cov_yy_m2 = 0.0;
  double max_probability = 0.0;  ///< probability of the argmax cell
  double cell_size_m = 0.0;      ///< side of the grid's cells [m]
  /// Area of the smallest set of cells holding credible_mass of the probability [m^2].
  double credible_area_m2 = 0.0;
  std::size_t credible_cells = 0;
  /// Cells with log value above this (relative to the max, <= 0) are in the credible region,
  /// cells at it partly (ties), cells below not.
  float credible_log_threshold = 0.0f;
  /// Bounding box of the credible region in cell indices (inclusive).
  int region_cx_min = 0, region_cx_max = 0, region_cy_min = 0, region_cy_max = 0;
};

/**
 * P_t(E | O) on a grid of cells, updated in log space as log P_t = log P_{t-1} + log P(o | E)
 * and normalised on read. Created on the first detection of a tag with a prior uniform over
 * the grid's free space (lower outside it); the grid grows (exactly, by replaying the kept
 * observations) when the credible region reaches its border.
 */
class TagPosterior
{
 public:
  /// Whether a tag may be at floor point (x, y) [m, map frame]: the map's free space.
  using FreeSpace = std::function<bool(double x_m, double y_m)>;

  /**
   * Creates the grid around @p first_detection's detection area and applies it as update 1.
   * Cells whose centre is outside @p free_space (when given) start at the prior
   * outside_free_space_prior, also when the grid grows.
   */
  TagPosterior(const PosteriorParams& params, const AntennaObservation& first_detection,
               FreeSpace free_space = {});

  /**
   * Applies one observation (seen or missed). Observations whose sensor support does not
   * overlap the grid change nothing and return false; otherwise returns true.
   */
  bool update(const AntennaObservation& observation);

  /**
   * Multiplies the Gaussian likelihood of @p measurement into every cell (log space; also
   * replayed when the grid grows). Returns false, changing nothing, when the measurement is
   * not finite or its covariance not positive definite.
   */
  bool updatePosition(const PositionMeasurement& measurement);

  /// One pass over the grid: argmax, mean, covariance and the credible region.
  PosteriorSummary summarize() const;
  /// 1 for the credible_cells cells of the credible region of @p summary, 0 elsewhere (grid
  /// layout); of cells tied at the threshold, those first in the layout.
  std::vector<std::uint8_t> credibleMask(const PosteriorSummary& summary) const;
  /// Normalised probabilities per cell, grid layout, summing to 1.
  std::vector<float> probabilities() const;

  const LogGrid& grid() const { return grid_; }
  /// Observations that changed the grid (the first detection included).
  std::size_t updates() const { return updates_; }
  std::size_t growths() const { return growths_; }
  const PosteriorParams& params() const { return params_; }

 private:
  struct Bounds
  {
    double x_min, x_max, y_min, y_max;
  };
  /// Map-frame bounding box of antenna-frame @p box placed at @p antenna_in_map.
  static Bounds boxBounds(const AntennaBox& box, const mrpt::math::TPose2D& antenna_in_map);
  static Bounds supportBounds(const AntennaObservation& observation);
  static bool overlaps(const Bounds& a, const Bounds& b);
  Bounds gridBounds() const;
  void apply(const AntennaObservation& observation);
  void applyPosition(const PositionMeasurement& measurement);
  void renormalise();
  void applyPrior();
  void maybeGrow();
  void rebuild(const Bounds& bounds);

  PosteriorParams params_;
  FreeSpace free_space_;
  LogGrid grid_;
  Bounds max_bounds_;
  std::deque<AntennaObservation> history_;
  std::vector<PositionMeasurement> position_history_;
  bool history_complete_ = true;
  /// Upper bound on the largest cell value; renormalised when it drifts far from 0.
  double max_bound_ = 0.0;
  std::size_t updates_ = 0;
  std::size_t growths_ = 0;
};

}  // namespace rfid_stereo_nav::core
