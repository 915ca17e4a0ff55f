#pragma once
// Fixed-size value types shared by the kinematics and stiffness code. All quantities are SI:
// metres, radians, newtons, newton-metres; Cartesian 6-vectors are ordered (linear, angular):
// twists (vx, vy, vz, wx, wy, wz), wrenches (fx, fy, fz, mx, my, mz).
//
// Only Eigen fixed-size types are used, so every value here lives on the stack or inside its
// owner: no heap, trivially copyable, usable in the control cycle. scaled_norm() is O(size),
// pure and re-entrant.

#include <cstddef>
#include <Eigen/Core>

#include <stiffis/scalar/scalar.h>

namespace stiffis::kinematics {

/// Number of joints of every supported arm (6R serial chains).
inline constexpr std::size_t kJointCount = 6;

using Scalar = stiffis::Scalar;  ///< the core's arithmetic type (stiffis/scalar/scalar.h)
using JointVector = Eigen::Matrix<Scalar, 6, 1>;  ///< one value per joint (rad, Nm/rad, ...)
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
using Vector6 = Eigen::Matrix<Scalar, 6, 1>;  ///< twist or wrench, (linear, angular)
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;
using Matrix6 = Eigen::Matrix<Scalar, 6, 6>;
/// Geometric Jacobian: column i is the twist of the reference point per unit rate of joint i;
/// rows (vx, vy, vz, wx, wy, wz).
using Jacobian = Eigen::Matrix<Scalar, 6, 6>;

/// Rigid transform (homogeneous 0T6 without the constant last row): p_base = R p_local + t.
struct Pose {
  Matrix3 rotation = Matrix3::Identity();   ///< orientation, columns are the frame's axes
  Vector3 translation_m = Vector3::Zero();  ///< origin of the frame, metres

  /// Composition this * other (other expressed in this frame).
  [[nodiscard]] Pose operator*(const Pose& other) const {
    return Pose{rotation * other.rotation, rotation * other.translation_m + translation_m};
  }
};

/// |v| as m |v / m|, m = max |v_i|: 1e300 does not overflow, 1e-300 does not underflow to 0,
/// and a vector along one axis gives exactly m (a bound checked at its edge holds there).
template <typename Derived>
[[nodiscard]] Scalar scaled_norm(const Eigen::MatrixBase<Derived>& v) {
  const Scalar largest = v.cwiseAbs().maxCoeff();
  return largest > 0 ? largest * (v / largest).norm() : Scalar(0);
}

}  // namespace stiffis::kinematics
