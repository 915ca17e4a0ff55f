#pragma once
// The three stability classes an answer reports (the study's less / moderate / high): the class
// of the stability output's term of greatest membership at the crisp value. A node maps it to
// its wire (stiffis::node::to_wire). Plain value, no cost.

#include <cstdint>

namespace stiffis::cycle {

/// Stability class, in rising order of the terms' centroids.
enum class StabilityClass : std::uint8_t { kLess, kModerate, kHigh };

}  // namespace stiffis::cycle
