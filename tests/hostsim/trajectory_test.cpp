#include "sim/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

namespace stiffis::hostsim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string temp_file(const char* name, const std::string& text) {
  const std::string path = std::string(STIFFIS_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(StudyPostures, AreTheStudysTableWithPosture2Q3Positive) {
  const auto& p = study_postures();
  ASSERT_EQ(p.size(), 5u);
  EXPECT_DOUBLE_EQ(p[0].q_deg[0], -4.62);
  EXPECT_DOUBLE_EQ(p[1].q_deg[2], 7.5);  // printed "-+7.5"; +7.5 is the documented choice
  EXPECT_DOUBLE_EQ(p[4].q_deg[4], 70.41);
  EXPECT_DOUBLE_EQ(p[2].stiffness_n_per_mm, 1288.0);
}

TEST(StudyPostures, HeldInTurnAndTaggedBySegment) {
  const Trajectory t = make_study_postures(3);
  ASSERT_EQ(t.size(), 15u);
  ASSERT_EQ(t.segment_names.size(), 5u);
  EXPECT_EQ(t.segment_names[3], "posture 4");
  EXPECT_EQ(t.segment[0], 0);
  EXPECT_EQ(t.segment[14], 4);
  EXPECT_NEAR(t.q_rad[3][1], 38.92 * kDeg, 1e-15);  // first sample of posture 2
  EXPECT_EQ(t.q_rad[3], t.q_rad[5]);
}

TEST(Trajectory, AppendRebasesSegmentsAndKeepsProcessAligned) {
  Trajectory a = make_study_postures(1);
  Trajectory b = make_random(4, 1.0, 7);
  b.process.assign(4, ProcessInputs{});
  a.append(b);
  ASSERT_EQ(a.size(), 9u);
  EXPECT_EQ(a.segment_names.back(), "random");
  EXPECT_EQ(a.segment[8], 5);
  ASSERT_EQ(a.process.size(), 9u);
  EXPECT_FALSE(a.process[0].has_value());
  EXPECT_TRUE(a.process[8].has_value());
}

TEST(RandomTrajectory, StaysWithinLimitsAndIsReproducible) {
  const Trajectory a = make_random(2000, 0.5, 42);
  const Trajectory b = make_random(2000, 0.5, 42);
  const Trajectory c = make_random(2000, 0.5, 43);
  EXPECT_EQ(a.q_rad, b.q_rad);
  EXPECT_NE(a.q_rad, c.q_rad);
  double largest = 0;
  for (const auto& q : a.q_rad)
    for (const double v : q) largest = std::max(largest, std::fabs(v));
  EXPECT_LE(largest, 0.5);
  EXPECT_GT(largest, 0.49);  // uniform: the range is actually used
}

TEST(JointSweep, IsSmooth) {
  const JointAngles start{0.1, 0.7, 0.1, 0.1, 1.2, 0.1};
  const Trajectory t = make_joint_sweep(start, 1000, 500.0);
  for (std::size_t i = 1; i < t.size(); ++i)
    for (std::size_t j = 0; j < 6; ++j)
      EXPECT_LT(std::fabs(t.q_rad[i][j] - t.q_rad[i - 1][j]), 0.01);
}

// A planar 3R-like toy chain is enough to test the IK loop: here, a "robot" whose flange
// position is q[0..2] directly and whose rotation is the identity (Jacobian = identity).
TEST(PolishSweep, FollowsTheRasterWithTheGivenKinematics) {
  const KinematicsFn identity_robot = [](const JointAngles& q) {
    FlangeKinematics k;
    k.position_m = {q[0], q[1], q[2]};
    k.rotation = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    for (std::size_t i = 0; i < 6; ++i) k.jacobian[i][i] = 1.0;
    return k;
  };
  PolishParams params;
  params.centre_offset_m = {0.05, 0.0, 0.0};  // the lead-in moves the flange 5 cm first
  std::string error;
  const JointAngles start{0.35, 0.1, 0.3, 0, 0, 0};
  const auto t = make_polish_sweep(start, 1000, 100.0, params, identity_robot, error);
  ASSERT_TRUE(t.has_value()) << error;
  ASSERT_EQ(t->size(), 1000u);
  double x_max = 0;
  for (std::size_t i = 0; i < t->size(); ++i) {
    const double time_s = static_cast<double>(i) / 100.0;
    EXPECT_NEAR(t->q_rad[i][0], 0.4 + 0.10 * std::sin(2 * std::numbers::pi * time_s / 2.0), 1e-6);
    EXPECT_NEAR(t->q_rad[i][1], 0.1 + 0.05 * std::sin(2 * std::numbers::pi * time_s / 16.0), 1e-6);
    EXPECT_NEAR(t->q_rad[i][2], 0.3, 1e-6);  // the plane is horizontal
    x_max = std::max(x_max, t->q_rad[i][0] - 0.4);
  }
  EXPECT_GT(x_max, 0.099);
}

TEST(PolishSweep, ReportsAnUnreachablePlane) {
  const KinematicsFn stuck = [](const JointAngles&) {
    FlangeKinematics k;  // Jacobian zero: no joint moves the flange
    k.rotation = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    return k;
  };
  std::string error;
  const auto t = make_polish_sweep({}, 100, 100.0, PolishParams{}, stuck, error);
  EXPECT_FALSE(t.has_value());
  EXPECT_NE(error.find("did not converge on the way to the raster centre"), std::string::npos)
      << error;
}

TEST(CsvTrajectory, ReadsDegreesAndOptionalProcessColumns) {
  const std::string path = temp_file("traj_ok.csv",
                                     "# a comment\n"
                                     "q1,q2,q3,q4,q5,q6,fx_n,fy_n,fz_n,damping\n"
                                     "0,90,0,0,0,0,1,-50,2.5,0.04\n"
                                     "\n"
                                     "-180, 1, 2, 3, 4, 5 ,0,0,0,0.07\r\n");
  std::string error;
  const auto t = read_csv_trajectory(path, error);
  ASSERT_TRUE(t.has_value()) << error;
  ASSERT_EQ(t->size(), 2u);
  EXPECT_NEAR(t->q_rad[0][1], std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(t->q_rad[1][0], -std::numbers::pi, 1e-15);
  ASSERT_EQ(t->process.size(), 2u);
  EXPECT_DOUBLE_EQ(t->process[0]->force_n[2], 2.5);
  EXPECT_DOUBLE_EQ(t->process[1]->damping_ratio, 0.07);
}

TEST(CsvTrajectory, NamesFileAndLineOfEveryError) {
  std::string error;
  EXPECT_FALSE(read_csv_trajectory(temp_file("t1.csv", "q1,q2,q3,q4,q5\n"), error));
  EXPECT_NE(error.find("t1.csv:1: missing column q6"), std::string::npos) << error;
  EXPECT_FALSE(read_csv_trajectory(temp_file("t2.csv", "q1,q2,q3,q4,q5,q6\n1,2,3,4,5,x\n"), error));
  EXPECT_NE(error.find("t2.csv:2: column q6: not a number: 'x'"), std::string::npos) << error;
  EXPECT_FALSE(read_csv_trajectory(temp_file("t3.csv", "q1,q2,q3,q4,q5,q6\n1,2,3\n"), error));
  EXPECT_NE(error.find("t3.csv:2: expected 6 values, found 3"), std::string::npos) << error;
  EXPECT_FALSE(read_csv_trajectory(temp_file("t4.csv", "q1,q2,q3,q4,q5,q6,fx_n\n"), error));
  EXPECT_NE(error.find("t4.csv:1: give all of"), std::string::npos) << error;
  EXPECT_FALSE(read_csv_trajectory(temp_file("t5.csv", "q1,q2,q3,q4,q5,q6,speed\n"), error));
  EXPECT_NE(error.find("unknown column 'speed'"), std::string::npos) << error;
  EXPECT_FALSE(read_csv_trajectory(temp_file("t6.csv", "# only\n"), error));
  EXPECT_NE(error.find("empty file"), std::string::npos) << error;
  EXPECT_FALSE(read_csv_trajectory(STIFFIS_BINARY_DIR "/missing.csv", error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

}  // namespace
}  // namespace stiffis::hostsim
