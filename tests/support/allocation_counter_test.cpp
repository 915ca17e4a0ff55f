// The counter itself must be able to fail: it sees new, malloc and std::string growth.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "allocation_counter.h"

namespace {

TEST(AllocationCounter, CountsOperatorNew) {
  stiffis::test::AllocationScope scope;
  auto p = std::make_unique<int>(3);
  EXPECT_EQ(scope.count(), 1u);
}

TEST(AllocationCounter, CountsMallocWhereInterposed) {
  stiffis::test::AllocationScope scope;
  void* volatile p = std::malloc(64);
  std::free(p);
  EXPECT_EQ(scope.count(), stiffis::test::counts_malloc() ? 1u : 0u);
}

TEST(AllocationCounter, CountsLibraryGrowthAndNothingElse) {
  std::string s;
  {
    stiffis::test::AllocationScope scope;
    int x = 1;
    x += 2;
    EXPECT_EQ(scope.count(), 0u) << x;
    s.assign(200, 'x');
    EXPECT_GE(scope.count(), 1u);
  }
}

}  // namespace
