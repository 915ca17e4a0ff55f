#pragma once
// Eigenvalues of a symmetric 3x3 matrix by cyclic Jacobi rotations: a fixed maximum of sweeps
// (bounded cost, no heap, no iteration on data-dependent convergence beyond that cap), accurate
// to a few ulps of the largest eigenvalue, robust for repeated and (near-)zero eigenvalues.

#include "kinematics/types.h"

namespace stiffis::stiffness {

using kinematics::Matrix3;
using kinematics::Scalar;
using kinematics::Vector3;

/// Upper bound of Jacobi sweeps (each sweep is three rotations); 3x3 converges in <= 5.
inline constexpr int kMaxJacobiSweeps = 8;

/// Eigenvalues of the symmetric part of `m`, ascending. ~150-400 flops.
[[nodiscard]] Vector3 symmetric_eigenvalues3(const Matrix3& m);

}  // namespace stiffis::stiffness
