#pragma once
// Eigenvalues of a symmetric 3x3 matrix in closed form (the trigonometric solution of the
// characteristic cubic, Smith 1961): no iteration, fixed cost (one acos, one cos/sin pair, one
// sqrt, ~80 flops), no heap. Chosen over cyclic Jacobi, which was accurate to a few ulps but cost
// ~10 rotations (20 square roots, 285 ns) per call: a third of the whole kernel.
//
// Accuracy (tests/stiffness/symmetric_eigen3_test.cpp): absolute error ~1e-15 x the largest
// |eigenvalue| for distinct eigenvalues; for an (almost) exactly repeated pair the acos of a
// value rounded near +-1 costs half the digits, ~1e-8 x the spread of the eigenvalues. Both are
// orders below the uncertainty of any joint-stiffness model. The input is scaled by its largest
// entry first, so any finite magnitude (1e-300 .. 1e300) is handled without overflow.

#include <stiffis/kinematics/types.h>

namespace stiffis::stiffness {

using kinematics::Matrix3;
using kinematics::Scalar;
using kinematics::Vector3;

/// Eigenvalues of the symmetric part of `m`, ascending. Zero matrix -> zeros. Finite for finite m.
[[nodiscard]] Vector3 symmetric_eigenvalues3(const Matrix3& m);

}  // namespace stiffis::stiffness
