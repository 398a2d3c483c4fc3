// The Bayes update against values computed by hand and by an independent product-form
// reference; the credible region; grid growth.
#include "rfid_stereo_nav/core/rfid/tag_posterior.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/rfid/simplified_sensor_model.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;
using rfid_stereo_nav::test::expectRejected;

namespace
{

SensorModelPtr model(double range_m = 1.0, double width_m = 1.0, double p_in = 0.8,
                     double p_out = 0.4)
{
  return std::make_shared<SimplifiedSensorModel>(
      SimplifiedSensorModelParams{0.0, range_m, width_m, p_in, p_out});
}

/// Cell probabilities from the product of the raw likelihoods (no logs, no ratios), normalised.
std::vector<double> productReference(const LogGrid& g, const std::vector<AntennaObservation>& obs)
{
  std::vector<double> p(g.getSizeX() * g.getSizeY(), 1.0);
  for (std::size_t cy = 0; cy < g.getSizeY(); ++cy) {
    for (std::size_t cx = 0; cx < g.getSizeX(); ++cx) {
      for (const AntennaObservation& o : obs) {
        const auto& a = o.antenna_in_map;
        const double dx = g.idx2x(cx) - a.x, dy = g.idx2y(cy) - a.y;
        const double c = std::cos(a.phi), s = std::sin(a.phi);
        const double pd = o.model->detectionProbability(c * dx + s * dy, -s * dx + c * dy);
        p[cy * g.getSizeX() + cx] *= o.seen ? pd : 1.0 - pd;
      }
    }
  }
  const double z = std::accumulate(p.begin(), p.end(), 0.0);
  for (double& v : p) v /= z;
  return p;
}

bool insideOf(const SensorModelPtr& m, const TPose2D& a, double x, double y)
{
  const double c = std::cos(a.phi), s = std::sin(a.phi);
  const double u = c * (x - a.x) + s * (y - a.y), v = -s * (x - a.x) + c * (y - a.y);
  return m->detectionProbability(u, v) > m->outsideProbability();
}

/// Reads of a tag at (kGrowthTagX, 0) beyond the first grid: detected from antennas whose
/// area contains it, missed otherwise, except a first, spurious read from x = 0 whose 2 m
/// grid (x in [0, 2]) does not contain it. The growth tests' scenario.
constexpr double kGrowthTagX = 2.6;

PosteriorParams growthParams()
{
  PosteriorParams params;
  params.initial_size_m = 2.0;
  params.max_size_m = 8.0;
  params.growth_check_interval = 5;
  return params;
}

std::vector<AntennaObservation> readsBeyondTheFirstGrid()
{
  const SensorModelPtr m = model(2.0, 1.0, 0.9, 0.1);
  const double tag_x = kGrowthTagX, tag_y = 0.0;
  std::vector<AntennaObservation> obs;
  // Antenna positions off the cell grid: a cell centre exactly on an area's edge may round
  // either way in the raster and in detectionProbability().
  for (double x = 0.013; x < 2.6; x += 0.1) {
    const TPose2D a(x, 0.0, 0.0);
    const bool seen = insideOf(m, a, tag_x, tag_y) || obs.empty();
    obs.push_back({a, m, seen});
  }
  for (double y = -1.487; y <= 1.5; y += 0.1) {
    const TPose2D a(1.513, y, 0.0);
    obs.push_back({a, m, m->detectionProbability(tag_x - a.x, tag_y - y) > 0.5});
  }
  return obs;
}

}  // namespace

TEST(TagPosterior, OneDetectionThenOneMissByHand)
{
  // 0.5 m cells; the antenna's 1 m x 1 m area covers some cells of the grid.
  PosteriorParams params;
  params.initial_size_m = 2.0;
  params.cell_size_m = 0.5;
  const SensorModelPtr m = model();
  const TPose2D a(-1.0, -0.25, 0.0);
  TagPosterior post(params, AntennaObservation{a, m, true});
  const LogGrid& g = post.grid();
  std::vector<float> p = post.probabilities();
  std::size_t n_in = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    n_in += insideOf(m, a, g.idx2x(static_cast<int>(i % g.getSizeX())),
                     g.idx2y(static_cast<int>(i / g.getSizeX())));
  }
  ASSERT_GT(n_in, 0u);
  ASSERT_LT(n_in, p.size());
  const double n_out = static_cast<double>(p.size() - n_in);
  // After a detection: 0.8 inside, 0.4 outside, normalised.
  const double z1 = 0.8 * n_in + 0.4 * n_out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool in = insideOf(m, a, g.idx2x(static_cast<int>(i % g.getSizeX())),
                             g.idx2y(static_cast<int>(i / g.getSizeX())));
    EXPECT_NEAR(p[i], (in ? 0.8 : 0.4) / z1, 1e-6) << i;
  }
  // Then a miss from the same pose: 0.8 * 0.2 = 0.16 inside, 0.4 * 0.6 = 0.24 outside.
  post.update(AntennaObservation{a, m, false});
  p = post.probabilities();
  const double z2 = 0.16 * n_in + 0.24 * n_out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool in = insideOf(m, a, g.idx2x(static_cast<int>(i % g.getSizeX())),
                             g.idx2y(static_cast<int>(i / g.getSizeX())));
    EXPECT_NEAR(p[i], (in ? 0.16 : 0.24) / z2, 1e-6) << i;
  }
  EXPECT_EQ(post.updates(), 2u);
}

TEST(TagPosterior, ManyUpdatesMatchTheProductReference)
{
  PosteriorParams params;
  params.max_size_m = params.initial_size_m;  // no growth: the grid stays comparable
  const SensorModelPtr m = model(3.0, 1.6, 0.9, 0.5);
  std::vector<AntennaObservation> obs{{TPose2D(0.0, 0.0, 0.3), m, true}};
  TagPosterior post(params, obs.front());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 1.5), ang(-0.6, 0.6);
  for (int k = 0; k < 60; ++k) {
    obs.push_back({TPose2D(u(rng), u(rng) - 0.5, ang(rng)), m, k % 3 != 0});
    post.update(obs.back());
  }
  const std::vector<double> ref = productReference(post.grid(), obs);
  const std::vector<float> p = post.probabilities();
  ASSERT_EQ(p.size(), ref.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(p[i], ref[i], 1e-6 + 1e-4 * ref[i]);
    sum += p[i];
  }
  EXPECT_NEAR(sum, 1.0, 1e-4);
}

TEST(TagPosterior, LikelihoodWeightIsAnExponent)
{
  PosteriorParams params;
  params.initial_size_m = 2.0;
  params.cell_size_m = 0.5;
  params.likelihood_weight = 0.5;
  const SensorModelPtr m = model();
  const TPose2D a(-1.0, -0.25, 0.0);
  TagPosterior post(params, AntennaObservation{a, m, true});
  const std::vector<float> p = post.probabilities();
  const float lo = *std::min_element(p.begin(), p.end());
  const float hi = *std::max_element(p.begin(), p.end());
  EXPECT_NEAR(hi / lo, std::sqrt(0.8 / 0.4), 1e-5);
}

TEST(TagPosterior, CredibleAreaIsTheSmallestSetHoldingTheMass)
{
  PosteriorParams params;
  params.max_size_m = params.initial_size_m;
  const SensorModelPtr m = model(3.0, 1.6, 0.9, 0.5);
  TagPosterior post(params, AntennaObservation{TPose2D(0.0, 0.0, 0.0), m, true});
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.5, 0.5), ang(-1.0, 1.0);
  for (int k = 0; k < 25; ++k) post.update({TPose2D(u(rng), u(rng), ang(rng)), m, k % 2 == 0});
  const PosteriorSummary s = post.summarize();
  // Reference: sort all cell probabilities and count until 90%.
  std::vector<float> p = post.probabilities();
  std::sort(p.begin(), p.end(), std::greater<float>());
  double acc = 0.0;
  std::size_t n = 0;
  while (acc < 0.9) acc += p[n++];
  EXPECT_NEAR(static_cast<double>(s.credible_cells), static_cast<double>(n), 1.0);
  EXPECT_NEAR(s.credible_area_m2, s.credible_cells * 0.04 * 0.04, 1e-9);
  const std::vector<std::uint8_t> mask = post.credibleMask(s);
  const std::size_t in_mask = static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1));
  EXPECT_EQ(in_mask, s.credible_cells);
  double mass = 0.0;
  const std::vector<float> q = post.probabilities();
  for (std::size_t i = 0; i < q.size(); ++i) mass += mask[i] ? q[i] : 0.0;
  EXPECT_GE(mass, 0.9 - 1e-4);
  EXPECT_LT(mass, 0.9 + *std::max_element(q.begin(), q.end()) + 1e-4);
}

TEST(TagPosterior, MeanAndCovarianceOfAUniformRectangle)
{
  // One detection of a 1.0 x 0.4 m area inside a grid: the posterior is piecewise uniform.
  PosteriorParams params;
  params.initial_size_m = 2.0;
  params.cell_size_m = 0.02;
  const SensorModelPtr m = model(1.0, 0.4, 0.98, 0.02);
  TagPosterior post(params, AntennaObservation{TPose2D(0.0, 0.0, 0.0), m, true});
  for (int k = 0; k < 3; ++k) post.update({TPose2D(0.0, 0.0, 0.0), m, true});
  const PosteriorSummary s = post.summarize();
  // Nearly all mass in x in [0, 1], y in [-0.2, 0.2]: mean (0.5, 0), var_x = 1/12, var_y =
  // 0.4^2/12.
  EXPECT_NEAR(s.mean_x_m, 0.5, 0.01);
  EXPECT_NEAR(s.mean_y_m, 0.0, 0.01);
  EXPECT_NEAR(s.cov_xx_m2, 1.0 / 12.0, 0.005);
  EXPECT_NEAR(s.cov_yy_m2, 0.16 / 12.0, 0.002);
  EXPECT_NEAR(s.cov_xy_m2, 0.0, 1e-3);
  // The 90% region: about 90% of the 0.4 m^2 rectangle.
  EXPECT_NEAR(s.credible_area_m2, 0.9 * 0.4, 0.02);
}

TEST(TagPosterior, GridGrowsWhenTheMassReachesItsBorderAndStaysExact)
{
  const PosteriorParams params = growthParams();
  const double tag_x = kGrowthTagX;
  const std::vector<AntennaObservation> obs = readsBeyondTheFirstGrid();
  TagPosterior post(params, obs.front());
  const double initial_x_max = post.grid().getXMax();
  ASSERT_LT(initial_x_max, tag_x);
  for (std::size_t i = 1; i < obs.size(); ++i) post.update(obs[i]);
  EXPECT_GE(post.growths(), 1u);
  EXPECT_GT(post.grid().getXMax(), tag_x);
  EXPECT_LE(post.grid().getXMax() - post.grid().getXMin(), params.max_size_m + 1e-9);
  const PosteriorSummary s = post.summarize();
  EXPECT_NEAR(s.argmax_x_m, tag_x, 0.25);
  // After growth the grid holds exactly what a grid of that size would hold from the start.
  const std::vector<double> ref = productReference(post.grid(), obs);
  const std::vector<float> p = post.probabilities();
  for (std::size_t i = 0; i < p.size(); ++i) ASSERT_NEAR(p[i], ref[i], 1e-6 + 1e-4 * ref[i]);
}

TEST(TagPosterior, TheFreeSpacePriorWeighsEveryCellOutsideAlsoAfterGrowth)
{
  // The growth scenario, with a wall at y = 0.3: cells beyond it start at the prior, in the
  // first grid and in the grown one.
  PosteriorParams params = growthParams();
  params.outside_free_space_prior = 0.01;
  const auto free_space = [](double, double y_m) { return y_m <= 0.3; };
  const std::vector<AntennaObservation> obs = readsBeyondTheFirstGrid();
  TagPosterior post(params, obs.front(), free_space);
  for (std::size_t i = 1; i < obs.size(); ++i) post.update(obs[i]);
  ASSERT_GE(post.growths(), 1u);
  // The product of the raw likelihoods, times the prior, normalised.
  const LogGrid& g = post.grid();
  std::vector<double> ref = productReference(g, obs);
  double z = 0.0;
  for (std::size_t cy = 0; cy < g.getSizeY(); ++cy) {
    for (std::size_t cx = 0; cx < g.getSizeX(); ++cx) {
      double& v = ref[cy * g.getSizeX() + cx];
      if (!free_space(g.idx2x(cx), g.idx2y(cy))) v *= params.outside_free_space_prior;
      z += v;
    }
  }
  const std::vector<float> p = post.probabilities();
  for (std::size_t i = 0; i < p.size(); ++i)
    ASSERT_NEAR(p[i], ref[i] / z, 1e-6 + 1e-4 * ref[i] / z);
  // And it moved mass: without the prior the same reads leave more beyond the wall.
  TagPosterior uniform(params, obs.front());
  for (std::size_t i = 1; i < obs.size(); ++i) uniform.update(obs[i]);
  const auto beyond = [](const TagPosterior& t) {
    const std::vector<float> q = t.probabilities();
    double mass = 0.0;
    for (std::size_t cy = 0; cy < t.grid().getSizeY(); ++cy) {
      for (std::size_t cx = 0; cx < t.grid().getSizeX(); ++cx)
        if (t.grid().idx2y(cy) > 0.3) mass += q[cy * t.grid().getSizeX() + cx];
    }
    return mass;
  };
  EXPECT_LT(beyond(post), 0.1 * beyond(uniform));
}

TEST(TagPosterior, ObservationsFarAwayChangeNothing)
{
  PosteriorParams params;
  const SensorModelPtr m = model(3.0, 1.6, 0.9, 0.5);
  TagPosterior post(params, AntennaObservation{TPose2D(0.0, 0.0, 0.0), m, true});
  const std::vector<float> before = post.probabilities();
  EXPECT_FALSE(post.update({TPose2D(50.0, 0.0, 0.0), m, false}));
  EXPECT_EQ(post.updates(), 1u);
  EXPECT_EQ(post.probabilities(), before);
}

TEST(TagPosterior, StaysNormalisedOverThousandsOfUpdates)
{
  PosteriorParams params;
  const SensorModelPtr m = model(3.0, 1.6, 0.9, 0.5);
  TagPosterior post(params, AntennaObservation{TPose2D(0.0, 0.0, 0.0), m, true});
  for (int k = 0; k < 5000; ++k) post.update({TPose2D(0.01 * (k % 50), 0.0, 0.0), m, true});
  const std::vector<float> p = post.probabilities();
  double sum = 0.0;
  for (const float v : p) {
    ASSERT_TRUE(std::isfinite(v));
    sum += v;
  }
  EXPECT_NEAR(sum, 1.0, 1e-3);
  const float* data = post.grid().cellByIndex(0, 0);
  const float max_value = *std::max_element(data, data + p.size());
  EXPECT_LE(std::abs(max_value), 25.0f);
}

TEST(PosteriorParams, ValidateRefusesNonsense)
{
  using P = PosteriorParams;
  expectRejected<P>("cell_size_m", [](P& p) { p.cell_size_m = 0.0; });
  expectRejected<P>("max_size_m", [](P& p) { p.max_size_m = 1.0; });
  expectRejected<P>("credible_mass", [](P& p) { p.credible_mass = 1.0; });
  expectRejected<P>("likelihood_weight", [](P& p) { p.likelihood_weight = 0.0; });
  for (const double prior : {0.0, -0.1, 1.5, std::nan("")}) {
    expectRejected<P>("outside_free_space_prior",
                      [prior](P& p) { p.outside_free_space_prior = prior; });
  }
}

TEST(TagPosterior, AStereoMeasurementConcentratesTheMass)
{
  PosteriorParams params;
  const SensorModelPtr m = model(3.0, 1.6, 0.9, 0.5);
  TagPosterior post(params, AntennaObservation{TPose2D(0.0, 0.0, 0.0), m, true});
  const PosteriorSummary before = post.summarize();
  // The camera measures the object at (1.5, 0.3) within 5 cm.
  PositionMeasurement z;
  z.x_m = 1.5;
  z.y_m = 0.3;
  z.cov_xx_m2 = z.cov_yy_m2 = 0.05 * 0.05;
  ASSERT_TRUE(post.updatePosition(z));
  EXPECT_EQ(post.updates(), 2u);
  const PosteriorSummary after = post.summarize();
  EXPECT_LT(after.credible_area_m2, 0.1 * before.credible_area_m2);
  EXPECT_LT(after.credible_area_m2, 0.1);
  EXPECT_NEAR(after.mean_x_m, z.x_m, 0.03);
  EXPECT_NEAR(after.mean_y_m, z.y_m, 0.03);
  EXPECT_NEAR(std::sqrt(after.cov_xx_m2), 0.05, 0.01);
  // Exact against the product of the detection's likelihood and the Gaussian.
  const std::vector<double> det =
      productReference(post.grid(), {AntennaObservation{TPose2D(0.0, 0.0, 0.0), m, true}});
  std::vector<double> ref(det.size());
  double total = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    int cx = 0, cy = 0;
    post.grid().idx2cxcy(static_cast<int>(i), cx, cy);
    const double dx = post.grid().idx2x(cx) - z.x_m, dy = post.grid().idx2y(cy) - z.y_m;
    ref[i] = det[i] * std::exp(-0.5 * (dx * dx + dy * dy) / z.cov_xx_m2);
    total += ref[i];
  }
  const std::vector<float> p = post.probabilities();
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_NEAR(p[i], ref[i] / total, 1e-6 + 1e-4 * ref[i] / total);
  }
}

TEST(TagPosterior, BadPositionMeasurementsChangeNothing)
{
  PosteriorParams params;
  const SensorModelPtr m = model(3.0, 1.6, 0.9, 0.5);
  TagPosterior post(params, AntennaObservation{TPose2D(0.0, 0.0, 0.0), m, true});
  const std::vector<float> before = post.probabilities();
  PositionMeasurement z;
  z.x_m = std::nan("");
  z.cov_xx_m2 = z.cov_yy_m2 = 0.01;
  EXPECT_FALSE(post.updatePosition(z));
  z.x_m = 1.0;
  z.cov_xx_m2 = 0.0;
  EXPECT_FALSE(post.updatePosition(z));
  z.cov_xx_m2 = 0.01;
  z.cov_xy_m2 = 0.02;  // not positive definite
  EXPECT_FALSE(post.updatePosition(z));
  EXPECT_EQ(post.probabilities(), before);
  EXPECT_EQ(post.updates(), 1u);
}
