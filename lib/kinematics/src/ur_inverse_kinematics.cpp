#include <stiffis/kinematics/ur_inverse_kinematics.h>

#include <cmath>
#include <numbers>
#include <Eigen/LU>

namespace stiffis::kinematics {
namespace {

constexpr Scalar kTwoPi = 2 * std::numbers::pi;

// Input rotations rebuilt from 17-digit text are orthonormal to ~1e-16; 1e-9 (the tool's check
// in validate_robot_model) rejects a wrong matrix without rejecting rounded input.
constexpr Scalar kOrthonormalityTolerance = 1e-9;

// Where a square root or an acos argument crosses its boundary (shoulder: wrist centre radius
// below |d4|; elbow: |cos q3| > 1) by less than this, the value is clamped onto the boundary and
// the solution flagged singular; beyond it the branch is unreachable. The arguments carry a
// rounding error of ~1e-15 (a few ulps of the reach), so 1e-12 is a thousandfold margin, and
// clamping moves the reached point by at most ~1e-12 x reach (shoulder: the radius error
// itself; elbow: a2 a3 1e-12 / distance, below 1e-11 m for every preset, stretched or folded),
// far inside the 1e-10 x reach the solutions are checked to.
constexpr Scalar kBoundaryTolerance = 1e-12;

// |sin q5| below this: axes 4 and 6 are parallel to rounding (x6.z1 and y6.z1 are products of
// unit vectors, accurate to a few ulps), q6 is not determined and is taken from the reference.
// Treating it as 0 changes the reached rotation by at most this.
constexpr Scalar kWristSinTolerance = 1e-12;

// The UR geometry read once from a Chain (theta offsets are 0 on the UR structure).
struct UrGeometry {
  Scalar d1, a2, a3, d4, d5, d6;
};

UrGeometry geometry_of(const Chain& chain) {
  const auto& l = chain.links;
  return {l[0].d_m, l[1].a_m, l[2].a_m, l[3].d_m, l[4].d_m, l[5].d_m};
}

// Shared by all branches: the flange pose and its wrist centre p5 = p6 - d6 z6.
struct Target {
  Pose flange;
  Vector3 wrist_centre_m;
};

// One shoulder root: q1 and the wrist centre's coordinate rho along x1 = (c1, s1, 0).
struct ShoulderRoot {
  Scalar q1 = 0, c1 = 1, s1 = 0, rho_m = 0;
  std::uint8_t singular = 0;
};

// One (shoulder, wrist) pair: q5, q6 and the sum q234 with its cosine and sine.
struct WristSolution {
  Scalar q5 = 0, q6 = 0, q234 = 0, c234 = 1, s234 = 0;
  std::uint8_t singular = 0;
};

bool is_finite(const Pose& pose) {
  return pose.rotation.allFinite() && pose.translation_m.allFinite();
}

bool is_rotation(const Matrix3& rotation) {
  const Scalar error = (rotation.transpose() * rotation - Matrix3::Identity()).norm();
  return error < kOrthonormalityTolerance && rotation.determinant() > 0;
}

Pose inverse(const Pose& pose) {
  const Matrix3 transposed = pose.rotation.transpose();
  return Pose{transposed, -(transposed * pose.translation_m)};
}

IkStatus prepare_target(const Chain& chain, const Pose& end_pose, const JointVector& reference,
                        Target& target) {
  if (!chain.ur_structure) return IkStatus::kNotUrStructure;
  const UrGeometry g = geometry_of(chain);
  // The planar 2R divides by a2 a3: without both links the arm has no elbow.
  if (g.a2 == 0 || g.a3 == 0) return IkStatus::kNotUrStructure;
  if (!is_finite(end_pose) || !reference.allFinite() || !is_rotation(end_pose.rotation)) {
    return IkStatus::kNotFinite;
  }
  target.flange = chain.model.has_tool ? end_pose * inverse(chain.model.tool) : end_pose;
  target.wrist_centre_m = target.flange.translation_m - g.d6 * target.flange.rotation.col(2);
  return IkStatus::kOk;
}

// The wrist centre lies at d4 along z1 = (s1, -c1, 0) from the plane of x1 and z0, so
//   p5x = rho c1 + d4 s1,  p5y = rho s1 - d4 c1,  rho = +-sqrt(px^2 + py^2 - d4^2),
// solved for (c1, s1) without a trigonometric call. shoulder_right picks rho > 0.
bool solve_shoulder(const Chain& chain, const Target& target, bool shoulder_right,
                    const JointVector& reference, ShoulderRoot& root) {
  const UrGeometry g = geometry_of(chain);
  const Scalar px = target.wrist_centre_m.x();
  const Scalar py = target.wrist_centre_m.y();
  const Scalar radius = std::hypot(px, py);
  const Scalar tolerance = kBoundaryTolerance * chain.reach_m;
  const Scalar excess = radius - std::abs(g.d4);
  if (excess < -tolerance) return false;
  root = ShoulderRoot{};
  if (radius <= tolerance) {
    // Wrist centre on axis 1 (only possible with d4 = 0): every q1 reaches it.
    root.q1 = reference(0);
    root.c1 = std::cos(root.q1);
    root.s1 = std::sin(root.q1);
    root.singular = kIkShoulderSingular;
    return true;
  }
  Scalar rho = 0;
  if (excess <= tolerance) {
    root.singular = kIkShoulderSingular;
  } else {
    rho = std::sqrt(excess * (radius + std::abs(g.d4)));
    if (!shoulder_right) rho = -rho;
  }
  const Scalar radius_squared = radius * radius;
  root.c1 = (rho * px - g.d4 * py) / radius_squared;
  root.s1 = (g.d4 * px + rho * py) / radius_squared;
  root.q1 = std::atan2(root.s1, root.c1);
  root.rho_m = rho;
  return true;
}

// With z1 = (s1, -c1, 0) the flange axes satisfy z6.z1 = c5, x6.z1 = c6 s5, y6.z1 = -s6 s5,
// and x4 = c5 (c6 x6 - s6 y6) - s5 z6 = c234 x1 + s234 z0.
WristSolution solve_wrist(const Target& target, const ShoulderRoot& root, bool flipped,
                          const JointVector& reference) {
  const Matrix3& r = target.flange.rotation;
  const Vector3 z1(root.s1, -root.c1, 0);
  const Scalar x6_z1 = r.col(0).dot(z1);
  const Scalar y6_z1 = r.col(1).dot(z1);
  WristSolution wrist;
  const Scalar c5 = r.col(2).dot(z1);
  Scalar s5 = std::hypot(x6_z1, y6_z1);
  Scalar c6 = 0;
  Scalar s6 = 0;
  if (s5 < kWristSinTolerance) {
    s5 = 0;
    wrist.q6 = reference(5);
    c6 = std::cos(wrist.q6);
    s6 = std::sin(wrist.q6);
    wrist.singular = kIkWristSingular;
  } else {
    if (flipped) s5 = -s5;
    c6 = x6_z1 / s5;
    s6 = -y6_z1 / s5;
    wrist.q6 = std::atan2(s6, c6);
  }
  wrist.q5 = std::atan2(s5, c5);
  const Vector3 x4 = c5 * (c6 * r.col(0) - s6 * r.col(1)) - s5 * r.col(2);
  const Scalar along_x1 = x4.x() * root.c1 + x4.y() * root.s1;
  const Scalar along_z0 = x4.z();
  const Scalar norm = std::hypot(along_x1, along_z0);
  wrist.c234 = along_x1 / norm;
  wrist.s234 = along_z0 / norm;
  wrist.q234 = std::atan2(along_z0, along_x1);
  return wrist;
}

// Planar 2R in the arm plane (x1, z0) from o1 to o4 = p5 - d5 z4, z4 = s234 x1 - c234 z0:
//   u = a2 c2 + a3 c23 = rho - d5 s234,  v = a2 s2 + a3 s23 = p5z - d1 + d5 c234.
// Returns false when the elbow cannot reach (|cos q3| beyond 1 by more than the tolerance).
bool solve_elbow(const Chain& chain, const Target& target, const ShoulderRoot& root,
                 const WristSolution& wrist, bool elbow_down, const JointVector& reference,
                 IkSolution& solution) {
  const UrGeometry g = geometry_of(chain);
  const Scalar u = root.rho_m - g.d5 * wrist.s234;
  const Scalar v = target.wrist_centre_m.z() - g.d1 + g.d5 * wrist.c234;
  Scalar c3 = (u * u + v * v - g.a2 * g.a2 - g.a3 * g.a3) / (2 * g.a2 * g.a3);
  if (std::abs(c3) > 1 + kBoundaryTolerance) return false;
  std::uint8_t singular = root.singular | wrist.singular;
  Scalar s3 = 0;
  if (std::abs(c3) >= 1 - kBoundaryTolerance) {
    c3 = c3 > 0 ? 1 : -1;
    singular |= kIkElbowSingular;
  } else {
    s3 = std::sqrt((1 - c3) * (1 + c3));
    if (elbow_down) s3 = -s3;
  }
  const Scalar q3 = std::atan2(s3, c3);
  // (u, v) is (a2 + a3 c3, a3 s3) turned by q2.
  const Scalar k1 = g.a2 + g.a3 * c3;
  const Scalar k2 = g.a3 * s3;
  const Scalar y = k1 * v - k2 * u;
  const Scalar x = k1 * u + k2 * v;
  // Both zero: wrist centre on axis 2 (a folded arm with |a2| = |a3|), q2 is free.
  const Scalar q2 = (x == 0 && y == 0) ? reference(1) : std::atan2(y, x);
  solution.q_rad << root.q1, q2, q3, wrist.q234 - q2 - q3, wrist.q5, wrist.q6;
  solution.singular = singular;
  return true;
}

// The 2 pi multiple of `angle_rad` nearest `reference_rad` (ties to the lower value) within
// [min_rad, max_rad]; false when no multiple fits. The distance is convex in the multiple, so
// the nearest admissible one is the unconstrained nearest clamped to the admissible range.
// Doubles throughout: a far reference or wide limits cannot overflow an integer.
bool wrap_into_limits(Scalar angle_rad, Scalar reference_rad, const JointDh& joint,
                      Scalar& wrapped_rad) {
  const Scalar lowest = std::ceil((joint.min_rad - angle_rad) / kTwoPi);
  const Scalar highest = std::floor((joint.max_rad - angle_rad) / kTwoPi);
  Scalar turns = std::ceil((reference_rad - angle_rad) / kTwoPi - 0.5);
  if (turns < lowest) turns = lowest;
  if (turns > highest) turns = highest;
  Scalar candidate = angle_rad + turns * kTwoPi;
  // The divisions round: step once inward when the candidate lands just outside.
  if (candidate < joint.min_rad) candidate += kTwoPi;
  if (candidate > joint.max_rad) candidate -= kTwoPi;
  if (candidate < joint.min_rad || candidate > joint.max_rad) return false;
  wrapped_rad = candidate;
  return true;
}

bool wrap_solution(const Chain& chain, const JointVector& reference, IkSolution& solution) {
  for (Eigen::Index i = 0; i < 6; ++i) {
    const JointDh& joint = chain.model.joints[static_cast<std::size_t>(i)];
    if (!wrap_into_limits(solution.q_rad(i), reference(i), joint, solution.q_rad(i))) {
      return false;
    }
  }
  return true;
}

// Counts of what the branches reached, to tell kUnreachable from kOutsideLimits.
struct BranchOutcome {
  bool reached = false;
  bool within_limits = false;
};

BranchOutcome solve_one(const Chain& chain, const Target& target, const ShoulderRoot& root,
                        const WristSolution& wrist, std::uint8_t branch,
                        const JointVector& reference, IkSolution& solution) {
  BranchOutcome outcome;
  if (!solve_elbow(chain, target, root, wrist, (branch & kIkBranchElbowDown) != 0, reference,
                   solution)) {
    return outcome;
  }
  outcome.reached = true;
  solution.branch = branch;
  outcome.within_limits = wrap_solution(chain, reference, solution);
  return outcome;
}

IkStatus status_of(bool reached, bool within_limits) {
  if (within_limits) return IkStatus::kOk;
  return reached ? IkStatus::kOutsideLimits : IkStatus::kUnreachable;
}

}  // namespace

IkStatus solve_ur_ik(const Chain& chain, const Pose& end_pose, const JointVector& reference_rad,
                     IkSolutions& out) {
  out.count = 0;
  Target target;
  const IkStatus prepared = prepare_target(chain, end_pose, reference_rad, target);
  if (prepared != IkStatus::kOk) return prepared;
  bool reached = false;
  bool within_limits = false;
  for (std::uint8_t shoulder = 0; shoulder < 2; ++shoulder) {
    ShoulderRoot root;
    if (!solve_shoulder(chain, target, shoulder != 0, reference_rad, root)) continue;
    for (std::uint8_t flipped = 0; flipped < 2; ++flipped) {
      const WristSolution wrist = solve_wrist(target, root, flipped != 0, reference_rad);
      for (std::uint8_t elbow = 0; elbow < 2; ++elbow) {
        const auto branch = static_cast<std::uint8_t>(shoulder * kIkBranchShoulderRight +
                                                      flipped * kIkBranchWristFlipped + elbow);
        IkSolution& slot = out.solution[out.count];
        const BranchOutcome outcome =
            solve_one(chain, target, root, wrist, branch, reference_rad, slot);
        reached = reached || outcome.reached;
        if (outcome.within_limits) {
          within_limits = true;
          ++out.count;
        }
      }
    }
  }
  return status_of(reached, within_limits);
}

IkStatus solve_ur_ik_branch(const Chain& chain, const Pose& end_pose, std::uint8_t branch,
                            const JointVector& reference_rad, IkSolution& out) {
  if (branch >= kMaxIkSolutions) return IkStatus::kInvalidBranch;
  Target target;
  const IkStatus prepared = prepare_target(chain, end_pose, reference_rad, target);
  if (prepared != IkStatus::kOk) return prepared;
  ShoulderRoot root;
  if (!solve_shoulder(chain, target, (branch & kIkBranchShoulderRight) != 0, reference_rad, root)) {
    return IkStatus::kUnreachable;
  }
  const WristSolution wrist =
      solve_wrist(target, root, (branch & kIkBranchWristFlipped) != 0, reference_rad);
  IkSolution solution;
  const BranchOutcome outcome =
      solve_one(chain, target, root, wrist, branch, reference_rad, solution);
  if (outcome.within_limits) out = solution;
  return status_of(outcome.reached, outcome.within_limits);
}

std::uint8_t ur_ik_branch_of(const Chain& chain, const JointVector& q_rad) {
  if (!chain.ur_structure) return 0;
  const UrGeometry g = geometry_of(chain);
  const Scalar q23 = q_rad(1) + q_rad(2);
  const Scalar rho =
      g.a2 * std::cos(q_rad(1)) + g.a3 * std::cos(q23) + g.d5 * std::sin(q23 + q_rad(3));
  std::uint8_t branch = 0;
  if (rho > 0) branch |= kIkBranchShoulderRight;
  if (std::sin(q_rad(4)) < 0) branch |= kIkBranchWristFlipped;
  if (std::sin(q_rad(2)) < 0) branch |= kIkBranchElbowDown;
  return branch;
}

const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::kOk:
      return "solved";
    case IkStatus::kNotUrStructure:
      return "robot is not of the UR structure (closed-form IK needs it)";
    case IkStatus::kNotFinite:
      return "pose or reference not finite, or rotation not orthonormal";
    case IkStatus::kUnreachable:
      return "pose out of reach";
    case IkStatus::kOutsideLimits:
      return "pose reached only outside the joint limits";
    case IkStatus::kInvalidBranch:
      return "branch index above 7";
  }
  return "unknown inverse-kinematics status";
}

}  // namespace stiffis::kinematics
