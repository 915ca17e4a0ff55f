#include <stiffis/kinematics/forward_kinematics.h>

#include <cmath>
#include <Eigen/Geometry>

namespace stiffis::kinematics {
namespace {

// One forward pass over the DH chain on the rotation's columns:
//   R_i = R_{i-1} Rz(theta) Rx(alpha),  p_i = p_{i-1} + d z_{i-1} + a x_i.
// Rz(theta) mixes only the x/y columns and Rx(alpha) only the new y with z, so each link costs
// 24 multiplications for the rotation and 6 for the position instead of a 4x4 product.
struct ForwardPass {
  Vector3 x = Vector3::UnitX();
  Vector3 y = Vector3::UnitY();
  Vector3 z = Vector3::UnitZ();
  Vector3 p = Vector3::Zero();

  void advance(const LinkConstants& link, Scalar cos_theta, Scalar sin_theta) {
    const Vector3 x_new = cos_theta * x + sin_theta * y;
    const Vector3 y_rotated = cos_theta * y - sin_theta * x;
    p += link.d_m * z + link.a_m * x_new;
    const Vector3 z_new = link.cos_alpha * z - link.sin_alpha * y_rotated;
    y = link.cos_alpha * y_rotated + link.sin_alpha * z;
    x = x_new;
    z = z_new;
  }

  [[nodiscard]] Pose pose() const {
    Pose result;
    result.rotation.col(0) = x;
    result.rotation.col(1) = y;
    result.rotation.col(2) = z;
    result.translation_m = p;
    return result;
  }
};

Pose apply_tool(const Chain& chain, const Pose& flange) {
  if (!chain.model.has_tool) return flange;
  return flange * chain.model.tool;
}

template <typename PerJoint>
Pose run_pass(const Chain& chain, const JointVector& q_rad, PerJoint&& per_joint) {
  ForwardPass pass;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const LinkConstants& link = chain.links[i];
    const Scalar theta = q_rad(static_cast<Eigen::Index>(i)) + link.theta_offset_rad;
    const Scalar c = std::cos(theta);
    const Scalar s = std::sin(theta);
    per_joint(i, pass, c, s);
    pass.advance(link, c, s);
  }
  return apply_tool(chain, pass.pose());
}

}  // namespace

Pose forward_kinematics(const Chain& chain, const JointVector& q_rad) {
  return run_pass(chain, q_rad, [](std::size_t, const ForwardPass&, Scalar, Scalar) {});
}

void link_poses(const Chain& chain, const JointVector& q_rad,
                std::array<Pose, kJointCount>& frames) {
  ForwardPass pass;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const LinkConstants& link = chain.links[i];
    const Scalar theta = q_rad(static_cast<Eigen::Index>(i)) + link.theta_offset_rad;
    pass.advance(link, std::cos(theta), std::sin(theta));
    frames[i] = pass.pose();
  }
}

void joint_frames(const Chain& chain, const JointVector& q_rad, JointFrames& frames) {
  frames.end =
      run_pass(chain, q_rad, [&frames](std::size_t i, const ForwardPass& pass, Scalar c, Scalar s) {
        frames.axis[i] = pass.z;
        frames.origin_m[i] = pass.p;
        frames.cos_theta(static_cast<Eigen::Index>(i)) = c;
        frames.sin_theta(static_cast<Eigen::Index>(i)) = s;
      });
}

Jacobian jacobian_from_frames(const JointFrames& frames) {
  Jacobian jacobian;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const auto column = static_cast<Eigen::Index>(i);
    const Vector3 lever = frames.end.translation_m - frames.origin_m[i];
    jacobian.block<3, 1>(0, column) = frames.axis[i].cross(lever);
    jacobian.block<3, 1>(3, column) = frames.axis[i];
  }
  return jacobian;
}

void pose_and_jacobian(const Chain& chain, const JointVector& q_rad, JointFrames& frames,
                       Jacobian& jacobian_base) {
  joint_frames(chain, q_rad, frames);
  jacobian_base = jacobian_from_frames(frames);
}

Jacobian jacobian_base(const Chain& chain, const JointVector& q_rad) {
  JointFrames frames;
  joint_frames(chain, q_rad, frames);
  return jacobian_from_frames(frames);
}

Jacobian rotate_jacobian_to_frame(const Jacobian& jacobian_base, const Matrix3& rotation) {
  Jacobian rotated;
  rotated.topRows<3>().noalias() = rotation.transpose() * jacobian_base.topRows<3>();
  rotated.bottomRows<3>().noalias() = rotation.transpose() * jacobian_base.bottomRows<3>();
  return rotated;
}

Jacobian jacobian_end_frame(const Chain& chain, const JointVector& q_rad) {
  JointFrames frames;
  joint_frames(chain, q_rad, frames);
  return rotate_jacobian_to_frame(jacobian_from_frames(frames), frames.end.rotation);
}

void jacobian_derivative(const JointFrames& frames, std::array<Jacobian, kJointCount>& derivative) {
  std::array<Vector3, kJointCount> lever;  // r_i = p - p_{i-1}
  for (std::size_t i = 0; i < kJointCount; ++i) {
    lever[i] = frames.end.translation_m - frames.origin_m[i];
  }
  for (std::size_t k = 0; k < kJointCount; ++k) {
    const Vector3& z_k = frames.axis[k];
    // Moving joint k moves the end point by z_k x r_k; axes after k rotate rigidly with it.
    const Vector3 end_velocity = z_k.cross(lever[k]);
    Jacobian& d = derivative[k];
    for (std::size_t i = 0; i < kJointCount; ++i) {
      const auto column = static_cast<Eigen::Index>(i);
      const Vector3& z_i = frames.axis[i];
      if (k <= i) {
        const Vector3 dz = z_k.cross(z_i);
        const Vector3 dr = z_k.cross(lever[i]);
        d.block<3, 1>(0, column) = dz.cross(lever[i]) + z_i.cross(dr);
        d.block<3, 1>(3, column) = dz;
      } else {
        d.block<3, 1>(0, column) = z_i.cross(end_velocity);
        d.block<3, 1>(3, column).setZero();
      }
    }
  }
}

}  // namespace stiffis::kinematics
