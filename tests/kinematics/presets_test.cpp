// The seven UR presets: lookup, the published DH table, the joint-stiffness defaults.

#include <gtest/gtest.h>

#include <numbers>

#include <stiffis/kinematics/chain.h>
#include <stiffis/kinematics/ur5e_joint_stiffness.h>
#include <stiffis/kinematics/ur_presets.h>

namespace stiffis::kinematics {
namespace {

struct Published {
  const char* name;
  double d1, a2, a3, d4, d5, d6, stiffness_scale;
};

// Universal Robots' table as given in issue 3; the scale is the documented payload / 5 kg.
constexpr Published kTable[] = {
    {"ur3", 0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819, 0.6},
    {"ur5", 0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823, 1.0},
    {"ur10", 0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922, 2.0},
    {"ur3e", 0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921, 0.6},
    {"ur5e", 0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996, 1.0},
    {"ur10e", 0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655, 2.5},
    {"ur16e", 0.1807, -0.4784, -0.36, 0.17415, 0.11985, 0.11655, 3.2},
};

TEST(UrPresets, AllSevenMatchThePublishedTable) {
  ASSERT_EQ(ur_presets().size(), std::size(kTable));
  for (std::size_t m = 0; m < std::size(kTable); ++m) {
    const Published& row = kTable[m];
    const RobotModel* preset = find_ur_preset(row.name);
    ASSERT_NE(preset, nullptr) << row.name;
    EXPECT_EQ(preset, &ur_presets()[m]);
    EXPECT_EQ(preset->name_view(), row.name);
    const double a[6] = {0, row.a2, row.a3, 0, 0, 0};
    const double d[6] = {row.d1, 0, 0, row.d4, row.d5, row.d6};
    const double alpha[6] = {std::numbers::pi / 2,  0, 0, std::numbers::pi / 2,
                             -std::numbers::pi / 2, 0};
    for (std::size_t i = 0; i < 6; ++i) {
      const JointDh& j = preset->joints[i];
      EXPECT_EQ(j.a_m, a[i]);
      EXPECT_EQ(j.d_m, d[i]);
      EXPECT_EQ(j.alpha_rad, alpha[i]);
      EXPECT_EQ(j.theta_offset_rad, 0.0);
      EXPECT_EQ(j.min_rad, -2 * std::numbers::pi);
      EXPECT_EQ(j.max_rad, 2 * std::numbers::pi);
      EXPECT_DOUBLE_EQ(j.stiffness_nm_per_rad,
                       kUr5eJointStiffnessNmPerRad[i] * row.stiffness_scale);
    }
    EXPECT_FALSE(preset->has_tool);
    Chain chain;
    ASSERT_EQ(prepare_chain(*preset, chain).error, ModelError::kNone);
    EXPECT_TRUE(chain.ur_structure);
  }
}

TEST(UrPresets, Ur5eUsesTheJointStiffnessHeaderUnscaled) {
  const RobotModel& ur5e = *find_ur_preset("ur5e");
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(ur5e.joints[i].stiffness_nm_per_rad, kUr5eJointStiffnessNmPerRad[i]);
    // The order of magnitude: joint compliance alone reaches the FE figures only there.
    EXPECT_GE(kUr5eJointStiffnessNmPerRad[i], 1e4);
    EXPECT_LE(kUr5eJointStiffnessNmPerRad[i], 1e7);
  }
}

// make_ur_preset is for boards without room for the table: it must give the table's model,
// value for value (exact: both come from the same construction).
TEST(UrPresets, MakeUrPresetBuildsTheTablesModel) {
  for (const Published& row : kTable) {
    RobotModel made;
    ASSERT_TRUE(make_ur_preset(row.name, made)) << row.name;
    const RobotModel& table = *find_ur_preset(row.name);
    EXPECT_EQ(made.name_view(), table.name_view());
    EXPECT_EQ(made.has_tool, table.has_tool);
    for (std::size_t i = 0; i < 6; ++i) {
      const JointDh& x = made.joints[i];
      const JointDh& y = table.joints[i];
      EXPECT_EQ(x.a_m, y.a_m) << row.name << " joint " << i;
      EXPECT_EQ(x.d_m, y.d_m) << row.name << " joint " << i;
      EXPECT_EQ(x.alpha_rad, y.alpha_rad) << row.name << " joint " << i;
      EXPECT_EQ(x.theta_offset_rad, y.theta_offset_rad) << row.name << " joint " << i;
      EXPECT_EQ(x.min_rad, y.min_rad) << row.name << " joint " << i;
      EXPECT_EQ(x.max_rad, y.max_rad) << row.name << " joint " << i;
      EXPECT_EQ(x.stiffness_nm_per_rad, y.stiffness_nm_per_rad) << row.name << " joint " << i;
    }
  }
}

TEST(UrPresets, MakeUrPresetRefusesUnknownNamesAndLeavesTheModelAlone) {
  RobotModel model = *find_ur_preset("ur10");
  EXPECT_FALSE(make_ur_preset("UR5e", model));
  EXPECT_FALSE(make_ur_preset("ur20", model));
  EXPECT_FALSE(make_ur_preset("", model));
  EXPECT_EQ(model.name_view(), "ur10");
  EXPECT_EQ(model.joints[1].a_m, find_ur_preset("ur10")->joints[1].a_m);
}

TEST(UrPresets, UnknownNamesAreNotFound) {
  EXPECT_EQ(find_ur_preset("UR5e"), nullptr);
  EXPECT_EQ(find_ur_preset("ur5e "), nullptr);
  EXPECT_EQ(find_ur_preset(""), nullptr);
  EXPECT_EQ(find_ur_preset("ur20"), nullptr);
  EXPECT_STREQ(ur_preset_names(), "ur3, ur5, ur10, ur3e, ur5e, ur10e, ur16e");
}

TEST(RobotModel, ValidationNamesTheFirstProblemAndItsJoint) {
  const RobotModel good = *find_ur_preset("ur5");
  EXPECT_EQ(validate_robot_model(good).error, ModelError::kNone);
  RobotModel bad = good;
  bad.joints[2].d_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(validate_robot_model(bad).error, ModelError::kNotFinite);
  EXPECT_EQ(validate_robot_model(bad).joint, 3);
  bad = good;
  bad.joints[4].min_rad = bad.joints[4].max_rad;
  EXPECT_EQ(validate_robot_model(bad).error, ModelError::kLimitsInverted);
  EXPECT_EQ(validate_robot_model(bad).joint, 5);
  bad = good;
  bad.joints[0].stiffness_nm_per_rad = 0;
  EXPECT_EQ(validate_robot_model(bad).error, ModelError::kStiffnessOutOfRange);
  bad = good;
  bad.has_tool = true;
  bad.tool.rotation(0, 0) = 1.001;
  EXPECT_EQ(validate_robot_model(bad).error, ModelError::kToolNotRigid);
  bad.tool.rotation = -Matrix3::Identity();  // orthonormal but a reflection
  EXPECT_EQ(validate_robot_model(bad).error, ModelError::kToolNotRigid);
  bad = good;
  bad.set_name("");
  EXPECT_EQ(validate_robot_model(bad).error, ModelError::kEmptyName);
  EXPECT_FALSE(bad.set_name("a_name_that_is_longer_than_31_chars"));
  Chain untouched;
  untouched.reach_m = 123;
  EXPECT_NE(prepare_chain(bad, untouched).error, ModelError::kNone);
  EXPECT_EQ(untouched.reach_m, 123);
}

// Finite but unphysical magnitudes made the kernel's products overflow into -nan deflections
// (issue 9 item 7): every length and stiffness is held to the stated bounds, at and past them.
TEST(RobotModel, MagnitudesOutsideThePhysicalBoundsAreRefused) {
  const RobotModel good = *find_ur_preset("ur5e");
  for (const double a : {kMaxLinkLengthM, -kMaxLinkLengthM}) {
    RobotModel edge = good;
    edge.joints[1].a_m = a;
    EXPECT_EQ(validate_robot_model(edge).error, ModelError::kNone) << a;
  }
  for (const double length : {10.000001, -11.0, 1e200, -1e300}) {
    RobotModel bad = good;
    bad.joints[0].a_m = length;
    EXPECT_EQ(validate_robot_model(bad).error, ModelError::kLengthOutOfRange) << length;
    EXPECT_EQ(validate_robot_model(bad).joint, 1);
    bad = good;
    bad.joints[5].d_m = length;
    EXPECT_EQ(validate_robot_model(bad).error, ModelError::kLengthOutOfRange) << length;
    EXPECT_EQ(validate_robot_model(bad).joint, 6);
    for (int axis = 0; axis < 3; ++axis) {
      bad = good;
      bad.has_tool = true;
      bad.tool.translation_m(axis) = length;
      EXPECT_EQ(validate_robot_model(bad).error, ModelError::kLengthOutOfRange) << length;
      EXPECT_EQ(validate_robot_model(bad).joint, 0);
    }
  }
  for (const double k : {kMinJointStiffnessNmPerRad, kMaxJointStiffnessNmPerRad}) {
    RobotModel edge = good;
    edge.joints[3].stiffness_nm_per_rad = k;
    EXPECT_EQ(validate_robot_model(edge).error, ModelError::kNone) << k;
  }
  for (const double k : {1e-300, 0.999, 1.000001e9, 1e300, -1.0}) {
    RobotModel bad = good;
    bad.joints[3].stiffness_nm_per_rad = k;
    EXPECT_EQ(validate_robot_model(bad).error, ModelError::kStiffnessOutOfRange) << k;
    EXPECT_EQ(validate_robot_model(bad).joint, 4);
  }
}

}  // namespace
}  // namespace stiffis::kinematics
