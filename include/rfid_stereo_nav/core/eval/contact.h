// Who made a contact between the robot's disc and a person: the robot, driving into them, or
// the person, walking into a robot that stood or moved away (the forward camera cannot see who
// comes from behind). The same rule for the ROS-free trial and for the evaluator of the stack,
// so that their `collisions` and `struck_by_people` count the same events. Map frame.
#pragma once

#include "rfid_stereo_nav/core/sim/world.h"

namespace rfid_stereo_nav::core
{

/// Above this speed towards a person, a contact counts as the robot's [m/s]: slower is within
/// what the base's ramps leave of a stop.
constexpr double kRobotDroveIntoMinApproachMps = 0.05;

/**
 * The robot's speed towards @p thing [m/s]: its forward speed @p linear_mps (along heading
 * @p heading_rad, from @p robot) projected on the line to the thing; negative moving away, 0
 * when the two centres coincide.
 */
double approachSpeedMps(const Point2& robot, double heading_rad, double linear_mps,
                        const Point2& thing);

/// True when a contact with a person is the robot's doing: it approached them faster than
/// kRobotDroveIntoMinApproachMps. Walls and furniture do not walk: a contact with them is
/// always the robot's.
bool robotDroveIntoPerson(const Point2& robot, double heading_rad, double linear_mps,
                          const Point2& person);

}  // namespace rfid_stereo_nav::core
