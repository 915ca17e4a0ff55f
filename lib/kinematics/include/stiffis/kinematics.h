#pragma once
// stiffis::kinematics: 6R arms in standard DH (presets and robot files), forward kinematics,
// the geometric Jacobian and its derivative, singularity measures and closed-form UR inverse
// kinematics. SI units, fixed-size values, no heap, re-entrant; each header states its own
// contract.

#include <stiffis/kinematics/chain.h>
#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/kinematics/robot_file.h>
#include <stiffis/kinematics/robot_model.h>
#include <stiffis/kinematics/types.h>
#include <stiffis/kinematics/ur5e_joint_stiffness.h>
#include <stiffis/kinematics/ur_inverse_kinematics.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/kinematics/ur_singularity.h>
