#include "symmetric_eigen3.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace stiffis::stiffness {

Vector3 symmetric_eigenvalues3(const Matrix3& m) {
  const Matrix3 symmetric = 0.5 * (m + m.transpose());
  const Scalar scale = symmetric.cwiseAbs().maxCoeff();
  if (!(scale > 0)) return Vector3::Zero();
  const Matrix3 a = symmetric / scale;  // entries in [-1, 1]: no overflow in the squares below
  // A = q I + p B with tr B = 0, ||B||_F^2 = 6; the eigenvalues of B are 2 cos(phi + 2 pi k / 3)
  // with cos(3 phi) = det(B) / 2.
  const Scalar q = a.trace() / 3;
  const Scalar off = a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2);
  const Scalar d0 = a(0, 0) - q;
  const Scalar d1 = a(1, 1) - q;
  const Scalar d2 = a(2, 2) - q;
  if (off == 0) {  // diagonal: exact, and no acos of a rounded +-1 for repeated entries
    Scalar e0 = symmetric(0, 0), e1 = symmetric(1, 1), e2 = symmetric(2, 2);
    if (e0 > e1) std::swap(e0, e1);
    if (e1 > e2) std::swap(e1, e2);
    if (e0 > e1) std::swap(e0, e1);
    return Vector3(e0, e1, e2);
  }
  const Scalar p = std::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2 * off) / 6);
  if (!(p > 0)) return Vector3::Constant(q * scale);  // a multiple of the identity
  const Scalar b00 = d0 / p, b11 = d1 / p, b22 = d2 / p;
  const Scalar b01 = a(0, 1) / p, b02 = a(0, 2) / p, b12 = a(1, 2) / p;
  const Scalar det_b =
      b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  Scalar r = det_b / 2;
  r = r < -1 ? -1 : (r > 1 ? 1 : r);  // rounding can push |r| just past 1
  const Scalar phi = std::acos(r) / 3;
  const Scalar c = std::cos(phi);
  const Scalar s = std::sin(phi);
  // cos(phi + 2 pi / 3) = -c/2 - (sqrt 3 / 2) s; no second trigonometric call.
  constexpr Scalar kHalfSqrt3 = 0.8660254037844386;
  Scalar largest = q + 2 * p * c;
  Scalar smallest = q + 2 * p * (-0.5 * c - kHalfSqrt3 * s);
  Scalar middle = 3 * q - largest - smallest;
  if (smallest > middle) std::swap(smallest, middle);
  if (middle > largest) std::swap(middle, largest);
  if (smallest > middle) std::swap(smallest, middle);
  return Vector3(smallest, middle, largest) * scale;
}

}  // namespace stiffis::stiffness
