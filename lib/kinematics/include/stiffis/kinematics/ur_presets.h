#pragma once
// Universal Robots presets (standard DH as published by Universal Robots; theta offsets 0,
// alpha = (pi/2, 0, 0, pi/2, -pi/2, 0), a1 = a4 = a5 = a6 = 0, d2 = d3 = 0):
//
//   model   d1       a2        a3        d4        d5       d6
//   ur3     0.1519   -0.24365  -0.21325  0.11235   0.08535  0.0819
//   ur5     0.089159 -0.425    -0.39225  0.10915   0.09465  0.0823
//   ur10    0.1273   -0.612    -0.5723   0.163941  0.1157   0.0922
//   ur3e    0.15185  -0.24355  -0.2132   0.13105   0.08535  0.0921
//   ur5e    0.1625   -0.425    -0.3922   0.1333    0.0997   0.0996
//   ur10e   0.1807   -0.6127   -0.57155  0.17415   0.11985  0.11655
//   ur16e   0.1807   -0.4784   -0.36     0.17415   0.11985  0.11655
//
// Joint limits: +/- 2 pi on every joint (UR's +/-360 deg; the UR3/UR3e wrist 3 is endless in
// the real arm and is limited to +/-360 deg here too).
//
// Joint stiffness: NO official table exists. ur5e uses kUr5eJointStiffnessNmPerRad
// (kinematics/ur5e_joint_stiffness.h, fitted by `stiffis calibrate` to the study's FE table).
// The others are NOT official either: the UR5e values scaled by rated payload / 5 kg
// (ur3/ur3e x0.6, ur5 x1, ur10 x2, ur10e x2.5, ur16e x3.2), a first guess for users to calibrate.

#include <stiffis/kinematics/robot_model.h>

#include <span>
#include <string_view>

namespace stiffis::kinematics {

/// All seven presets, in the table's order. Static storage, built on the first call (C++'s
/// thread-safe static initialisation): no heap, safe from any thread; O(presets) the first
/// time, O(1) after.
[[nodiscard]] std::span<const RobotModel> ur_presets();

/// The preset named `name` ("ur3", "ur5", "ur10", "ur3e", "ur5e", "ur10e", "ur16e"; exact,
/// lower case), or nullptr. Returned pointer refers to static storage. O(presets x name length),
/// re-entrant.
[[nodiscard]] const RobotModel* find_ur_preset(std::string_view name);

/// Build the preset named `name` (as find_ur_preset) into `out` and return true, or return false
/// and leave `out` alone. The same model as find_ur_preset's, without its static table of all
/// seven (9 KiB in float): for a board that needs one preset and has little RAM. O(presets x
/// name length + one model), re-entrant, no heap.
[[nodiscard]] bool make_ur_preset(std::string_view name, RobotModel& out);

/// Comma-separated list of the preset names, for help and error messages (static string).
[[nodiscard]] const char* ur_preset_names();

}  // namespace stiffis::kinematics
