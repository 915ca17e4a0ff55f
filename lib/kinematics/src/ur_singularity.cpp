#include <stiffis/kinematics/ur_singularity.h>

#include <cmath>
#include <Eigen/LU>

namespace stiffis::kinematics {
namespace {

SingularityReport from_trig(const Chain& chain, const JointVector& c, const JointVector& s,
                            const Jacobian& jacobian, const SingularityThresholds& thresholds) {
  SingularityReport report;
  const Scalar reach_cubed = chain.reach_m * chain.reach_m * chain.reach_m;
  if (chain.ur_structure) {
    const auto& j = chain.model.joints;
    const Scalar a2 = j[1].a_m;
    const Scalar a3 = j[2].a_m;
    const Scalar d5 = j[4].d_m;
    // Angle sums from the per-joint sines/cosines: no extra trigonometric calls.
    const Scalar c23 = c(1) * c(2) - s(1) * s(2);
    const Scalar s23 = s(1) * c(2) + c(1) * s(2);
    const Scalar s234 = s23 * c(3) + c23 * s(3);
    report.elbow_sin = std::abs(s(2));
    report.wrist_sin = std::abs(s(4));
    report.shoulder_radius_m = a2 * c(1) + a3 * c23 + d5 * s234;
    report.determinant = a2 * a3 * s(2) * s(4) * report.shoulder_radius_m;
    report.closed_form = true;
    if (report.elbow_sin < thresholds.elbow_sin) report.flags |= kSingularElbow;
    if (report.wrist_sin < thresholds.wrist_sin) report.flags |= kSingularWrist;
    if (std::abs(report.shoulder_radius_m) < thresholds.shoulder_radius_m) {
      report.flags |= kSingularShoulder;
    }
  } else {
    // Fixed-size LU: no heap. Finite for finite J (partial pivoting never divides by a zero
    // pivot: Eigen skips the elimination step of an exactly zero column).
    report.determinant = Eigen::PartialPivLU<Jacobian>(jacobian).determinant();
    if (!std::isfinite(report.determinant)) report.determinant = 0;
  }
  report.normalized_determinant = reach_cubed > 0 ? std::abs(report.determinant) / reach_cubed : 0;
  if (!chain.ur_structure && report.normalized_determinant < thresholds.normalized_determinant) {
    report.flags |= kSingularDeterminant;
  }
  return report;
}

}  // namespace

SingularityReport singularity_report(const Chain& chain, const JointVector& q_rad,
                                     const Jacobian& jacobian,
                                     const SingularityThresholds& thresholds) {
  JointVector c;
  JointVector s;
  for (Eigen::Index i = 0; i < 6; ++i) {
    const Scalar theta = q_rad(i) + chain.links[static_cast<std::size_t>(i)].theta_offset_rad;
    c(i) = std::cos(theta);
    s(i) = std::sin(theta);
  }
  return from_trig(chain, c, s, jacobian, thresholds);
}

SingularityReport singularity_report(const Chain& chain, const JointFrames& frames,
                                     const Jacobian& jacobian,
                                     const SingularityThresholds& thresholds) {
  return from_trig(chain, frames.cos_theta, frames.sin_theta, jacobian, thresholds);
}

}  // namespace stiffis::kinematics
