// Link compliance in the fit: link groups parse; deflections the KERNEL computes for an arm with
// known joint stiffness and link beams are fitted back to those values (vectors exactly by NNLS,
// magnitudes by LM), with joints fixed or fitted, for default patterns and for a robot file's own
// link compliance; an unobservable link is refused; leave-one-out folds are fits without their
// record. The study table's joint-only and link models give the leave-one-out figures that
// docs/kinematics-and-stiffness.md quotes.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include <stiffis/calibration/fit.h>
#include <stiffis/calibration/leave_one_out.h>
#include <stiffis/calibration/link_parameters.h>
#include <stiffis/kinematics/robot_file.h>
#include "study_table.h"
#include "synthetic.h"

namespace stiffis::calibration {
namespace {

const JointVector kJointTruth = (JointVector() << 3e5, 3e5, 3e5, 8e4, 8e4, 8e4).finished();
constexpr double kLinkEi = 2.5e5;  // N m^2, links 2 and 3

// The ur5e with the truth joints and links 2 and 3 as the default-pattern beam of EI kLinkEi.
kinematics::RobotModel arm_with_links() {
  kinematics::RobotModel robot = test::ur5e_with(kJointTruth);
  for (std::size_t i : {1u, 2u}) {
    robot.links[i] = scaled_link(*kinematics::find_ur_preset("ur5e"), i, 1 / kLinkEi);
  }
  return robot;
}

JointGroups groups_of(const char* joints, const char* links) {
  JointGroups groups;
  EXPECT_EQ(parse_joint_groups(joints, groups).error, GroupsError::kNone) << joints;
  EXPECT_EQ(parse_link_groups(links, groups).error, GroupsError::kNone) << links;
  return groups;
}

// Records at `count` postures of `generator`'s arm, measured with the model `chain` (the rigid
// ur5e: the link patterns are the default ones, as the CLI would use for the preset).
std::unique_ptr<RecordSet> records_of(test::SampleGenerator& generator,
                                      const kinematics::Chain& chain, int count,
                                      MeasuredQuantity quantity) {
  auto records = std::make_unique<RecordSet>();
  for (int n = 0; n < count; ++n) {
    const test::Sample s = generator.next(quantity == MeasuredQuantity::kTwist);
    EXPECT_EQ(records->add(chain, s.q_rad, s.wrench, test::measure(s, quantity, 0, generator)),
              AddStatus::kOk);
  }
  return records;
}

kinematics::Chain preset_chain() {
  kinematics::Chain chain;
  EXPECT_EQ(kinematics::prepare_chain(*kinematics::find_ur_preset("ur5e"), chain).error,
            kinematics::ModelError::kNone);
  return chain;
}

TEST(LinkGroups, ParseAfterTheJointGroupsAndLeaveUnlistedLinksFixed) {
  JointGroups groups = groups_of("1-3,4-6", "2+3,5");
  EXPECT_EQ(groups.group_count, 4);
  EXPECT_EQ(groups.group_of_link[1], 2);
  EXPECT_EQ(groups.group_of_link[2], 2);
  EXPECT_EQ(groups.group_of_link[4], 3);
  EXPECT_EQ(groups.group_of_link[0], kFixed);
  EXPECT_EQ(groups.link_mask(2), 0b110);
  JointGroups none;
  ASSERT_EQ(parse_joint_groups(" none ", none).error, GroupsError::kNone);
  EXPECT_EQ(none.group_count, 0);
  EXPECT_EQ(none.group_of_joint[3], kFixed);
  EXPECT_EQ(parse_link_groups("2+2", none).error, GroupsError::kJointRepeated);
  EXPECT_EQ(parse_link_groups("7", none).error, GroupsError::kBadJoint);
  EXPECT_EQ(parse_link_groups("2,", none).error, GroupsError::kEmptyGroup);
  EXPECT_EQ(none.group_count, 0);  // untouched on error
}

TEST(LinkFit, VectorsRecoverJointsAndLinkBendingExactly) {
  test::SampleGenerator generator(arm_with_links(), 71);
  const auto records = records_of(generator, preset_chain(), 8, MeasuredQuantity::kTwist);
  FitResult fit;
  ASSERT_EQ(fit_stiffness(*records, groups_of("1-3,4-6", "2+3"), FixedValues{}, FitOptions{}, fit),
            FitStatus::kOk);
  EXPECT_EQ(fit.method, FitMethod::kNonNegativeLeastSquares);
  // Exact data, a well-conditioned linear problem: rounding only (1e-9).
  // readme-tests: link-fit 1e-9
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(fit.stiffness_nm_per_rad(j) / kJointTruth(j), 1, 1e-9);
  EXPECT_NEAR(fit.link_scale(1) * kLinkEi, 1, 1e-9);
  EXPECT_NEAR(fit.link_scale(2) * kLinkEi, 1, 1e-9);
  EXPECT_EQ(fit.link_scale(0), 0);
  EXPECT_LT(fit.rms_residual, 1e-15);
}

TEST(LinkFit, MagnitudesRecoverTheLinksWithJointsFixedAtTheirValues) {
  test::SampleGenerator generator(arm_with_links(), 72);
  const auto records = records_of(generator, preset_chain(), 12, MeasuredQuantity::kMagnitude);
  FixedValues fixed;
  fixed.joint_compliance_rad_per_nm = kJointTruth.cwiseInverse();
  FitResult fit;
  ASSERT_EQ(fit_stiffness(*records, groups_of("none", "2,3"), fixed, FitOptions{}, fit),
            FitStatus::kOk);
  EXPECT_EQ(fit.method, FitMethod::kLevenbergMarquardt);
  // LM's stopping rule converges the values to ~1e-7 (fit.h): 1e-6.
  EXPECT_NEAR(fit.link_scale(1) * kLinkEi, 1, 1e-6);  // readme-tests: link-fit 1e-6
  EXPECT_NEAR(fit.link_scale(2) * kLinkEi, 1, 1e-6);
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(fit.stiffness_nm_per_rad(j), kJointTruth(j));  // fixed: reported as given
    EXPECT_EQ(fit.relative_standard_error(j), 0);
  }
  EXPECT_GT(fit.link_relative_standard_error(1), 0);
}

TEST(LinkFit, ARobotFilesOwnLinkComplianceGetsAMultiplier) {
  // The model has an explicit link-3 matrix; the "true" arm's is 2.5 times it.
  kinematics::RobotModel model = *kinematics::find_ur_preset("ur5e");
  model.links[2].kind = kinematics::LinkComplianceKind::kMatrix;
  model.links[2].matrix = Matrix6::Identity() * 1e-7;
  model.links[2].matrix(1, 5) = model.links[2].matrix(5, 1) = 3e-8;
  kinematics::RobotModel truth = model;
  truth.set_joint_stiffness(kJointTruth);
  truth.links[2].matrix *= 2.5;
  kinematics::Chain chain;
  ASSERT_EQ(kinematics::prepare_chain(model, chain).error, kinematics::ModelError::kNone);
  test::SampleGenerator generator(truth, 73);
  const auto records = records_of(generator, chain, 6, MeasuredQuantity::kTranslation);
  FitResult fit;
  ASSERT_EQ(
      fit_stiffness(*records, groups_of("1-3,4-6", "3"), fixed_values_of(model), FitOptions{}, fit),
      FitStatus::kOk);
  EXPECT_NEAR(fit.link_scale(2), 2.5, 1e-9);
  const kinematics::LinkCompliance scaled = scaled_link(model, 2, fit.link_scale(2));
  EXPECT_LE((scaled.matrix - truth.links[2].matrix).cwiseAbs().maxCoeff(), 1e-9 * 2.5e-7);
}

TEST(LinkFit, ALinkWithoutLengthOrComplianceIsRefusedAsUnobservable) {
  kinematics::RobotModel robot = *kinematics::find_ur_preset("ur5e");
  robot.joints[3].d_m = 0;  // link 4: a = d = 0, no default pattern
  kinematics::Chain chain;
  ASSERT_EQ(kinematics::prepare_chain(robot, chain).error, kinematics::ModelError::kNone);
  test::SampleGenerator generator(robot, 74);
  const auto records = records_of(generator, chain, 6, MeasuredQuantity::kTranslation);
  FitResult fit;
  EXPECT_EQ(fit_stiffness(*records, groups_of("1-3,4-6", "2,4"), FixedValues{}, FitOptions{}, fit),
            FitStatus::kJointUnobservable);
  EXPECT_EQ(fit.unobservable_link_mask, 1 << 3);
  EXPECT_EQ(fit.unobservable_joint_mask, 0);
  char text[1024];
  describe_fit(fit, text, sizeof text);
  EXPECT_NE(std::string(text).find("link(s) 4 changes no measured value"), std::string::npos)
      << text;
}

TEST(LeaveOneOut, EachFoldIsTheFitWithoutItsRecord) {
  // Noisy magnitudes: every fold differs from the full fit, and from each other.
  test::SampleGenerator generator(arm_with_links(), 75);
  auto records = std::make_unique<RecordSet>();
  const kinematics::Chain chain = preset_chain();
  for (int n = 0; n < 7; ++n) {
    const test::Sample s = generator.next_study_load();
    ASSERT_EQ(records->add(chain, s.q_rad, s.wrench,
                           test::measure(s, MeasuredQuantity::kMagnitude, 0.05, generator)),
              AddStatus::kOk);
  }
  const JointGroups groups = groups_of("1-6", "2+3");
  LeaveOneOutResult loo;
  leave_one_out(*records, groups, FixedValues{}, FitOptions{}, loo);
  ASSERT_EQ(loo.folds.size(), 7u);
  double sum_sq = 0;
  for (int r = 0; r < 7; ++r) {
    FitResult by_hand;
    ASSERT_EQ(fit_stiffness(records->without(r), groups, FixedValues{}, FitOptions{}, by_hand),
              FitStatus::kOk);
    const LeaveOneOutFold& fold = loo.folds[static_cast<std::size_t>(r)];
    ASSERT_EQ(fold.status, FitStatus::kOk);
    EXPECT_EQ(fold.fit.stiffness_nm_per_rad, by_hand.stiffness_nm_per_rad);
    const double predicted =
        predicted_deflection((*records)[r], by_hand.compliance_rad_per_nm, by_hand.link_scale)
            .head<3>()
            .norm();
    EXPECT_EQ(fold.predicted_magnitude_m, predicted);
    EXPECT_EQ(fold.error, predicted - (*records)[r].measured.magnitude_m);
    sum_sq += fold.error * fold.error;
  }
  EXPECT_NEAR(loo.rms_error, std::sqrt(sum_sq / 7), 1e-18);
  EXPECT_EQ(loo.refused_folds, 0);
}

// The study table: the figures docs/kinematics-and-stiffness.md and the final report quote
// (leave-one-out rms, mm; 3 significant digits). The joint-only preset fit, and the link models.
struct StudyCase {
  const char* joints;
  const char* links;
  bool joints_rigid;  // joints fixed at 1e9 Nm/rad (the links carry all compliance)
  double loo_rms_mm;
};

TEST(StudyLeaveOneOut, JointOnlyAndLinkModelsGiveTheDocumentedErrors) {
  const std::vector<test::StudyPosture> postures = test::read_study_file();
  // readme-tests: link-fit 0.0136 0.0117 0.0135
  const StudyCase cases[] = {{"1-3,4-6", "", false, 0.0136},
                             {"1-6", "", false, 0.0117},
                             {"1-6", "2+3", false, 0.0117},
                             {"none", "2+3", true, 0.0135}};
  for (const StudyCase& c : cases) {
    kinematics::RobotModel robot = *kinematics::find_ur_preset("ur5e");
    if (c.joints_rigid) {
      robot.set_joint_stiffness(JointVector::Constant(kinematics::kMaxJointStiffnessNmPerRad));
    }
    kinematics::Chain chain;
    ASSERT_EQ(kinematics::prepare_chain(robot, chain).error, kinematics::ModelError::kNone);
    RecordSet records;
    for (const test::StudyPosture& p : postures) {
      Measurement m;
      m.magnitude_m = p.deflection_m;
      ASSERT_EQ(records.add(chain, p.q_rad, p.wrench, m), AddStatus::kOk);
    }
    JointGroups groups;
    ASSERT_EQ(parse_joint_groups(c.joints, groups).error, GroupsError::kNone);
    if (c.links[0] != '\0') {
      ASSERT_EQ(parse_link_groups(c.links, groups).error, GroupsError::kNone);
    }
    LeaveOneOutResult loo;
    leave_one_out(records, groups, fixed_values_of(robot), FitOptions{}, loo);
    EXPECT_EQ(loo.refused_folds, 0) << c.joints << " " << c.links;
    EXPECT_NEAR(loo.rms_error * 1e3, c.loo_rms_mm, 0.00005) << c.joints << " " << c.links;
  }
}

TEST(StudyLeaveOneOut, ShippedLinkRobotFileIsTheLinksOnlyFit) {
  std::ifstream in(STIFFIS_SOURCE_DIR "/rules/robots/ur5e_links.robot");
  std::stringstream text;
  text << in.rdbuf();
  kinematics::RobotModel shipped;
  kinematics::RobotFileError error;
  ASSERT_TRUE(kinematics::parse_robot_file(text.str(), shipped, error)) << error.line;
  // Its fit: joints fixed at the file's 1e9, links 2 and 3 one default-pattern EI.
  kinematics::RobotModel base = shipped;
  base.links = kinematics::RobotModel{}.links;
  kinematics::Chain chain;
  ASSERT_EQ(kinematics::prepare_chain(base, chain).error, kinematics::ModelError::kNone);
  RecordSet records;
  for (const test::StudyPosture& p : test::read_study_file()) {
    Measurement m;
    m.magnitude_m = p.deflection_m;
    ASSERT_EQ(records.add(chain, p.q_rad, p.wrench, m), AddStatus::kOk);
  }
  FitResult fit;
  ASSERT_EQ(
      fit_stiffness(records, groups_of("none", "2+3"), fixed_values_of(base), FitOptions{}, fit),
      FitStatus::kOk);
  for (std::size_t i : {1u, 2u}) {
    const kinematics::LinkCompliance fitted = scaled_link(base, i, fit.link_scale(Eigen::Index(i)));
    const kinematics::BeamSection& file = shipped.links[i].beam;
    // The file writes 6 significant digits: 1e-5.
    // readme-tests: link-fit 1e-5
    EXPECT_NEAR(file.bending_rigidity_1_nm2 / fitted.beam.bending_rigidity_1_nm2, 1, 1e-5);
    EXPECT_NEAR(file.bending_rigidity_2_nm2 / fitted.beam.bending_rigidity_2_nm2, 1, 1e-5);
    EXPECT_NEAR(file.torsional_rigidity_nm2 / fitted.beam.torsional_rigidity_nm2, 1, 1e-5);
    EXPECT_EQ(file.axial_rigidity_n, kinematics::kInfinitelyRigid);
    EXPECT_EQ(file.length_m, fitted.beam.length_m);
  }
  EXPECT_NEAR(fit.rms_residual * 1e3, 0.0110, 0.00005);  // readme-tests: link-fit 0.0110
  // readme-tests: link-fit 13.2
  EXPECT_NEAR(fit.link_relative_standard_error(1) * 100, 13.2, 0.05);
}

}  // namespace
}  // namespace stiffis::calibration
