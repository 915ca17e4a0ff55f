#pragma once
// The study's five FE postures (rules/calibration/ur5e_study_fea.csv) read without the CLI, for
// the tests that refit them in-process.

#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <stiffis/calibration/record_set.h>

namespace stiffis::calibration::test {

struct StudyPosture {
  JointVector q_rad = JointVector::Zero();
  Vector6 wrench = Vector6::Zero();
  double deflection_m = 0;
};

// The shipped CSV has no quoting and a fixed header; a plain split is enough here.
inline std::vector<StudyPosture> read_study_file() {
  std::ifstream in(STIFFIS_SOURCE_DIR "/rules/calibration/ur5e_study_fea.csv");
  EXPECT_TRUE(in.good());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "id,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg,fx_n,fy_n,fz_n,d_m");
  std::vector<StudyPosture> postures;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream fields(line);
    std::string field;
    std::getline(fields, field, ',');  // id
    StudyPosture p;
    for (int j = 0; j < 6; ++j) {
      std::getline(fields, field, ',');
      p.q_rad(j) = std::stod(field) / 180.0 * std::numbers::pi;
    }
    for (int j = 0; j < 3; ++j) {
      std::getline(fields, field, ',');
      p.wrench(j) = std::stod(field);
    }
    std::getline(fields, field, ',');
    p.deflection_m = std::stod(field);
    postures.push_back(p);
  }
  return postures;
}

}  // namespace stiffis::calibration::test
