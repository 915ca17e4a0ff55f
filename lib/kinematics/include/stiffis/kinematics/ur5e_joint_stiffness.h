#pragma once
// Default joint stiffness of the ur5e preset, Nm/rad, joints 1..6. NOT an official Universal
// Robots figure (none is published): fitted to the source study's five finite-element postures.
//
// Produced by (tests/calibration/study_default_test.cpp refits it and checks these numbers):
//   stiffis calibrate rules/calibration/ur5e_study_fea.csv --groups 1-3,4-6
// Dumas et al. (2011) model dX = J K^-1 J^T w, magnitudes only (50 N along base -Y at the
// flange, FE |dD| 0.0375-0.0556 mm), the UR's two joint sizes as two unknowns, posture 2 read
// with q3 = +7.5 deg (rms 0.00956 mm; -7.5 deg gives 0.0109 mm), angles in UR's DH zero.
//
// Fit quality, read before relying on these values:
//  - rms residual 0.00956 mm, i.e. the joint-compliance model misses the FE deformations by up
//    to -32 % .. +17 % per posture (the FE model also bends the links, which joint compliance
//    cannot represent); working stiffness at the five postures: 1327, 991, 1474, 1156, 1136 N/mm
//    vs the study's 899, 1124, 1289, 1334, 1334 N/mm.
//  - joints 1-3: relative standard error 29 %. joints 4-6: 6070 %, i.e. NOT determined: a force
//    at the flange barely loads the wrist, and any wrist value >= the shoulder value gives the
//    same rms to 3 digits. The wrist figure below is simply where the optimum fell; it affects
//    the study's postures little, but loads with moments or a long tool depend on it.
// Calibrate your own arm (`stiffis calibrate`, deflection vectors if you can measure them).

#include <array>

namespace stiffis::kinematics {

inline constexpr std::array<double, 6> kUr5eJointStiffnessNmPerRad = {
    3.96488e5, 3.96488e5, 3.96488e5, 1.57536e6, 1.57536e6, 1.57536e6};

}  // namespace stiffis::kinematics
