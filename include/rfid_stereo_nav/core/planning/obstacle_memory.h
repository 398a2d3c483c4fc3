// The standing obstacles the robot avoids (paper section 5): each from its tag's Bayes
// posterior once that has narrowed, or from a stereo measurement, as a circle R = r + r_err
// and the box its footprint (from the tag's memory) can lie in, grown by r_err too; kept until
// it is not re-estimated for obstacle_timeout_s. Map frame [m, rad]; times [s] on any one
// clock. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/planning/avoidance_geometry.h"
#include "rfid_stereo_nav/core/planning/footprint_box.h"
#include "rfid_stereo_nav/core/planning/navigator_config.h"
#include "rfid_stereo_nav/core/planning/position_estimate.h"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// An obstacle's size as its tag's memory gives it [m].
struct ObstacleSize
{
  double radius_m = 0.0;       ///< circumscribed radius r of the footprint
  double half_length_m = 0.0;  ///< half the footprint's sides (0: unknown, the circle alone)
  double half_width_m = 0.0;

  double halfNarrowerSideM() const { return std::min(half_length_m, half_width_m); }
};

/// The size in @p memory (footprint_length_m, footprint_width_m, radius_m).
ObstacleSize sizeFromMemory(const TagDescription& memory);

class ObstacleMemory
{
 public:
  /// Reads @p config's obstacle_timeout_s, max_obstacle_area_m2 and max_obstacle_error_m;
  /// @p strips: the corridors the obstacles stand in. Throws ConfigError for a bad @p config.
  ObstacleMemory(const NavigatorConfig& config, std::vector<CorridorStrip> strips);

  /**
   * Tag @p tag_id's posterior at @p time_s: mean and covariance @p e, 90 % credible area
   * @p area90_m2 [m^2], @p size from the tag's memory. A posterior with a larger area than
   * max_obstacle_area_m2 or a larger r_err than max_obstacle_error_m makes the obstacle
   * unknown (forgotten). A mean nearer a wall than half the footprint's narrower side, or
   * beyond one, is moved to that distance inside the corridor, its r_err kept. The footprint's
   * box holds every orientation at which it stands inside the corridors
   * (footprintBetweenWalls). An obstacle stereo measured is only refreshed (its time), not
   * moved.
   */
  void onPosterior(const std::string& tag_id, const PositionEstimate& e, double area90_m2,
                   const ObstacleSize& size, double time_s);
  /**
   * Tag @p tag_id's obstacle measured by stereo (fused with its posterior) at @p time_s, its
   * yaw @p yaw_rad with standard deviation @p yaw_sigma_rad [rad]: replaces what was known of
   * it; later posteriors only refresh it. The footprint's box holds the orientations within
   * two standard deviations, or those the walls leave when that is tighter.
   */
  void onObstacleSeen(const std::string& tag_id, const PositionEstimate& e,
                      const ObstacleSize& size, double yaw_rad, double yaw_sigma_rad,
                      double time_s);

  /// The obstacles known at @p time_s (estimated within obstacle_timeout_s), by id; standing
  /// (velocity 0), position_error_m = r_err, box as above.
  std::vector<CircularObstacle> obstacles(double time_s) const;

 private:
  struct Known
  {
    CircularObstacle circle;
    double seen_s = 0.0;     // the latest estimate [s]
    bool by_stereo = false;  // measured by stereo: posteriors only refresh seen_s
  };

  double timeout_s_, max_area_m2_, max_error_m_;  // NavigatorConfig's, see the constructor
  std::vector<CorridorStrip> strips_;
  std::map<std::string, Known> known_;
};

}  // namespace rfid_stereo_nav::core
