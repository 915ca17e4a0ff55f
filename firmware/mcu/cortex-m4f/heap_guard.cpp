#include "heap_guard.h"

#include <cstddef>
#include <cstdint>

namespace {
std::uint32_t requests = 0;

void* refuse() {
  ++requests;
  return nullptr;
}
}  // namespace

namespace stiffis::mcu {
std::uint32_t heap_requests() {
  return requests;
}
}  // namespace stiffis::mcu

struct _reent;

// newlib's allocator entry points, all of them: defining only some would let the linker pull
// newlib's nano-mallocr.o for the others and clash with these.
extern "C" {
void* malloc(std::size_t) {
  return refuse();
}
void* calloc(std::size_t, std::size_t) {
  return refuse();
}
void* realloc(void*, std::size_t) {
  return refuse();
}
void* memalign(std::size_t, std::size_t) {
  return refuse();
}
void free(void*) {}
void* _malloc_r(_reent*, std::size_t) {
  return refuse();
}
void* _calloc_r(_reent*, std::size_t, std::size_t) {
  return refuse();
}
void* _realloc_r(_reent*, void*, std::size_t) {
  return refuse();
}
void* _memalign_r(_reent*, std::size_t, std::size_t) {
  return refuse();
}
void _free_r(_reent*, void*) {}
}
