// The single-precision build (STIFFIS_SCALAR=float, for MCUs without a double FPU):
// the whole engine compiles with Scalar = float and the shipped system agrees with the double
// build's reference to float precision.

#include <gtest/gtest.h>

#include <type_traits>

#include <stiffis/fuzzy/engine.h>
#include "allocation_counter.h"
#include "test_systems.h"

namespace stiffis::fuzzy {
namespace {

static_assert(std::is_same_v<Scalar, float>, "this test is built with STIFFIS_SCALAR=float");

TEST(SinglePrecision, ShippedSystemEvaluates) {
  System s;
  test::build_shipped(s);
  Diagnostic error;
  ASSERT_TRUE(validate(s, error)) << error.message();
  Workspace ws;
  reset(s, ws);
  std::array<float, 3> x{800.0f, 0.03f, 0.0485f};
  std::array<float, 1> y{};
  stiffis::test::AllocationScope scope;
  ASSERT_EQ(evaluate(s, ws, x, y), EvalStatus::kOk);
  // Double build: 16.3230460... at the centre (see engine_test); float keeps ~6 digits.
  EXPECT_NEAR(y[0], 16.32305f, 1e-3f);
  s.outputs[0].defuzzifier = Defuzzifier::kCentroidExact;
  reset(s, ws);
  ASSERT_EQ(evaluate(s, ws, x, y), EvalStatus::kOk);
  EXPECT_NEAR(y[0], 16.32305f, 1e-3f);
  EXPECT_EQ(scope.count(), 0u);
  std::printf("float build: sizeof(System) = %zu, sizeof(Workspace) = %zu\n", sizeof(System),
              sizeof(Workspace));
}

}  // namespace
}  // namespace stiffis::fuzzy
