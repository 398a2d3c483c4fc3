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
  /// whole in the level camera's image from about 2.5 m.
  double near_m = 2.3, far_m = 5.5;
  double half_width_m = 0.6;  ///< to either side of the heading [m]

  /// Throws ConfigError unless 0 <= near_m < far_m and half_width_m > 0.
  void validate() const;
};

/**
 * @p tag_id with @p description (its memory) to be looked for in the rectangle ahead of the
 * robot at (@p x_m, @p y_m) heading @p yaw_rad (base_link in the map): region_map its four corners, the "posterior" a Gaussian
 * with the rectangle's centre and spread, so that the pipeline's gate takes whoever is in it.
 */
TrackedTag searchAhead(const std::string& tag_id, const TagDescription& description,
                       double x_m, double y_m, double yaw_rad, const SearchRegionParams& params);

}  // namespace rfid_stereo_nav::core
