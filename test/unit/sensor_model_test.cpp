// The paper's simplified model, its raster update against a per-cell reference, and loading.
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/rfid/simplified_sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace rfid_stereo_nav::core;

namespace
{

/// log-ratio the model should add at every cell centre, computed cell by cell.
double referenceLogRatio(const SensorModel& m, const mrpt::math::TPose2D& a, double x, double y,
                         bool seen)
{
  const double c = std::cos(a.phi), s = std::sin(a.phi);
  const double u = c * (x - a.x) + s * (y - a.y), v = -s * (x - a.x) + c * (y - a.y);
  const double p = m.detectionProbability(u, v), po = m.outsideProbability();
  return seen ? std::log(p / po) : std::log((1.0 - p) / (1.0 - po));
}

}  // namespace

TEST(SimplifiedSensorModel, PaperValuesInsideAndOutside)
{
  const SimplifiedSensorModel m{SimplifiedSensorModelParams{}};
  EXPECT_DOUBLE_EQ(m.detectionProbability(2.0, 0.0), 0.9);
  EXPECT_DOUBLE_EQ(m.detectionProbability(3.9, 0.89), 0.9);
  EXPECT_DOUBLE_EQ(m.detectionProbability(4.1, 0.0), 0.5);
  EXPECT_DOUBLE_EQ(m.detectionProbability(2.0, 0.95), 0.5);
  EXPECT_DOUBLE_EQ(m.detectionProbability(-0.1, 0.0), 0.5);
}

TEST(SimplifiedSensorModel, AddsLogNinthsOverFifthsInsideOnly)
{
  const SimplifiedSensorModel m{SimplifiedSensorModelParams{}};
  LogGrid g(-1.0, 6.0, -2.0, 2.0, 0.1);
  const float zero = 0.0f;
  g.fill(zero);
  m.addLogLikelihoodRatio(mrpt::math::TPose2D(0.0, 0.0, 0.0), true, g);
  // Inside: log(0.9 / 0.5); outside: 0 (the constant factor cancels in the normalisation).
  EXPECT_NEAR(*g.cellByPos(2.05, 0.05), std::log(0.9 / 0.5), 1e-6);
  EXPECT_FLOAT_EQ(*g.cellByPos(5.05, 0.05), 0.0f);
  EXPECT_FLOAT_EQ(*g.cellByPos(2.05, 1.25), 0.0f);
  m.addLogLikelihoodRatio(mrpt::math::TPose2D(0.0, 0.0, 0.0), false, g);
  // A miss inside: log(0.1 / 0.5).
  EXPECT_NEAR(*g.cellByPos(2.05, 0.05), std::log(0.9 / 0.5) + std::log(0.1 / 0.5), 1e-6);
}

TEST(SimplifiedSensorModel, RasterAgreesWithPerCellReferenceAtAnyPose)
{
  const SimplifiedSensorModel m{SimplifiedSensorModelParams{0.2, 3.5, 1.4, 0.85, 0.3}};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), ang(-M_PI, M_PI);
  for (int k = 0; k < 40; ++k) {
    LogGrid g(-2.0, 2.0, -2.0, 2.0, 0.04);
    const float zero = 0.0f;
    g.fill(zero);
    const mrpt::math::TPose2D a(pos(rng), pos(rng), ang(rng));
    const bool seen = k % 2 == 0;
    m.addLogLikelihoodRatio(a, seen, g, 0.5f);
    for (std::size_t cy = 0; cy < g.getSizeY(); ++cy) {
      for (std::size_t cx = 0; cx < g.getSizeX(); ++cx) {
        const double ref = 0.5 * referenceLogRatio(m, a, g.idx2x(cx), g.idx2y(cy), seen);
        ASSERT_NEAR(*g.cellByIndex(cx, cy), ref, 1e-5)
            << "pose " << k << " cell " << cx << "," << cy;
      }
    }
  }
}

TEST(SimplifiedSensorModel, BadParametersAreRefused)
{
  SimplifiedSensorModelParams p;
  p.p_inside = 1.0;
  EXPECT_THROW(SimplifiedSensorModel{p}, ConfigError);
  p = SimplifiedSensorModelParams{};
  p.range_m = -1.0;
  EXPECT_THROW(SimplifiedSensorModel{p}, ConfigError);
}

TEST(LoadSensorModel, UnknownTypeAndTyposNameTheKey)
{
  const auto load = [](const std::string& text) {
    return loadSensorModel(YamlParams(YAML::Load(text), "m.yaml"));
  };
  EXPECT_NO_THROW(load("type: simplified\nrange_m: 3.0"));
  try {
    load("type: ellipse");
    FAIL() << "accepted an unknown type";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'type'"), std::string::npos) << e.what();
  }
  try {
    load("type: simplified\nrange: 3.0");
    FAIL() << "accepted a misspelt key";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'range'"), std::string::npos) << e.what();
  }
  try {
    load("type: simplified\np_inside: 1.5");
    FAIL() << "accepted p_inside > 1";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml"), std::string::npos) << e.what();
  }
}
