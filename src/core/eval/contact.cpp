#include "rfid_stereo_nav/core/eval/contact.h"

#include <cmath>

namespace rfid_stereo_nav::core
{

double approachSpeedMps(const Point2& robot, double heading_rad, double linear_mps,
                        const Point2& thing)
{
  const double dx = thing.x_m - robot.x_m, dy = thing.y_m - robot.y_m;
  const double d = std::hypot(dx, dy);
  if (d <= 0.0) return 0.0;
  return linear_mps * (std::cos(heading_rad) * dx + std::sin(heading_rad) * dy) / d;
}

bool robotDroveIntoPerson(const Point2& robot, double heading_rad, double linear_mps,
                          const Point2& person)
{
  return approachSpeedMps(robot, heading_rad, linear_mps, person) > kRobotDroveIntoMinApproachMps;
}

}  // namespace rfid_stereo_nav::core
