// The robot file format: the shipped example reproduces the ur5e preset exactly, files written by
// write_robot_file() parse back to the same model, and each kind of malformed file gets its
// exact FILE:LINE message.

#include <stiffis/kinematics/robot_file.h>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/text/robot_file_writer.h>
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
    const LinkCompliance& u = a.links[i];
    const LinkCompliance& v = b.links[i];
    EXPECT_EQ(u.kind, v.kind) << "link " << i + 1;
    if (u.kind == LinkComplianceKind::kBeam && v.kind == u.kind) {
      EXPECT_EQ(u.beam.length_m, v.beam.length_m) << "link " << i + 1;
      EXPECT_EQ(u.beam.axial_rigidity_n, v.beam.axial_rigidity_n) << "link " << i + 1;
      EXPECT_EQ(u.beam.torsional_rigidity_nm2, v.beam.torsional_rigidity_nm2) << "link " << i + 1;
      EXPECT_EQ(u.beam.bending_rigidity_1_nm2, v.beam.bending_rigidity_1_nm2) << "link " << i + 1;
      EXPECT_EQ(u.beam.bending_rigidity_2_nm2, v.beam.bending_rigidity_2_nm2) << "link " << i + 1;
    }
    if (u.kind == LinkComplianceKind::kMatrix && v.kind == u.kind) {
      EXPECT_EQ(u.matrix, v.matrix) << "link " << i + 1;
    }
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
    if (n % 2 == 1) test::add_random_link_compliance(model, rng);
    ASSERT_EQ(validate_robot_model(model).error, ModelError::kNone);
    char buffer[8192];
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

TEST(RobotFile, LinkBeamsAndMatricesAreReadInTheFileUnits) {
  const char* text =
      "stiffis-robot 1\nname arm\nlength-unit mm\nangle-unit deg\n"
      "joint 1 0 162.5 90 0 -360 360 1e5\n"
      "joint 2 -425 0 0 0 -360 360 1e5\n"
      "joint 3 -392.2 0 0 0 -360 360 1e5\n"
      "link 3 beam 400 rigid 2.5e5 3e5 +3.5e5  # comment\n"
      "joint 4 0 133.3 90 0 -360 360 1e5\n"
      "link 5 row 1 1e-6 0 0 0 0 0\nlink 5 row 2 0 2e-6 0 0 0 0\n"
      "link 5 row 3 0 0 3e-6 0 0 0\nlink 5 row 4 0 0 0 4e-6 0 0\n"
      "link 5 row 5 0 0 0 0 5e-6 1e-6\nlink 5 row 6 0 0 0 0 1e-6 6e-6\n"
      "joint 5 0 99.7 -90 0 -360 360 1e5\n"
      "joint 6 0 99.6 0 0 -360 360 1e5\n"
      "end\n";
  RobotModel model;
  RobotFileError error;
  ASSERT_TRUE(parse_robot_file(text, model, error))
      << static_cast<int>(error.code) << " line " << error.line;
  EXPECT_EQ(model.compliant_link_mask(), 0b10100);
  const BeamSection& beam = model.links[2].beam;
  EXPECT_EQ(model.links[2].kind, LinkComplianceKind::kBeam);
  EXPECT_DOUBLE_EQ(beam.length_m, 0.4);  // length-unit mm; rigidities always SI
  EXPECT_EQ(beam.axial_rigidity_n, kInfinitelyRigid);
  EXPECT_EQ(beam.torsional_rigidity_nm2, 2.5e5);
  EXPECT_EQ(beam.bending_rigidity_1_nm2, 3e5);
  EXPECT_EQ(beam.bending_rigidity_2_nm2, 3.5e5);
  EXPECT_EQ(model.links[4].kind, LinkComplianceKind::kMatrix);
  EXPECT_EQ(model.links[4].matrix(4, 5), 1e-6);
  EXPECT_EQ(model.links[4].matrix(5, 4), 1e-6);
  EXPECT_EQ(model.links[4].matrix(3, 3), 4e-6);
  EXPECT_EQ(model.links[0].kind, LinkComplianceKind::kRigid);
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
     "stiffness_nm_per_rad; tool x y z roll pitch yaw; link i beam L EA GJ EI1 EI2; link i row r "
     "c1..c6; name/length-unit/angle-unit one value; end none) 'stiffis-robot'"},
    {HEAD "spring 1\n",
     "arm.robot:5: unknown keyword (stiffis-robot, name, length-unit, angle-unit, joint, tool, "
     "link, end) 'spring'"},
    // Link compliance: every key's refusal names the line and what is wrong.
    {"stiffis-robot 1\nname a\nlink 2 beam 0.4 rigid 1e5 1e5 1e5\n",
     "arm.robot:3: length-unit and angle-unit must come before 'link'"},
    {HEAD "link 1\n",
     "arm.robot:5: wrong number of fields (joint i a d alpha theta_offset min max "
     "stiffness_nm_per_rad; tool x y z roll pitch yaw; link i beam L EA GJ EI1 EI2; link i row r "
     "c1..c6; name/length-unit/angle-unit one value; end none) 'link'"},
    {HEAD "link 7 beam 0.4 rigid 1e5 1e5 1e5\n", "arm.robot:5: link index must be 1..6 '7'"},
    {HEAD "link 2 spring 0.4\n", "arm.robot:5: expected 'beam' or 'row' after 'link i' 'spring'"},
    {HEAD "link 2 beam 0.4 rigid 1e5 1e5\n",
     "arm.robot:5: wrong number of fields (joint i a d alpha theta_offset min max "
     "stiffness_nm_per_rad; tool x y z roll pitch yaw; link i beam L EA GJ EI1 EI2; link i row r "
     "c1..c6; name/length-unit/angle-unit one value; end none) 'link'"},
    {HEAD "link 2 beam 0.4 stiff 1e5 1e5 1e5\n", "arm.robot:5: not a finite number 'stiff'"},
    {HEAD "link 2 beam rigid rigid 1e5 1e5 1e5\n", "arm.robot:5: not a finite number 'rigid'"},
    {HEAD "link 2 beam 0.4 rigid 1e5 1e5 1e5\nlink 2 beam 0.4 rigid 1e5 1e5 1e5\n",
     "arm.robot:6: statement given twice 'link'"},
    {HEAD "link 3 row 2 1 0 0 0 0 0\n",
     "arm.robot:5: link matrix row out of order (rows 1 to 6, in order) '2'"},
    {HEAD "link 3 row 1 1e-6 0 0 0 0 0\nlink 3 row 2 0 1e-6 0 0 0 0\n" JOINTS "end\n",
     "arm.robot:6: link matrix has fewer than 6 rows; its last 'row'"},
    {HEAD JOINTS "link 3 row 1 1e-6 0 0 0 0 0\nlink 4 row 1 1e-6 0 0 0 0 0\n",
     "arm.robot:11: link matrix has fewer than 6 rows; its last 'row'"},
    {HEAD JOINTS "link 3 row 1 1e-6 0 0 0 0 0\n",
     "arm.robot:11: link matrix has fewer than 6 rows; its last 'row'"},
    {HEAD JOINTS "link 2 beam 0 rigid 1e5 1e5 1e5\nend\n",
     "arm.robot:11: invalid robot model: link 2: beam length must lie within (0, 10] m"},
    {HEAD JOINTS "link 2 beam 0.4 rigid 1e5 0.5 1e5\nend\n",
     "arm.robot:11: invalid robot model: link 2: beam rigidity must be 'rigid' or within [1, 1e15] "
     "(N, N m^2)"},
    {HEAD JOINTS "link 2 beam 0.4 rigid 1e5 1e16 1e5\nend\n",
     "arm.robot:11: invalid robot model: link 2: beam rigidity must be 'rigid' or within [1, 1e15] "
     "(N, N m^2)"},
    {HEAD "joint 1 0 0.1625 1.57 0 -6 6 1e5\n"
          "joint 2 0 0 0 0 -6 6 1e5\n"
          "joint 3 -0.3922 0 0 0 -6 6 1e5\n"
          "joint 4 0 0.1333 1.57 0 -6 6 1e5\n"
          "joint 5 0 0.0997 -1.57 0 -6 6 1e5\n"
          "joint 6 0 0.0996 0 0 -6 6 1e5\n"
          "link 2 beam 0.4 rigid 1e5 1e5 1e5\nend\n",
     "arm.robot:11: invalid robot model: link 2: a beam needs a link with a or d non-zero (its "
     "axis); give a compliance matrix"},
    {HEAD JOINTS "link 4 row 1 1e-6 0 0 0 0 0\nlink 4 row 2 0 1e-6 0 0 0 0\n"
                 "link 4 row 3 0 0 1e-6 0 0 0\nlink 4 row 4 0 0 0 1e-6 0 0\n"
                 "link 4 row 5 0 0 0 0 1e-6 0\nlink 4 row 6 1e-7 0 0 0 0 1e-6\nend\n",
     "arm.robot:16: invalid robot model: link 4: link compliance matrix is not symmetric"},
    {HEAD JOINTS "link 4 row 1 1e-6 0 0 0 0 0\nlink 4 row 2 0 1e-6 0 0 0 0\n"
                 "link 4 row 3 0 0 1e-6 0 0 0\nlink 4 row 4 0 0 0 1e-6 0 0\n"
                 "link 4 row 5 0 0 0 0 1e-6 2e-6\nlink 4 row 6 0 0 0 0 2e-6 1e-6\nend\n",
     "arm.robot:16: invalid robot model: link 4: link compliance matrix is not positive "
     "semi-definite"},
    // Zero diagonal entries under a non-zero coupling: indefinite, and no pivot can be taken.
    {HEAD JOINTS "link 4 row 1 1e-6 0 0 0 0 0\nlink 4 row 2 0 1e-6 0 0 0 0\n"
                 "link 4 row 3 0 0 1e-6 0 0 0\nlink 4 row 4 0 0 0 1e-6 0 0\n"
                 "link 4 row 5 0 0 0 0 0 1e-6\nlink 4 row 6 0 0 0 0 1e-6 0\nend\n",
     "arm.robot:16: invalid robot model: link 4: link compliance matrix is not positive "
     "semi-definite"},
    {HEAD JOINTS "link 4 row 1 1e4 0 0 0 0 0\nlink 4 row 2 0 1e-6 0 0 0 0\n"
                 "link 4 row 3 0 0 1e-6 0 0 0\nlink 4 row 4 0 0 0 1e-6 0 0\n"
                 "link 4 row 5 0 0 0 0 1e-6 0\nlink 4 row 6 0 0 0 0 0 1e-6\nend\n",
     "arm.robot:16: invalid robot model: link 4: link compliance entry not finite or above 1e3 "
     "(SI)"},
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
     "stiffness_nm_per_rad; tool x y z roll pitch yaw; link i beam L EA GJ EI1 EI2; link i row r "
     "c1..c6; name/length-unit/angle-unit one value; end none) 'joint'"},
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
     "stiffness_nm_per_rad; tool x y z roll pitch yaw; link i beam L EA GJ EI1 EI2; link i row r "
     "c1..c6; name/length-unit/angle-unit one value; end none) 'end'"},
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
  std::mt19937_64 rng(22);
  RobotModel with_links = *find_ur_preset("ur5e");
  test::add_random_link_compliance(with_links, rng);
  ASSERT_NE(with_links.compliant_link_mask(), 0);
  char links_text[8192];
  ASSERT_LT(write_robot_file(with_links, links_text, sizeof links_text), 8192);
  RobotModel model;
  RobotFileError error;
  char message[256];
  test::AllocationScope scope;
  EXPECT_TRUE(parse_robot_file(links_text, model, error));
  EXPECT_TRUE(parse_robot_file(text, model, error));
  EXPECT_FALSE(parse_robot_file("stiffis-robot 1\nname x!\n", model, error));
  format_robot_file_error(error, "a.robot", message, sizeof message);
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace stiffis::kinematics
