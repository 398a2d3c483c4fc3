// Where to look for a tag whose posterior cannot say where it is now: a walking person's
// Bayes grid assumes a tag that stands still, so it lags and smears behind them. When such a
// tag is read, the camera searches the stretch of floor ahead of the robot instead. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/perception/perception_pipeline.h"

#include <optional>
#include <string>
#include <vector>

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
  /// Where people were surely looked for (surelySearched) keeps this far inside the region
  /// and the camera's view [m]: a body circle (0.25 m) the view's edge cuts, and what the
  /// detector misses there.
  double sure_margin_m = 0.4;

  /// Throws ConfigError unless 0 <= near_m < far_m, half_width_m > 0, recent_s > 0 and
  /// sure_margin_m >= 0.
  void validate() const;
};

/**
 * @p tag_id with @p description (its memory) to be looked for in the rectangle ahead of the
 * robot at (@p x_m, @p y_m) heading @p yaw_rad (base_link in the map): region_map its four
 * corners (search_region set), the "posterior" a Gaussian with the rectangle's centre and
 * spread, so that the pipeline's gate takes whoever is in it.
 */
TrackedTag searchAhead(const std::string& tag_id, const TagDescription& description, double x_m,
                       double y_m, double yaw_rad, const SearchRegionParams& params);

/// Where base_link is in the map [m, m, rad] (the perception tier does not use MRPT).
struct BaseInMap
{
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
};

/**
 * Where a frame that searched ahead of @p base (searchAhead's rectangle) surely looked for
 * people: the rectangle within the view of a level camera on base_link's axis seeing
 * @p half_view_rad to either side, shrunk by sure_margin_m all round. A convex polygon in the
 * map frame [m], counter-clockwise; empty when nothing is left. A walker predicted inside that
 * the frame did not find is not there.
 */
std::vector<Eigen::Vector2d> surelySearched(const BaseInMap& base, double half_view_rad,
                                            const SearchRegionParams& params);

/**
 * Where a frame that looked for @p tags (tagsToLookFor's) from @p base surely searched for
 * people: surelySearched() when one of them is a person searched ahead, else empty. The
 * camera's half view comes from its intrinsics (@p fx_px, @p cx_px, @p width_px): the
 * narrower side of the principal point. Shared by the perception nodelet and the navigation
 * trial.
 */
std::vector<Eigen::Vector2d> peopleSearched(const std::vector<TrackedTag>& tags,
                                            const BaseInMap& base, double fx_px, double cx_px,
                                            int width_px, const SearchRegionParams& params);

/// A tag the reader's tracker knows, with what its memory says: the input of tagsToLookFor.
struct KnownTag
{
  std::string tag_id;
  TagDescription description;
  /// Its Bayes posterior: mean and covariance [m, m^2] and 90 % credible area [m^2].
  PlanarGaussian posterior;
  double area90_m2 = 0.0;
  /// Since the reader last read it [s].
  double since_read_s = 0.0;
};

/**
 * What the camera looks for, of @p tags (those the caller trusts: not lost, a description):
 * obstacles where their posterior says; people read within recent_s ahead of the robot at
 * @p base (base_link in the map: searchAhead), for their static posterior lags a walker, or
 * at their posterior while the robot's pose is not known. People not read that long are not
 * looked for: where they stood then says nothing of where they are. Landmarks are the
 * landmark localizer's. Shared by the perception nodelet and the navigation trial, so that
 * what is evaluated is what runs.
 */
std::vector<TrackedTag> tagsToLookFor(const std::vector<KnownTag>& tags,
                                      const std::optional<BaseInMap>& base,
                                      const SearchRegionParams& params);

}  // namespace rfid_stereo_nav::core
