#pragma once
// A RobotModel written as a robot file (format: stiffis/kinematics/robot_file.h, whose reader
// stays in stiffis::kinematics). Contract: no heap, no OS calls, no exceptions; re-entrant;
// O(1) (six joints, six links); the caller's buffer is never overrun (snprintf semantics).

#include <stiffis/kinematics/robot_model.h>

#include <cstddef>

namespace stiffis::kinematics {

/// Writes `model` in the robot file format (radians and metres, %.17g, so that parsing it back
/// gives the same DH doubles; a tool rotation goes through roll/pitch/yaw, exact to ~1e-16).
/// Returns the characters needed (as snprintf).
int write_robot_file(const RobotModel& model, char* buffer, std::size_t buffer_size);

}  // namespace stiffis::kinematics
