#include <stiffis/stiffness/link_compliance.h>

#include <cmath>
#include <Eigen/Geometry>

#include <stiffis/kinematics/precision.h>

namespace stiffis::stiffness {
namespace {

// 1/rigidity, 0 for kRigid.
Scalar compliance_of(Scalar rigidity) {
  return rigidity == kinematics::kInfinitelyRigid ? Scalar(0) : 1 / rigidity;
}

// -[r]x: the matrix S with S w = w x r, the linear velocity at a point r away from the reference
// point for an angular velocity w.
Matrix3 shift(const Vector3& r) {
  Matrix3 s;
  s << 0, r.z(), -r.y(),  //
      -r.z(), 0, r.x(),   //
      r.y(), -r.x(), 0;
  return s;
}

}  // namespace

Matrix6 beam_compliance(const kinematics::BeamSection& beam) {
  const Scalar l = beam.length_m;
  const Scalar bend1 = compliance_of(beam.bending_rigidity_1_nm2);
  const Scalar bend2 = compliance_of(beam.bending_rigidity_2_nm2);
  Matrix6 c = Matrix6::Zero();
  c(0, 0) = l * compliance_of(beam.axial_rigidity_n);
  c(3, 3) = l * compliance_of(beam.torsional_rigidity_nm2);
  // Along b1, bending about b2: a force along +b1 turns the tip about +b2 (t x b1 = b2).
  c(1, 1) = l * l * l / 3 * bend2;
  c(5, 5) = l * bend2;
  c(1, 5) = c(5, 1) = l * l / 2 * bend2;
  // Along b2, bending about b1: a force along +b2 turns the tip about -b1.
  c(2, 2) = l * l * l / 3 * bend1;
  c(4, 4) = l * bend1;
  c(2, 4) = c(4, 2) = -l * l / 2 * bend1;
  return c;
}

Matrix3 beam_axes(const kinematics::JointDh& joint) {
  const Vector3 link(joint.a_m, joint.d_m * std::sin(joint.alpha_rad),
                     joint.d_m * std::cos(joint.alpha_rad));
  const Vector3 t = link.normalized();
  Vector3 b1 = Vector3::UnitZ() - t.z() * t;
  // z_i along the beam (|sin| below 1e-6): x_i, perpendicular to z_i and so to t.
  if (b1.norm() < kinematics::precision::kBeamAxisParallel) b1 = Vector3::UnitX() - t.x() * t;
  b1.normalize();
  Matrix3 axes;
  axes.col(0) = t;
  axes.col(1) = b1;
  axes.col(2) = t.cross(b1);
  return axes;
}

Matrix6 link_frame_compliance(const kinematics::JointDh& joint,
                              const kinematics::LinkCompliance& link) {
  switch (link.kind) {
    case kinematics::LinkComplianceKind::kRigid:
      break;
    case kinematics::LinkComplianceKind::kMatrix:
      return link.matrix;
    case kinematics::LinkComplianceKind::kBeam: {
      const Matrix3 axes = beam_axes(joint);
      Matrix6 rotate = Matrix6::Zero();
      rotate.topLeftCorner<3, 3>() = axes;
      rotate.bottomRightCorner<3, 3>() = axes;
      return rotate * beam_compliance(link.beam) * rotate.transpose();
    }
  }
  return Matrix6::Zero();
}

void prepare_link_compliances(const kinematics::RobotModel& robot, LinkCompliances& links) {
  for (std::size_t i = 0; i < kinematics::kJointCount; ++i) {
    links.in_link_frame[i] = link_frame_compliance(robot.joints[i], robot.links[i]);
  }
  links.compliant_mask = robot.compliant_link_mask();
}

void link_rotations(const kinematics::Chain& chain, const kinematics::JointFrames& frames,
                    std::uint8_t mask, std::array<Matrix3, kinematics::kJointCount>& rotation) {
  // R_i = R_{i-1} Rz(theta_i) Rx(alpha_i) on the columns, as the forward pass does.
  Vector3 x = Vector3::UnitX();
  Vector3 y = Vector3::UnitY();
  Vector3 z = Vector3::UnitZ();
  for (std::size_t i = 0; i < kinematics::kJointCount && (mask >> i) != 0; ++i) {
    const kinematics::LinkConstants& link = chain.links[i];
    const Scalar c = frames.cos_theta(static_cast<Eigen::Index>(i));
    const Scalar s = frames.sin_theta(static_cast<Eigen::Index>(i));
    const Vector3 x_new = c * x + s * y;
    const Vector3 y_rotated = c * y - s * x;
    const Vector3 z_new = link.cos_alpha * z - link.sin_alpha * y_rotated;
    y = link.cos_alpha * y_rotated + link.sin_alpha * z;
    x = x_new;
    z = z_new;
    rotation[i].col(0) = x;
    rotation[i].col(1) = y;
    rotation[i].col(2) = z;
  }
}

Matrix6 link_to_end_transform(const Matrix3& rotation, const Vector3& origin_m,
                              const Vector3& end_m) {
  Matrix6 d = Matrix6::Zero();
  d.topLeftCorner<3, 3>() = rotation;
  d.topRightCorner<3, 3>().noalias() = shift(end_m - origin_m) * rotation;
  d.bottomRightCorner<3, 3>() = rotation;
  return d;
}

void add_link_compliance(const kinematics::Chain& chain, const kinematics::JointFrames& frames,
                         const LinkCompliances& links, Matrix6& compliance) {
  std::array<Matrix3, kinematics::kJointCount> rotation;
  link_rotations(chain, frames, links.compliant_mask, rotation);
  const Vector3& end = frames.end.translation_m;
  for (std::size_t i = 0; i < kinematics::kJointCount; ++i) {
    if (!((links.compliant_mask >> i) & 1u)) continue;
    const Matrix3& r = rotation[i];
    // Frame i's origin: the next joint's origin, or the flange (before the tool) for link 6.
    Vector3 origin = end;
    if (i + 1 < kinematics::kJointCount) {
      origin = frames.origin_m[i + 1];
    } else if (chain.model.has_tool) {
      origin.noalias() -= r * chain.model.tool.translation_m;
    }
    const Matrix6& c = links.in_link_frame[i];
    // Rotated to base axes by 3x3 blocks (C symmetric: the lower-left block is B^T), then moved
    // to the end point: [A B; B^T E] -> [A + S B^T + B' S^T, B' = B + S E; B'^T, E].
    Matrix3 temp;
    Matrix3 a, b, e;
    temp.noalias() = r * c.topLeftCorner<3, 3>();
    a.noalias() = temp * r.transpose();
    temp.noalias() = r * c.topRightCorner<3, 3>();
    b.noalias() = temp * r.transpose();
    temp.noalias() = r * c.bottomRightCorner<3, 3>();
    e.noalias() = temp * r.transpose();
    const Matrix3 s = shift(end - origin);
    a.noalias() += s * b.transpose();
    b.noalias() += s * e;
    a.noalias() += b * s.transpose();
    compliance.topLeftCorner<3, 3>() += a;
    compliance.topRightCorner<3, 3>() += b;
    compliance.bottomLeftCorner<3, 3>() += b.transpose();
    compliance.bottomRightCorner<3, 3>() += e;
  }
}

}  // namespace stiffis::stiffness
