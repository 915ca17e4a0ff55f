// The counter itself must be able to fail: it sees new, malloc and std::string growth.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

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

TEST(AllocationCounter, ProcessCountSeesOtherThreads) {
  std::size_t before = 0;
  std::size_t inside = 0;
  // The thread object's own state is allocated here, before the window; the thread's body
  // allocates exactly once (a malloc the compiler cannot elide: it may drop an unused new).
  std::thread thread([&] {
    before = stiffis::test::process_allocations();
    void* volatile p = ::operator new(64);
    inside = stiffis::test::process_allocations() - before;
    ::operator delete(p);
  });
  thread.join();
  EXPECT_EQ(inside, 1u);
  EXPECT_GE(stiffis::test::process_allocations(), before + 1);
}

}  // namespace
