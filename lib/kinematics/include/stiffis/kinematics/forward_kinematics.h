#pragma once
// Forward kinematics and the geometric Jacobian of a prepared Chain, in one pass.
//
// Conventions
//  - Pose: the end frame in the base frame. The end frame is the TCP when the model has a tool,
//    else the flange (frame 6).
//  - Jacobian (base): J q_dot = (v, w), v the linear velocity of the END FRAME ORIGIN and w the
//    angular velocity, both expressed in the base frame (same as KDL's ChainJntToJacSolver).
//    Column i = [z_{i-1} x (p - p_{i-1}); z_{i-1}], z_{i-1}/p_{i-1} the axis/origin of frame i-1.
//  - Jacobian (end frame): the same twist expressed in the end frame,
//    J_end = [R^T 0; 0 R^T] J_base, R the end frame's rotation.
// Joint angles are NOT range-checked here (the stiffness kernel does that); they must be finite.
//
// Cost: O(joints), fixed: one sincos per joint and a fixed number of 3x3/3-vector products per
// joint; no data-dependent loop. Memory: no heap; results go to caller-owned values.
// Re-entrancy: pure functions of their arguments; any number of threads may share one Chain.
// Errors: none reported; finite angles give finite results (non-finite ones propagate).

#include <stiffis/kinematics/chain.h>

namespace stiffis::kinematics {

/// Axes and origins of frames 0..5 (the joint axes) and the end point, from one forward pass:
/// what the Jacobian and its derivatives are built from.
struct JointFrames {
  std::array<Vector3, kJointCount> axis{};      ///< z_{i-1}: axis of joint i, base frame, unit
  std::array<Vector3, kJointCount> origin_m{};  ///< p_{i-1}: origin of frame i-1 (on axis i), m
  Pose end{};                                   ///< end frame (TCP or flange) in the base frame
  JointVector cos_theta = JointVector::Ones();  ///< cos(q_i + theta_offset_i)
  JointVector sin_theta = JointVector::Zero();  ///< sin(q_i + theta_offset_i)
};

/// Pose of the end frame. O(joints).
[[nodiscard]] Pose forward_kinematics(const Chain& chain, const JointVector& q_rad);

/// Pose of every frame 1..6 (flange, before the tool) in the base frame; frames[5] = 0T6.
void link_poses(const Chain& chain, const JointVector& q_rad,
                std::array<Pose, kJointCount>& frames);

/// The joint axes/origins and end pose.
void joint_frames(const Chain& chain, const JointVector& q_rad, JointFrames& frames);

/// Jacobian in the base frame, reference point the end frame origin, from given frames.
[[nodiscard]] Jacobian jacobian_from_frames(const JointFrames& frames);

/// Pose and base-frame Jacobian in one pass (the cycle's call). `frames` may be reused by
/// jacobian_derivative() and the complementary stiffness.
void pose_and_jacobian(const Chain& chain, const JointVector& q_rad, JointFrames& frames,
                       Jacobian& jacobian_base);

/// Base-frame Jacobian (reference point: end frame origin).
[[nodiscard]] Jacobian jacobian_base(const Chain& chain, const JointVector& q_rad);

/// End-frame Jacobian: [R^T 0; 0 R^T] J_base.
[[nodiscard]] Jacobian jacobian_end_frame(const Chain& chain, const JointVector& q_rad);

/// Re-expresses a base-frame Jacobian in a frame of rotation `rotation` (R^T applied blockwise).
[[nodiscard]] Jacobian rotate_jacobian_to_frame(const Jacobian& jacobian_base,
                                                const Matrix3& rotation);

/// Closed-form dJ/dq_k of the base-frame Jacobian (reference point: end frame origin), for
/// revolute joints: with r_i = p - p_{i-1},
///   k <= i: d z_{i-1} = z_{k-1} x z_{i-1},  d r_i = z_{k-1} x r_i
///   k >  i: d z_{i-1} = 0,                  d r_i = z_{k-1} x r_k
/// and d(J_v,i) = d z x r + z x d r. Result: derivative[k] = dJ/dq_{k+1} (k = 0..5).
/// O(joints^2) cross products; no heap.
void jacobian_derivative(const JointFrames& frames, std::array<Jacobian, kJointCount>& derivative);

}  // namespace stiffis::kinematics
