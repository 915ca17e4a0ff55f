#pragma once
// What a link's fitted value means. The fit identifies one scale s per link group; link i's
// compliance is s times its pattern P_i (frame i, at its origin, SI per unit of s):
//  - the robot model's own compliance of link i when it has one: s is a multiplier, s = 1 the
//    model as given;
//  - else a beam along the DH link (kinematics::BeamSection's axes) of the DH length
//    sqrt(a^2 + d^2), EI1 = EI2 = 1 N m^2, GJ = 1 / (1 + nu) N m^2 (a thin-walled circular tube,
//    whose J = 2 I, with nu = kDefaultPoissonRatio) and axially rigid (a tube's axial compliance
//    is about 1 % of its bending's at UR proportions, below what a fit can see): s is then 1/EI
//    in 1/(N m^2). A link with a = d = 0 has no such pattern (zero: nothing to fit).
// Links sharing a group share s: the same EI for default patterns, the same multiplier else.
//
// Cost: O(1) per call. Memory: values only. Re-entrant. Errors: none (a validated model).

#include <stiffis/kinematics/robot_model.h>

#include <cstddef>

namespace stiffis::calibration {

/// Poisson's ratio of the default pattern's torsion (aluminium's 1/3: GJ = 0.75 EI).
inline constexpr double kDefaultPoissonRatio = 1.0 / 3.0;

/// True when link `link` (0-based) has no compliance of its own, so its pattern is the default.
[[nodiscard]] bool uses_default_link_pattern(const kinematics::RobotModel& robot, std::size_t link);

/// The default pattern's beam for link `link` with bending rigidity `bending_rigidity_nm2`.
[[nodiscard]] kinematics::BeamSection default_link_beam(const kinematics::RobotModel& robot,
                                                        std::size_t link,
                                                        double bending_rigidity_nm2);

/// P_i: link `link`'s compliance per unit scale, frame i (see above).
[[nodiscard]] kinematics::Matrix6 link_pattern(const kinematics::RobotModel& robot,
                                               std::size_t link);

/// Link `link`'s compliance for scale `scale` >= 0 (kRigid for 0): a beam with its rigidities
/// divided by the scale, or the matrix times it. The value to put in a robot file.
[[nodiscard]] kinematics::LinkCompliance scaled_link(const kinematics::RobotModel& robot,
                                                     std::size_t link, double scale);

}  // namespace stiffis::calibration
