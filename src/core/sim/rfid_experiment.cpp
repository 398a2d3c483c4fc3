#include "rfid_stereo_nav/core/sim/rfid_experiment.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rfid_stereo_nav::core
{

PassScore scorePass(const RfidRecording& recording, const TrackerParams& params,
                    const SensorModelPtr& model)
{
  std::map<int, SensorModelPtr> models;
  for (std::size_t a = 0; a < recording.antenna_mounts.size(); ++a) {
    models[static_cast<int>(a)] = model;
  }
  TagTracker tracker(params, models);
  for (const RecordedCycle& c : recording.cycles) tracker.process(c.cycle);
  PassScore score;
  const TruthTag& truth = recording.tags.front();
  const double end_s = recording.cycles.empty() ? 0.0 : recording.cycles.back().cycle.stamp_s;
  for (const TagEstimate& e : tracker.estimates(end_s)) {
    if (e.tag_id != truth.id) continue;
    score.detected = true;
    score.error_m = std::hypot(e.x_m - truth.x_m, e.y_m - truth.y_m);
    score.area_m2 = e.posterior.credible_area_m2;
    score.updates = e.updates;
    const TagPosterior* post = tracker.posterior(e.tag_id);
    const float* cell = post->grid().cellByPos(truth.x_m, truth.y_m);
    if (cell) {
      const std::vector<std::uint8_t> mask = post->credibleMask(e.posterior);
      score.covered = mask[static_cast<std::size_t>(cell - post->grid().cellByIndex(0, 0))] != 0;
    }
  }
  return score;
}

double quantile(std::vector<double> values, double q)
{
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(values.size() - 1, lo + 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

double median(std::vector<double> values)
{
  return quantile(std::move(values), 0.5);
}

}  // namespace rfid_stereo_nav::core
