#pragma once
// Singularity measures. For the UR family (Chain::ur_structure) the Jacobian determinant
// factorises as
//   det J = a2 a3 sin(q3) sin(q5) * (a2 cos q2 + a3 cos(q2+q3) + d5 sin(q2+q3+q4))
// (angles as given to the kernel, theta offsets 0): elbow (q3 = 0, arm stretched or folded),
// wrist (q5 = 0, axes 4 and 6 aligned) and shoulder (wrist centre on axis 1: radius 0).
// The determinant is independent of the reference point and of the frame the Jacobian is
// expressed in, so the same value holds for the base and end-frame Jacobians and with a tool.
// For other arms only the numeric determinant is available.
//
// Units: metres (shoulder radius), m^3 (det J); sines dimensionless. Cost: O(1) (three sincos
// or none when frames are given; a fixed-size 6x6 LU for other arms). Memory: no heap.
// Re-entrancy: pure functions. Errors: none; always finite for finite inputs.

#include <stiffis/kinematics/forward_kinematics.h>

#include <cstdint>

namespace stiffis::kinematics {

/// Default thresholds: |sin| < 0.05 is within 2.9 deg of the elbow/wrist singularity, where
/// the Jacobian's condition number exceeds ~20x its regular value; a wrist centre within 10 mm
/// of axis 1 makes the base rotation move the flange by < 10 mm per rad.
struct SingularityThresholds {
  Scalar elbow_sin = Scalar(0.05);           ///< flag when |sin q3| < this
  Scalar wrist_sin = Scalar(0.05);           ///< flag when |sin q5| < this
  Scalar shoulder_radius_m = Scalar(0.010);  ///< flag when |shoulder radius| < this, metres
  /// Other arms: flag when |det J| / reach^3 < this (det J has units m^3).
  Scalar normalized_determinant = Scalar(1e-4);
};

/// Which singularities are near (bits of SingularityReport::flags).
enum SingularityFlag : std::uint8_t {
  kSingularElbow = 1u << 0,        ///< |sin q3| below threshold
  kSingularWrist = 1u << 1,        ///< |sin q5| below threshold
  kSingularShoulder = 1u << 2,     ///< shoulder radius below threshold
  kSingularDeterminant = 1u << 3,  ///< non-UR arm: normalised |det J| below threshold
};

/// The three factors and the determinant. For non-UR arms the factors are 1 (not applicable)
/// and only determinant / normalized_determinant are meaningful.
struct SingularityReport {
  Scalar elbow_sin = 1;               ///< |sin q3|
  Scalar wrist_sin = 1;               ///< |sin q5|
  Scalar shoulder_radius_m = 1;       ///< a2 cos q2 + a3 cos(q2+q3) + d5 sin(q2+q3+q4), signed, m
  Scalar determinant = 0;             ///< det J, m^3 (closed form for UR, numeric LU otherwise)
  Scalar normalized_determinant = 0;  ///< |det J| / reach^3 (dimensionless)
  std::uint8_t flags = 0;             ///< SingularityFlag bits; 0 = regular
  bool closed_form = false;           ///< true when computed from the UR formula
};

/// UR family: closed form from the angles (3 sincos). Other arms: numeric determinant of
/// `jacobian` (fixed-size LU, no heap). Always finite for finite inputs.
[[nodiscard]] SingularityReport singularity_report(const Chain& chain, const JointVector& q_rad,
                                                   const Jacobian& jacobian,
                                                   const SingularityThresholds& thresholds);

/// Same, reusing the joint sines/cosines of a forward pass (no trigonometric calls).
[[nodiscard]] SingularityReport singularity_report(const Chain& chain, const JointFrames& frames,
                                                   const Jacobian& jacobian,
                                                   const SingularityThresholds& thresholds);

}  // namespace stiffis::kinematics
