#include <stiffis/stiffness/compliance.h>

#include <cmath>
#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace stiffis::stiffness {

Matrix6 cartesian_compliance(const Jacobian& jacobian,
                             const JointVector& joint_stiffness_nm_per_rad) {
  const JointVector joint_compliance = joint_stiffness_nm_per_rad.cwiseInverse();
  Jacobian scaled;
  scaled.noalias() = jacobian * joint_compliance.asDiagonal();
  Matrix6 compliance;
  compliance.noalias() = scaled * jacobian.transpose();
  return compliance;
}

bool invert_symmetric3(const Matrix3& m, Matrix3& inverse, Scalar relative_floor) {
  Matrix3 adjugate;
  adjugate(0, 0) = m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1);
  adjugate(0, 1) = m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2);
  adjugate(0, 2) = m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1);
  adjugate(1, 0) = m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2);
  adjugate(1, 1) = m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0);
  adjugate(1, 2) = m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2);
  adjugate(2, 0) = m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0);
  adjugate(2, 1) = m(0, 1) * m(2, 0) - m(0, 0) * m(2, 1);
  adjugate(2, 2) = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  const Scalar determinant =
      m(0, 0) * adjugate(0, 0) + m(0, 1) * adjugate(1, 0) + m(0, 2) * adjugate(2, 0);
  const Scalar norm = m.norm();
  if (!(std::abs(determinant) > relative_floor * norm * norm * norm)) return false;
  inverse = adjugate / determinant;
  return true;
}

bool invert_compliance6(const Matrix6& compliance, const Matrix3& translational_inverse,
                        Matrix6& stiffness, Scalar relative_floor) {
  const Matrix3 upper_right = compliance.topRightCorner<3, 3>();
  const Matrix3 lower_left = compliance.bottomLeftCorner<3, 3>();
  Matrix3 a_inverse_b;
  a_inverse_b.noalias() = translational_inverse * upper_right;
  Matrix3 e_a_inverse;
  e_a_inverse.noalias() = lower_left * translational_inverse;
  Matrix3 schur = compliance.bottomRightCorner<3, 3>();
  schur.noalias() -= lower_left * a_inverse_b;
  Matrix3 schur_inverse;
  if (!invert_symmetric3(schur, schur_inverse, relative_floor)) return false;
  Matrix3 f;
  f.noalias() = a_inverse_b * schur_inverse;
  Matrix6 result;
  result.topLeftCorner<3, 3>() = translational_inverse;
  result.topLeftCorner<3, 3>().noalias() += f * e_a_inverse;
  result.topRightCorner<3, 3>() = -f;
  result.bottomLeftCorner<3, 3>().noalias() = -schur_inverse * e_a_inverse;
  result.bottomRightCorner<3, 3>() = schur_inverse;
  if (!result.allFinite()) return false;
  stiffness = result;
  return true;
}

Scalar frobenius_condition3(const Matrix3& a, const Matrix3& a_inverse) {
  return a.norm() * a_inverse.norm() / 3;
}

Scalar translational_manipulability(const Jacobian& jacobian) {
  Matrix3 gram;
  gram.noalias() = jacobian.topRows<3>() * jacobian.topRows<3>().transpose();
  const Scalar determinant = gram.determinant();
  return determinant > 0 ? std::sqrt(determinant) : 0;  // rounding can make a zero slightly < 0
}

Scalar directional_stiffness(const Matrix3& translational_compliance,
                             const Vector3& unit_direction) {
  const Scalar compliance = unit_direction.dot(translational_compliance * unit_direction);
  return compliance > 0 ? 1 / compliance : 0;
}

Matrix6 complementary_stiffness(
    const std::array<Jacobian, kinematics::kJointCount>& jacobian_derivative,
    const Vector6& wrench) {
  // Row i of dJ/dq_k^T w is (dJ_i/dq_k) . w: one 6x6 matrix-vector product per k.
  Matrix6 complementary;
  for (std::size_t k = 0; k < kinematics::kJointCount; ++k) {
    complementary.col(static_cast<Eigen::Index>(k)).noalias() =
        jacobian_derivative[k].transpose() * wrench;
  }
  return complementary;
}

bool cct_compliance(const Jacobian& jacobian, const JointVector& joint_stiffness_nm_per_rad,
                    const Matrix6& complementary, Matrix6& compliance) {
  Matrix6 effective = -complementary;
  effective.diagonal() += joint_stiffness_nm_per_rad;
  const Matrix6 symmetric_part = 0.5 * (effective + effective.transpose());
  const Eigen::LLT<Matrix6> positive_definite(symmetric_part);
  if (positive_definite.info() != Eigen::Success) return false;
  const Eigen::PartialPivLU<Matrix6> lu(effective);
  Matrix6 solved;
  solved.noalias() = lu.solve(jacobian.transpose());
  Matrix6 result;
  result.noalias() = jacobian * solved;
  if (!result.allFinite()) return false;
  compliance = result;
  return true;
}

}  // namespace stiffis::stiffness
