#pragma once
// The image has no heap: every allocation function of newlib (malloc, calloc, realloc,
// memalign and their reentrant _r forms, which operator new calls) is replaced by one that
// counts the request and returns null. An image proves the core allocates nothing by reading
// heap_requests() after exercising it.
//
// Cost: O(1). Memory: one counter. Re-entrancy: not interrupt-safe (an image allocates from
// one context, or not at all).

#include <cstdint>

namespace stiffis::mcu {

/// Allocation requests refused since reset.
[[nodiscard]] std::uint32_t heap_requests();

}  // namespace stiffis::mcu
