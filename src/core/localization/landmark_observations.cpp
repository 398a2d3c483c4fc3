#include "rfid_stereo_nav/core/localization/landmark_observations.h"

#include "rfid_stereo_nav/core/nav/pose2d_ops.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace rfid_stereo_nav::core
{

LandmarkMeasurements landmarkObservations(const MarkerDetections& found,
                                          const std::vector<KnownLandmark>& known,
                                          const LandmarkNoise& noise,
                                          const PinholeIntrinsics& intrinsics)
{
  if (!(intrinsics.fx > 0.0)) throw std::invalid_argument("landmarkObservations: fx must be > 0");
  if (!(noise.corner_sigma_px >= 0.0 && noise.disparity_sigma_px >= 0.0))
    throw std::invalid_argument("landmarkObservations: sigmas must be >= 0");
  std::map<int, const KnownLandmark*> by_marker;
  for (const KnownLandmark& k : known) {
    if (k.description.marker_id >= 0) by_marker[k.description.marker_id] = &k;
  }
  LandmarkMeasurements m;
  for (const MarkerDetection& d : found.markers) {
    const auto k = by_marker.find(d.id);
    if (k == by_marker.end()) {
      ++m.unknown_markers;
      continue;
    }
    const TagDescription& t = k->second->description;
    LandmarkObservation o;
    o.tag_id = k->second->tag_id;
    o.x_m = t.world_x_m;
    o.y_m = t.world_y_m;
    o.bearing_rad = d.bearing_rad;
    // A zero sigma would make the solver's weights infinite; a hundredth of a pixel stands in.
    o.sigma_bearing_rad = std::max(0.01, 0.5 * noise.corner_sigma_px) / intrinsics.fx;
    if (d.stereo_range_m == d.stereo_range_m && intrinsics.baseline_m > 0.0) {
      o.range_m = d.stereo_range_m;
      o.sigma_range_m = std::max(0.01, noise.disparity_sigma_px) * d.stereo_range_m *
                        d.stereo_range_m / (intrinsics.fx * intrinsics.baseline_m);
    }
    o.node_index = t.node_index;
    m.observations.push_back(o);
    m.node_ids.push_back(t.node_id);
  }
  return m;
}

LandmarkObservation carriedForward(const RememberedObservation& r,
                                   const mrpt::math::TPose2D& odom_now, const CameraMount2D& mount)
{
  const LandmarkObservation& then = r.observation;
  if (!then.hasRange())
    throw std::invalid_argument("carriedForward: tag '" + then.tag_id + "' has no range");
  // The point in the camera then, in base_link then, in base_link now, in the camera now.
  const mrpt::math::TPose2D point_then(then.range_m * std::cos(then.bearing_rad),
                                       then.range_m * std::sin(then.bearing_rad), 0.0);
  const mrpt::math::TPose2D then_to_now = composePose(inversePose(odom_now), r.odom_at_image);
  const mrpt::math::TPose2D p = composePose(
      inversePose(mount.pose()), composePose(then_to_now, composePose(mount.pose(), point_then)));
  LandmarkObservation now = then;
  now.range_m = std::hypot(p.x, p.y);
  now.bearing_rad = std::atan2(p.y, p.x);
  now.sigma_bearing_rad =
      std::hypot(then.range_m * then.sigma_bearing_rad, then.sigma_range_m) / now.range_m;
  return now;
}

std::optional<std::array<LandmarkObservation, 4>> nodeQuad(const LandmarkMeasurements& m)
{
  std::map<int, std::array<const LandmarkObservation*, 4>> by_node;
  for (std::size_t i = 0; i < m.observations.size(); ++i) {
    const int index = m.observations[i].node_index;
    if (index < 1 || index > 4) continue;
    auto& slots = by_node.try_emplace(m.node_ids[i]).first->second;
    slots[static_cast<std::size_t>(index - 1)] = &m.observations[i];
  }
  for (const auto& [node, slots] : by_node) {
    if (slots[0] && slots[1] && slots[2] && slots[3])
      return std::array<LandmarkObservation, 4>{*slots[0], *slots[1], *slots[2], *slots[3]};
  }
  return std::nullopt;
}

}  // namespace rfid_stereo_nav::core
