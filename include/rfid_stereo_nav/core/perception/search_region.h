// Where to look for a tag whose posterior cannot say where it is now: a walking person's
// Bayes grid assumes a tag that stands still, so it lags and smears behind them. When such a
// tag is read, the camera searches the stretch of floor ahead of the robot instead. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/perception/perception_pipeline.h"

namespace rfid_stereo_nav::core
{

struct SearchRegionParams
{
  /// The region runs from near_m to far_m ahead of base_link along its heading [m]: people are
  /// whole in the level camera's image from about 2.5 m, nearer the detector takes them by
  /// depth and size (PersonDetectorParams::head_cut_max_range_m).
  double near_m = 0.9, far_m = 5.5;
  /// To either side of the heading [m]: the corridor's width, for a robot that turns while
  /// a walker comes along the corridor.
  double half_width_m = 1.2;
  /// A person tag read within this long is searched for ahead [s].
  double recent_s = 15.0;

  /// Throws ConfigError unless 0 <= near_m < far_m, half_width_m > 0 and recent_s > 0.
  void validate() const;
};

/**
 * @p tag_id with @p description (its memory) to be looked for in the rectangle ahead of the
 * robot at (@p x_m, @p y_m) heading @p yaw_rad (base_link in the map): region_map its four
 * corners (search_region set), the "posterior" a Gaussian with the rectangle's centre and
 * spread, so that the pipeline's gate takes whoever is in it.
 */
TrackedTag searchAhead(const std::string& tag_id, const TagDescription& description,
                       double x_m, double y_m, double yaw_rad, const SearchRegionParams& params);

}  // namespace rfid_stereo_nav::core
