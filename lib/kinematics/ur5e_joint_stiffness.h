#pragma once
// Default joint stiffness of the ur5e preset, Nm/rad, joints 1..6.
//
// PLACEHOLDER until the calibration lands: `stiffis calibrate` (Dumas et al. 2011 linear
// least squares) on rules/calibration/ur5e_study_fea.csv replaces these numbers with values
// fitted to the study's five FE postures (899-1334 N/mm at the flange under 50 N along base -Y),
// together with the fit's residual. The placeholder is of the order the issue derives (1e5-1e6;
// joint compliance alone needs that much to reach ~1000 N/mm), shoulder/elbow joints (size 3/4
// drives) stiffer than the wrist (size 1/2 drives). Not an official Universal Robots figure.

#include <array>

namespace stiffis::kinematics {

inline constexpr std::array<double, 6> kUr5eJointStiffnessNmPerRad = {8.0e5, 8.0e5, 8.0e5,
                                                                      2.0e5, 2.0e5, 2.0e5};

}  // namespace stiffis::kinematics
