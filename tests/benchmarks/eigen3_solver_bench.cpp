// Eigenvalues of the kernel's 3x3 translational compliance: the kernel's call
// (stiffness/src/symmetric_eigen3: symmetric part, diagonal shortcut, Eigen's computeDirect)
// against bare computeDirect and Eigen's iterative solver, in one run on the same inputs, so the
// ratios are free of machine drift. This file first compared the kernel's hand-written closed
// form with computeDirect; Eigen's was faster, so the own solver went (docs/decisions.md). Inputs
// are compliance-like: random rotations of positive eigenvalues spread over three decades, a fresh
// matrix each op so that no branch is learned.
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <Eigen/Eigenvalues>

#include "stiffness/src/symmetric_eigen3.h"

namespace {

using stiffis::kinematics::Matrix3;
using stiffis::kinematics::Vector3;

constexpr std::size_t kInputCount = 1024;  // a power of two: the index wraps with a mask

const std::array<Matrix3, kInputCount>& inputs() {
  static const std::array<Matrix3, kInputCount> matrices = [] {
    std::array<Matrix3, kInputCount> out{};
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> exponent(-3.0, 0.0);
    for (Matrix3& m : out) {
      const Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
      const Matrix3 r = q.normalized().toRotationMatrix();
      const Vector3 eigenvalues(std::pow(10.0, exponent(rng)), std::pow(10.0, exponent(rng)),
                                std::pow(10.0, exponent(rng)));
      m = 1e-6 * r * eigenvalues.asDiagonal() * r.transpose();  // m/N, as the kernel's C_t
    }
    return out;
  }();
  return matrices;
}

template <typename Solve>
void run(benchmark::State& state, Solve solve) {
  const auto& matrices = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    Vector3 eigenvalues = solve(matrices[i++ & (kInputCount - 1)]);
    benchmark::DoNotOptimize(eigenvalues);
  }
}

void BM_Eigen3Kernel(benchmark::State& state) {
  run(state, [](const Matrix3& m) { return stiffis::stiffness::symmetric_eigenvalues3(m); });
}

void BM_Eigen3EigenDirect(benchmark::State& state) {
  run(state, [](const Matrix3& m) {
    Eigen::SelfAdjointEigenSolver<Matrix3> solver;
    solver.computeDirect(m, Eigen::EigenvaluesOnly);
    return Vector3(solver.eigenvalues());
  });
}

void BM_Eigen3EigenIterative(benchmark::State& state) {
  run(state, [](const Matrix3& m) {
    return Vector3(Eigen::SelfAdjointEigenSolver<Matrix3>(m, Eigen::EigenvaluesOnly).eigenvalues());
  });
}

BENCHMARK(BM_Eigen3Kernel);
BENCHMARK(BM_Eigen3EigenDirect);
BENCHMARK(BM_Eigen3EigenIterative);

}  // namespace

BENCHMARK_MAIN();
