// Underdetermined or unusable problems are refused with a status, the counts that explain it
// and a message saying what would make the fit determined.
#include <gtest/gtest.h>
#include <stiffis/calibration.h>  // the umbrella, so that it is compiled

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "allocation_counter.h"
#include "synthetic.h"

namespace stiffis::calibration {
namespace {

std::string message(const FitResult& result) {
  char buffer[1024];
  stiffis::test::AllocationScope scope;
  const int length = describe_fit(result, buffer, sizeof buffer);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_LT(length, static_cast<int>(sizeof buffer));
  return buffer;
}

class Refusal : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_ =
        test::ur5e_with(test::kTrueStiffness, true);  // TCP off the flange axis: joint 6 observable
    ASSERT_EQ(kinematics::prepare_chain(robot_, chain_).error, kinematics::ModelError::kNone);
  }
  void add(int count, MeasuredQuantity quantity, bool with_moments, bool study_load = false) {
    for (int i = 0; i < count; ++i) {
      const test::Sample s = study_load ? gen_.next_study_load() : gen_.next(with_moments);
      ASSERT_EQ(records_->add(chain_, s.q_rad, s.wrench, test::measure(s, quantity, 0.0, gen_)),
                AddStatus::kOk);
    }
  }
  FitStatus fit(const char* groups_text) {
    JointGroups groups;
    EXPECT_EQ(parse_joint_groups(groups_text, groups).error, GroupsError::kNone);
    return fit_joint_stiffness(*records_, groups, FitOptions{}, *result_);
  }

  kinematics::RobotModel robot_;
  kinematics::Chain chain_;
  test::SampleGenerator gen_{test::ur5e_with(test::kTrueStiffness, true), 21};
  std::unique_ptr<RecordSet> records_ = std::make_unique<RecordSet>();
  std::unique_ptr<FitResult> result_ = std::make_unique<FitResult>();
};

TEST_F(Refusal, FiveMagnitudesForSixJoints) {
  add(5, MeasuredQuantity::kMagnitude, true);
  EXPECT_EQ(fit("1,2,3,4,5,6"), FitStatus::kTooFewEquations);
  EXPECT_EQ(result_->unknowns, 6);
  EXPECT_EQ(result_->equations, 5);
  EXPECT_EQ(result_->more_records_needed, 1);
  const std::string text = message(*result_);
  EXPECT_NE(text.find("6 unknowns"), std::string::npos) << text;
  EXPECT_NE(text.find("only 5 equations"), std::string::npos) << text;
  EXPECT_NE(text.find("add at least 1 more record "), std::string::npos) << text;
  EXPECT_NE(text.find("--groups 1-3,4-6"), std::string::npos) << text;
  // One more record makes it determined.
  add(1, MeasuredQuantity::kMagnitude, true);
  EXPECT_EQ(fit("1,2,3,4,5,6"), FitStatus::kOk) << message(*result_);
}

TEST_F(Refusal, OneVectorForSixJointsNeedsOneMoreVector) {
  add(1, MeasuredQuantity::kTranslation, true);
  EXPECT_EQ(fit("1-6"), FitStatus::kOk);  // 1 unknown, 3 equations: fine
  EXPECT_EQ(fit("1,2,3,4,5,6"), FitStatus::kTooFewEquations);
  EXPECT_EQ(result_->more_records_needed, 1);  // 3 more equations from one more vector
  EXPECT_NE(message(*result_).find("add at least 1 more record"), std::string::npos);
}

TEST(RefusalAtFlange, TranslationsAtTheFlangeNeverSeeJointSix) {
  // Joint 6's axis passes through the flange origin: its compliance rotates the flange about
  // that point and moves it not at all, whatever the load (moments included).
  const kinematics::RobotModel robot = test::ur5e_with(test::kTrueStiffness);
  kinematics::Chain chain;
  ASSERT_EQ(kinematics::prepare_chain(robot, chain).error, kinematics::ModelError::kNone);
  test::SampleGenerator gen(robot, 22);
  auto records = std::make_unique<RecordSet>();
  for (int i = 0; i < 8; ++i) {
    const test::Sample s = gen.next(true);
    const auto quantity = i % 2 ? MeasuredQuantity::kMagnitude : MeasuredQuantity::kTranslation;
    ASSERT_EQ(records->add(chain, s.q_rad, s.wrench, test::measure(s, quantity, 0.0, gen)),
              AddStatus::kOk);
  }
  auto result = std::make_unique<FitResult>();
  JointGroups groups;
  ASSERT_EQ(parse_joint_groups("1-3,4,5,6", groups).error, GroupsError::kNone);
  EXPECT_EQ(fit_joint_stiffness(*records, groups, {}, *result), FitStatus::kJointUnobservable);
  EXPECT_EQ(result->unobservable_joint_mask, 1 << 5);
  const std::string text = message(*result);
  EXPECT_NE(text.find("compliance of joint 6 changes no measured value"), std::string::npos)
      << text;
  EXPECT_NE(text.find("--groups 1-3,4-6"), std::string::npos) << text;
  ASSERT_EQ(parse_joint_groups("1-3,4-6", groups).error, GroupsError::kNone);
  EXPECT_EQ(fit_joint_stiffness(*records, groups, {}, *result), FitStatus::kOk) << message(*result);
}

TEST(RefusalAtFlange, PureForcesNeverLoadJointSixEvenWithRotationsMeasured) {
  const kinematics::RobotModel robot = test::ur5e_with(test::kTrueStiffness);
  kinematics::Chain chain;
  ASSERT_EQ(kinematics::prepare_chain(robot, chain).error, kinematics::ModelError::kNone);
  test::SampleGenerator gen(robot, 23);
  auto records = std::make_unique<RecordSet>();
  for (int i = 0; i < 4; ++i) {
    const test::Sample s = gen.next(false);
    ASSERT_EQ(records->add(chain, s.q_rad, s.wrench,
                           test::measure(s, MeasuredQuantity::kTwist, 0.0, gen)),
              AddStatus::kOk);
  }
  auto result = std::make_unique<FitResult>();
  EXPECT_EQ(fit_joint_stiffness(*records, JointGroups::each_joint_alone(), {}, *result),
            FitStatus::kJointUnobservable);
  EXPECT_EQ(result->unobservable_joint_mask, 1 << 5);
}

TEST_F(Refusal, RepeatedPostureIsRankDeficient) {
  // The same posture and load four times: 12 equations but rank 3 at most.
  const test::Sample s = gen_.next(true);
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(records_->add(chain_, s.q_rad, s.wrench,
                            test::measure(s, MeasuredQuantity::kTranslation, 0.0, gen_)),
              AddStatus::kOk);
  }
  EXPECT_EQ(fit("1,2,3,4,5,6"), FitStatus::kRankDeficient);
  EXPECT_EQ(result_->equations, 12);
  EXPECT_EQ(result_->independent_equations, 3);
  EXPECT_EQ(result_->more_records_needed, 1);
  EXPECT_NE(result_->undetermined_joint_mask, 0);
  const std::string text = message(*result_);
  EXPECT_NE(text.find("determine only 3 independent combinations"), std::string::npos) << text;
  EXPECT_NE(text.find("cannot tell apart"), std::string::npos) << text;
}

TEST_F(Refusal, MagnitudesOfOnePostureAreRankDeficientAtTheSolution) {
  // Two magnitudes per posture under loads that differ only in sign carry the same information.
  for (int i = 0; i < 4; ++i) {
    test::Sample s = gen_.next(false);
    for (double sign : {1.0, -1.0}) {
      Measurement m;
      m.magnitude_m = s.deflection.head<3>().norm();
      ASSERT_EQ(records_->add(chain_, s.q_rad, sign * s.wrench, m), AddStatus::kOk);
    }
  }
  // 8 equations for 6 unknowns but only 4 distinct magnitudes.
  EXPECT_EQ(fit("1,2,3,4,5-6"), FitStatus::kRankDeficient) << message(*result_);
  EXPECT_LE(result_->independent_equations, 4);
}

TEST_F(Refusal, EmptyAndZeroDeflection) {
  EXPECT_EQ(fit("1-3,4-6"), FitStatus::kNoRecords);
  EXPECT_EQ(message(*result_), "no records to fit");
  const test::Sample s = gen_.next(true);
  for (int i = 0; i < 3; ++i) {
    Measurement m;
    m.quantity = MeasuredQuantity::kTranslation;  // zero deflection
    ASSERT_EQ(records_->add(chain_, gen_.next(true).q_rad, s.wrench, m), AddStatus::kOk);
  }
  EXPECT_EQ(fit("1-3,4-6"), FitStatus::kZeroDeflection);
}

TEST_F(Refusal, InvalidGroupsStructure) {
  JointGroups groups;
  groups.group_count = 2;  // but joints point to groups 0..5
  EXPECT_EQ(fit_joint_stiffness(*records_, groups, {}, *result_), FitStatus::kInvalidGroups);
}

TEST(RecordSet, RefusesBadRecordsAndTakesMoreThan256) {
  auto records = std::make_unique<RecordSet>();
  const Jacobian j = Jacobian::Identity();
  const Vector6 w = Vector6::Ones();
  Measurement m;
  m.magnitude_m = 1e-5;
  Measurement negative = m;
  negative.magnitude_m = -1e-5;
  EXPECT_EQ(records->add(j, w, negative), AddStatus::kNegativeMagnitude);
  Measurement nan = m;
  nan.deflection(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(records->add(j, w, nan), AddStatus::kNotFinite);
  Jacobian bad = j;
  bad(3, 3) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(records->add(bad, w, m), AddStatus::kNotFinite);
  EXPECT_EQ(records->size(), 0);
  // The core's set refused record 257; the host one keeps every record, in order.
  for (int i = 0; i < 1000; ++i) {
    m.magnitude_m = 1e-5 * (1 + i);
    ASSERT_EQ(records->add(j, w, m), AddStatus::kOk);
  }
  EXPECT_EQ(records->size(), 1000);
  EXPECT_EQ((*records)[999].measured.magnitude_m, 1e-5 * 1000);
  EXPECT_EQ((*records)[256].measured.magnitude_m, 1e-5 * 257);
}

// Issue 9: deflections of 1e300 or 1e-300 were stored and the fit then called the problem
// "underdetermined ... add 2 more records". The scale is the cause, so the record is refused
// naming it: for magnitudes, vectors and twists, at and past each bound.
TEST(RecordSet, DeflectionsAndLoadsOutOfScaleAreRefusedNamingTheScale) {
  auto records = std::make_unique<RecordSet>();
  const Jacobian j = Jacobian::Identity();
  const Vector6 w = Vector6::Ones();
  const auto magnitude = [](double d) {
    Measurement m;
    m.magnitude_m = d;
    return m;
  };
  const auto vector = [](double d, MeasuredQuantity q, double r = 0) {
    Measurement m;
    m.quantity = q;
    m.deflection << 0, d, 0, r, 0, 0;
    return m;
  };
  for (const double d : {1e300, 1e-300, 1.0000001, 0.99e-9}) {
    EXPECT_EQ(records->add(j, w, magnitude(d)), AddStatus::kDeflectionOutOfScale) << d;
    EXPECT_EQ(records->add(j, w, vector(d, MeasuredQuantity::kTranslation)),
              AddStatus::kDeflectionOutOfScale)
        << d;
    EXPECT_EQ(records->add(j, w, vector(d, MeasuredQuantity::kTwist)),
              AddStatus::kDeflectionOutOfScale)
        << d;
  }
  EXPECT_EQ(records->add(j, w, vector(1e-3, MeasuredQuantity::kTwist, 1.5)),
            AddStatus::kDeflectionOutOfScale);
  EXPECT_EQ(records->add(j, w * 1e300, magnitude(1e-3)), AddStatus::kLoadOutOfScale);
  EXPECT_EQ(records->size(), 0);
  for (const double d : {0.0, kMinDeflectionM, kMaxDeflectionM}) {
    EXPECT_EQ(records->add(j, w, magnitude(d)), AddStatus::kOk) << d;
    EXPECT_EQ(records->add(j, w, vector(d, MeasuredQuantity::kTwist, kMaxRotationRad)),
              AddStatus::kOk)
        << d;
  }
  EXPECT_EQ(std::string(to_string(AddStatus::kDeflectionOutOfScale)),
            "deflection out of scale: |dp| must be 0 or within [1e-9, 1] m and a rotation at most "
            "1 rad (a small elastic deflection; is the unit right?)");
}

// A |dp| column that contradicts the vector by 100 % was ignored silently; the disagreement is
// what the caller warns about beyond kMagnitudeTolerance.
TEST(RecordSet, MagnitudeDisagreementIsRelativeToTheLargerAndScaleFree) {
  const kinematics::Vector3 v(3e-3, 0, 4e-3);  // |v| = 5 mm
  EXPECT_NEAR(magnitude_disagreement(5e-3, v), 0, 1e-15);
  EXPECT_NEAR(magnitude_disagreement(5.2e-3, v), 0.2 / 5.2, 1e-12);
  EXPECT_NEAR(magnitude_disagreement(10e-3, v), 0.5, 1e-12);
  EXPECT_EQ(magnitude_disagreement(0, v), 1);
  EXPECT_EQ(magnitude_disagreement(5e-3, kinematics::Vector3::Zero()), 1);
  EXPECT_EQ(magnitude_disagreement(0, kinematics::Vector3::Zero()), 0);
  EXPECT_NEAR(magnitude_disagreement(5e-300, v * 1e-297), 0, 1e-12);
  EXPECT_NEAR(magnitude_disagreement(5e300, v * 1e303), 0, 1e-12);
  EXPECT_LT(magnitude_disagreement(5.2e-3, v), kMagnitudeTolerance);
  EXPECT_GT(magnitude_disagreement(5.3e-3, v), kMagnitudeTolerance);
}

TEST(RecordSet, SensitivityColumnsAreJointTwistTimesJointTorque) {
  Jacobian j;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) j(r, c) = 0.1 * (r + 1) - 0.07 * c * c;
  const Vector6 w = (Vector6() << 10, -20, 5, 1, -2, 0.5).finished();
  const JointVector k = (JointVector() << 1e5, 2e5, 3e5, 4e4, 5e4, 6e4).finished();
  // dX = J K^-1 J^T w must equal A(q, w) x with x = 1/k.
  const Vector6 direct = j * k.cwiseInverse().asDiagonal() * j.transpose() * w;
  Record record;
  record.sensitivity = sensitivity_matrix(j, w);
  const Vector6 via_a = predicted_deflection(record, k.cwiseInverse());
  EXPECT_LT((direct - via_a).norm(), 1e-15 * direct.norm());
}

}  // namespace
}  // namespace stiffis::calibration
