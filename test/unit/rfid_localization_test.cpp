// The whole chain on simulated passes over many seeds, with the truth model (not the
// filter's) generating the reads: loose bounds that a broken chain cannot meet.
#include "rfid_stereo_nav/core/sim/rfid_experiment.h"

#include <gtest/gtest.h>

using namespace rfid_stereo_nav::core;

namespace
{

struct Figures
{
  double median_error_m, median_area_m2, coverage;
};

Figures run(const std::string& model_file, bool negative, double alpha_deg, int seeds)
{
  const SensorModelPtr model = loadSensorModel(std::string(RSN_SOURCE_DIR) + "/" + model_file);
  const RfidTruthModel truth{RfidTruthParams{}};
  const PassScenario scenario = passWithAlpha(alpha_deg);
  TrackerParams params;
  params.use_negative_information = negative;
  std::vector<double> errors, areas;
  int covered = 0;
  for (int s = 0; s < seeds; ++s) {
    const PassScore score = scorePass(simulatePass(scenario, truth, 500 + s), params, model);
    EXPECT_TRUE(score.detected) << "seed " << 500 + s;
    errors.push_back(score.error_m);
    areas.push_back(score.area_m2);
    covered += score.covered;
  }
  return {median(errors), median(areas), double(covered) / seeds};
}

}  // namespace

TEST(RfidLocalization, TableModelLocalizesTheChairTag)
{
  const Figures f = run("launch/config/sensor_model_table.yaml", true, 30.0, 20);
  // A prior over the 4 x 4 m grid has a median error near 1.5 m and a 90% area near 14 m^2.
  EXPECT_LT(f.median_error_m, 0.25);
  EXPECT_LT(f.median_area_m2, 0.2);
  EXPECT_GT(f.coverage, 0.25);
}

TEST(RfidLocalization, PapersConfigurationNarrowsTheTagDown)
{
  // The paper's simplified model, detections only: coarse but far better than the prior.
  const Figures f = run("launch/config/sensor_model_simplified.yaml", false, 30.0, 20);
  EXPECT_LT(f.median_error_m, 1.0);
  EXPECT_LT(f.median_area_m2, 4.0);
}

TEST(RfidLocalization, MedianHelpers)
{
  EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0, 2.0, 3.0}), 2.5);
  EXPECT_DOUBLE_EQ(quantile({0.0, 10.0}, 0.9), 9.0);
  EXPECT_TRUE(std::isnan(median({})));
}
