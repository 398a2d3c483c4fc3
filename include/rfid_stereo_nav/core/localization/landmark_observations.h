// From markers found in a stereo frame to what the pose solvers take: each marker's tag (by the
// marker id its memory holds), the tag's map position from that memory, the bearing and stereo
// range the camera measured, and their standard deviations from the pixel noise. ROS-free.
#pragma once

#include "rfid_stereo_nav/core/drivers/tag_memory.h"
#include "rfid_stereo_nav/core/nav/landmark_pose.h"
#include "rfid_stereo_nav/core/perception/landmark_detector.h"

#include <mrpt/math/TPose2D.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace rfid_stereo_nav::core
{

/// Pixel noise behind a marker's bearing and range.
struct LandmarkNoise
{
  double corner_sigma_px = 0.5;     ///< of a corner's image position [px]
  double disparity_sigma_px = 0.3;  ///< of the corners' mean disparity [px]
};

/// A landmark tag the reader reported, with its decoded memory (world position, node, marker).
struct KnownLandmark
{
  std::string tag_id;
  TagDescription description;
};

struct LandmarkMeasurements
{
  std::vector<LandmarkObservation> observations;
  std::vector<int> node_ids;  ///< per observation: the node its tag belongs to (memory)
  int unknown_markers = 0;    ///< found markers no known landmark carries: not used
};

/**
 * The observations of the markers in @p found whose id a landmark of @p known carries. The
 * bearing's sigma is corner_sigma_px / (2 fx) (the centre averages four corners); the range's
 * sigma is range^2 disparity_sigma_px / (fx baseline), that of stereo depth. Throws
 * std::invalid_argument for fx <= 0 or a negative sigma.
 */
LandmarkMeasurements landmarkObservations(const MarkerDetections& found,
                                          const std::vector<KnownLandmark>& known,
                                          const LandmarkNoise& noise,
                                          const PinholeIntrinsics& intrinsics);

/// A marker measured in an earlier frame, with odom -> base_link at that frame's image.
struct RememberedObservation
{
  LandmarkObservation observation;
  int node_id = 0;
  mrpt::math::TPose2D odom_at_image;
  double stamp_s = 0.0;  ///< the image's [s]
};

/**
 * @p r (which has a stereo range) as the camera mounted at @p mount would measure it at
 * @p odom_now: its point moved through the odometry between the two images. The range sigma
 * is kept, the bearing sigma is that of the point's lateral error, both sigmas seen from now.
 * Throws std::invalid_argument when @p r has no range.
 */
LandmarkObservation carriedForward(const RememberedObservation& r,
                                   const mrpt::math::TPose2D& odom_now, const CameraMount2D& mount);

/// Tags 1-4 of one node, in index order, when @p m holds all four of a node (the first such
/// node by id); what the paper's closed form needs.
std::optional<std::array<LandmarkObservation, 4>> nodeQuad(const LandmarkMeasurements& m);

}  // namespace rfid_stereo_nav::core
