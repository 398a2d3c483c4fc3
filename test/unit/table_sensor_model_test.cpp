#include "rfid_stereo_nav/core/rfid/table_sensor_model.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace rfid_stereo_nav::core;

namespace
{

/// A 4 x 2 table of 0.5 m cells from (0, -0.5) with distinct values.
SensorTable smallTable()
{
  SensorTable t;
  t.x_min_m = 0.0;
  t.y_min_m = -0.5;
  t.cell_size_m = 0.5;
  t.size_x = 4;
  t.size_y = 2;
  t.p_seen = {0.2, 0.4, 0.6, 0.8, 0.3, 0.5, 0.7, 0.9};
  t.p_outside = 0.1;
  return t;
}

}  // namespace

TEST(TableSensorModel, LooksUpTheCellHoldingThePoint)
{
  const TableSensorModel m(smallTable());
  EXPECT_DOUBLE_EQ(m.detectionProbability(0.1, -0.4), 0.2);
  EXPECT_DOUBLE_EQ(m.detectionProbability(1.9, -0.1), 0.8);
  EXPECT_DOUBLE_EQ(m.detectionProbability(1.2, 0.3), 0.7);
  EXPECT_DOUBLE_EQ(m.detectionProbability(2.1, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(m.detectionProbability(-0.1, 0.0), 0.1);
}

TEST(TableSensorModel, MajorAreaIsWhereReadsAreLikely)
{
  const TableSensorModel m(smallTable());
  const AntennaBox a = m.majorArea();
  // Cells >= 0.45 (half of 0.9): x index 1..3 -> [0.5, 2.0]; both rows -> [-0.5, 0.5].
  EXPECT_DOUBLE_EQ(a.x_min_m, 0.5);
  EXPECT_DOUBLE_EQ(a.x_max_m, 2.0);
  EXPECT_DOUBLE_EQ(a.y_min_m, -0.5);
  EXPECT_DOUBLE_EQ(a.y_max_m, 0.5);
}

TEST(TableSensorModel, RasterAgreesWithPerCellReference)
{
  const TableSensorModel m(smallTable());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-1.5, 1.5), ang(-M_PI, M_PI);
  for (int k = 0; k < 40; ++k) {
    LogGrid g(-2.0, 2.0, -2.0, 2.0, 0.04);
    const float zero = 0.0f;
    g.fill(zero);
    const mrpt::math::TPose2D a(pos(rng), pos(rng), ang(rng));
    const bool seen = k % 2 == 1;
    m.addLogLikelihoodRatio(a, seen, g);
    const double c = std::cos(a.phi), s = std::sin(a.phi);
    for (std::size_t cy = 0; cy < g.getSizeY(); ++cy) {
      for (std::size_t cx = 0; cx < g.getSizeX(); ++cx) {
        const double dx = g.idx2x(cx) - a.x, dy = g.idx2y(cy) - a.y;
        const double p = m.detectionProbability(c * dx + s * dy, -s * dx + c * dy);
        const double ref = seen ? std::log(p / 0.1) : std::log((1.0 - p) / 0.9);
        ASSERT_NEAR(*g.cellByIndex(cx, cy), ref, 1e-5) << "pose " << k;
      }
    }
  }
}

TEST(TableSensorModel, InvalidTablesAreRefused)
{
  SensorTable t = smallTable();
  t.p_seen.pop_back();
  EXPECT_THROW(TableSensorModel{t}, ConfigError);
  t = smallTable();
  t.p_seen[3] = 0.0;
  EXPECT_THROW(TableSensorModel{t}, ConfigError);
  t = smallTable();
  t.cell_size_m = 0.0;
  EXPECT_THROW(TableSensorModel{t}, ConfigError);
}

TEST(TableSensorModel, LoadsFromYamlAndNamesBadKeys)
{
  const std::string ok =
      "type: table\nx_min_m: 0\ny_min_m: 0\ncell_size_m: 1\nsize_x: 2\nsize_y: 1\n"
      "p_outside: 0.1\np_seen: [0.5, 0.6]";
  const SensorModelPtr m = loadSensorModel(YamlParams(YAML::Load(ok), "t.yaml"));
  EXPECT_DOUBLE_EQ(m->detectionProbability(1.5, 0.5), 0.6);
  try {
    loadSensorModel(YamlParams(YAML::Load(ok + "\nsize: 3"), "t.yaml"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'size'"), std::string::npos);
  }
  try {
    loadSensorModel(YamlParams(YAML::Load("type: table\nx_min_m: 0\ny_min_m: 0\ncell_size_m: 1\n"
                                          "size_x: 2\nsize_y: 1\np_outside: 0.1\n"
                                          "p_seen: [0.5, oops]"),
                               "t.yaml"));
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'p_seen[1]'"), std::string::npos) << e.what();
  }
}
