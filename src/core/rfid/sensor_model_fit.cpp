#include "rfid_stereo_nav/core/rfid/sensor_model_fit.h"

#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace rfid_stereo_nav::core
{
namespace
{

/// Separable Gaussian blur of a size_x * size_y field, edges clamped.
std::vector<double> blur(const std::vector<double>& in, int size_x, int size_y, double sigma)
{
  if (sigma <= 0.0) return in;
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  for (int i = -radius; i <= radius; ++i) {
    kernel[static_cast<std::size_t>(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
  }
  std::vector<double> tmp(in.size(), 0.0), out(in.size(), 0.0);
  auto at = [](int v, int n) { return std::min(std::max(v, 0), n - 1); };
  for (int y = 0; y < size_y; ++y) {
    for (int x = 0; x < size_x; ++x) {
      double acc = 0.0;
      for (int k = -radius; k <= radius; ++k) {
        acc += kernel[static_cast<std::size_t>(k + radius)] *
               in[static_cast<std::size_t>(y * size_x + at(x + k, size_x))];
      }
      tmp[static_cast<std::size_t>(y * size_x + x)] = acc;
    }
  }
  for (int y = 0; y < size_y; ++y) {
    for (int x = 0; x < size_x; ++x) {
      double acc = 0.0;
      for (int k = -radius; k <= radius; ++k) {
        acc += kernel[static_cast<std::size_t>(k + radius)] *
               tmp[static_cast<std::size_t>(at(y + k, size_y) * size_x + x)];
      }
      out[static_cast<std::size_t>(y * size_x + x)] = acc;
    }
  }
  return out;
}

}  // namespace

void TableFitParams::validate() const
{
  auto bad = [](const std::string& what) { throw ConfigError("table fit: " + what); };
  if (!(cell_size_m > 0.0)) bad("cell_size_m must be > 0");
  if (!(x_max_m > x_min_m) || !(y_max_m > y_min_m)) bad("empty extent");
  if (!(smoothing_sigma_cells >= 0.0) || !(prior_strength >= 0.0)) bad("negative smoothing");
  if (!(p_min > 0.0 && p_min < p_max && p_max < 1.0)) bad("need 0 < p_min < p_max < 1");
}

TableModelFitter::TableModelFitter(const TableFitParams& params) : params_(params)
{
  params_.validate();
  size_x_ = static_cast<int>(std::round((params_.x_max_m - params_.x_min_m) / params_.cell_size_m));
  size_y_ = static_cast<int>(std::round((params_.y_max_m - params_.y_min_m) / params_.cell_size_m));
  seen_.assign(static_cast<std::size_t>(size_x_ * size_y_), 0.0);
  total_.assign(seen_.size(), 0.0);
}

void TableModelFitter::add(const mrpt::math::TPose2D& antenna, double tag_x_m, double tag_y_m,
                           bool seen)
{
  const double dx = tag_x_m - antenna.x, dy = tag_y_m - antenna.y;
  const double c = std::cos(antenna.phi), s = std::sin(antenna.phi);
  const double u = c * dx + s * dy, v = -s * dx + c * dy;
  ++samples_;
  const double fx = (u - params_.x_min_m) / params_.cell_size_m;
  const double fy = (v - params_.y_min_m) / params_.cell_size_m;
  if (fx < 0.0 || fy < 0.0 || fx >= size_x_ || fy >= size_y_) {
    outside_total_ += 1.0;
    outside_seen_ += seen ? 1.0 : 0.0;
    return;
  }
  const auto i = static_cast<std::size_t>(static_cast<int>(fy) * size_x_ + static_cast<int>(fx));
  total_[i] += 1.0;
  seen_[i] += seen ? 1.0 : 0.0;
}

SensorTable TableModelFitter::fit() const
{
  double inside = 0.0;
  for (const double t : total_) inside += t;
  if (inside <= 0.0) throw std::runtime_error("table fit: no sample fell inside the table");
  SensorTable t;
  t.x_min_m = params_.x_min_m;
  t.y_min_m = params_.y_min_m;
  t.cell_size_m = params_.cell_size_m;
  t.size_x = size_x_;
  t.size_y = size_y_;
  // Outside the table the reads are rare; with no samples there, assume the smallest level.
  const double p_out = outside_total_ > 0.0 ? outside_seen_ / outside_total_ : params_.p_min;
  t.p_outside = std::clamp(p_out, params_.p_min, params_.p_max);
  const std::vector<double> seen = blur(seen_, size_x_, size_y_, params_.smoothing_sigma_cells);
  const std::vector<double> total = blur(total_, size_x_, size_y_, params_.smoothing_sigma_cells);
  t.p_seen.resize(seen.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const double p =
        (seen[i] + params_.prior_strength * t.p_outside) / (total[i] + params_.prior_strength);
    t.p_seen[i] = std::clamp(p, params_.p_min, params_.p_max);
  }
  return t;
}

void writeTableSensorModel(const SensorTable& table, const std::string& path,
                           const std::string& description)
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "# RFID sensor model fitted from calibration data (fit_sensor_model).\n"
      << "# P(seen) per antenna-frame cell: x along the boresight, y to the left [m].\n"
      << "type: table\n"
      << "description: \"" << description << "\"\n"
      << std::setprecision(6) << "x_min_m: " << table.x_min_m << "\n"
      << "y_min_m: " << table.y_min_m << "\n"
      << "cell_size_m: " << table.cell_size_m << "\n"
      << "size_x: " << table.size_x << "\n"
      << "size_y: " << table.size_y << "\n"
      << "p_outside: " << table.p_outside << "\n"
      << "p_seen: [";
  out << std::setprecision(4);
  for (std::size_t i = 0; i < table.p_seen.size(); ++i) {
    if (i % static_cast<std::size_t>(table.size_x) == 0) out << "\n  ";
    out << table.p_seen[i] << (i + 1 < table.p_seen.size() ? ", " : "");
  }
  out << "]\n";
}

}  // namespace rfid_stereo_nav::core
