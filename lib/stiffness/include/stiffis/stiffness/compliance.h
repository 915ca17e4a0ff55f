#pragma once
// The finer calls of the stiffness kernel, for tools and tests (the cycle uses
// stiffness/kernel.h, which calls these). All SI: compliance in m/N (translational block),
// rad/(N m) (rotational block) and mixed off-diagonal; stiffness in N/m.
//
// Cost: each call is O(1), a fixed number of 3x3/6x6 products (no iteration, no
// data-dependent loop). Memory: no heap; results in caller-owned values. Re-entrancy: pure
// functions. Errors: a numerically singular or non-positive-definite input is reported by the
// bool result (outputs untouched), never by assertion.

#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/kinematics/precision.h>

#include <array>

namespace stiffis::stiffness {

using kinematics::Jacobian;
using kinematics::JointVector;
using kinematics::Matrix3;
using kinematics::Matrix6;
using kinematics::Scalar;
using kinematics::Vector3;
using kinematics::Vector6;

/// C = J diag(1/k) J^T (J never inverted). Symmetric PSD by construction.
[[nodiscard]] Matrix6 cartesian_compliance(const Jacobian& jacobian,
                                           const JointVector& joint_stiffness_nm_per_rad);

/// Inverse of a 3x3 matrix (symmetric or not) by the adjugate. Returns false (out
/// untouched) when |det| <= relative_floor * ||m||_F^3 (numerically singular).
[[nodiscard]] bool invert_symmetric3(
    const Matrix3& m, Matrix3& inverse,
    Scalar relative_floor = kinematics::precision::kInverseRelativeFloor);

/// Inverse of a 6x6 compliance (symmetric or not) by 3x3 blocks: with C = [A B; E D] and the
/// given A^-1 (e.g. K_t), S = D - E A^-1 B and K = [A^-1 + A^-1 B S^-1 E A^-1, -A^-1 B S^-1;
/// -S^-1 E A^-1, S^-1]: 3x3 work only, no 6x6 LU. Returns false (out untouched) when S
/// is numerically singular (relative_floor as above) or the result is not finite.
[[nodiscard]] bool invert_compliance6(
    const Matrix6& compliance, const Matrix3& translational_inverse, Matrix6& stiffness,
    Scalar relative_floor = kinematics::precision::kInverseRelativeFloor);

/// Frobenius condition number of a 3x3 matrix and its inverse: (1/3) ||A||_F ||A^-1||_F (>= 1).
[[nodiscard]] Scalar frobenius_condition3(const Matrix3& a, const Matrix3& a_inverse);

/// Yoshikawa manipulability of the translational Jacobian, sqrt(det(J_v J_v^T)), m^3/rad^3.
[[nodiscard]] Scalar translational_manipulability(const Jacobian& jacobian);

/// Stiffness along a unit direction u: 1 / (u^T C_t u), N/m. Returns 0 when u^T C_t u <= 0.
[[nodiscard]] Scalar directional_stiffness(const Matrix3& translational_compliance,
                                           const Vector3& unit_direction);

/// Complementary stiffness of the conservative congruence transformation (Chen & Kao 2000):
/// K_C(i, k) = d(J^T w)_i / d q_k = (dJ_i/dq_k)^T w, from the closed-form Jacobian derivative.
/// `wrench` is the external wrench at the end frame origin, base frame (N, N m), the same one
/// whose joint torques are tau = J^T w. Symmetric when w is a pure force.
[[nodiscard]] Matrix6 complementary_stiffness(
    const std::array<Jacobian, kinematics::kJointCount>& jacobian_derivative,
    const Vector6& wrench);

/// CCT compliance C = J (K_theta - K_C)^-1 J^T. Returns false (out untouched) when the
/// symmetric part of K_theta - K_C is not positive definite (LLT fails): the loaded arm is then
/// at or beyond its static stability limit under that wrench and no compliance exists.
[[nodiscard]] bool cct_compliance(const Jacobian& jacobian,
                                  const JointVector& joint_stiffness_nm_per_rad,
                                  const Matrix6& complementary, Matrix6& compliance);

}  // namespace stiffis::stiffness
