#include <stiffis/kinematics/ur_inverse_kinematics.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <Eigen/LU>

#include <stiffis/kinematics/precision.h>

namespace stiffis::kinematics {
namespace {

constexpr Scalar kTwoPi = 2 * std::numbers::pi_v<Scalar>;

// Input rotations rebuilt from 17-digit text are orthonormal to ~1e-16; 1e-9 (the tool's check
// in validate_robot_model) rejects a wrong matrix without rejecting rounded input.
constexpr Scalar kOrthonormalityTolerance = precision::kOrthonormality;

// A square root or an acos argument (shoulder: wrist-centre radius minus |d4|; elbow:
// 1 - |cos q3|) within this of its boundary is flagged singular; one past the boundary by less
// than this is clamped onto it, beyond that the branch is unreachable. The arguments carry a
// rounding error of ~1e-15 (a few ulps of the reach), so 1e-12 is a thousandfold margin, and
// clamping moves the reached point by at most ~1e-12 x reach (shoulder: the radius error
// itself; elbow: a2 a3 1e-12 / distance, below 1e-11 m for every preset, stretched or folded),
// far inside the 1e-10 x reach the solutions are checked to. Inside the boundary nothing is
// clamped: the solution stays exact, and the two branches across the boundary differ by at
// most ~sqrt(1e-12) rad.
constexpr Scalar kBoundaryTolerance = precision::kIkBoundary;

// |sin q5| below this: axes 4 and 6 are parallel to rounding (x6.z1 and y6.z1 are products of
// unit vectors, accurate to a few ulps), q6 is not determined and is taken from the reference.
// Treating it as 0 changes the reached rotation by at most this.
constexpr Scalar kWristSinTolerance = precision::kIkWristSin;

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
  // The wrist centre lies within |d1| + |a2| + |a3| + |d4| + |d5| <= reach of the base. Refusing
  // it beyond keeps every later square finite (a 1e200 m pose would overflow to inf and NaN).
  if (!(scaled_norm(target.wrist_centre_m) <= chain.reach_m)) return IkStatus::kUnreachable;
  return IkStatus::kOk;
}

// The wrist centre lies at d4 along z1 = (s1, -c1, 0) from the plane of x1 and z0, so
//   p5x = rho c1 + d4 s1,  p5y = rho s1 - d4 c1,  rho = +-sqrt(px^2 + py^2 - d4^2),
// solved for (c1, s1) without a trigonometric call. shoulder_right picks rho > 0. The comment
// of kBoundaryTolerance bounds what clamping rho to 0 costs.
bool solve_shoulder(const Chain& chain, const Target& target, bool shoulder_right,
                    const JointVector& reference, ShoulderRoot& root) {
  const UrGeometry g = geometry_of(chain);
  const Scalar px = target.wrist_centre_m.x();
  const Scalar py = target.wrist_centre_m.y();
  const Scalar radius = std::sqrt(px * px + py * py);
  const Scalar tolerance = kBoundaryTolerance * chain.reach_m;
  const Scalar excess = radius - std::abs(g.d4);
  if (!(excess >= -tolerance)) return false;
  root = ShoulderRoot{};
  if (radius <= tolerance) {
    // Wrist centre on axis 1 (only possible with d4 = 0): every q1 reaches it.
    root.q1 = reference(0);
    root.c1 = std::cos(root.q1);
    root.s1 = std::sin(root.q1);
    root.singular = kIkShoulderSingular;
    return true;
  }
  if (excess <= tolerance) root.singular = kIkShoulderSingular;
  Scalar rho = std::sqrt(std::max(excess, Scalar(0)) * (radius + std::abs(g.d4)));
  if (!shoulder_right) rho = -rho;
  // Divided by |(rho, d4)| |p5 xy| rather than |p5 xy|^2 so that (c1, s1) stays a unit vector
  // when rho was clamped: z1 must be unit for the rotation to be exact.
  const Scalar scale = std::sqrt(rho * rho + g.d4 * g.d4) * radius;
  root.c1 = (rho * px - g.d4 * py) / scale;
  root.s1 = (g.d4 * px + rho * py) / scale;
  root.q1 = std::atan2(root.s1, root.c1);
  root.rho_m = rho;
  return true;
}

// With z1 = (s1, -c1, 0) the flange axes satisfy z6.z1 = c5, x6.z1 = c6 s5, y6.z1 = -s6 s5,
// and x4 = c5 (c6 x6 - s6 y6) - s5 z6 = c234 x1 + s234 z0.
// At the wrist singularity the rotation fixes only q234 + sign(c5) q6, and q234 also swings
// o4 = p5 - d5 z4 on a circle of radius d5 about the wrist centre: the reference's q6 can leave
// the elbow out of reach where another q6 reaches. Then the nearest q234 (so the nearest q6) at
// which the planar distance D lies in [||a2| - |a3||, |a2| + |a3|] is taken, from
//   D^2 = W^2 + d5^2 - 2 d5 W sin(q234 - psi),  (W, psi) the polar form of (rho, p5z - d1).
void keep_elbow_in_reach(const Chain& chain, const Target& target, const ShoulderRoot& root,
                         Scalar c5, WristSolution& wrist) {
  const UrGeometry g = geometry_of(chain);
  const Scalar along = root.rho_m;
  const Scalar up = target.wrist_centre_m.z() - g.d1;
  const Scalar w = std::sqrt(along * along + up * up);
  const Scalar scale = 2 * g.d5 * w;
  if (scale == 0) return;  // D does not depend on q234
  const Scalar inner = std::abs(std::abs(g.a2) - std::abs(g.a3));
  const Scalar outer = std::abs(g.a2) + std::abs(g.a3);
  const Scalar base = w * w + g.d5 * g.d5;
  Scalar low = (base - outer * outer) / scale;
  Scalar high = (base - inner * inner) / scale;
  if (scale < 0) std::swap(low, high);
  low = std::max(low, Scalar(-1));
  high = std::min(high, Scalar(1));
  if (low > high) return;  // no q234 reaches: the elbow reports it unreachable
  const Scalar sine = (wrist.s234 * along - wrist.c234 * up) / w;  // sin(q234 - psi)
  if (sine >= low && sine <= high) return;
  // sin(theta) in [low, high]: theta in [asin low, asin high] or [pi - asin high, pi - asin low].
  const Scalar theta = wrist.q234 - std::atan2(up, along);
  const Scalar edges[4] = {std::asin(low), std::asin(high),
                           std::numbers::pi_v<Scalar> - std::asin(high),
                           std::numbers::pi_v<Scalar> - std::asin(low)};
  Scalar shift = std::remainder(edges[0] - theta, kTwoPi);
  for (const Scalar edge : edges) {
    const Scalar candidate = std::remainder(edge - theta, kTwoPi);
    if (std::abs(candidate) < std::abs(shift)) shift = candidate;
  }
  wrist.q234 += shift;
  wrist.q6 -= (c5 > 0 ? shift : -shift);
  wrist.c234 = std::cos(wrist.q234);
  wrist.s234 = std::sin(wrist.q234);
}

// The wrist with sin q5 >= 0; wrist_flipped() gives the other sign.
WristSolution solve_wrist(const Chain& chain, const Target& target, const ShoulderRoot& root,
                          const JointVector& reference) {
  const Matrix3& r = target.flange.rotation;
  const Vector3 z1(root.s1, -root.c1, 0);
  const Scalar x6_z1 = r.col(0).dot(z1);
  const Scalar y6_z1 = r.col(1).dot(z1);
  WristSolution wrist;
  const Scalar c5 = r.col(2).dot(z1);
  Scalar s5 = std::sqrt(x6_z1 * x6_z1 + y6_z1 * y6_z1);
  Scalar c6 = 0;
  Scalar s6 = 0;
  if (s5 < kWristSinTolerance) {
    s5 = 0;
    wrist.q6 = reference(5);
    c6 = std::cos(wrist.q6);
    s6 = std::sin(wrist.q6);
    wrist.singular = kIkWristSingular;
  } else {
    c6 = x6_z1 / s5;
    s6 = -y6_z1 / s5;
    wrist.q6 = std::atan2(s6, c6);
  }
  wrist.q5 = std::atan2(s5, c5);
  const Vector3 x4 = c5 * (c6 * r.col(0) - s6 * r.col(1)) - s5 * r.col(2);
  const Scalar along_x1 = x4.x() * root.c1 + x4.y() * root.s1;
  const Scalar along_z0 = x4.z();
  const Scalar norm = std::sqrt(along_x1 * along_x1 + along_z0 * along_z0);
  wrist.c234 = along_x1 / norm;
  wrist.s234 = along_z0 / norm;
  wrist.q234 = std::atan2(along_z0, along_x1);
  if (wrist.singular != 0) keep_elbow_in_reach(chain, target, root, c5, wrist);
  return wrist;
}

// The other sign of sin q5: s5 -> -s5 turns (c6, s6) into (-c6, -s6) and x4 into -x4, so
// q5 -> -q5, q6 -> q6 + pi, q234 -> q234 + pi, with no trigonometric call. At the wrist
// singularity both signs are the same solution.
WristSolution wrist_flipped(const WristSolution& wrist) {
  if (wrist.singular != 0) return wrist;
  WristSolution flipped = wrist;
  flipped.q5 = -wrist.q5;
  flipped.q6 = wrist.q6 + std::numbers::pi_v<Scalar>;
  flipped.q234 = wrist.q234 + std::numbers::pi_v<Scalar>;
  flipped.c234 = -wrist.c234;
  flipped.s234 = -wrist.s234;
  return flipped;
}

WristSolution solve_wrist_branch(const Chain& chain, const Target& target, const ShoulderRoot& root,
                                 bool flipped, const JointVector& reference) {
  const WristSolution wrist = solve_wrist(chain, target, root, reference);
  return flipped ? wrist_flipped(wrist) : wrist;
}

// Planar 2R in the arm plane (x1, z0) from o1 to o4 = p5 - d5 z4, z4 = s234 x1 - c234 z0:
//   u = a2 c2 + a3 c23 = rho - d5 s234,  v = a2 s2 + a3 s23 = p5z - d1 + d5 c234,
// shared by both elbows: they differ only in the sign of s3 (and so of q3).
struct ElbowPair {
  Scalar u = 0, v = 0, c3 = 1, s3 = 0, q3 = 0;  // s3 >= 0, q3 = atan2(s3, c3)
  bool on_axis_2 = false;
  std::uint8_t singular = 0;
};

// False when the elbow cannot reach (|cos q3| beyond 1 by more than the tolerance).
bool solve_elbow_pair(const Chain& chain, const Target& target, const ShoulderRoot& root,
                      const WristSolution& wrist, ElbowPair& pair) {
  const UrGeometry g = geometry_of(chain);
  pair.u = root.rho_m - g.d5 * wrist.s234;
  pair.v = target.wrist_centre_m.z() - g.d1 + g.d5 * wrist.c234;
  const Scalar distance_squared = pair.u * pair.u + pair.v * pair.v;
  const Scalar c3 = (distance_squared - g.a2 * g.a2 - g.a3 * g.a3) / (2 * g.a2 * g.a3);
  if (!(std::abs(c3) <= 1 + kBoundaryTolerance)) return false;
  pair.singular = root.singular | wrist.singular;
  if (std::abs(c3) >= 1 - kBoundaryTolerance) pair.singular |= kIkElbowSingular;
  pair.c3 = std::clamp(c3, Scalar(-1), Scalar(1));
  pair.s3 = std::sqrt((1 - pair.c3) * (1 + pair.c3));
  pair.q3 = std::atan2(pair.s3, pair.c3);
  // o4 on axis 2 (a folded arm with |a2| = |a3|): q2 is free. Any q2 then moves o4 by at most
  // twice the distance, <= 2e-12 x reach.
  const Scalar axis_tolerance = kBoundaryTolerance * chain.reach_m;
  pair.on_axis_2 = distance_squared <= axis_tolerance * axis_tolerance;
  return true;
}

void solve_elbow(const Chain& chain, const ShoulderRoot& root, const WristSolution& wrist,
                 const ElbowPair& pair, bool elbow_down, const JointVector& reference,
                 IkSolution& solution) {
  const UrGeometry g = geometry_of(chain);
  const Scalar s3 = elbow_down ? -pair.s3 : pair.s3;
  const Scalar q3 = elbow_down ? -pair.q3 : pair.q3;
  // (u, v) is (a2 + a3 c3, a3 s3) turned by q2.
  const Scalar k1 = g.a2 + g.a3 * pair.c3;
  const Scalar k2 = g.a3 * s3;
  const Scalar y = k1 * pair.v - k2 * pair.u;
  const Scalar x = k1 * pair.u + k2 * pair.v;
  const Scalar q2 = pair.on_axis_2 ? reference(1) : std::atan2(y, x);
  solution.q_rad << root.q1, q2, q3, wrist.q234 - q2 - q3, wrist.q5, wrist.q6;
  solution.singular = pair.singular;
}

// The 2 pi multiple of `angle_rad` nearest `reference_rad` (ties to the lower value) within
// [min_rad, max_rad]; false when no multiple fits. The distance is convex in the multiple, so
// when the unconstrained nearest lies beyond a limit, the admissible multiple nearest that limit
// is the answer. Floating point throughout: a far reference or wide limits cannot overflow an
// integer.
bool wrap_into_limits(Scalar angle_rad, Scalar reference_rad, const JointDh& joint,
                      Scalar& wrapped_rad) {
  constexpr Scalar kTurnsPerRad = 1 / kTwoPi;
  Scalar candidate =
      angle_rad + kTwoPi * std::ceil((reference_rad - angle_rad) * kTurnsPerRad - Scalar(0.5));
  if (candidate > joint.max_rad) {
    candidate -= kTwoPi * std::ceil((candidate - joint.max_rad) * kTurnsPerRad);
  } else if (candidate < joint.min_rad) {
    candidate += kTwoPi * std::ceil((joint.min_rad - candidate) * kTurnsPerRad);
  }
  // The products round: step once inward when the candidate lands just outside.
  if (candidate > joint.max_rad) candidate -= kTwoPi;
  if (candidate < joint.min_rad) candidate += kTwoPi;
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

// Whether a branch reached the pose and fitted the limits, to tell kUnreachable from
// kOutsideLimits.
struct BranchOutcome {
  bool reached = false;
  bool within_limits = false;
};

bool finish(const Chain& chain, const ShoulderRoot& root, const WristSolution& wrist,
            const ElbowPair& pair, std::uint8_t branch, const JointVector& reference,
            IkSolution& solution) {
  solve_elbow(chain, root, wrist, pair, (branch & kIkBranchElbowDown) != 0, reference, solution);
  solution.branch = branch;
  return wrap_solution(chain, reference, solution);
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
  BranchOutcome outcome;
  for (std::uint8_t shoulder = 0; shoulder < 2; ++shoulder) {
    ShoulderRoot root;
    if (!solve_shoulder(chain, target, shoulder != 0, reference_rad, root)) continue;
    const WristSolution unflipped = solve_wrist(chain, target, root, reference_rad);
    for (std::uint8_t flipped = 0; flipped < 2; ++flipped) {
      const WristSolution wrist = flipped != 0 ? wrist_flipped(unflipped) : unflipped;
      ElbowPair pair;
      if (!solve_elbow_pair(chain, target, root, wrist, pair)) continue;
      outcome.reached = true;
      for (std::uint8_t elbow = 0; elbow < 2; ++elbow) {
        const auto branch = static_cast<std::uint8_t>(shoulder * kIkBranchShoulderRight +
                                                      flipped * kIkBranchWristFlipped + elbow);
        if (finish(chain, root, wrist, pair, branch, reference_rad, out.solution[out.count])) {
          outcome.within_limits = true;
          ++out.count;
        }
      }
    }
  }
  return status_of(outcome.reached, outcome.within_limits);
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
      solve_wrist_branch(chain, target, root, (branch & kIkBranchWristFlipped) != 0, reference_rad);
  ElbowPair pair;
  if (!solve_elbow_pair(chain, target, root, wrist, pair)) return IkStatus::kUnreachable;
  IkSolution solution;
  if (!finish(chain, root, wrist, pair, branch, reference_rad, solution)) {
    return IkStatus::kOutsideLimits;
  }
  out = solution;
  return IkStatus::kOk;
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
