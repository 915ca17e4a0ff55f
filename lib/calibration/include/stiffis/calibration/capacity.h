#pragma once
// Compile-time capacities of the calibration problem. A RecordSet holds at most kMaxRecords
// measurements; adding one more is refused with AddStatus::kCapacityExceeded (never truncated).
// A RecordSet therefore occupies about kMaxRecords * 400 bytes (~100 KB): give it static storage
// or allocate it once at start-up, not on a small stack.

#include <cstddef>

namespace stiffis::calibration {

/// Joints of the arm (6R chains only); also the largest number of unknowns.
inline constexpr int kJointCount = 6;
/// Most measurement records one calibration problem can hold.
inline constexpr int kMaxRecords = 256;

}  // namespace stiffis::calibration
