#pragma once
// Default joint stiffness of the ur5e preset, Nm/rad, joints 1..6. NOT an official Universal
// Robots figure (none is published): fitted to the source study's five finite-element postures.
//
// Produced by (tests/calibration/study_default_test.cpp refits it and checks these numbers):
//   stiffis calibrate rules/calibration/ur5e_study_fea.csv --groups 1-3,4-6
// Dumas et al. (2011) model dX = J K^-1 J^T w, magnitudes only (the study's load, 50 N along
// base -Y at the flange), the UR's two joint sizes as two unknowns, angles in UR's DH zero.
//
// Read the fit's quality before relying on these values (docs/kinematics-and-stiffness.md):
// joints 4-6 are NOT determined by that data (a force at the flange barely loads the wrist), so
// the wrist value is where the optimum fell; loads with moments or a long tool depend on it.
// Calibrate your own arm (`stiffis calibrate`, deflection vectors if you can measure them).
// Units: Nm/rad. Memory: static constant data.

#include <array>

namespace stiffis::kinematics {

inline constexpr std::array<double, 6> kUr5eJointStiffnessNmPerRad = {
    3.96488e5, 3.96488e5, 3.96488e5, 1.57536e6, 1.57536e6, 1.57536e6};

}  // namespace stiffis::kinematics
