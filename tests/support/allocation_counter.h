#pragma once
// Counts heap allocations made by the current thread inside a scope, and by the whole process
// (process_allocations(): for windows across threads). Linked into every test
// binary: it replaces the global operator new/delete family and, in non-sanitizer builds, also
// interposes malloc/calloc/realloc/aligned_alloc/posix_memalign/memalign (glibc), so allocations
// from C code and from libstdc++ are seen too. Under ASan the sanitizer owns malloc, so only
// operator new is counted there; the release build is the one that proves "zero malloc".
//
//   stiffis::test::AllocationScope scope;
//   run_the_cycle();
//   EXPECT_EQ(scope.count(), 0u);

#include <cstddef>

namespace stiffis::test {

/// True when this build also counts malloc-family calls (false under sanitizers).
bool counts_malloc();

/// Counts allocations of the constructing thread between construction and count()/destruction.
/// Scopes nest; the innermost one active on a thread receives the counts.
class AllocationScope {
 public:
  AllocationScope();
  ~AllocationScope();
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;
  /// Allocations (operator new, and malloc family where counted) seen so far in this scope.
  [[nodiscard]] std::size_t count() const { return count_; }

 private:
  friend void note_allocation();
  AllocationScope* outer_;
  std::size_t count_ = 0;
};

/// Allocations made by every thread of the process since it started (same functions counted as
/// by AllocationScope). For a window spanning threads the test does not run its code on (the
/// firmware's real-time threads): read it before and after; the difference is the window's.
[[nodiscard]] std::size_t process_allocations();

/// Called by the replaced allocation functions; public for the firmware's own loop test.
void note_allocation();

}  // namespace stiffis::test
