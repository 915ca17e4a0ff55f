#pragma once
// Every threshold of kinematics, stiffness and planner whose value depends on the precision of
// Scalar, in one place. The double values are the ones the double code was tuned and tested
// with (the double build stays bit-identical); the float values are multiples of float's
// epsilon (1.19e-7), each with the reason for its size. Physical thresholds (singularity
// distances, force bounds, caps) are the same in both builds and stay where they are used.
//
// Cost: compile-time constants.

#include <limits>

#include <stiffis/scalar/scalar.h>

namespace stiffis::kinematics::precision {

/// Float's machine epsilon, the unit of every float value below.
inline constexpr float kFloatEps = std::numeric_limits<float>::epsilon();

/// |DH value - UR value| that still counts as the UR structure (angles to 2 pi, lengths to 1 m):
/// a few float ulps of 2 pi (4.8e-7 each) with a tenfold margin.
inline constexpr Scalar kUrStructure = by_precision(1e-12, 64 * kFloatEps);

/// Frobenius |R^T R - I| a rotation may have (tool, IK target): a float rotation built by trig
/// and products is orthonormal to a few eps; 128 eps (1.5e-5) still rejects a mistyped digit.
inline constexpr Scalar kOrthonormality = by_precision(1e-9, 128 * kFloatEps);

/// Relative |C - C^T| of a link compliance: two float roundings of the same decimal differ by
/// at most an ulp per entry; 16 eps over the Frobenius norm leaves the rounding accepted.
inline constexpr Scalar kComplianceSymmetry = by_precision(1e-9, 16 * kFloatEps);

/// Diagonal shift (relative to max |c_ii|) of the link compliance's PSD Cholesky test: a 6x6
/// float Cholesky's backward error is ~6 eps of the largest entry; 64 eps is a tenfold margin.
inline constexpr Scalar kCompliancePsdShift = by_precision(1e-12, 64 * kFloatEps);

/// Closed-form IK: a square-root or acos argument within this (relative) of its boundary is
/// singular, and clamped when past it by less. The arguments carry a few ulps of the reach
/// (a few eps); 64 eps is a tenfold margin, and clamping moves the reached point by at most
/// 7.6e-6 x reach (the double value: 1e-12 x reach).
inline constexpr Scalar kIkBoundary = by_precision(1e-12, 64 * kFloatEps);

/// Closed-form IK: |sin q5| below this is the wrist singularity (a product of unit vectors,
/// accurate to a few ulps): the same tenfold margin as kIkBoundary.
inline constexpr Scalar kIkWristSin = by_precision(1e-12, 64 * kFloatEps);

/// 3x3 inverse refused when |det| <= this x ||m||_F^3: a float 3x3 determinant is exact to a
/// few eps x ||m||_F^3, so below 64 eps (7.6e-6) it is rounding, not the matrix.
inline constexpr Scalar kInverseRelativeFloor = by_precision(1e-14, 64 * kFloatEps);

/// Beam bending axis: |z - (t.z) t| below this takes x instead (z along the beam). The vector's
/// rounding is ~eps: at 8192 eps (9.8e-4) its normalised direction is good to ~1e-4 rad.
inline constexpr Scalar kBeamAxisParallel = by_precision(1e-6, 8192 * kFloatEps);

/// Planner: smallest relative gain that makes a sample the best. The kernel's float rounding is
/// ~100 eps relative (stiffness to ~1e-5); 1024 eps (1.2e-4) is above it, below any gain worth a
/// motion.
inline constexpr Scalar kMinRelativeGain = by_precision(1e-9, 1024 * kFloatEps);

}  // namespace stiffis::kinematics::precision
