#pragma once
// A RobotModel prepared for computation: the constant trigonometry of every link (cos/sin of
// alpha) computed once, and whether the arm has the Universal Robots structure for which the
// closed-form singularity factors apply.
//
// Memory: a plain value (fixed-size members only, no heap, no pointers), caller-owned.
// Re-entrancy: read-only after prepare_chain(); share one Chain freely between threads.

#include <stiffis/kinematics/robot_model.h>

namespace stiffis::kinematics {

/// Per-joint constants used by the forward pass.
struct LinkConstants {
  Scalar a_m = 0;               ///< DH a
  Scalar d_m = 0;               ///< DH d
  Scalar cos_alpha = 1;         ///< cos(alpha)
  Scalar sin_alpha = 0;         ///< sin(alpha)
  Scalar theta_offset_rad = 0;  ///< DH theta offset
};

/// The prepared arm.
struct Chain {
  RobotModel model{};                              ///< the description it was prepared from
  std::array<LinkConstants, kJointCount> links{};  ///< per-joint constants
  /// True when a1 = a4 = a5 = a6 = 0, d2 = d3 = 0, alpha = (pi/2, 0, 0, pi/2, -pi/2, 0) and all
  /// theta offsets are 0 (within 1e-12): the UR family, where
  /// det J = a2 a3 sin(q3) sin(q5) (a2 cos q2 + a3 cos(q2+q3) + d5 sin(q2+q3+q4)).
  bool ur_structure = false;
  /// Sum of |a_i| + |d_i| + |tool offset|: an upper bound of the reach (m), the length scale
  /// for relative tolerances and the normalised determinant.
  Scalar reach_m = 0;
};

/// Validates `model` and prepares `chain`. On error `chain` is untouched. O(1), no heap.
[[nodiscard]] ModelCheck prepare_chain(const RobotModel& model, Chain& chain);

}  // namespace stiffis::kinematics
