// The robot file format: the shipped example reproduces the ur5e preset exactly, files written by
// write_robot_file() parse back to the same model, and each kind of malformed file gets its
// exact FILE:LINE message.

#include <stiffis/kinematics/robot_file.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <stiffis/kinematics/ur_presets.h>
#include "allocation_counter.h"
#include "random_postures.h"

namespace stiffis::kinematics {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void expect_same_model(const RobotModel& a, const RobotModel& b) {
  EXPECT_EQ(a.name_view(), b.name_view());
  for (std::size_t i = 0; i < 6; ++i) {
    const JointDh& x = a.joints[i];
    const JointDh& y = b.joints[i];
    EXPECT_EQ(x.a_m, y.a_m) << "joint " << i + 1;
    EXPECT_EQ(x.d_m, y.d_m) << "joint " << i + 1;
    EXPECT_EQ(x.alpha_rad, y.alpha_rad) << "joint " << i + 1;
    EXPECT_EQ(x.theta_offset_rad, y.theta_offset_rad) << "joint " << i + 1;
    EXPECT_EQ(x.min_rad, y.min_rad) << "joint " << i + 1;
    EXPECT_EQ(x.max_rad, y.max_rad) << "joint " << i + 1;
    EXPECT_EQ(x.stiffness_nm_per_rad, y.stiffness_nm_per_rad) << "joint " << i + 1;
  }
  EXPECT_EQ(a.has_tool, b.has_tool);
}

TEST(RobotFile, ShippedUr5eFileEqualsThePresetBitForBit) {
  const std::string text = read_file(std::string(STIFFIS_SOURCE_DIR) + "/rules/robots/ur5e.robot");
  ASSERT_FALSE(text.empty());
  RobotModel parsed;
  RobotFileError error;
  ASSERT_TRUE(parse_robot_file(text, parsed, error))
      << static_cast<int>(error.code) << " line " << error.line;
  expect_same_model(parsed, *find_ur_preset("ur5e"));
}

TEST(RobotFile, WrittenFilesParseBackToTheSameModel) {
  std::mt19937_64 rng(21);
  for (int n = 0; n < 50; ++n) {
    RobotModel model = n < 7 ? ur_presets()[static_cast<std::size_t>(n)] : test::random_arm(rng);
    if (n % 3 == 0) {
      model.has_tool = true;
      model.tool = test::typical_tool();
    }
    char buffer[2048];
    const int needed = write_robot_file(model, buffer, sizeof buffer);
    ASSERT_GT(needed, 0);
    ASSERT_LT(static_cast<std::size_t>(needed), sizeof buffer);
    RobotModel parsed;
    RobotFileError error;
    ASSERT_TRUE(parse_robot_file(buffer, parsed, error)) << buffer;
    expect_same_model(parsed, model);
    if (model.has_tool) {
      EXPECT_LE((parsed.tool.rotation - model.tool.rotation).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_EQ(parsed.tool.translation_m, model.tool.translation_m);
    }
  }
}

TEST(RobotFile, WriterReportsTheFullLengthWhenTheBufferIsShort) {
  char full[2048];
  const int needed = write_robot_file(*find_ur_preset("ur3"), full, sizeof full);
  char small[64];
  EXPECT_EQ(write_robot_file(*find_ur_preset("ur3"), small, sizeof small), needed);
  EXPECT_EQ(std::string(small), std::string(full).substr(0, sizeof small - 1));
}

TEST(RobotFile, UnitsToolAndCommentsAreApplied) {
  const char* text =
      "# a comment line\n"
      "stiffis-robot 1   # trailing comment\n"
      "name my-arm_2.0\r\n"
      "angle-unit deg\n"
      "length-unit mm\n"
      "joint 1 0 162.5 90 0 -180 180 1e5\n"
      "joint 2 -425 0 0 -90 -180 180 +2e5\n"
      "joint 3 -392.2 0 0 0 -180 180 3e5\n"
      "joint 4 0 133.3 90 0 -180 180 4e5\n"
      "joint 5 0 99.7 -90 0 -180 180 5e5\n"
      "\tjoint 6 0 99.6 0 0 -360 360 6e5\n"
      "tool 10 0 50 0 0 90\n"
      "end\n";
  RobotModel model;
  RobotFileError error;
  ASSERT_TRUE(parse_robot_file(text, model, error))
      << static_cast<int>(error.code) << " line " << error.line;
  EXPECT_EQ(model.name_view(), "my-arm_2.0");
  EXPECT_DOUBLE_EQ(model.joints[0].d_m, 0.1625);
  EXPECT_DOUBLE_EQ(model.joints[2].a_m, -0.3922);
  EXPECT_EQ(model.joints[1].theta_offset_rad, -std::numbers::pi / 2);
  EXPECT_EQ(model.joints[0].max_rad, std::numbers::pi);
  EXPECT_EQ(model.joints[5].min_rad, -2 * std::numbers::pi);
  EXPECT_EQ(model.joints[1].stiffness_nm_per_rad, 2e5);
  ASSERT_TRUE(model.has_tool);
  EXPECT_DOUBLE_EQ(model.tool.translation_m.x(), 0.010);
  EXPECT_DOUBLE_EQ(model.tool.translation_m.z(), 0.050);
  // yaw 90 deg: tool x along flange y.
  EXPECT_NEAR(model.tool.rotation(1, 0), 1.0, 1e-15);
  EXPECT_NEAR(model.tool.rotation(0, 1), -1.0, 1e-15);
}

struct Malformed {
  const char* text;
  const char* message;  // exact format_robot_file_error() output for file "arm.robot"
};

// Six valid joint lines (UR5e, radians) to splice into the cases.
#define JOINTS                                        \
  "joint 1 0 0.1625 1.5707963267948966 0 -6 6 1e5\n"  \
  "joint 2 -0.425 0 0 0 -6 6 1e5\n"                   \
  "joint 3 -0.3922 0 0 0 -6 6 1e5\n"                  \
  "joint 4 0 0.1333 1.5707963267948966 0 -6 6 1e5\n"  \
  "joint 5 0 0.0997 -1.5707963267948966 0 -6 6 1e5\n" \
  "joint 6 0 0.0996 0 0 -6 6 1e5\n"
#define HEAD "stiffis-robot 1\nname arm\nlength-unit m\nangle-unit rad\n"

const Malformed kMalformed[] = {
    {"", "arm.robot:1: the first statement must be 'stiffis-robot 1'"},
    {"name arm\n", "arm.robot:1: the first statement must be 'stiffis-robot 1' 'name'"},
    {"stiffis-robot 2\n", "arm.robot:1: unsupported robot file version '2'"},
    {"stiffis-robot\n",
     "arm.robot:1: wrong number of fields (joint i a d alpha theta_offset min max "
     "stiffness_nm_per_rad; tool x y z roll pitch yaw; name/length-unit/angle-unit one value; end "
     "none) 'stiffis-robot'"},
    {HEAD "link 1\n",
     "arm.robot:5: unknown keyword (stiffis-robot, name, length-unit, angle-unit, joint, tool, "
     "end) 'link'"},
    {HEAD "name other\n", "arm.robot:5: statement given twice 'name'"},
    {"stiffis-robot 1\nname ur5e!\n",
     "arm.robot:2: robot name must be 1-31 characters from [A-Za-z0-9_.-] 'ur5e!'"},
    {"stiffis-robot 1\nname abcdefghijklmnopqrstuvwxyz0123456\n",
     "arm.robot:2: robot name must be 1-31 characters from [A-Za-z0-9_.-] "
     "'abcdefghijklmnopqrstuvwxyz0123456'"},
    {"stiffis-robot 1\nlength-unit inch\n",
     "arm.robot:2: unknown unit (length-unit m|mm, angle-unit rad|deg) 'inch'"},
    {"stiffis-robot 1\nangle-unit grad\n",
     "arm.robot:2: unknown unit (length-unit m|mm, angle-unit rad|deg) 'grad'"},
    {"stiffis-robot 1\nname a\nlength-unit m\njoint 1 0 0 0 0 -1 1 1\n",
     "arm.robot:4: length-unit and angle-unit must come before 'joint'"},
    {HEAD "joint 1 0 0.1625 1.57 0 -6 6 1e5x\n", "arm.robot:5: not a finite number '1e5x'"},
    {HEAD "joint 1 0 0.1625 1.57 0 -6 6 inf\n", "arm.robot:5: not a finite number 'inf'"},
    {HEAD "joint 1 0 nan 1.57 0 -6 6 1\n", "arm.robot:5: not a finite number 'nan'"},
    {HEAD "joint 1 0 1e999 1.57 0 -6 6 1\n", "arm.robot:5: not a finite number '1e999'"},
    {HEAD "joint 1 0 0,5 1.57 0 -6 6 1\n", "arm.robot:5: not a finite number '0,5'"},
    {HEAD "joint 1 0 0.1625 1.57 0 -6 6\n",
     "arm.robot:5: wrong number of fields (joint i a d alpha theta_offset min max "
     "stiffness_nm_per_rad; tool x y z roll pitch yaw; name/length-unit/angle-unit one value; end "
     "none) 'joint'"},
    {HEAD "joint 2 0 0.1625 1.57 0 -6 6 1\n",
     "arm.robot:5: joint index out of order (joints 1 to 6, each once, in order) '2'"},
    {HEAD JOINTS "joint 7 0 0 0 0 -6 6 1\n",
     "arm.robot:11: joint index out of order (joints 1 to 6, each once, in order) '7'"},
    {HEAD "joint 1 0 0.1625 1.57 0 -6 6 1\nend\n", "arm.robot:6: fewer than 6 joints before 'end'"},
    {"stiffis-robot 1\nlength-unit m\nangle-unit rad\n" JOINTS "end\n",
     "arm.robot:10: no 'name' statement before 'end'"},
    {HEAD JOINTS, "arm.robot:10: the file ends without an 'end' statement"},
    {HEAD JOINTS "\n# done\n\n", "arm.robot:13: the file ends without an 'end' statement"},
    {HEAD JOINTS "tool 0 0 0.1 0 0 0", "arm.robot:11: the file ends without an 'end' statement"},
    {HEAD JOINTS "# end\n", "arm.robot:11: the file ends without an 'end' statement"},
    {HEAD JOINTS "end\njoint 1 0 0 0 0 -6 6 1\n", "arm.robot:12: statement after 'end' 'joint'"},
    {HEAD JOINTS "end extra\n",
     "arm.robot:11: wrong number of fields (joint i a d alpha theta_offset min max "
     "stiffness_nm_per_rad; tool x y z roll pitch yaw; name/length-unit/angle-unit one value; end "
     "none) 'end'"},
    {HEAD JOINTS "tool 0 0 0.1 0 0 0\ntool 0 0 0.1 0 0 0\nend\n",
     "arm.robot:12: statement given twice 'tool'"},
    {HEAD "joint 1 0 0.1625 1.57 0 6 -6 1e5\n"
          "joint 2 -0.425 0 0 0 -6 6 1e5\n"
          "joint 3 -0.3922 0 0 0 -6 6 1e5\n"
          "joint 4 0 0.1333 1.57 0 -6 6 1e5\n"
          "joint 5 0 0.0997 -1.57 0 -6 6 1e5\n"
          "joint 6 0 0.0996 0 0 -6 6 1e5\nend\n",
     "arm.robot:5: invalid robot model: joint 1: joint limits inverted (min >= max)"},
    {HEAD "joint 1 0 0.1625 1.57 0 -6 6 1e5\n"
          "joint 2 -0.425 0 0 0 -6 6 1e5\n"
          "joint 3 -0.3922 0 0 0 -6 6 -1e5\n"
          "joint 4 0 0.1333 1.57 0 -6 6 1e5\n"
          "joint 5 0 0.0997 -1.57 0 -6 6 1e5\n"
          "joint 6 0 0.0996 0 0 -6 6 1e5\nend\n",
     "arm.robot:7: invalid robot model: joint 3: joint stiffness must lie within [1, 1e9] Nm/rad"},
    // Finite but unphysical magnitudes (issue 9 item 7): they gave -nan deflections.
    {HEAD JOINTS "tool 1e300 0 0 0 0 0\nend\n",
     "arm.robot:11: invalid robot model: link length or tool offset above 10 m"},
    {HEAD "joint 1 1e200 1e200 1.57 0 -6 6 1e5\n"
          "joint 2 -0.425 0 0 0 -6 6 1e5\n"
          "joint 3 -0.3922 0 0 0 -6 6 1e5\n"
          "joint 4 0 0.1333 1.57 0 -6 6 1e5\n"
          "joint 5 0 0.0997 -1.57 0 -6 6 1e5\n"
          "joint 6 0 0.0996 0 0 -6 6 1e5\nend\n",
     "arm.robot:5: invalid robot model: joint 1: link length or tool offset above 10 m"},
    {"stiffis-robot 1\nname arm\nlength-unit mm\nangle-unit rad\n"
     "joint 1 0 162.5 1.57 0 -6 6 1e5\n"
     "joint 2 -425 0 0 0 -6 6 1e5\n"
     "joint 3 -392.2 0 0 0 -6 6 1e5\n"
     "joint 4 0 133.3 1.57 0 -6 6 1e5\n"
     "joint 5 0 99.7 -1.57 0 -6 6 1e5\n"
     "joint 6 0 10001 0 0 -6 6 1e-300\nend\n",
     "arm.robot:10: invalid robot model: joint 6: joint stiffness must lie within [1, 1e9] Nm/rad"},
};

TEST(RobotFile, MalformedFilesGetExactFileLineMessagesAndLeaveTheModelUntouched) {
  for (const Malformed& c : kMalformed) {
    RobotModel model = *find_ur_preset("ur10");
    RobotFileError error;
    EXPECT_FALSE(parse_robot_file(c.text, model, error)) << c.text;
    EXPECT_NE(error.code, RobotFileErrorCode::kNone);
    char message[512];
    format_robot_file_error(error, "arm.robot", message, sizeof message);
    EXPECT_STREQ(message, c.message) << "file:\n" << c.text;
    EXPECT_EQ(model.name_view(), "ur10");  // untouched on error
  }
}

TEST(RobotFile, OverlongLineIsAnErrorNotATruncation) {
  std::string text = "stiffis-robot 1\nname " + std::string(300, 'a') + "\n";
  RobotModel model;
  RobotFileError error;
  EXPECT_FALSE(parse_robot_file(text, model, error));
  EXPECT_EQ(error.code, RobotFileErrorCode::kLineTooLong);
  EXPECT_EQ(error.line, 2u);
  char message[256];
  format_robot_file_error(error, "x.robot", message, sizeof message);
  EXPECT_STREQ(message,
               "x.robot:2: line longer than 256 characters, starting 'name aaaaaaaaaaaaaaa'");
}

TEST(RobotFile, ParsingAllocatesNothing) {
  const std::string text = read_file(std::string(STIFFIS_SOURCE_DIR) + "/rules/robots/ur5e.robot");
  RobotModel model;
  RobotFileError error;
  char message[256];
  test::AllocationScope scope;
  EXPECT_TRUE(parse_robot_file(text, model, error));
  EXPECT_FALSE(parse_robot_file("stiffis-robot 1\nname x!\n", model, error));
  format_robot_file_error(error, "a.robot", message, sizeof message);
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace stiffis::kinematics
