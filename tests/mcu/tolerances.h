#pragma once
// How closely the image must agree with the host's double x86-64 goldens, per kind of
// observation (observer.h). Two builds of the image: float (the MCU default) and double.
//
// Float: the single-precision unit roundoff is u = 2^-24 = 6.0e-8 (eps 1.2e-7).
//  * Kernel stiffness and deflection: relative 1e-5. The kernel is a fixed chain of about 300
//    products and sums (FK, J, J K^-1 J^T, a 3x3 solve and eigenvalues), with cancellation only
//    in the compliance's smallest directions; a posture loses one or two decimal digits of
//    float's seven, so 1e-5 is about 170 u, the figure (measured 4.2e-7 at most, the
//    near-singular posture 1 included).
//  * The condition number kappa = (1/3) ||C_t||_F ||C_t^-1||_F: relative 1e-6 x kappa. Inverting
//    C_t multiplies the relative error of its entries (about 1e-6, the same chain) by up to
//    kappa, so a fixed relative bound would be wrong for the ill-conditioned postures (kappa 27
//    to 109 here; measured 1.1e-5 relative at kappa 92, 1.2e-7 x kappa).
//  * Stability: absolute 1e-4 of the output's range (32.61 - 0.0361 = 32.57, so 3.3e-3). The
//    centroid is a ratio of two sums over 101 samples of clipped memberships: each sum is
//    accurate to about 101 u relative, and the inputs themselves arrive rounded to float.
//  * Decoded values: relative 1e-6 (raw x scale, one rounding of the product, a few u).
//  * Quantized wire fields: 1 LSB. The field is round(x / scale); the float x differs from the
//    double one by far less than an LSB (1e-5 x 1326 N/mm = 0.013 N/mm against 0.1), so the
//    two round alike except when x lies that close to a rounding boundary (x / scale within
//    1e-5 x x / scale of a half-integer), and then by exactly one LSB.
//  * Exact kinds (statuses, counters, frame bytes): equal.
// Double: the image computes what x86-64 computes, except newlib's libm (sin, cos, exp, sqrt)
// may round differently from glibc's by an ulp: 1e-12 relative for every value (the condition
// number 1e-14 x kappa), 0 LSB on the wire (frames identical).

#include <type_traits>

#include <stiffis/fuzzy/capacity.h>
#include <stiffis/kinematics/types.h>
#include "observer.h"

namespace stiffis::mcu_test {

/// True in the float image (the engine's Scalar is float).
inline constexpr bool kFloatImage = std::is_same_v<fuzzy::Scalar, float>;

/// Width of the stability output's range in the shipped rules, [0.0361, 32.61].
inline constexpr double kStabilityRange = 32.61 - 0.0361;

/// The bound of `kind`, in the unit of its error (error_of()).
[[nodiscard]] constexpr double tolerance(Kind kind) {
  switch (kind) {
    case Kind::kExact:
      return 0;
    case Kind::kStiffness:
    case Kind::kDeformation:
      return kFloatImage ? 1e-5 : 1e-12;  // readme-tests: cortex-m4f-image 1e-5 1e-12
    case Kind::kCondition:
      return kFloatImage ? 1e-6 : 1e-14;  // readme-tests: cortex-m4f-image 1e-6 1e-14
    case Kind::kStability:
      return kFloatImage ? 1e-4 : 1e-12;  // readme-tests: cortex-m4f-image 1e-4
    case Kind::kDecoded:
      return kFloatImage ? 1e-6 : 1e-12;  // readme-tests: cortex-m4f-image 1e-6
    case Kind::kWireLsb:
      return kFloatImage ? 1 : 0;
  }
  return 0;
}

/// The error of `got` against the golden `want` as tolerance() measures it: relative for the
/// kernel and decoded values (absolute below 1e-30), relative per unit of itself for the
/// condition number, a fraction of the stability range for the stability, the absolute
/// difference otherwise (LSBs for the wire fields).
[[nodiscard]] double error_of(Kind kind, double got, double want);

}  // namespace stiffis::mcu_test
