#include "rfid_stereo_nav/core/nav/landmark_pose.h"

#include "rfid_stereo_nav/core/nav/pose2d_ops.h"

#include <cmath>

namespace rfid_stereo_nav::core
{

const char* toString(PoseStatus status)
{
  switch (status) {
    case PoseStatus::kOk:
      return "ok";
    case PoseStatus::kTooFewLandmarks:
      return "too_few_landmarks";
    case PoseStatus::kBehindCamera:
      return "behind_camera";
    case PoseStatus::kWrongOrder:
      return "wrong_order";
    case PoseStatus::kDegenerate:
      return "degenerate";
    case PoseStatus::kNoIntersection:
      return "no_intersection";
    case PoseStatus::kBadGeometry:
      return "bad_geometry";
    case PoseStatus::kNotConverged:
      return "not_converged";
  }
  return "unknown";
}

double predictBearing(const mrpt::math::TPose2D& base, const CameraMount2D& mount, double x_m,
                      double y_m)
{
  const mrpt::math::TPose2D camera = composePose(base, mount.pose());
  return wrapAngle(std::atan2(y_m - camera.y, x_m - camera.x) - camera.phi);
}

double predictRange(const mrpt::math::TPose2D& base, const CameraMount2D& mount, double x_m,
                    double y_m)
{
  const mrpt::math::TPose2D camera = composePose(base, mount.pose());
  return std::hypot(x_m - camera.x, y_m - camera.y);
}

}  // namespace rfid_stereo_nav::core
