// Benchmarks of the tag posterior (scripts/bench rfid).
//
// BM_Update/<model>       one Bayes update of a 100 x 100 grid (4 m at 4 cm) as TagPosterior does
// it BM_NaiveUpdate/<model>  the same update written the obvious way: every cell through the MRPT
//                         accessors, the model's probability, a log, and a normalisation pass
// BM_Summarize/<model>    estimate, covariance and 90% region of a 100 x 100 grid
// BM_TrackerSecond        one second of a 10 Hz reader with 200 tags in view of both antennas
//                         (every tag updated every cycle) plus two estimates() calls (2 Hz)

#include "rfid_stereo_nav/core/rfid/simplified_sensor_model.h"
#include "rfid_stereo_nav/core/rfid/tag_tracker.h"
#include "rfid_stereo_nav/core/sim/rfid_truth_model.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>

using namespace rfid_stereo_nav::core;
using mrpt::math::TPose2D;

namespace
{

SensorModelPtr modelFor(int which)
{
  if (which == 0) return std::make_shared<SimplifiedSensorModel>(SimplifiedSensorModelParams{});
  return loadSensorModel(std::string(RSN_SOURCE_DIR) + "/launch/config/sensor_model_table.yaml");
}

/// Antenna poses near the grid, so that every update touches a good part of it.
std::vector<TPose2D> poses(std::size_t n)
{
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> x(-0.5, 0.5), a(-0.4, 0.4);
  std::vector<TPose2D> out;
  for (std::size_t i = 0; i < n; ++i) out.emplace_back(x(rng), x(rng), a(rng));
  return out;
}

void BM_Update(benchmark::State& state)
{
  const SensorModelPtr model = modelFor(static_cast<int>(state.range(0)));
  PosteriorParams params;
  params.max_size_m = params.initial_size_m;  // a fixed 100 x 100 grid
  const std::vector<TPose2D> ps = poses(1024);
  auto fresh = [&] {
    return TagPosterior(params, AntennaObservation{TPose2D(0, 0, 0), model, true});
  };
  TagPosterior post = fresh();
  std::size_t i = 0;
  for (auto _ : state) {
    if (i % 2000 == 1999) {
      // Keep the posterior in its normal regime (history within bounds).
      state.PauseTiming();
      post = fresh();
      state.ResumeTiming();
    }
    post.update(AntennaObservation{ps[i % ps.size()], model, (i % 3) != 0});
    ++i;
  }
  benchmark::DoNotOptimize(post.grid().cellByIndex(0, 0));
  state.SetLabel(model->describe().substr(0, 10));
}

void BM_NaiveUpdate(benchmark::State& state)
{
  const SensorModelPtr model = modelFor(static_cast<int>(state.range(0)));
  LogGrid grid(-2.0, 2.0, -2.0, 2.0, 0.04);
  const float zero = 0.0f;
  grid.fill(zero);
  const std::vector<TPose2D> ps = poses(1024);
  std::size_t i = 0;
  for (auto _ : state) {
    const TPose2D& a = ps[i % ps.size()];
    const bool seen = (i % 3) != 0;
    const double c = std::cos(a.phi), s = std::sin(a.phi);
    for (std::size_t cy = 0; cy < grid.getSizeY(); ++cy) {
      for (std::size_t cx = 0; cx < grid.getSizeX(); ++cx) {
        const double dx = grid.idx2x(static_cast<int>(cx)) - a.x;
        const double dy = grid.idx2y(static_cast<int>(cy)) - a.y;
        const double p = model->detectionProbability(c * dx + s * dy, -s * dx + c * dy);
        *grid.cellByIndex(static_cast<unsigned>(cx), static_cast<unsigned>(cy)) +=
            static_cast<float>(std::log(seen ? p : 1.0 - p));
      }
    }
    float max_value = -1e30f;
    for (std::size_t cy = 0; cy < grid.getSizeY(); ++cy) {
      for (std::size_t cx = 0; cx < grid.getSizeX(); ++cx) {
        max_value = std::max(
            max_value, *grid.cellByIndex(static_cast<unsigned>(cx), static_cast<unsigned>(cy)));
      }
    }
    for (std::size_t cy = 0; cy < grid.getSizeY(); ++cy) {
      for (std::size_t cx = 0; cx < grid.getSizeX(); ++cx) {
        *grid.cellByIndex(static_cast<unsigned>(cx), static_cast<unsigned>(cy)) -= max_value;
      }
    }
    ++i;
  }
  benchmark::DoNotOptimize(grid.cellByIndex(0, 0));
  state.SetLabel(model->describe().substr(0, 10));
}

void BM_Summarize(benchmark::State& state)
{
  const SensorModelPtr model = modelFor(static_cast<int>(state.range(0)));
  PosteriorParams params;
  params.max_size_m = params.initial_size_m;
  TagPosterior post(params, AntennaObservation{TPose2D(0, 0, 0), model, true});
  const std::vector<TPose2D> ps = poses(200);
  for (std::size_t i = 0; i < ps.size(); ++i) post.update({ps[i], model, (i % 3) != 0});
  for (auto _ : state) benchmark::DoNotOptimize(post.summarize());
  state.SetLabel(model->describe().substr(0, 10));
}

void BM_TrackerSecond(benchmark::State& state)
{
  const SensorModelPtr model = modelFor(static_cast<int>(state.range(0)));
  const int n_tags = 200;
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> ux(0.5, 4.0), uy(-3.0, 3.0);
  // A robot at the origin with antennas 45 deg left and right; 200 tags in front of it where
  // the antennas reach, reads drawn from the truth model: every tag is updated every cycle.
  const std::vector<CycleAntenna> antennas{CycleAntenna{0, TPose2D(0.25, 0.1, M_PI / 4)},
                                           CycleAntenna{1, TPose2D(0.25, -0.1, -M_PI / 4)}};
  const RfidTruthModel truth{RfidTruthParams{}};
  std::vector<TruthTag> tags;
  for (int k = 0; k < n_tags; ++k) {
    tags.push_back(truth.makeTag("tag_" + std::to_string(k), ux(rng), uy(rng), rng));
  }
  auto cycle = [&](double t) {
    InventoryCycle c;
    c.stamp_s = t;
    c.antennas = antennas;
    for (TruthTag& tag : tags) {
      truth.advanceCycle(tag, rng);
      for (const CycleAntenna& a : antennas) {
        // Every tag is read at least once, so that all 200 are tracked.
        if (truth.sample(tag, a.pose_in_map, rng) || t < 0.15) {
          TagRead r;
          r.tag_id = tag.id;
          r.antenna = a.antenna;
          c.reads.push_back(r);
        }
      }
    }
    return c;
  };
  TagTracker tracker(TrackerParams{}, {{0, model}, {1, model}});
  double t = 0.0;
  std::vector<InventoryCycle> warmup;
  for (int k = 0; k < 50; ++k) tracker.process(cycle(t += 0.1));
  std::vector<InventoryCycle> second;
  for (int k = 0; k < 10; ++k) second.push_back(cycle(0.0));
  for (auto _ : state) {
    for (InventoryCycle& c : second) {
      c.stamp_s = (t += 0.1);
      tracker.process(c);
    }
    // The nodelet publishes at 2 Hz.
    benchmark::DoNotOptimize(tracker.estimates(t - 0.5));
    benchmark::DoNotOptimize(tracker.estimates(t));
  }
  state.counters["tracked_tags"] = static_cast<double>(tracker.trackedCount());
  double cells = 0.0;
  for (const TagEstimate& e : tracker.estimates(t)) {
    const LogGrid& g = tracker.posterior(e.tag_id)->grid();
    cells += static_cast<double>(g.getSizeX() * g.getSizeY());
  }
  state.counters["mean_grid_cells"] = cells / static_cast<double>(tracker.trackedCount());
  state.SetLabel(model->describe().substr(0, 10));
}

}  // namespace

BENCHMARK(BM_Update)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NaiveUpdate)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Summarize)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrackerSecond)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
