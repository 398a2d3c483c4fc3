// Runs a simulated recording through the tag tracker and scores the result against the truth.
#pragma once

#include "rfid_stereo_nav/core/sim/rfid_pass.h"

namespace rfid_stereo_nav::core
{

/// Score of one tag after a whole recording.
struct PassScore
{
  bool detected = false;  ///< the tag was tracked at all
  double error_m = 0.0;   ///< distance of the reported position from the truth [m]
  double area_m2 = 0.0;   ///< credible region [m^2]
  bool covered = false;   ///< the truth lies inside the credible region
  std::size_t updates = 0;
};

/// Feeds every cycle of @p recording to a tracker with @p params and one @p model for every
/// antenna, then scores the first truth tag.
PassScore scorePass(const RfidRecording& recording, const TrackerParams& params,
                    const SensorModelPtr& model);

/// Median of @p values (copied); NaN when empty.
double median(std::vector<double> values);
/// The @p q quantile (0..1) by linear interpolation; NaN when empty.
double quantile(std::vector<double> values, double q);

}  // namespace rfid_stereo_nav::core
