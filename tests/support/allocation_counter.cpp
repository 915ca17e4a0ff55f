#include "allocation_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

#if !defined(STIFFIS_SANITIZED)
// glibc's real allocator entry points; our interposed malloc forwards to them.
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* __libc_memalign(std::size_t, std::size_t);
extern "C" void __libc_free(void*);
#endif

namespace stiffis::test {
namespace {
thread_local AllocationScope* active_scope = nullptr;
// Constant-initialised: counts correctly from the first allocation, before any constructor ran.
std::atomic<std::size_t> process_total{0};

void* raw_malloc(std::size_t n) {
#if defined(STIFFIS_SANITIZED)
  return std::malloc(n);
#else
  return __libc_malloc(n);
#endif
}
void* raw_aligned(std::size_t alignment, std::size_t n) {
#if defined(STIFFIS_SANITIZED)
  return std::aligned_alloc(alignment, (n + alignment - 1) / alignment * alignment);
#else
  return __libc_memalign(alignment, n);
#endif
}
void raw_free(void* p) {
#if defined(STIFFIS_SANITIZED)
  std::free(p);
#else
  __libc_free(p);
#endif
}
void* checked_new(std::size_t n) {
  note_allocation();
  void* p = raw_malloc(n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* checked_new_aligned(std::size_t n, std::align_val_t a) {
  note_allocation();
  void* p = raw_aligned(static_cast<std::size_t>(a), n == 0 ? 1 : n);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

bool counts_malloc() {
#if defined(STIFFIS_SANITIZED)
  return false;
#else
  return true;
#endif
}

AllocationScope::AllocationScope() : outer_(active_scope) {
  active_scope = this;
}
AllocationScope::~AllocationScope() {
  active_scope = outer_;
}

void note_allocation() {
  process_total.fetch_add(1, std::memory_order_relaxed);
  if (active_scope != nullptr) ++active_scope->count_;
}

std::size_t process_allocations() {
  return process_total.load(std::memory_order_relaxed);
}

}  // namespace stiffis::test

using stiffis::test::note_allocation;

void* operator new(std::size_t n) {
  return stiffis::test::checked_new(n);
}
void* operator new[](std::size_t n) {
  return stiffis::test::checked_new(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  return stiffis::test::checked_new_aligned(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return stiffis::test::checked_new_aligned(n, a);
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return stiffis::test::checked_new(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return stiffis::test::checked_new(n);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept {
  stiffis::test::raw_free(p);
}
void operator delete[](void* p) noexcept {
  stiffis::test::raw_free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  stiffis::test::raw_free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  stiffis::test::raw_free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  stiffis::test::raw_free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  stiffis::test::raw_free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  stiffis::test::raw_free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  stiffis::test::raw_free(p);
}

#if !defined(STIFFIS_SANITIZED)
// The C allocator, interposed for the whole test binary. operator new above does not call these
// (it uses __libc_malloc), so nothing is counted twice.
extern "C" {
void* malloc(std::size_t n) {
  note_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t count, std::size_t n) {
  note_allocation();
  return __libc_calloc(count, n);
}
void* realloc(void* p, std::size_t n) {
  note_allocation();
  return __libc_realloc(p, n);
}
void free(void* p) {
  __libc_free(p);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  note_allocation();
  return __libc_memalign(alignment, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  note_allocation();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  note_allocation();
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}
#endif
