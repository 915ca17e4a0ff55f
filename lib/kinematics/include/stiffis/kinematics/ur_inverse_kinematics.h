#pragma once
// Closed-form inverse kinematics of the Universal Robots structure (Chain::ur_structure: parallel
// axes 2, 3 and 4 and an offset wrist). Any robot file with that geometry is accepted, not only
// the presets.
//
// Branches: a pose has up to eight solutions, two choices each of
//   bit 2  shoulder: the two q1 roots, told apart by the sign of the wrist centre
//          p5 = p6 - d6 z6 along x1 = (cos q1, sin q1, 0),
//          rho = a2 cos q2 + a3 cos(q2+q3) + d5 sin(q2+q3+q4) (ur_singularity's shoulder
//          radius): 0 = rho <= 0 (with d4 > 0, as on every preset, the offset d4 z1 points to
//          the + side of the plane of axis 1 and p5, normal z0 x p5: "left"), 1 = rho > 0,
//   bit 1  wrist:    the sign of sin(q5) (0 = sin q5 >= 0, 1 = flipped),
//   bit 0  elbow:    the sign of sin(q3) (0 = sin q3 >= 0, "elbow up"; 1 = "elbow down"),
// so branch index = shoulder * 4 + wrist * 2 + elbow. ur_ik_branch_of(q) gives the branch of a
// posture, so a caller can stay on it (solve_ur_ik_branch()).
//
// Angles: each joint is wrapped by multiples of 2 pi to the value nearest `reference_rad`
// (ties to the lower value) that lies within the joint's limits; a solution with a joint that
// fits no wrap is dropped. The end pose is the end frame of the chain (TCP when the model has a
// tool, else the flange).
//
// Singular cases give the solutions that exist, flagged, never NaN. On a singular boundary
// the two branches across it coincide: both are returned and flagged, so every branch index
// that reaches the pose has a solution.
//  - shoulder (rho = 0: p5 on the plane through axis 1 parallel to axis 2, |p5 xy| = |d4|):
//    the two q1 roots meet; only when p5 lies on axis 1 itself (possible only with d4 = 0) is
//    q1 free, and then it is taken from the reference;
//  - wrist (sin q5 = 0: axes 4 and 6 parallel): q6 is taken from the reference and q2..q4
//    absorb the rest; when that q6 would leave the elbow out of reach (q234 also swings the
//    wrist point on a circle of radius d5), the nearest q6 that reaches is taken instead;
//  - elbow (sin q3 = 0: arm stretched or folded): q3 = 0 or pi; if the folded arm puts the
//    wrist point o4 = p5 - d5 z4 on axis 2 (|a2| = |a3|) q2 is free and taken from the reference.
// Tolerances: a square-root or acos argument within 1e-12 (relative; its rounding error is
// ~1e-15) of its boundary is flagged singular, and clamped onto the boundary when it lies past
// it by less than that; further past, the branch is unreachable. |sin q5| < 1e-12 counts as 0.
// Near a boundary the two flagged branches differ by at most ~1e-6 rad. Clamping moves the
// reached pose by <= ~1e-12 x reach, so every solution reproduces the pose by FK to 1e-10 x
// Chain::reach_m in position and 1e-10 in rotation (Frobenius norm), as the tests check.
//
// Cost: O(1) fixed, no iteration: for all eight solutions 20 atan2 and about 15 square roots
// (about 6,200 instructions on a UR5e pose, docs/performance.md); one branch 6 atan2.
// Memory: no heap; results go to caller-owned values. Re-entrancy: pure functions.
// Errors: an IkStatus, never an assertion.

#include <stiffis/kinematics/chain.h>

#include <array>
#include <cstdint>

namespace stiffis::kinematics {

/// Most solutions a pose can have (two shoulder x two wrist x two elbow choices).
inline constexpr std::size_t kMaxIkSolutions = 8;

/// Bits of the branch index (see the file comment).
inline constexpr std::uint8_t kIkBranchElbowDown = 1u << 0;      ///< sin(q3) < 0
inline constexpr std::uint8_t kIkBranchWristFlipped = 1u << 1;   ///< sin(q5) < 0
inline constexpr std::uint8_t kIkBranchShoulderRight = 1u << 2;  ///< rho > 0 (file comment)

/// Bits of IkSolution::singular.
enum IkSingularFlag : std::uint8_t {
  kIkShoulderSingular = 1u << 0,  ///< rho = 0: the q1 roots meet (q1 from the reference on axis 1)
  kIkElbowSingular = 1u << 1,     ///< sin(q3) = 0: arm stretched or folded
  kIkWristSingular = 1u << 2,     ///< sin(q5) = 0: axes 4 and 6 parallel, q6 from the reference
};

/// Outcome of a solve call.
enum class IkStatus : std::uint8_t {
  kOk,              ///< at least one solution
  kNotUrStructure,  ///< the chain is not of the UR structure (or a2 or a3 is 0: no elbow)
  kNotFinite,       ///< a pose/reference entry is NaN/inf, or |R^T R - I| >= 1e-9 or det R <= 0
  kUnreachable,     ///< no branch reaches the pose
  kOutsideLimits,   ///< the pose is reached, but no solution fits the joint limits
  kInvalidBranch,   ///< solve_ur_ik_branch() was given a branch index above 7
};

/// One solution.
struct IkSolution {
  JointVector q_rad = JointVector::Zero();  ///< joint angles, rad, within the limits
  std::uint8_t branch = 0;                  ///< 0..7, see the kIkBranch bits
  std::uint8_t singular = 0;                ///< IkSingularFlag bits
};

/// Up to eight solutions, in ascending branch order.
struct IkSolutions {
  std::array<IkSolution, kMaxIkSolutions> solution{};  ///< the first `count` are valid
  std::uint8_t count = 0;                              ///< 0..8
};

/// All solutions of `end_pose` within the limits. `out` is cleared first. O(1), no heap.
[[nodiscard]] IkStatus solve_ur_ik(const Chain& chain, const Pose& end_pose,
                                   const JointVector& reference_rad, IkSolutions& out);

/// The solution on one branch (0..7), for a caller that must not change branch. `out` is
/// written only on kOk. O(1), no heap.
[[nodiscard]] IkStatus solve_ur_ik_branch(const Chain& chain, const Pose& end_pose,
                                          std::uint8_t branch, const JointVector& reference_rad,
                                          IkSolution& out);

/// The branch index of a posture (0..7); on a singular boundary the lower choice; 0 for a
/// chain without the UR structure. O(1) (five sin/cos), pure.
[[nodiscard]] std::uint8_t ur_ik_branch_of(const Chain& chain, const JointVector& q_rad);

/// English name of a status, e.g. "pose out of reach".
[[nodiscard]] const char* to_string(IkStatus status);

}  // namespace stiffis::kinematics
