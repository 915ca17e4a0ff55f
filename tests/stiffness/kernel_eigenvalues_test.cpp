// The kernel's 3x3 eigenvalues (Eigen's closed-form computeDirect, through the kernel's
// symmetric_eigenvalues3) against Eigen's iterative SelfAdjointEigenSolver and against matrices
// built from known eigenvalues (distinct, repeated, zero and widely spread). The kernel's own
// outputs are checked against the characteristic polynomial of its C_t in kernel_test.cpp.
//
// Tolerances (unchanged from the hand-written solver these tests were written for): distinct
// eigenvalues 1e-14 x max|lambda| (a few ulps). An (almost) repeated pair puts the cubic's angle
// within rounding of its end, where an error of eps grows to sqrt(eps) ~ 1.5e-8, so the pair is
// good to ~1e-8 x the spread (lambda_max - lambda_min); the bound used is 3e-8 x spread +
// 1e-14 x max|lambda|.

#include <gtest/gtest.h>
// Through the umbrella headers, so that they are compiled (and stay self-contained).
#include <stiffis/kinematics.h>
#include <stiffis/stiffness.h>

#include <random>
#include <Eigen/Eigenvalues>

#include "allocation_counter.h"
#include "stiffness/src/symmetric_eigen3.h"

namespace stiffis::stiffness {
namespace {

Matrix3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

void expect_eigenvalues(const Matrix3& m, const Vector3& expected, double tolerance) {
  const Vector3 got = symmetric_eigenvalues3(m);
  EXPECT_LE((got - expected).cwiseAbs().maxCoeff(), tolerance)
      << "got " << got.transpose() << " expected " << expected.transpose();
  EXPECT_LE(got(0), got(1));
  EXPECT_LE(got(1), got(2));
}

TEST(KernelEigenvalues, MatchesEigenOnRandomSymmetricMatrices) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> entry(-1, 1);
  for (int n = 0; n < 20000; ++n) {
    Matrix3 a;
    for (int r = 0; r < 3; ++r) {
      for (int c = r; c < 3; ++c) a(r, c) = a(c, r) = entry(rng);
    }
    const Vector3 reference = Eigen::SelfAdjointEigenSolver<Matrix3>(a).eigenvalues();
    // Both are backward stable: errors of a few ulps of the largest eigenvalue (|.| <= 3).
    expect_eigenvalues(a, reference, 1e-14);
  }
}

TEST(KernelEigenvalues, RepeatedZeroAndSpreadEigenvalues) {
  std::mt19937_64 rng(2);
  const Vector3 cases[] = {
      {1, 1, 1},     {0, 0, 0},          {1, 1, 2},          {0, 0, 1},      {-1, 0, 1},
      {1e-12, 1, 1}, {1e-9, 1e-6, 1e-3}, {5e-7, 5e-7, 5e-7}, {0, 1e-300, 1}, {1e-8, 2e-8, 1e-6}};
  for (const Vector3& eigenvalues : cases) {
    for (int n = 0; n < 200; ++n) {
      const Matrix3 r = random_rotation(rng);
      const Matrix3 m = r * eigenvalues.asDiagonal() * r.transpose();
      const double spread = eigenvalues.maxCoeff() - eigenvalues.minCoeff();
      expect_eigenvalues(m, eigenvalues,
                         1e-14 * eigenvalues.cwiseAbs().maxCoeff() + 3e-8 * spread + 1e-300);
    }
  }
}

TEST(KernelEigenvalues, DiagonalIsExactAndNonSymmetricInputUsesTheSymmetricPart) {
  expect_eigenvalues(Vector3(3, -2, 7).asDiagonal().toDenseMatrix(), Vector3(-2, 3, 7), 0);
  Matrix3 m;
  m << 2, 1, 0, -1, 2, 0, 0, 0, 5;  // symmetric part diag(2, 2, 5)
  expect_eigenvalues(m, Vector3(2, 2, 5), 0);
}

TEST(KernelEigenvalues, DistinctEigenvaluesAreAccurateToAFewUlps) {
  std::mt19937_64 rng(4);
  for (int n = 0; n < 2000; ++n) {
    const Matrix3 r = random_rotation(rng);
    const Vector3 eigenvalues(1e-3, 0.4, 1.0);  // a compliance with condition number 1000
    const Matrix3 m = r * eigenvalues.asDiagonal() * r.transpose();
    expect_eigenvalues(m, eigenvalues, 1e-14);
  }
}

TEST(KernelEigenvalues, HugeAndTinyScalesStayFinite) {
  std::mt19937_64 rng(3);
  for (double scale : {1e-150, 1e150}) {
    const Matrix3 r = random_rotation(rng);
    const Matrix3 m = r * Vector3(1, 2, 3).asDiagonal() * r.transpose() * scale;
    const Vector3 got = symmetric_eigenvalues3(m);
    ASSERT_TRUE(got.allFinite());
    EXPECT_NEAR(got(2) / scale, 3, 1e-13);
  }
}

TEST(KernelEigenvalues, AllocatesNothing) {
  Matrix3 m;
  m << 4, 1, 2, 1, 5, 3, 2, 3, 6;
  test::AllocationScope scope;
  const Vector3 e = symmetric_eigenvalues3(m);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_NEAR(e.sum(), 15, 1e-13);  // trace
}

}  // namespace
}  // namespace stiffis::stiffness
