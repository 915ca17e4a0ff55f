#pragma once
// Eigenvalues of a symmetric 3x3 matrix: Eigen's closed form (SelfAdjointEigenSolver::
// computeDirect, the trigonometric solution of the characteristic cubic on the shifted and
// scaled matrix). No iteration, fixed cost, no heap; any finite magnitude is handled because
// Eigen scales by the largest entry first. Eigen's own solver replaced a hand-written copy of
// the same method: tests/benchmarks/eigen3_solver_bench.cpp measured it no slower, and the
// accuracy tests (tests/stiffness/kernel_eigenvalues_test.cpp) hold it to the same bounds.

#include <stiffis/kinematics/types.h>

#include <utility>
#include <Eigen/Eigenvalues>

namespace stiffis::stiffness {

using kinematics::Matrix3;
using kinematics::Scalar;
using kinematics::Vector3;

/// Eigenvalues of the symmetric part of `m`, ascending. Zero matrix -> zeros. Finite for finite
/// m. A diagonal input returns its sorted diagonal exactly: computeDirect's shift and scale
/// would round entries that need no solving.
[[nodiscard]] inline Vector3 symmetric_eigenvalues3(const Matrix3& m) {
  const Matrix3 symmetric = Scalar{0.5} * (m + m.transpose());
  if (symmetric(0, 1) == 0 && symmetric(0, 2) == 0 && symmetric(1, 2) == 0) {
    Scalar e0 = symmetric(0, 0), e1 = symmetric(1, 1), e2 = symmetric(2, 2);
    if (e0 > e1) std::swap(e0, e1);
    if (e1 > e2) std::swap(e1, e2);
    if (e0 > e1) std::swap(e0, e1);
    return Vector3(e0, e1, e2);
  }
  Eigen::SelfAdjointEigenSolver<Matrix3> solver;
  solver.computeDirect(symmetric, Eigen::EigenvaluesOnly);
  return solver.eigenvalues();
}

}  // namespace stiffis::stiffness
