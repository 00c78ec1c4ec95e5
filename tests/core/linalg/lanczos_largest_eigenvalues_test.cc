#include "core/linalg/lanczos_largest_eigenvalues.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "core/linalg/generalized_eigen.h"

namespace platebif {
namespace {

constexpr double kEpsilon = 2.220446049250313e-16;

// Q diag(values) Q^T with Q a seeded random orthogonal matrix: the spectrum is
// `values` up to the rounding of the product, a few eps * max |value| (an
// orthogonal similarity), which is the tolerance scale below.
Eigen::MatrixXd WithSpectrum(const Eigen::VectorXd& values, unsigned seed) {
  const int n = static_cast<int>(values.size());
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd random(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) random(i, j) = normal(generator);
  }
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(random).householderQ();
  return q * values.asDiagonal() * q.transpose();
}

// sigma_j = 1 / j^4: the decay of the reduced reversed frequency pencil of a
// plate (mu_j ~ j^4), the case the method is for.
Eigen::VectorXd PlateLikeSpectrum(int n) {
  Eigen::VectorXd values(n);
  for (int j = 0; j < n; ++j) values(j) = 1.0 / std::pow(j + 1.0, 4);
  return values;
}

TEST(LanczosLargestEigenvalues, FindsTheLargestOfAPlateLikeSpectrumToDenseAccuracy) {
  for (const int n : {24, 32, 48}) {
    const Eigen::VectorXd values = PlateLikeSpectrum(n);
    const Eigen::MatrixXd a = WithSpectrum(values, 7u + n);
    for (const int count : {1, 5, 7}) {
      const LargestEigenvalues largest = ComputeLargestEigenvalues(a, count);
      ASSERT_TRUE(largest.success) << "n = " << n << ", count = " << count << ": " << largest.message;
      ASSERT_EQ(largest.eigenvalues.size(), count);
      EXPECT_LT(largest.steps, n) << "expected the Krylov space to suffice before it is the whole space";
      for (int i = 0; i < count; ++i) {
        // values(0) = 1 is the largest; eigenvalues ascending, so entry i is
        // the (count - i)-th largest, values(count - 1 - i). Tolerance: 16 n eps
        // times the norm 1, the dense QL solve's absolute accuracy with room.
        const double expected = values(count - 1 - i);
        EXPECT_NEAR(largest.eigenvalues(i), expected, 16.0 * n * kEpsilon)
            << "n = " << n << ", count = " << count << ", entry " << i;
      }
    }
  }
}

TEST(LanczosLargestEigenvalues, AgreesWithTheDenseSolveOnAnIndefiniteSlowlyDecayingSpectrum) {
  // Eigenvalues -1 ... 1 evenly spaced: slow Lanczos convergence, largest
  // algebraic wanted. Either certified and right, or refused; the reference
  // is Eigen's dense QR.
  const int n = 40;
  const Eigen::VectorXd values = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0);
  const Eigen::MatrixXd a = WithSpectrum(values, 99u);
  const LargestEigenvalues largest = ComputeLargestEigenvalues(a, 3);
  ASSERT_TRUE(largest.success) << largest.message;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(largest.eigenvalues(i), values(n - 3 + i), 16.0 * n * kEpsilon);
}

TEST(LanczosLargestEigenvalues, AnExactlyDoubleEigenvalueIsNeverReportedOnce) {
  // sigma_1 = sigma_2 = 1: one start vector's Krylov space holds one vector of
  // the two-dimensional eigenspace (up to rounding), so a Lanczos result
  // without certification would list 1 once and shift the rest up by one. The
  // inertia check must refuse that; if rounding did resolve both copies, the
  // values must be the true ones.
  const int n = 32;
  Eigen::VectorXd values = PlateLikeSpectrum(n);
  values(1) = values(0);
  const Eigen::MatrixXd a = WithSpectrum(values, 3u);
  const LargestEigenvalues largest = ComputeLargestEigenvalues(a, 5);
  if (largest.success) {
    const Eigen::VectorXd expected = values.head(5).reverse();
    EXPECT_LE((largest.eigenvalues - expected).cwiseAbs().maxCoeff(), 16.0 * n * kEpsilon)
        << "certified values " << largest.eigenvalues.transpose() << ", expected " << expected.transpose();
  } else {
    EXPECT_NE(largest.message.find("inertia"), std::string::npos)
        << "expected the inertia check to refuse, got: " << largest.message;
  }
}

TEST(LanczosLargestEigenvalues, AStartBlindToTheFifthEigenvectorIsRefusedByTheInertia) {
  // A start vector exactly orthogonal to the fifth eigenvector: the Krylov space
  // holds it only through rounding, Lanczos converges to sigma_1 ... sigma_4 and
  // sigma_6 as if they were the five largest, and only the inertia of A - tau I
  // (five eigenvalues above tau, not four) can tell. (Blind to a dominant one,
  // sigma_1 or sigma_3, rounding's eps component grows like (sigma_j /
  // sigma_6)^m and Lanczos finds it anyway, correctly.) Control: the same start
  // with a 1e-3 component along that eigenvector is certified and right.
  const int n = 32;
  const Eigen::VectorXd values = PlateLikeSpectrum(n);
  std::mt19937 generator(5u);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd random(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) random(i, j) = normal(generator);
  }
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(random).householderQ();
  const Eigen::MatrixXd a = q * values.asDiagonal() * q.transpose();
  Eigen::VectorXd coordinates = Eigen::VectorXd::Ones(n);
  coordinates(4) = 0.0;
  const LargestEigenvalues blind = ComputeLargestEigenvalues(a, 5, 4.0 * kEpsilon, q * coordinates);
  EXPECT_FALSE(blind.success) << "certified " << blind.eigenvalues.transpose() << " without sigma_5 = 1 / 625";
  EXPECT_NE(blind.message.find("inertia"), std::string::npos) << blind.message;
  coordinates(4) = 1e-3;
  const LargestEigenvalues seeing = ComputeLargestEigenvalues(a, 5, 4.0 * kEpsilon, q * coordinates);
  ASSERT_TRUE(seeing.success) << seeing.message;
  EXPECT_LE((seeing.eigenvalues - values.head(5).reverse()).cwiseAbs().maxCoeff(), 16.0 * n * kEpsilon);
}

TEST(LanczosLargestEigenvalues, RefusesCountsOutsideTheRangeAndNonFiniteInput) {
  const Eigen::MatrixXd a = WithSpectrum(PlateLikeSpectrum(8), 1u);
  EXPECT_FALSE(ComputeLargestEigenvalues(a, 0).success);
  EXPECT_FALSE(ComputeLargestEigenvalues(a, 8).success);
  Eigen::MatrixXd broken = a;
  broken(5, 2) = std::nan("");
  const LargestEigenvalues result = ComputeLargestEigenvalues(broken, 2);
  EXPECT_FALSE(result.success);
  EXPECT_EQ(result.message, "non-finite entries");
}

// The pencil K v = mu M v with K = V^-T diag(mu) V^-1, M = V^-T V^-1 (V seeded,
// moderately conditioned): generalized eigenvalues mu_j = j^4, as a plate's. The
// lowest five through lowest_count (Lanczos on the reduced reversed pencil)
// must equal those of the full dense solve within the dense solve's own error
// model: the reversed pencil's absolute error eps sigma_1 in sigma_i = 1 / mu_i
// is eps mu_i^2 / mu_1 in mu_i (core/linalg/generalized_eigen.h); 64 n times that.
TEST(LanczosLargestEigenvalues, LowestFrequenciesOfAPencilMatchTheFullDenseSolve) {
  const int n = 32;
  std::mt19937 generator(11u);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);
  Eigen::MatrixXd v = Eigen::MatrixXd::Identity(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) v(i, j) += uniform(generator) / n;
  }
  const Eigen::MatrixXd v_inverse = v.inverse();
  Eigen::VectorXd mu(n);
  for (int j = 0; j < n; ++j) mu(j) = std::pow(j + 1.0, 4);
  const Eigen::MatrixXd mass = v_inverse.transpose() * v_inverse;
  const Eigen::MatrixXd stiffness = v_inverse.transpose() * mu.asDiagonal() * v_inverse;
  const SymmetricEigenResult full = SolveGeneralizedSymmetric(stiffness, mass, false);
  const SymmetricEigenResult lowest =
      SolveGeneralizedSymmetric(stiffness, mass, false, std::numeric_limits<double>::quiet_NaN(), 5);
  ASSERT_TRUE(full.success && lowest.success) << full.message << " / " << lowest.message;
  ASSERT_EQ(lowest.eigenvalues.size(), 5) << "expected the Lanczos path (n = 32 >= 4 * 5 + 4)";
  for (int i = 0; i < 5; ++i) {
    const double model = 64.0 * n * kEpsilon * full.eigenvalues(i) * full.eigenvalues(i) / full.eigenvalues(0);
    EXPECT_NEAR(lowest.eigenvalues(i), full.eigenvalues(i), model) << "mode " << i + 1;
    // And near the constructed j^4: rounding K and M moves mu_i by up to about
    // eps cond(V)^2 mu_max = 2e-9 (cond(V) <= 3, mu_max = 32^4), relative to mu_1 = 1.
    EXPECT_NEAR(lowest.eigenvalues(i) / mu(i), 1.0, 1e-8) << "mode " << i + 1;
  }
}

// The interrupt poll comes before every Lanczos step: one that never says stop
// changes nothing (steps and values), one that says stop at its k-th call ends
// the process after k - 1 steps with status interrupted and no values.
TEST(LanczosLargestEigenvalues, APollStopsTheProcessBetweenSteps) {
  const Eigen::MatrixXd a = WithSpectrum(PlateLikeSpectrum(48), 55u);
  const LargestEigenvalues plain = ComputeLargestEigenvalues(a, 5);
  ASSERT_TRUE(plain.success) << plain.message;
  EXPECT_EQ(plain.status, RunStatus::kCompleted);
  int polls = 0;
  const LargestEigenvalues polled =
      ComputeLargestEigenvalues(a, 5, 4.0 * kEpsilon, Eigen::VectorXd(), [&polls] { return ++polls < 0; });
  ASSERT_TRUE(polled.success);
  EXPECT_EQ(polled.steps, plain.steps);
  EXPECT_TRUE((polled.eigenvalues.array() == plain.eigenvalues.array()).all());
  EXPECT_EQ(polls, plain.steps + 1);  // every step and the certification
  polls = 0;
  const LargestEigenvalues stopped =
      ComputeLargestEigenvalues(a, 5, 4.0 * kEpsilon, Eigen::VectorXd(), [&polls] { return ++polls >= 4; });
  EXPECT_FALSE(stopped.success);
  EXPECT_EQ(stopped.status, RunStatus::kInterrupted);
  EXPECT_EQ(stopped.steps, 3);
  EXPECT_EQ(stopped.eigenvalues.size(), 0);
}

}  // namespace
}  // namespace platebif
