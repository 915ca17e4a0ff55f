#pragma once
// Link compliance in the virtual-joint-method form (Pashkevich, Klimchik, Chablat 2009-2011):
// each link i is a 6x6 compliance C_i at the origin of its DH frame i in that frame's axes
// (kinematics::LinkCompliance), moved to the end point by the link-to-end twist transformation
//   D_i = [I  -[p_end - p_i]x; 0  I] [R_i 0; 0 R_i]      (R_i, p_i: frame i in the base)
// and added to the joint part: C = J K_theta^-1 J^T + sum_i D_i C_i D_i^T. A wrench w at the end
// point loads link i's tip with D_i^T w; its deflection C_i D_i^T w moves the end point by D_i
// times it. Twists and wrenches are (linear, angular), SI.
//
// Cost: beam_compliance and link_frame_compliance O(1) (prepare time); add_link_compliance is a
// fixed number of 3x3 products per compliant link (no trigonometry: the rotations come from the
// forward pass's cos/sin), no iteration. Memory: no heap; results in caller-owned values.
// Re-entrancy: pure functions. Errors: none; the inputs are a validated model
// (kinematics::validate_robot_model) and a forward pass of it.

#include <stiffis/kinematics/forward_kinematics.h>

#include <array>
#include <cstdint>

namespace stiffis::stiffness {

using kinematics::Matrix3;
using kinematics::Matrix6;
using kinematics::Scalar;
using kinematics::Vector3;

/// Euler-Bernoulli cantilever compliance at the free end in the beam's axes (t, b1, b2), clamped
/// at the other end: dt = F_t L/EA; twist about t = M_t L/GJ; force along b1 bends about b2:
/// db1 = F L^3/(3 EI2), rotation about b2 = F L^2/(2 EI2) (and M: L/EI2, L^2/(2 EI2)); force
/// along b2 bends about b1 with the coupling's sign reversed. A kInfinitelyRigid rigidity gives 0
/// there.
[[nodiscard]] Matrix6 beam_compliance(const kinematics::BeamSection& beam);

/// Columns t, b1, b2 of a beam on link `joint` (see kinematics::BeamSection), in frame i.
/// The link must have a or d non-zero (validate_robot_model checks it).
[[nodiscard]] Matrix3 beam_axes(const kinematics::JointDh& joint);

/// Link i's compliance at frame i's origin in frame i's axes (zero when rigid), SI.
[[nodiscard]] Matrix6 link_frame_compliance(const kinematics::JointDh& joint,
                                            const kinematics::LinkCompliance& link);

/// The compliances of a model's links, ready for the cycle.
struct LinkCompliances {
  std::array<Matrix6, kinematics::kJointCount> in_link_frame{};  ///< C_i (zero when rigid)
  std::uint8_t compliant_mask = 0;                               ///< bit i: link i+1 is not rigid
};

/// Fills `links` from `robot` (validated). O(1), no heap.
void prepare_link_compliances(const kinematics::RobotModel& robot, LinkCompliances& links);

/// Rotation R_i of DH frame i (i = 1..6, index i-1) in the base, for the links up to the highest
/// one in `mask`, from the forward pass's cos/sin (no trigonometry). O(joints).
void link_rotations(const kinematics::Chain& chain, const kinematics::JointFrames& frames,
                    std::uint8_t mask, std::array<Matrix3, kinematics::kJointCount>& rotation);

/// D_i: the twist of frame i's origin (frame i's axes) as the twist of point `end_m` in base
/// axes, for a frame of rotation `rotation` and origin `origin_m`.
[[nodiscard]] Matrix6 link_to_end_transform(const Matrix3& rotation, const Vector3& origin_m,
                                            const Vector3& end_m);

/// compliance += sum over the links in `links.compliant_mask` of D_i C_i D_i^T at the end point
/// of `frames` (the TCP when the chain has a tool). O(compliant links), no heap.
void add_link_compliance(const kinematics::Chain& chain, const kinematics::JointFrames& frames,
                         const LinkCompliances& links, Matrix6& compliance);

}  // namespace stiffis::stiffness
