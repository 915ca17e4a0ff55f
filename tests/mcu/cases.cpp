#include "cases.h"

#include <cmath>
#include <numbers>

namespace stiffis::mcu_test {

const std::array<std::array<double, kJoints>, kPostureCount> kStudyPosturesDeg{{
    {-4.62, 44.72, -2.26, 40.28, 60.17, 12.15},
    {1.5, 38.92, 7.5, -30.0, 29.68, -7.49},
    {-3.47, 38.67, 12.19, 48.79, 25.62, -5.29},
    {-2.42, 45.82, 4.47, -14.39, 54.49, 25.69},
    {0.7, 40.52, 5.49, 3.71, 70.41, 5.6},
}};

std::array<double, kJoints> posture_rad(std::size_t p) {
  std::array<double, kJoints> q{};
  for (std::size_t j = 0; j < kJoints; ++j)
    q[j] = kStudyPosturesDeg[p][j] * (std::numbers::pi / 180);
  return q;
}

std::array<double, 3> engine_input(std::size_t i) {
  // The R3 sequence (Roberts' generalisation of the golden ratio): step 1/g^k per axis with g
  // the plastic-like root of x^4 = x + 1, g = 1.2207440846057596; evenly spread for any count.
  constexpr std::array<double, 3> kStep = {0.8191725133961645, 0.6710436067037893,
                                           0.5497004779019703};
  // Each input's range widened by about 3 % on both sides: stiffness [0, 1600] N/mm,
  // deformation [0, 0.06] mm, damping [0.027, 0.07].
  constexpr std::array<double, 3> kLow = {-50.0, -0.002, 0.0257};
  constexpr std::array<double, 3> kWidth = {1700.0, 0.064, 0.0456};
  std::array<double, 3> x{};
  for (std::size_t k = 0; k < 3; ++k) {
    const double u = 0.5 + static_cast<double>(i + 1) * kStep[k];
    x[k] = kLow[k] + (u - std::floor(u)) * kWidth[k];
  }
  return x;
}

}  // namespace stiffis::mcu_test
