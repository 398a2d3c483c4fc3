// The simulated reads' truth model: its physics, and that it is NOT the filter's model.
#include "rfid_stereo_nav/core/sim/rfid_truth_model.h"
#include "rfid_stereo_nav/core/rfid/simplified_sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;

namespace
{

/// A tag facing the antenna at the origin (looking along +x), sensitivity 1, not faded.
TruthTag tagAt(double x, double y)
{
  TruthTag t;
  t.id = "t";
  t.x_m = x;
  t.y_m = y;
  t.facing_rad = std::atan2(-y, -x);
  return t;
}

}  // namespace

TEST(RfidTruthModel, FallsWithDistanceAndAngleOffTheAxis)
{
  const RfidTruthModel m{RfidTruthParams{}};
  const TPose2D antenna(0, 0, 0);
  EXPECT_GT(m.detectionProbability(tagAt(1.0, 0.0), antenna), 0.9);
  EXPECT_GT(m.detectionProbability(tagAt(2.0, 0.0), antenna),
            m.detectionProbability(tagAt(4.0, 0.0), antenna));
  EXPECT_LT(m.detectionProbability(tagAt(6.0, 0.0), antenna), 0.05);
  EXPECT_GT(m.detectionProbability(tagAt(2.0, 0.0), antenna),
            m.detectionProbability(tagAt(2.0, 1.2), antenna));
}

TEST(RfidTruthModel, ReadsBehindTheAntennaAndFades)
{
  const RfidTruthModel m{RfidTruthParams{}};
  const TPose2D antenna(0, 0, 0);
  TruthTag behind = tagAt(-0.4, 0.0);
  EXPECT_GT(m.detectionProbability(behind, antenna), 0.05);
  TruthTag ahead = tagAt(1.5, 0.0);
  const double clear = m.detectionProbability(ahead, antenna);
  ahead.faded = true;
  EXPECT_NEAR(m.detectionProbability(ahead, antenna), clear * RfidTruthParams{}.fade_factor, 1e-12);
}

TEST(RfidTruthModel, EdgeOnTagsHaveAShorterRange)
{
  const RfidTruthModel m{RfidTruthParams{}};
  TruthTag face_on = tagAt(3.6, 0.0);
  TruthTag edge_on = face_on;
  edge_on.facing_rad = M_PI / 2;
  EXPECT_GT(m.detectionProbability(face_on, TPose2D(0, 0, 0)),
            m.detectionProbability(edge_on, TPose2D(0, 0, 0)) + 0.3);
}

TEST(RfidTruthModel, DiffersFromThePapersSimplifiedModel)
{
  const RfidTruthModel truth{RfidTruthParams{}};
  const SimplifiedSensorModel filter{SimplifiedSensorModelParams{}};
  // Beside the antenna, inside the filter's rectangle: the filter says 0.9, the lobe ~0.
  EXPECT_DOUBLE_EQ(filter.detectionProbability(0.3, 0.8), 0.9);
  EXPECT_LT(truth.detectionProbability(tagAt(0.3, 0.8), TPose2D(0, 0, 0)), 0.1);
  // Far outside the rectangle the filter says 0.5; reads there are rare.
  EXPECT_DOUBLE_EQ(filter.detectionProbability(5.0, 3.0), 0.5);
  EXPECT_LT(truth.detectionProbability(tagAt(5.0, 3.0), TPose2D(0, 0, 0)), 0.05);
}

TEST(RfidTruthModel, FadesComeInBursts)
{
  const RfidTruthModel m{RfidTruthParams{}};
  std::mt19937_64 rng(2);
  TruthTag t = tagAt(1.0, 0.0);
  int faded = 0, runs = 0;
  bool previous = false;
  for (int i = 0; i < 200000; ++i) {
    m.advanceCycle(t, rng);
    faded += t.faded;
    runs += t.faded && !previous;
    previous = t.faded;
  }
  const RfidTruthParams p;
  // Stationary share enter / (enter + exit); mean burst length 1 / exit.
  EXPECT_NEAR(faded / 200000.0, p.fade_enter_p / (p.fade_enter_p + p.fade_exit_p), 0.01);
  EXPECT_NEAR(static_cast<double>(faded) / runs, 1.0 / p.fade_exit_p, 0.3);
}
