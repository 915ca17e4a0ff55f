#include "stiffness/symmetric_eigen3.h"

#include <cmath>

namespace stiffis::stiffness {

Vector3 symmetric_eigenvalues3(const Matrix3& m) {
  // Cyclic Jacobi on the symmetric part: each rotation zeroes one off-diagonal element; the
  // off-diagonal norm falls quadratically, so a 3x3 reaches rounding level in 3-5 sweeps. The
  // early exit only shortens a loop whose length is already capped.
  Scalar a[3][3];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a[r][c] = 0.5 * (m(r, c) + m(c, r));
  }
  constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (int sweep = 0; sweep < kMaxJacobiSweeps; ++sweep) {
    const Scalar off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const Scalar diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-34 * diag || off == 0) break;
    for (const auto& pair : kPairs) {
      const int p = pair[0];
      const int q = pair[1];
      const Scalar apq = a[p][q];
      if (apq == 0) continue;
      const Scalar theta = (a[q][q] - a[p][p]) / (2 * apq);
      // Smaller root of t^2 + 2 theta t - 1 = 0 (rotation angle <= pi/4); for huge theta the
      // square would overflow, and t ~ 1/(2 theta) is exact to rounding.
      const Scalar t =
          std::abs(theta) > 1e150
              ? 1 / (2 * theta)
              : std::copysign(1.0, theta) / (std::abs(theta) + std::sqrt(theta * theta + 1));
      const Scalar c = 1 / std::sqrt(t * t + 1);
      const Scalar s = t * c;
      a[p][p] -= t * apq;
      a[q][q] += t * apq;
      a[p][q] = a[q][p] = 0;
      const int r = 3 - p - q;  // the remaining index
      const Scalar arp = a[r][p];
      const Scalar arq = a[r][q];
      a[r][p] = a[p][r] = c * arp - s * arq;
      a[r][q] = a[q][r] = s * arp + c * arq;
    }
  }
  Scalar e0 = a[0][0], e1 = a[1][1], e2 = a[2][2];
  if (e0 > e1) std::swap(e0, e1);
  if (e1 > e2) std::swap(e1, e2);
  if (e0 > e1) std::swap(e0, e1);
  return Vector3(e0, e1, e2);
}

}  // namespace stiffis::stiffness
