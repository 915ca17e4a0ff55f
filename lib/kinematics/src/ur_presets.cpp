#include <stiffis/kinematics/ur_presets.h>

#include <array>
#include <numbers>

#include <stiffis/kinematics/ur5e_joint_stiffness.h>

namespace stiffis::kinematics {
namespace {

constexpr Scalar kHalfPi = std::numbers::pi_v<Scalar> / 2;

// A preset's dimensions and joint stiffness in Scalar. ur() rounds the published decimals once
// and scales the stiffness in double, at compile time: no double arithmetic at run time.
struct UrDimensions {
  const char* name;
  Scalar d1, a2, a3, d4, d5, d6;
  std::array<Scalar, kJointCount> stiffness_nm_per_rad;
};

// stiffness_scale: rated payload / 5 kg, the non-official first guess (see header).
constexpr UrDimensions ur(const char* name, double d1, double a2, double a3, double d4, double d5,
                          double d6, double stiffness_scale) {
  UrDimensions dim{name,
                   static_cast<Scalar>(d1),
                   static_cast<Scalar>(a2),
                   static_cast<Scalar>(a3),
                   static_cast<Scalar>(d4),
                   static_cast<Scalar>(d5),
                   static_cast<Scalar>(d6),
                   {}};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    dim.stiffness_nm_per_rad[i] =
        static_cast<Scalar>(kUr5eJointStiffnessNmPerRad[i] * stiffness_scale);
  }
  return dim;
}

constexpr UrDimensions kDimensions[] = {
    ur("ur3", 0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819, 0.6),
    ur("ur5", 0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823, 1.0),
    ur("ur10", 0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922, 2.0),
    ur("ur3e", 0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921, 0.6),
    ur("ur5e", 0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996, 1.0),
    ur("ur10e", 0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655, 2.5),
    ur("ur16e", 0.1807, -0.4784, -0.36, 0.17415, 0.11985, 0.11655, 3.2),
};
constexpr std::size_t kPresetCount = sizeof(kDimensions) / sizeof(kDimensions[0]);

RobotModel make_preset(const UrDimensions& dim) {
  RobotModel model;
  model.set_name(dim.name);
  const Scalar a[kJointCount] = {0, dim.a2, dim.a3, 0, 0, 0};
  const Scalar d[kJointCount] = {dim.d1, 0, 0, dim.d4, dim.d5, dim.d6};
  const Scalar alpha[kJointCount] = {kHalfPi, 0, 0, kHalfPi, -kHalfPi, 0};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    JointDh& joint = model.joints[i];
    joint.a_m = a[i];
    joint.d_m = d[i];
    joint.alpha_rad = alpha[i];
    joint.theta_offset_rad = 0;
    joint.min_rad = -2 * std::numbers::pi_v<Scalar>;
    joint.max_rad = 2 * std::numbers::pi_v<Scalar>;
    joint.stiffness_nm_per_rad = dim.stiffness_nm_per_rad[i];
  }
  return model;
}

struct PresetTable {
  RobotModel models[kPresetCount];
  PresetTable() {
    for (std::size_t i = 0; i < kPresetCount; ++i) models[i] = make_preset(kDimensions[i]);
  }
};

// Built on first use (thread-safe static initialisation); no heap: RobotModel is a plain value.
const PresetTable& table() {
  static const PresetTable presets;
  return presets;
}

}  // namespace

std::span<const RobotModel> ur_presets() {
  return {table().models, kPresetCount};
}

const RobotModel* find_ur_preset(std::string_view name) {
  for (const RobotModel& model : ur_presets()) {
    if (model.name_view() == name) return &model;
  }
  return nullptr;
}

bool make_ur_preset(std::string_view name, RobotModel& out) {
  for (const UrDimensions& dim : kDimensions) {
    if (name == dim.name) {
      out = make_preset(dim);
      return true;
    }
  }
  return false;
}

const char* ur_preset_names() {
  return "ur3, ur5, ur10, ur3e, ur5e, ur10e, ur16e";
}

}  // namespace stiffis::kinematics
