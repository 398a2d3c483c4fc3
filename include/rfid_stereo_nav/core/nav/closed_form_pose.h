// The paper's closed-form robot pose from one landmark node (section 6.2, Fig. 17): the angle
// alpha that tags 1-2 subtend at the camera, the angle beta of tags 3-4, and the bearing delta
// of tag 1 give the camera's position as an intersection of two inscribed-angle circles and
// its heading from tag 1's direction. Full derivation: docs/landmark_localization.md.
//
// The node-local frame (the paper's; built from the four tags' map positions):
//
//        local y (along the corridor)
//           ^
//       L --+ tag 2 (0, L) . . . . . . . . . . . . tag 4 (W, L)
//           |     |  alpha: angle at the camera    |  beta: angle at the camera
//           |     |  between tags 1 and 2          |  between tags 3 and 4
//       0 --+ tag 1 (0, 0) . . . . . . . . . . . . tag 3 (W, 0)
//           |          .                         .
//           |   delta:   .    ^ optical axis   .
//           |   axis to    .  |             .
//           |   tag 1        .|          .
//           |                 * camera (x, y), y < 0 when approaching from tag 1's side
//           +------------------------------------------> local x (across the corridor)
//          wall of tags 1-2 (x = 0)             wall of tags 3-4 (x = W)
//
//   circle 1: through tags 1, 2 and the camera, R1 = L / (2 sin alpha), centre (R1 cos alpha, L/2)
//   circle 2: through tags 3, 4 and the camera, R2 = L / (2 sin beta),
//             centre (W - R2 cos beta, L/2)
//   x = ((W - R2 cos beta)^2 + R1^2 sin^2 alpha - R2^2) / (2 (W - R2 cos beta - R1 cos alpha))
//   y = L/2 -+ sqrt(R1^2 - (x - R1 cos alpha)^2)     (both roots tried, see below)
//   epsilon = atan2(-y, -x) - delta                  (the optical axis from local x, CCW)
//
// The two circles' centres both lie on y = L/2, so the two intersections are mirror images
// about that line and alpha, beta and the bearings' left-right order are the same from both:
// the root is chosen as the one from which all four tags lie in front of the camera at the
// measured bearings (the mirror root sees tags 1-2 and 3-4 on the other sides).
//
// The local frame: origin tag 1, y along tag 1 -> tag 2, x across towards tags 3-4. When tags
// 3-4 lie to the right of tag 1 -> tag 2 (as seen in the map) the frame is right-handed as in
// the figure; otherwise it is a mirror image of the map, and the bearings change sign in it.
#pragma once

#include "rfid_stereo_nav/core/nav/landmark_pose.h"

#include <array>
#include <string>

namespace rfid_stereo_nav::core
{

struct ClosedFormParams
{
  /// How far the four tags may be off a rectangle with tags 1-2 and 3-4 facing each other [m].
  double rectangle_tolerance_m = 0.05;
  /// alpha or beta below this (or above pi minus this): the circle is undefined [rad].
  double min_subtended_rad = 1e-3;
  /// The circles' centres closer than this: concentric, no unique intersection [m]. Happens
  /// when the camera lies on the circle through all four tags.
  double min_centre_separation_m = 1e-3;
  /// A negative R1^2 - (x - R1 cos alpha)^2 down to this fraction of R1^2 is taken as zero
  /// (tangent circles); below it the circles do not meet.
  double intersection_tolerance = 1e-6;
  /// The chosen root must reproduce every measured bearing within this [rad]; otherwise the
  /// bearings contradict the geometry (tags confused, swapped or mismeasured).
  double max_bearing_residual_rad = 0.05;

  /// Throws ConfigError for non-positive values.
  void validate() const;
};

struct ClosedFormResult
{
  PoseStatus status = PoseStatus::kDegenerate;
  mrpt::math::TPose2D pose;  ///< base_link in the map (valid when status is kOk)
  double alpha_rad = 0.0;    ///< angle tags 1-2 subtend at the camera [rad]
  double beta_rad = 0.0;     ///< angle tags 3-4 subtend at the camera [rad]
  double delta_rad = 0.0;    ///< bearing of tag 1 from the optical axis [rad]
  /// The camera in the node-local frame (the figure above) [m] and its heading there [rad].
  double local_x_m = 0.0, local_y_m = 0.0, epsilon_rad = 0.0;
  double corridor_width_m = 0.0, tag_spacing_m = 0.0;  ///< W and L from the map [m]
  std::string detail;  ///< what went wrong, in words (empty when ok)
};

/**
 * The paper's closed form from the four tags of one node, in the paper's order (tags 1-2 on
 * one wall, 3 opposite 1, 4 opposite 2). Only the bearings are used (not the ranges). Returns a
 * status for every measurement-dependent failure; throws std::invalid_argument for a
 * non-finite bearing or position, and ConfigError for bad @p params.
 */
ClosedFormResult closedFormPose(const std::array<LandmarkObservation, 4>& tags_1_to_4,
                                const CameraMount2D& mount, const ClosedFormParams& params = {});

}  // namespace rfid_stereo_nav::core
