#include "rfid_stereo_nav/core/rfid/tag_posterior.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace rfid_stereo_nav::core
{
namespace
{

// Renormalise once the largest value may exceed this: keeps floats near 0 where they are
// precise, and bounds how far below the peak a cell can sink.
constexpr double kRenormaliseAbove = 20.0;
constexpr float kFloorBelowMax = -200.0f;

// Credible-region histogram: bins of relative log value over [-kBinRange, 0]; cells below
// fall into the last bin (their mass is below e^-50 of the peak each).
constexpr int kBins = 512;
constexpr double kBinRange = 50.0;

}  // namespace

void PosteriorParams::validate() const
{
  auto bad = [](const std::string& what) { throw ConfigError("posterior: " + what); };
  if (!(cell_size_m > 0.0)) bad("cell_size_m must be > 0");
  if (!(initial_size_m >= cell_size_m)) bad("initial_size_m must be >= cell_size_m");
  if (!(max_size_m >= initial_size_m)) bad("max_size_m must be >= initial_size_m");
  if (!(grow_step_m > 0.0)) bad("grow_step_m must be > 0");
  if (border_cells < 1) bad("border_cells must be >= 1");
  if (growth_check_interval < 1) bad("growth_check_interval must be >= 1");
  if (!(growth_relative_probability > 0.0 && growth_relative_probability < 1.0)) {
    bad("growth_relative_probability must be in (0, 1)");
  }
  if (!(growth_max_region_fraction > 0.0 && growth_max_region_fraction <= 1.0)) {
    bad("growth_max_region_fraction must be in (0, 1]");
  }
  if (!(likelihood_weight > 0.0 && likelihood_weight <= 1.0)) {
    bad("likelihood_weight must be in (0, 1]");
  }
  if (!(credible_mass > 0.0 && credible_mass < 1.0)) bad("credible_mass must be in (0, 1)");
  if (!(outside_free_space_prior > 0.0 && outside_free_space_prior <= 1.0)) {
    bad("outside_free_space_prior must be in (0, 1]");
  }
  if (max_history < 1) bad("max_history must be >= 1");
}

TagPosterior::TagPosterior(const PosteriorParams& params, const AntennaObservation& first,
                           FreeSpace free_space)
    : params_(params), free_space_(std::move(free_space))
{
  params_.validate();
  const Bounds area = boxBounds(first.model->majorArea(), first.antenna_in_map);
  const double res = params_.cell_size_m;
  const double cx = 0.5 * (area.x_min + area.x_max);
  const double cy = 0.5 * (area.y_min + area.y_max);
  const double side_x =
      std::min(params_.max_size_m, std::max(params_.initial_size_m, area.x_max - area.x_min));
  const double side_y =
      std::min(params_.max_size_m, std::max(params_.initial_size_m, area.y_max - area.y_min));
  // Whole cells, aligned to multiples of the resolution so grids of different tags agree.
  const auto lo = [res](double v) { return res * std::floor(v / res); };
  const auto hi = [res](double v) { return res * std::ceil(v / res); };
  const float zero = 0.0f;
  grid_.setSize(lo(cx - 0.5 * side_x), hi(cx + 0.5 * side_x), lo(cy - 0.5 * side_y),
                hi(cy + 0.5 * side_y), res, &zero);
  const double half_max = 0.5 * params_.max_size_m;
  max_bounds_ = Bounds{lo(cx - half_max), hi(cx + half_max), lo(cy - half_max), hi(cy + half_max)};
  applyPrior();
  update(first);
}

TagPosterior::Bounds TagPosterior::boxBounds(const AntennaBox& box,
                                             const mrpt::math::TPose2D& antenna_in_map)
{
  const auto& p = antenna_in_map;
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  Bounds b{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const double u : {box.x_min_m, box.x_max_m}) {
    for (const double v : {box.y_min_m, box.y_max_m}) {
      const double x = p.x + c * u - s * v;
      const double y = p.y + s * u + c * v;
      b.x_min = std::min(b.x_min, x);
      b.x_max = std::max(b.x_max, x);
      b.y_min = std::min(b.y_min, y);
      b.y_max = std::max(b.y_max, y);
    }
  }
  return b;
}

TagPosterior::Bounds TagPosterior::supportBounds(const AntennaObservation& observation)
{
  return boxBounds(observation.model->support(), observation.antenna_in_map);
}

bool TagPosterior::overlaps(const Bounds& a, const Bounds& b)
{
  return a.x_min < b.x_max && b.x_min < a.x_max && a.y_min < b.y_max && b.y_min < a.y_max;
}

TagPosterior::Bounds TagPosterior::gridBounds() const
{
  return Bounds{grid_.getXMin(), grid_.getXMax(), grid_.getYMin(), grid_.getYMax()};
}

bool TagPosterior::update(const AntennaObservation& observation)
{
  const Bounds support = supportBounds(observation);
  if (!overlaps(support, max_bounds_)) return false;
  if (history_complete_) {
    if (history_.size() < static_cast<std::size_t>(params_.max_history)) {
      history_.push_back(observation);
    } else {
      history_complete_ = false;
      history_.clear();
    }
  }
  if (!overlaps(support, gridBounds())) return false;
  apply(observation);
  ++updates_;
  if (updates_ % static_cast<std::size_t>(params_.growth_check_interval) == 0) maybeGrow();
  return true;
}

void TagPosterior::apply(const AntennaObservation& observation)
{
  observation.model->addLogLikelihoodRatio(observation.antenna_in_map, observation.seen, grid_,
                                           static_cast<float>(params_.likelihood_weight));
  max_bound_ += params_.likelihood_weight * observation.model->maxAbsLogRatio();
  if (max_bound_ > kRenormaliseAbove) renormalise();
}

bool TagPosterior::updatePosition(const PositionMeasurement& m)
{
  const double det = m.cov_xx_m2 * m.cov_yy_m2 - m.cov_xy_m2 * m.cov_xy_m2;
  if (!std::isfinite(m.x_m) || !std::isfinite(m.y_m) || !std::isfinite(det) ||
      !(m.cov_xx_m2 > 0.0) || !(det > 0.0)) {
    return false;
  }
  if (position_history_.size() < static_cast<std::size_t>(params_.max_history)) {
    position_history_.push_back(m);
  }
  applyPosition(m);
  ++updates_;
  return true;
}

void TagPosterior::applyPosition(const PositionMeasurement& m)
{
  const double det = m.cov_xx_m2 * m.cov_yy_m2 - m.cov_xy_m2 * m.cov_xy_m2;
  const double ixx = m.cov_yy_m2 / det, ixy = -m.cov_xy_m2 / det, iyy = m.cov_xx_m2 / det;
  const double w = -0.5 * params_.likelihood_weight;
  const int size_x = static_cast<int>(grid_.getSizeX());
  const int size_y = static_cast<int>(grid_.getSizeY());
  float* data = grid_.cellByIndex(0, 0);
  for (int cy = 0; cy < size_y; ++cy) {
    const double dy = grid_.idx2y(cy) - m.y_m;
    float* row = data + static_cast<std::ptrdiff_t>(cy) * size_x;
    for (int cx = 0; cx < size_x; ++cx) {
      const double dx = grid_.idx2x(cx) - m.x_m;
      const double log_l = w * (ixx * dx * dx + 2.0 * ixy * dx * dy + iyy * dy * dy);
      // The floor keeps far cells finite and comparable, as renormalise() does.
      row[cx] += std::max(static_cast<float>(log_l), kFloorBelowMax);
    }
  }
  // The likelihood's peak is 0 (unnormalised): the largest value can only fall, so the
  // bound stays; a peak far below it is renormalised at once.
  renormalise();
}

void TagPosterior::applyPrior()
{
  if (!free_space_ || params_.outside_free_space_prior >= 1.0) return;
  const float outside =
      std::max(static_cast<float>(std::log(params_.outside_free_space_prior)), kFloorBelowMax);
  const int size_x = static_cast<int>(grid_.getSizeX());
  const int size_y = static_cast<int>(grid_.getSizeY());
  float* data = grid_.cellByIndex(0, 0);
  for (int cy = 0; cy < size_y; ++cy) {
    const double y = grid_.idx2y(cy);
    float* row = data + static_cast<std::ptrdiff_t>(cy) * size_x;
    for (int cx = 0; cx < size_x; ++cx) {
      if (!free_space_(grid_.idx2x(cx), y)) row[cx] += outside;
    }
  }
}

void TagPosterior::renormalise()
{
  float* data = grid_.cellByIndex(0, 0);
  const std::size_t n = grid_.getSizeX() * grid_.getSizeY();
  const float max_value = *std::max_element(data, data + n);
  for (std::size_t i = 0; i < n; ++i) data[i] = std::max(data[i] - max_value, kFloorBelowMax);
  max_bound_ = 0.0;
}

namespace
{

constexpr float kBinScale = static_cast<float>(kBins / kBinRange);

/// The credible-region histogram's bin of relative log value @p rel (<= 0).
int binOf(float rel)
{
  return std::min(kBins - 1, static_cast<int>(-rel * kBinScale));
}

/// Pass 1 over a grid: mass, moments and a histogram of the mass by relative log value, all
/// of exp(value - max_value) per cell.
struct GridMass
{
  std::array<double, kBins> bin_mass{};
  std::array<std::size_t, kBins> bin_count{};
  double z = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
};

GridMass gridMass(const LogGrid& grid, float max_value)
{
  const float* data = grid.cellByIndex(0, 0);
  const int size_x = static_cast<int>(grid.getSizeX());
  const int size_y = static_cast<int>(grid.getSizeY());
  GridMass m;
  for (int cy = 0; cy < size_y; ++cy) {
    const double y = grid.idx2y(cy);
    const float* row = data + static_cast<std::ptrdiff_t>(cy) * size_x;
    double rz = 0.0, rx = 0.0, rxx = 0.0;
    for (int cx = 0; cx < size_x; ++cx) {
      const float rel = row[cx] - max_value;
      const double p = std::exp(rel);
      const double x = grid.idx2x(cx);
      rz += p;
      rx += p * x;
      rxx += p * x * x;
      const int b = binOf(rel);
      m.bin_mass[static_cast<std::size_t>(b)] += p;
      ++m.bin_count[static_cast<std::size_t>(b)];
    }
    m.z += rz;
    m.sx += rx;
    m.sxx += rxx;
    m.sy += rz * y;
    m.syy += rz * y * y;
    m.sxy += rx * y;
  }
  return m;
}

/// Argmax cell @p argmax's centre, its probability, the mean and the covariance into @p s.
void setMoments(const LogGrid& grid, std::size_t argmax, const GridMass& m, PosteriorSummary& s)
{
  int acx = 0, acy = 0;
  grid.idx2cxcy(static_cast<int>(argmax), acx, acy);
  s.argmax_x_m = grid.idx2x(acx);
  s.argmax_y_m = grid.idx2y(acy);
  s.max_probability = 1.0 / m.z;
  s.cell_size_m = grid.getResolution();
  s.mean_x_m = m.sx / m.z;
  s.mean_y_m = m.sy / m.z;
  s.cov_xx_m2 = std::max(0.0, m.sxx / m.z - s.mean_x_m * s.mean_x_m);
  s.cov_yy_m2 = std::max(0.0, m.syy / m.z - s.mean_y_m * s.mean_y_m);
  s.cov_xy_m2 = m.sxy / m.z - s.mean_x_m * s.mean_y_m;
}

/// The credible region reaching @p target mass: whole bins above the one where the cumulated
/// mass crosses it are in the region; the crossing bin's own cells are sorted to take exactly
/// as many as needed. Sets the region's cells, threshold and bounding box in @p s.
void setCredibleRegion(const LogGrid& grid, float max_value, const GridMass& m, double target,
                       PosteriorSummary& s)
{
  double cumulated = 0.0;
  std::size_t cells = 0;
  int crossing = kBins - 1;
  for (int b = 0; b < kBins; ++b) {
    if (cumulated + m.bin_mass[static_cast<std::size_t>(b)] >= target) {
      crossing = b;
      break;
    }
    cumulated += m.bin_mass[static_cast<std::size_t>(b)];
    cells += m.bin_count[static_cast<std::size_t>(b)];
  }

  // Pass 2: the crossing bin's cells, and the bounding box of the bins above it.
  const float* data = grid.cellByIndex(0, 0);
  const int size_x = static_cast<int>(grid.getSizeX());
  const int size_y = static_cast<int>(grid.getSizeY());
  s.region_cx_min = size_x;
  s.region_cy_min = size_y;
  s.region_cx_max = s.region_cy_max = -1;
  auto extend = [&s](int cx, int cy) {
    s.region_cx_min = std::min(s.region_cx_min, cx);
    s.region_cx_max = std::max(s.region_cx_max, cx);
    s.region_cy_min = std::min(s.region_cy_min, cy);
    s.region_cy_max = std::max(s.region_cy_max, cy);
  };
  std::vector<std::pair<float, std::size_t>> in_bin;
  in_bin.reserve(m.bin_count[static_cast<std::size_t>(crossing)]);
  for (int cy = 0; cy < size_y; ++cy) {
    const float* row = data + static_cast<std::ptrdiff_t>(cy) * size_x;
    for (int cx = 0; cx < size_x; ++cx) {
      const float rel = row[cx] - max_value;
      const int b = binOf(rel);
      if (b < crossing) {
        extend(cx, cy);
      } else if (b == crossing) {
        in_bin.emplace_back(rel, static_cast<std::size_t>(cy) * size_x + cx);
      }
    }
  }
  std::sort(in_bin.begin(), in_bin.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  float threshold = in_bin.empty() ? 0.0f : in_bin.front().first;
  for (const auto& [rel, index] : in_bin) {
    threshold = rel;
    cumulated += std::exp(static_cast<double>(rel));
    ++cells;
    extend(static_cast<int>(index % size_x), static_cast<int>(index / size_x));
    if (cumulated >= target) break;
  }
  s.credible_cells = cells;
  s.credible_log_threshold = threshold;
  s.credible_area_m2 = static_cast<double>(cells) * grid.getResolution() * grid.getResolution();
}

}  // namespace

PosteriorSummary TagPosterior::summarize() const
{
  PosteriorSummary s;
  const float* data = grid_.cellByIndex(0, 0);
  const int size_x = static_cast<int>(grid_.getSizeX());
  const int size_y = static_cast<int>(grid_.getSizeY());
  const std::size_t n = static_cast<std::size_t>(size_x) * static_cast<std::size_t>(size_y);
  const std::size_t argmax = static_cast<std::size_t>(std::max_element(data, data + n) - data);
  const float max_value = data[argmax];
  const GridMass mass = gridMass(grid_, max_value);
  setMoments(grid_, argmax, mass, s);
  setCredibleRegion(grid_, max_value, mass, params_.credible_mass * mass.z, s);
  return s;
}

std::vector<std::uint8_t> TagPosterior::credibleMask(const PosteriorSummary& summary) const
{
  const float* data = grid_.cellByIndex(0, 0);
  const std::size_t n = grid_.getSizeX() * grid_.getSizeY();
  const float max_value = *std::max_element(data, data + n);
  std::vector<std::uint8_t> mask(n, 0);
  std::size_t taken = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (data[i] - max_value > summary.credible_log_threshold) {
      mask[i] = 1;
      ++taken;
    }
  }
  // Cells tied at the threshold (piecewise-constant posteriors have many): only as many as
  // the region holds, so that the mask has exactly credible_cells cells.
  for (std::size_t i = 0; i < n && taken < summary.credible_cells; ++i) {
    if (!mask[i] && data[i] - max_value == summary.credible_log_threshold) {
      mask[i] = 1;
      ++taken;
    }
  }
  return mask;
}

std::vector<float> TagPosterior::probabilities() const
{
  const float* data = grid_.cellByIndex(0, 0);
  const std::size_t n = grid_.getSizeX() * grid_.getSizeY();
  const float max_value = *std::max_element(data, data + n);
  std::vector<float> p(n);
  double z = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    p[i] = std::exp(data[i] - max_value);
    z += p[i];
  }
  const float inv_z = static_cast<float>(1.0 / z);
  for (float& v : p) v *= inv_z;
  return p;
}

void TagPosterior::maybeGrow()
{
  if (!history_complete_) return;
  // Cells within log(growth_relative_probability) of the peak: a region found by comparisons
  // alone, cheap enough to check often.
  const float* data = grid_.cellByIndex(0, 0);
  const int size_x = static_cast<int>(grid_.getSizeX());
  const int size_y = static_cast<int>(grid_.getSizeY());
  const std::size_t n = static_cast<std::size_t>(size_x) * static_cast<std::size_t>(size_y);
  const float cut = *std::max_element(data, data + n) +
                    static_cast<float>(std::log(params_.growth_relative_probability));
  std::size_t count = 0;
  int cx_min = size_x, cx_max = -1, cy_min = size_y, cy_max = -1;
  for (int cy = 0; cy < size_y; ++cy) {
    const float* row = data + static_cast<std::ptrdiff_t>(cy) * size_x;
    int first = -1, last = -1;
    for (int cx = 0; cx < size_x; ++cx) {
      if (row[cx] < cut) continue;
      if (first < 0) first = cx;
      last = cx;
      ++count;
    }
    if (first < 0) continue;
    cx_min = std::min(cx_min, first);
    cx_max = std::max(cx_max, last);
    cy_min = std::min(cy_min, cy);
    cy_max = cy;
  }
  if (static_cast<double>(count) > params_.growth_max_region_fraction * static_cast<double>(n)) {
    return;
  }
  const int band = params_.border_cells;
  Bounds b = gridBounds();
  const double step = params_.grow_step_m;
  if (cx_min < band) b.x_min = std::max(max_bounds_.x_min, b.x_min - step);
  if (cx_max >= size_x - band) b.x_max = std::min(max_bounds_.x_max, b.x_max + step);
  if (cy_min < band) b.y_min = std::max(max_bounds_.y_min, b.y_min - step);
  if (cy_max >= size_y - band) b.y_max = std::min(max_bounds_.y_max, b.y_max + step);
  const Bounds old = gridBounds();
  const double eps = 0.5 * grid_.getResolution();
  if (std::abs(b.x_min - old.x_min) < eps && std::abs(b.x_max - old.x_max) < eps &&
      std::abs(b.y_min - old.y_min) < eps && std::abs(b.y_max - old.y_max) < eps) {
    return;
  }
  rebuild(b);
}

void TagPosterior::rebuild(const Bounds& bounds)
{
  const float zero = 0.0f;
  grid_.setSize(bounds.x_min, bounds.x_max, bounds.y_min, bounds.y_max, grid_.getResolution(),
                &zero);
  max_bound_ = 0.0;
  updates_ = 0;
  applyPrior();
  for (const AntennaObservation& o : history_) {
    if (!overlaps(supportBounds(o), bounds)) continue;
    apply(o);
    ++updates_;
  }
  for (const PositionMeasurement& m : position_history_) {
    applyPosition(m);
    ++updates_;
  }
  ++growths_;
}

}  // namespace rfid_stereo_nav::core
