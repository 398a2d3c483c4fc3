#include "rfid_stereo_nav/core/rfid/sensor_model_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;

namespace
{

/// A known detection probability in the antenna frame: 0.8 in a 2 x 1 m box, 0.05 elsewhere.
double knownModel(double u, double v)
{
  return (u > 0.5 && u < 2.5 && std::abs(v) < 0.5) ? 0.8 : 0.05;
}

}  // namespace

TEST(TableModelFitter, RecoversAKnownModelFromRandomSamples)
{
  TableFitParams p;
  p.x_min_m = -1.0;
  p.x_max_m = 4.0;
  p.y_min_m = -2.0;
  p.y_max_m = 2.0;
  p.cell_size_m = 0.25;
  p.smoothing_sigma_cells = 0.0;
  p.prior_strength = 0.0;
  TableModelFitter fitter(p);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> pos(-6.0, 6.0), ang(-M_PI, M_PI), u01(0.0, 1.0);
  for (int i = 0; i < 400000; ++i) {
    const TPose2D a(pos(rng), pos(rng), ang(rng));
    const double tx = 0.3, ty = -0.2;
    const double c = std::cos(a.phi), s = std::sin(a.phi);
    const double u = c * (tx - a.x) + s * (ty - a.y), v = -s * (tx - a.x) + c * (ty - a.y);
    fitter.add(a, tx, ty, u01(rng) < knownModel(u, v));
  }
  const TableSensorModel m(fitter.fit());
  // Cell centres well inside each region.
  EXPECT_NEAR(m.detectionProbability(1.5, 0.0), 0.8, 0.05);
  EXPECT_NEAR(m.detectionProbability(3.5, 1.5), 0.05, 0.03);
  EXPECT_NEAR(m.detectionProbability(-0.5, -1.5), 0.05, 0.03);
  EXPECT_NEAR(m.outsideProbability(), 0.05, 0.01);
}

TEST(TableModelFitter, SparseCellsFallBackTowardsTheOutsideLevel)
{
  TableFitParams p;
  p.smoothing_sigma_cells = 0.0;
  p.prior_strength = 2.0;
  TableModelFitter fitter(p);
  // Only one sample, seen, at antenna-frame (1.05, 0.05); many outside samples, never seen.
  fitter.add(TPose2D(0, 0, 0), 1.05, 0.05, true);
  for (int i = 0; i < 100; ++i) fitter.add(TPose2D(0, 0, 0), 20.0, 0.0, false);
  const SensorTable t = fitter.fit();
  EXPECT_DOUBLE_EQ(t.p_outside, p.p_min);
  const TableSensorModel m(t);
  // (1 + 2 * p_min) / (1 + 2): pulled far below 1 by the prior.
  EXPECT_NEAR(m.detectionProbability(1.05, 0.05), (1.0 + 2 * p.p_min) / 3.0, 1e-9);
  // A cell without any sample sits at the outside level.
  EXPECT_NEAR(m.detectionProbability(3.05, 1.05), p.p_min, 1e-9);
}

TEST(TableModelFitter, WritesAFileThatLoadsBack)
{
  TableFitParams p;
  TableModelFitter fitter(p);
  for (int i = 0; i < 50; ++i) fitter.add(TPose2D(0, 0, 0), 1.0 + 0.01 * i, 0.0, i % 2 == 0);
  const SensorTable t = fitter.fit();
  const std::string path = testing::TempDir() + "/fitted.yaml";
  writeTableSensorModel(t, path, "unit test");
  const SensorModelPtr m = loadSensorModel(path);
  EXPECT_NEAR(m->detectionProbability(1.2, 0.0), TableSensorModel(t).detectionProbability(1.2, 0.0),
              1e-4);
}

TEST(TableModelFitter, NoSampleInsideIsAnError)
{
  TableModelFitter fitter(TableFitParams{});
  fitter.add(TPose2D(0, 0, 0), 50.0, 0.0, true);
  EXPECT_THROW(fitter.fit(), std::runtime_error);
}
