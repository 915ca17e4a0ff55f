// The ur5e preset's default joint stiffness is the fit of the study's five FE postures
// (rules/calibration/ur5e_study_fea.csv, magnitudes only, --groups 1-3,4-6). This refits the
// shipped file and checks the committed constants, the documented residual and the q3 sign
// choice. Tolerance on the constants: 1e-5 relative (they are written with 6 significant
// digits; the fit itself is reproducible to ~1e-10).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <stiffis/calibration/fit.h>
#include <stiffis/kinematics/ur5e_joint_stiffness.h>
#include "study_table.h"
#include "synthetic.h"

namespace stiffis::calibration {
namespace {

using test::read_study_file;
using test::StudyPosture;

std::unique_ptr<FitResult> fit_study(const std::vector<StudyPosture>& postures) {
  kinematics::Chain chain;
  EXPECT_EQ(kinematics::prepare_chain(*kinematics::find_ur_preset("ur5e"), chain).error,
            kinematics::ModelError::kNone);
  auto records = std::make_unique<RecordSet>();
  for (const StudyPosture& p : postures) {
    Measurement m;
    m.magnitude_m = p.deflection_m;
    EXPECT_EQ(records->add(chain, p.q_rad, p.wrench, m), AddStatus::kOk);
  }
  JointGroups groups;
  EXPECT_EQ(parse_joint_groups("1-3,4-6", groups).error, GroupsError::kNone);
  auto result = std::make_unique<FitResult>();
  EXPECT_EQ(fit_joint_stiffness(*records, groups, FitOptions{}, *result), FitStatus::kOk);
  return result;
}

TEST(StudyDefault, PresetIsTheFitOfTheShippedStudyTable) {
  const std::vector<StudyPosture> postures = read_study_file();
  ASSERT_EQ(postures.size(), 5u);
  const auto result = fit_study(postures);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(result->stiffness_nm_per_rad(j) /
                    kinematics::kUr5eJointStiffnessNmPerRad[static_cast<std::size_t>(j)],
                1.0, 1e-5)
        << "joint " << j + 1 << ": fit gives " << result->stiffness_nm_per_rad(j);
  }
  // The rms residual docs/kinematics-and-stiffness.md quotes: 0.00956 mm.
  EXPECT_NEAR(result->rms_residual * 1e3, 0.00956, 0.000005);
  // ... and the preset's own ur5e model is what the kernel uses by default.
  const kinematics::JointVector preset = kinematics::find_ur_preset("ur5e")->joint_stiffness();
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(preset(j), kinematics::kUr5eJointStiffnessNmPerRad[static_cast<std::size_t>(j)]);
  }
}

TEST(StudyDefault, KernelWithThePresetReproducesTheFittedPredictions) {
  const std::vector<StudyPosture> postures = read_study_file();
  const auto result = fit_study(postures);
  const kinematics::RobotModel& ur5e = *kinematics::find_ur_preset("ur5e");
  stiffness::Model model;
  ASSERT_EQ(stiffness::prepare_model(ur5e, stiffness::Settings{}, model).robot.error,
            kinematics::ModelError::kNone);
  for (std::size_t r = 0; r < postures.size(); ++r) {
    stiffness::Workspace ws;
    stiffness::Output out;
    // Posture 1 has q3 = -2.26 deg, within the elbow flag's 2.9 deg: flagged, still exact.
    const stiffness::Status status = stiffness::compute(model, ws, postures[r].q_rad, out);
    ASSERT_TRUE(status == stiffness::Status::kOk || status == stiffness::Status::kNearSingular);
    // Same model, two code paths; the preset is rounded to 6 digits: 1e-5.
    // readme-tests: calibration 1e-5
    EXPECT_NEAR(out.deflection_mm / (result->predicted_magnitude_m[r] * 1e3), 1.0, 1e-5)
        << "posture " << r + 1;
    EXPECT_NEAR(out.working_stiffness_n_per_mm * out.deflection_mm, 50.0, 1e-9);
  }
}

TEST(StudyDefault, PositiveQ3InPostureTwoFitsBetter) {
  std::vector<StudyPosture> postures = read_study_file();
  ASSERT_GT(postures[1].q_rad(2), 0.0);  // the file keeps +7.5 deg
  const double rms_plus = fit_study(postures)->rms_residual;
  postures[1].q_rad(2) = -postures[1].q_rad(2);
  const double rms_minus = fit_study(postures)->rms_residual;
  EXPECT_LT(rms_plus, rms_minus);
  EXPECT_NEAR(rms_minus * 1e3, 0.0109, 0.00005);  // quoted in rules/calibration/README.md
}

}  // namespace
}  // namespace stiffis::calibration
