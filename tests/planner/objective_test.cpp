// The objectives: each stiffness objective is the kernel output's own index, stability is the
// caller's evaluation, and a missing or failing evaluator is refused, never scored.

#include <gtest/gtest.h>

#include <limits>

#include <stiffis/planner/objective.h>

namespace stiffis::planner {
namespace {

using kinematics::Scalar;

stiffness::Output distinct_indices() {
  stiffness::Output out;
  out.working_stiffness_n_per_mm = 1100;
  out.normal_stiffness_n_per_mm = 1200;
  out.min_stiffness_n_per_mm = 700;
  out.deflection_mm = 0.045;
  return out;
}

TEST(Objective, StiffnessObjectivesReadTheKernelsIndices) {
  const stiffness::Output out = distinct_indices();
  Scalar value = 0;
  ASSERT_EQ(objective_value(Objective::kWorkingStiffness, out, nullptr, value),
            ObjectiveStatus::kOk);
  EXPECT_EQ(value, 1100);
  ASSERT_EQ(objective_value(Objective::kNormalStiffness, out, nullptr, value),
            ObjectiveStatus::kOk);
  EXPECT_EQ(value, 1200);
  ASSERT_EQ(objective_value(Objective::kMinTranslationalStiffness, out, nullptr, value),
            ObjectiveStatus::kOk);
  EXPECT_EQ(value, 700);
  EXPECT_STREQ(objective_unit(Objective::kNormalStiffness), "N/mm");
}

struct Stub {
  Scalar result = 0;
  bool ok = true;
  const stiffness::Output* seen = nullptr;
  static bool evaluate(void* context, const stiffness::Output& kernel, Scalar& stability) {
    auto* self = static_cast<Stub*>(context);
    self->seen = &kernel;
    stability = self->result;
    return self->ok;
  }
};

TEST(Objective, StabilityIsTheCallersEvaluation) {
  const stiffness::Output out = distinct_indices();
  Stub stub{15.5};
  const StabilityEvaluator evaluator{&Stub::evaluate, &stub};
  Scalar value = -1;
  ASSERT_EQ(objective_value(Objective::kStability, out, &evaluator, value), ObjectiveStatus::kOk);
  EXPECT_EQ(value, 15.5);
  EXPECT_EQ(stub.seen, &out);  // the kernel output itself, not a copy
  EXPECT_STREQ(objective_unit(Objective::kStability), "");
}

TEST(Objective, StabilityWithoutAWorkingEvaluatorIsRefused) {
  const stiffness::Output out = distinct_indices();
  Scalar value = -1;
  EXPECT_EQ(objective_value(Objective::kStability, out, nullptr, value),
            ObjectiveStatus::kNoEvaluator);
  const StabilityEvaluator empty{};
  EXPECT_EQ(objective_value(Objective::kStability, out, &empty, value),
            ObjectiveStatus::kNoEvaluator);
  Stub failing{3.0, false};
  const StabilityEvaluator refusing{&Stub::evaluate, &failing};
  EXPECT_EQ(objective_value(Objective::kStability, out, &refusing, value),
            ObjectiveStatus::kEvaluationFailed);
  Stub nan{std::numeric_limits<Scalar>::quiet_NaN()};
  const StabilityEvaluator not_finite{&Stub::evaluate, &nan};
  EXPECT_EQ(objective_value(Objective::kStability, out, &not_finite, value),
            ObjectiveStatus::kEvaluationFailed);
  EXPECT_EQ(value, -1);  // written only on kOk
}

}  // namespace
}  // namespace stiffis::planner
