// The tracker's handling of whole cycles: misses, lifecycle, capacity, and every kind of bad
// input (counted, never applied, never corrupting a posterior).
#include "rfid_stereo_nav/core/rfid/tag_tracker.h"
#include "rfid_stereo_nav/core/common/yaml_params.h"
#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/rfid/simplified_sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;

namespace
{

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::map<int, SensorModelPtr> twoAntennas()
{
  const auto m = std::make_shared<SimplifiedSensorModel>(SimplifiedSensorModelParams{});
  return {{0, m}, {1, m}};
}

InventoryCycle cycle(double t, double x, std::vector<TagRead> reads)
{
  InventoryCycle c;
  c.stamp_s = t;
  c.antennas = {CycleAntenna{0, TPose2D(x, 0.1, 0.8)}, CycleAntenna{1, TPose2D(x, -0.1, -0.8)}};
  c.reads = std::move(reads);
  return c;
}

TagRead read(const std::string& id, int antenna)
{
  TagRead r;
  r.tag_id = id;
  r.antenna = antenna;
  return r;
}

/// A short drive with tag "a" seen by antenna 0 for a while.
std::vector<InventoryCycle> drive()
{
  std::vector<InventoryCycle> cycles;
  for (int k = 0; k < 40; ++k) {
    std::vector<TagRead> reads;
    if (k >= 5 && k < 25 && k % 4 != 0) reads.push_back(read("a", 0));
    cycles.push_back(cycle(1.0 + 0.1 * k, 0.03 * k, reads));
  }
  return cycles;
}

std::vector<float> posteriorOf(const TagTracker& t, const std::string& id)
{
  const TagPosterior* p = t.posterior(id);
  return p ? p->probabilities() : std::vector<float>{};
}

/// Runs drive() with @p bad inserted before cycle @p at; returns the final posterior of "a".
std::vector<float> withBadCycle(const InventoryCycle& bad, std::size_t at, InputCounters* counters)
{
  TagTracker t(TrackerParams{}, twoAntennas());
  const std::vector<InventoryCycle> cycles = drive();
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    if (i == at) t.process(bad);
    t.process(cycles[i]);
  }
  if (counters) *counters = t.counters();
  return posteriorOf(t, "a");
}

}  // namespace

TEST(TagTracker, CreatesAPosteriorOnTheFirstDetectionOnly)
{
  TagTracker t(TrackerParams{}, twoAntennas());
  t.process(cycle(1.0, 0.0, {}));
  EXPECT_EQ(t.trackedCount(), 0u);
  t.process(cycle(1.1, 0.0, {read("a", 1)}));
  ASSERT_EQ(t.trackedCount(), 1u);
  const std::vector<TagEstimate> e = t.estimates(1.1);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].tag_id, "a");
  EXPECT_EQ(e[0].detections, 1u);
  // Antenna 1 saw it; antenna 0's miss in the same cycle updates it too.
  EXPECT_EQ(e[0].updates, 2u);
  // The right-looking antenna saw it: the estimate is to the right.
  EXPECT_LT(e[0].y_m, 0.0);
}

TEST(TagTracker, TheFreeSpaceIsThePriorOfPosteriorsMadeAfterIt)
{
  // drive()'s tag "a" is read by the left antenna: without a prior it lies left (y > 0). A
  // wall at y = 0.2 keeps it from straying far beyond.
  TrackerParams params;
  params.posterior.outside_free_space_prior = 1e-3;
  TagTracker uniform(params, twoAntennas());
  TagTracker walled(params, twoAntennas());
  walled.setFreeSpace([](double, double y_m) { return y_m <= 0.2; });
  for (const InventoryCycle& c : drive()) {
    uniform.process(c);
    walled.process(c);
  }
  const std::vector<TagEstimate> u = uniform.estimates(5.0), w = walled.estimates(5.0);
  ASSERT_EQ(u.size(), 1u);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_GT(u[0].posterior.mean_y_m, 0.4);
  EXPECT_LT(w[0].posterior.mean_y_m, 0.2);
}

TEST(TagTracker, MissesUpdateOnlyWithNegativeInformation)
{
  for (const bool negative : {true, false}) {
    TrackerParams p;
    p.use_negative_information = negative;
    TagTracker t(p, twoAntennas());
    t.process(cycle(1.0, 0.0, {read("a", 0)}));
    const std::size_t after_first = t.estimates(1.0)[0].updates;
    for (int k = 1; k <= 5; ++k) t.process(cycle(1.0 + 0.1 * k, 0.05 * k, {}));
    const std::size_t after_misses = t.estimates(1.5)[0].updates;
    if (negative) {
      EXPECT_EQ(after_misses, after_first + 10u);
    } else {
      EXPECT_EQ(after_misses, after_first);
    }
  }
}

TEST(TagTracker, BadStampsAreDroppedWithoutTouchingThePosterior)
{
  const std::vector<float> clean = withBadCycle(InventoryCycle{}, 1000, nullptr);
  InputCounters c;
  EXPECT_EQ(withBadCycle(cycle(kNaN, 0.3, {read("a", 0)}), 10, &c), clean);
  EXPECT_EQ(c.cycles_bad_stamp, 1u);
  EXPECT_EQ(withBadCycle(cycle(0.5, 0.3, {read("a", 0)}), 10, &c), clean);
  EXPECT_EQ(c.cycles_stamp_backwards, 1u);
  EXPECT_EQ(c.cycles_accepted, 40u);
}

TEST(TagTracker, NonFinitePosesSilenceTheAntennaOnly)
{
  TagTracker t(TrackerParams{}, twoAntennas());
  InventoryCycle c = cycle(1.0, 0.0, {read("a", 0), read("b", 1)});
  c.antennas[1].pose_in_map.x = kNaN;
  std::vector<std::string> problems;
  t.process(c, &problems);
  EXPECT_EQ(t.counters().antennas_bad_pose, 1u);
  EXPECT_EQ(t.counters().reads_unknown_antenna, 1u);
  EXPECT_NE(t.posterior("a"), nullptr);
  EXPECT_EQ(t.posterior("b"), nullptr);
  EXPECT_EQ(problems.size(), 2u);
  for (const float v : posteriorOf(t, "a")) ASSERT_TRUE(std::isfinite(v));
}

TEST(TagTracker, UnknownAntennasAreCountedAndIgnored)
{
  TagTracker t(TrackerParams{}, twoAntennas());
  InventoryCycle c = cycle(1.0, 0.0, {read("a", 7)});
  c.antennas.push_back(CycleAntenna{7, TPose2D(0, 0, 0)});
  t.process(c);
  EXPECT_EQ(t.counters().antennas_unknown, 1u);
  EXPECT_EQ(t.counters().reads_unknown_antenna, 1u);
  EXPECT_EQ(t.trackedCount(), 0u);
}

TEST(TagTracker, NonFiniteRssiIsIgnoredButTheReadCounts)
{
  TagTracker t(TrackerParams{}, twoAntennas());
  TagRead r = read("a", 0);
  r.rssi_valid = true;
  r.rssi_dbm = std::numeric_limits<double>::infinity();
  t.process(cycle(1.0, 0.0, {r}));
  EXPECT_EQ(t.counters().reads_bad_rssi, 1u);
  EXPECT_EQ(t.trackedCount(), 1u);
}

TEST(TagTracker, EmptyTagIdsAreDropped)
{
  TagTracker t(TrackerParams{}, twoAntennas());
  t.process(cycle(1.0, 0.0, {read("", 0)}));
  EXPECT_EQ(t.counters().reads_empty_id, 1u);
  EXPECT_EQ(t.trackedCount(), 0u);
}

TEST(TagTracker, TagMemoryIsDecodedAndABadChecksumIsCounted)
{
  TagDescription chair;
  chair.kind = TagKind::kObstacle;
  chair.object_class = ObjectClass::kChair;
  chair.label = "chair";
  const auto bytes = encodeTagMemory(chair);
  TagRead good = read("a", 0);
  good.memory.assign(bytes.begin(), bytes.end());
  TagRead bad = read("b", 0);
  bad.memory = good.memory;
  bad.memory[20] ^= 0x01;

  TagTracker t(TrackerParams{}, twoAntennas());
  t.process(cycle(1.0, 0.0, {good, bad}));
  EXPECT_EQ(t.counters().reads_bad_memory, 1u);
  const std::vector<TagEstimate> e = t.estimates(1.0);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_TRUE(e[0].has_description);
  EXPECT_EQ(e[0].description.object_class, ObjectClass::kChair);
  EXPECT_FALSE(e[1].has_description);
  EXPECT_EQ(e[1].memory_status, TagMemoryStatus::kBadChecksum);
  // The bad memory does not cost the detection.
  EXPECT_EQ(e[1].detections, 1u);
}

TEST(TagTracker, LostConvergedAndTracking)
{
  TrackerParams p;
  p.lost_timeout_s = 2.0;
  p.converged_area_m2 = 50.0;  // any posterior: converged
  TagTracker t(p, twoAntennas());
  t.process(cycle(1.0, 0.0, {read("a", 0)}));
  EXPECT_EQ(t.estimates(1.5)[0].state, TagState::kConverged);
  EXPECT_EQ(t.estimates(3.5)[0].state, TagState::kLost);
  p.converged_area_m2 = 1e-6;
  TagTracker t2(p, twoAntennas());
  t2.process(cycle(1.0, 0.0, {read("a", 0)}));
  EXPECT_EQ(t2.estimates(1.5)[0].state, TagState::kTracking);
}

TEST(TagTracker, CapacityEvictsTheLongestLostOrRefuses)
{
  TrackerParams p;
  p.max_tracked_tags = 2;
  p.lost_timeout_s = 1.0;
  TagTracker t(p, twoAntennas());
  t.process(cycle(1.0, 0.0, {read("a", 0), read("b", 0)}));
  t.process(cycle(1.2, 0.0, {read("c", 0)}));
  EXPECT_EQ(t.counters().tags_refused_capacity, 1u);
  EXPECT_EQ(t.posterior("c"), nullptr);
  t.process(cycle(1.5, 0.0, {read("b", 0)}));
  t.process(cycle(3.0, 0.0, {read("c", 0)}));  // "a" unseen since 1.0 s: lost, evicted
  EXPECT_EQ(t.counters().tags_evicted, 1u);
  EXPECT_EQ(t.posterior("a"), nullptr);
  EXPECT_NE(t.posterior("b"), nullptr);
  EXPECT_NE(t.posterior("c"), nullptr);
}

TEST(TagTracker, PreDetectionHistoryAppliesEarlierCyclesAsMisses)
{
  TrackerParams p;
  p.pre_detection_history_s = 1.0;
  TagTracker with(p, twoAntennas());
  TagTracker without(TrackerParams{}, twoAntennas());
  for (TagTracker* t : {&with, &without}) {
    for (int k = 0; k < 20; ++k) t->process(cycle(1.0 + 0.1 * k, 0.05 * k, {}));
    t->process(cycle(3.0, 1.0, {read("a", 0)}));
  }
  // Cycles within 1 s before the detection (stamps 2.0..2.9): 10 cycles x 2 antennas.
  EXPECT_EQ(with.estimates(3.0)[0].updates, without.estimates(3.0)[0].updates + 20u);
}

TEST(TagTracker, NeedsAModelPerAntenna)
{
  EXPECT_THROW(TagTracker(TrackerParams{}, {}), ConfigError);
  EXPECT_THROW(TagTracker(TrackerParams{}, {{0, nullptr}}), ConfigError);
}

TEST(TagTracker, RegisteredTagsGetTheirDescriptionUntilTheirMemoryIsRead)
{
  TagDescription table;
  table.kind = TagKind::kObstacle;
  table.object_class = ObjectClass::kTable;
  table.label = "desk";
  TagRegistry registry;
  registry.add("0A0B", table);
  TagTracker t(TrackerParams{}, twoAntennas());
  t.setRegistry(registry);
  t.process(cycle(1.0, 0.0, {read("0a0b", 0), read("0C0D", 0)}));
  const auto byId = [&](double now, const std::string& id) {
    for (const TagEstimate& e : t.estimates(now)) {
      if (e.tag_id == id) return e;
    }
    ADD_FAILURE() << "no estimate of " << id;
    return TagEstimate{};
  };
  // The registry matches ids whatever their case.
  const TagEstimate registered = byId(1.0, "0a0b");
  EXPECT_TRUE(registered.has_description);
  EXPECT_TRUE(registered.description_from_registry);
  EXPECT_EQ(registered.description.label, "desk");
  EXPECT_FALSE(byId(1.0, "0C0D").has_description);
  TagDescription chair;
  chair.object_class = ObjectClass::kChair;
  const auto bytes = encodeTagMemory(chair);
  TagRead with_memory = read("0a0b", 0);
  with_memory.memory.assign(bytes.begin(), bytes.end());
  t.process(cycle(1.1, 0.0, {with_memory}));
  const TagEstimate from_memory = byId(1.1, "0a0b");
  EXPECT_FALSE(from_memory.description_from_registry);
  EXPECT_EQ(from_memory.description.object_class, ObjectClass::kChair);
}

TEST(TagTracker, StereoPositionsRefineThePosteriorAtMostOncePerInterval)
{
  TagTracker t(TrackerParams{}, twoAntennas());
  for (const InventoryCycle& c : drive()) t.process(c);
  const double area_before = t.estimates(5.0).front().posterior.credible_area_m2;
  const TagEstimate rfid_only = t.estimates(5.0).front();
  PositionMeasurement z;
  z.x_m = rfid_only.posterior.mean_x_m + 0.1;
  z.y_m = rfid_only.posterior.mean_y_m;
  z.cov_xx_m2 = z.cov_yy_m2 = 0.04 * 0.04;
  EXPECT_TRUE(t.applyPosition("a", z, 5.0));
  // The next frame's measurement, 0.1 s later: correlated with this one, not applied.
  EXPECT_FALSE(t.applyPosition("a", z, 5.1));
  const TagEstimate e = t.estimates(5.2).front();
  EXPECT_LT(e.posterior.credible_area_m2, 0.2 * area_before);
  // Pulled to the measurement, the RFID posterior still weighing in.
  EXPECT_NEAR(e.posterior.mean_x_m, z.x_m, 0.05);
  EXPECT_GT(e.posterior.mean_x_m, rfid_only.posterior.mean_x_m + 0.05);
  EXPECT_EQ(e.updates, rfid_only.updates + 1);
  EXPECT_EQ(t.counters().positions_applied, 1u);
  EXPECT_TRUE(t.applyPosition("a", z, 6.1));
  // Unknown tags and bad measurements are counted, never applied.
  EXPECT_FALSE(t.applyPosition("nobody", z, 7.0));
  z.cov_xx_m2 = -1.0;
  const std::vector<float> before = posteriorOf(t, "a");
  std::vector<std::string> problems;
  EXPECT_FALSE(t.applyPosition("a", z, 9.0, &problems));
  EXPECT_EQ(posteriorOf(t, "a"), before);
  EXPECT_EQ(t.counters().positions_rejected, 2u);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("tag a"), std::string::npos);
}
