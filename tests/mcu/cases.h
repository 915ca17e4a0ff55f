#pragma once
// The fixed inputs of the MCU scenarios, the same on the host and on the target: the study's
// five postures and the 200 engine inputs (a deterministic low-discrepancy sequence over the
// shipped rules' input ranges and a little beyond, so that clamping is exercised too).
//
// Units: angles in degrees (as the study prints them), stiffness N/mm, deformation mm, damping
// ratio 1. Everything is computed in double with exactly rounded operations only (+, *,
// floor), so host and target get bit-identical inputs.

#include <array>
#include <cstddef>

namespace stiffis::mcu_test {

// readme-tests: cortex-m4f-image 5
inline constexpr std::size_t kPostureCount = 5;  ///< the study's postures
// readme-tests: cortex-m4f-image 200
inline constexpr std::size_t kEngineInputCount = 200;  ///< the fixed engine inputs
inline constexpr std::size_t kJoints = 6;              ///< joint angles per posture

/// The study's postures 1..5, q1..q6 in degrees (docs/source-study.md; posture 2's q3 = +7.5,
/// docs/decisions.md).
extern const std::array<std::array<double, kJoints>, kPostureCount> kStudyPosturesDeg;

/// Posture `p` (0-based) in radians.
[[nodiscard]] std::array<double, kJoints> posture_rad(std::size_t p);

/// Engine input `i` of the fixed set: {stiffness N/mm, deformation mm, damping ratio}.
[[nodiscard]] std::array<double, 3> engine_input(std::size_t i);

}  // namespace stiffis::mcu_test
