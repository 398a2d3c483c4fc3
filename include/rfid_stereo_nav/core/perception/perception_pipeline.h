// One stereo frame through the paper's perception (its section 4): for every tracked tag, the
// region of interest its posterior gives; stereo only inside the union of those regions and
// only over the disparities the objects can have; per obstacle tag the colour blobs of its
// described colour, the blob of its size, its pose, and that measurement fused with the
// posterior; per person tag the people detector on its own region's depth (at its reduced
// resolution). Everything a nodelet needs, nothing of ROS. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/perception/colour_blobs.h"
#include "rfid_stereo_nav/core/perception/obstacle_measurement.h"
#include "rfid_stereo_nav/core/perception/obstacle_pose.h"
#include "rfid_stereo_nav/core/perception/person_detector.h"
#include "rfid_stereo_nav/core/perception/region_of_interest.h"
#include "rfid_stereo_nav/core/perception/stereo_matcher.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

struct PerceptionParams
{
  /// Margin around each tag's projected region [px]: the posterior is only roughly right
  /// and edge pixels of a blob must be inside for its shape.
  int roi_margin_px = 10;
  /// Added to the object's height from tag memory for the region [m] (the tag says the
  /// nominal height; casters and cushions are not in it).
  double height_margin_m = 0.1;
  /// Widening of the disparity range each side [px].
  int disparity_margin_px = 4;
  /// The disparity search never exceeds this [px] (a multiple of 16).
  int max_num_disparities = 128;
  /// Mass of the posterior's credible ellipse used as the region when a tag comes without
  /// its own region (0.9: the 90% region the tag localizer reports).
  double credible_mass = 0.9;
  /// Tags whose credible region is larger than this are not looked for [m^2]: their ROI
  /// would be most of the frame, and the posterior says too little to tell objects apart.
  double max_region_area_m2 = 4.0;
  /// Of a region's pixels, at least this fraction must have a disparity, or the frame has
  /// "no depth" there (a lens cap, a black or textureless view).
  double min_depth_fraction = 0.02;
  /// A region whose left-image grey levels vary less than this (standard deviation [grey
  /// levels]) has no depth either: SGBM returns confident-looking disparities on a uniform
  /// (black, saturated) image, so texture is checked before matching.
  double min_texture_grey = 1.5;
  /// The matcher; min_disparity and num_disparities are replaced by the regions' range.
  StereoMatcherParams stereo;
  /// Obstacles' stereo at 1/this of the resolution (1, 2 or 4); their colour blobs stay at
  /// full resolution. Above 1 it is faster and coarser: a blob's edge pixels take the
  /// background's depth (docs/perception.md).
  int obstacle_downscale = 1;
  ColourBlobParams blobs;
  StereoNoiseParams noise;
  /// The people detector (its own stereo settings and resolution).
  PersonDetectorParams people;
  /// A person found farther than this from their tag's posterior mean, beyond twice the
  /// posterior's largest standard deviation, is someone else [m].
  double person_gate_m = 0.5;
  /// The same for obstacles: a blob of the tag's colour and size beyond it is something else
  /// (a wall of that colour behind the region) [m].
  double obstacle_gate_m = 0.5;

  /// Throws ConfigError naming the bad field (also of the nested parameters).
  void validate() const;
};

/// A tag the tag localizer tracks, as the pipeline needs it. Map frame.
struct TrackedTag
{
  std::string tag_id;
  /// What the tag's memory says (kind, class, colour box, footprint, height).
  TagDescription description;
  /// The posterior's mean and covariance [m, m^2].
  PlanarGaussian posterior;
  /// Credible-region polygon or corners on the floor [m]; empty: the credible ellipse of
  /// posterior (PerceptionParams::credible_mass) is used.
  std::vector<Eigen::Vector2d> region_map;
  /// Area of the credible region [m^2]; <= 0: that of the ellipse.
  double region_area_m2 = 0.0;
  /// region_map is a search region (searchAhead), not a credible region: max_region_area_m2
  /// does not apply.
  bool search_region = false;
};

/// One stereo frame: rectified images and where the left camera was.
struct StereoInput
{
  cv::Mat left_bgr, right_bgr;  ///< CV_8UC3, rectified, the same size
  PinholeCamera camera;         ///< the rectified left camera [px]
  double baseline_m = 0.0;      ///< distance between the optical centres [m], > 0
  /// The left optical frame (z forward, x right, y down) in the map at the image's stamp.
  Eigen::Isometry3d optical_in_map = Eigen::Isometry3d::Identity();
};

/// An obstacle or a person found in the frame. Map frame.
struct ObstacleDetection
{
  std::string tag_id;
  ObjectClass object_class = ObjectClass::kUnknown;
  /// The stereo fit: x, y [m], theta [rad] (people: 0, unknown), range [m].
  ObstaclePose pose;
  PlanarGaussian stereo;                ///< the stereo measurement alone [m, m^2]
  PlanarGaussian fused;                 ///< product of the posterior and the stereo measurement
  double theta_sigma_rad = 0.0;         ///< standard deviation of pose.theta_rad [rad]
  double radius_m = 0.0;                ///< r, from tag memory [m]
  double radius_err_m = 0.0;            ///< r_err = radiusError(fused.cov_m2) [m]
  double posterior_radius_err_m = 0.0;  ///< radiusError(posterior cov) for comparison [m]
  /// Apparent size at pose.range_m [m]: the blob's; a person's height above the floor and
  /// typical width.
  double height_m = 0.0, width_m = 0.0;
  cv::Rect bbox;  ///< the chosen blob, or the person's segment, in the left image [px]
};

/// Why a tag gave no detection in this frame.
enum class TagOutcome : std::uint8_t
{
  kDetected,
  kNotAnObstacle,     ///< landmarks, unknown kinds: not this pipeline's
  kNoPersonModel,     ///< people: no trained person model was given
  kNoPerson,          ///< people: nobody in the region passed the human model
  kRegionTooLarge,    ///< credible region above max_region_area_m2
  kBadPosterior,      ///< non-finite or non-PSD posterior
  kRoiOffImage,       ///< the region projects outside the image or lies behind the camera
  kNoDepth,           ///< too few disparities inside the tag's region
  kNoBlob,            ///< no blob of the tag's colour and size
  kNoPose,            ///< the blob's 3-D points did not fit the shape
  kOutsidePosterior,  ///< the object found lies outside the gate around the tag's posterior
  /// The blob touches the image's left or right side: the object is partly out of view, and
  /// a fit to its visible part would misplace it.
  kCutByImageSide,
};
const char* toString(TagOutcome outcome);

/// What happened to one tag, for debug images and diagnostics.
struct TagReport
{
  std::string tag_id;
  TagOutcome outcome = TagOutcome::kNotAnObstacle;
  cv::Rect roi;        ///< its region of interest (empty when none) [px]
  cv::Rect blob_bbox;  ///< the chosen blob (empty when none) [px]
};

struct PerceptionResult
{
  std::vector<ObstacleDetection> obstacles;
  std::vector<ObstacleDetection> people;  ///< class kPerson, theta unknown
  std::vector<TagReport> tags;            ///< one per input tag, in input order
  /// Union of the tags' regions: where stereo ran (empty: it did not run) [px].
  cv::Rect stereo_roi;
  DisparityRange disparity_range;
  /// Fraction of stereo_roi's pixels with a disparity (0 when stereo did not run or the
  /// regions have no texture).
  double depth_fraction = 0.0;
  /// Person tags in view, not processed: no person model.
  int people_skipped = 0;
  /// Disparity [px] and depth [m] of the frame, CV_32FC1, NaN outside stereo_roi; empty when
  /// stereo did not run (no region, or none with texture).
  cv::Mat disparity_px, depth_m;
};

class PerceptionPipeline
{
 public:
  /// Throws ConfigError for bad @p params or @p person_model. Without a person model, person
  /// tags are counted and not looked for.
  explicit PerceptionPipeline(const PerceptionParams& params,
                              std::optional<PersonModel> person_model = std::nullopt);

  /**
   * Processes one frame for @p tags. Throws std::invalid_argument for images that are not
   * CV_8UC3 of equal, non-empty size, a camera with fx, fy <= 0, a baseline <= 0 or a
   * non-finite pose (the ROS tier checks those first and says which).
   */
  PerceptionResult process(const StereoInput& input, const std::vector<TrackedTag>& tags) const;

  const PerceptionParams& params() const { return params_; }

 private:
  std::optional<ObstacleDetection> detectObstacle(const StereoInput& input, const TrackedTag& tag,
                                                  const cv::Rect& roi, const cv::Mat& depth_m,
                                                  TagReport& report) const;
  std::optional<ObstacleDetection> detectPerson(const StereoInput& input, const TrackedTag& tag,
                                                const std::vector<Eigen::Vector2d>& region,
                                                const cv::Rect& roi, TagReport& report) const;

  PerceptionParams params_;
  std::optional<PersonModel> person_model_;
};

/**
 * Whether stereo found @p detection where its tag's posterior (the one of @p tags with its id)
 * allows: the squared Mahalanobis distance of the two, with both covariances, within
 * @p chi2 (2 dof; 9.21 = 99 %). A blob of the tag's colour elsewhere (a red brick wall for a
 * red chair) is something else; false too when no tag has its id.
 */
bool agreesWithPosterior(const ObstacleDetection& detection, const std::vector<TrackedTag>& tags,
                         double chi2 = 9.21);

}  // namespace rfid_stereo_nav::core
