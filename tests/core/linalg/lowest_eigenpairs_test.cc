#include "core/linalg/lowest_eigenpairs.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include "core/linalg/bunch_kaufman.h"
#include "core/linalg/generalized_eigen.h"

namespace platebif {
namespace {

// A symmetric pencil with known spectrum: K = M^{1/2}-congruent to
// Q diag(mu) Q^T, i.e. K = C Q diag(mu) Q^T C^T and M = C C^T with C a
// random well-conditioned factor, so the exact eigenvalues of (K, M) are mu.
struct Pencil {
  Eigen::MatrixXd stiffness, mass;
  Eigen::VectorXd exact;  // ascending
};

Pencil MakePencil(const Eigen::VectorXd& mu, unsigned seed) {
  const int n = static_cast<int>(mu.size());
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd random(n, n), factor(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      random(i, j) = uniform(generator);
      factor(i, j) = 0.2 * uniform(generator) / std::sqrt(n);
    }
  }
  factor += Eigen::MatrixXd::Identity(n, n);
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(random);
  const Eigen::MatrixXd q = qr.householderQ();
  Pencil pencil;
  pencil.stiffness = factor * q * mu.asDiagonal() * q.transpose() * factor.transpose();
  pencil.stiffness = 0.5 * (pencil.stiffness + pencil.stiffness.transpose()).eval();
  pencil.mass = factor * factor.transpose();
  pencil.exact = mu;
  std::sort(pencil.exact.data(), pencil.exact.data() + n);
  return pencil;
}

// mu_j = j^2 shifted: a plate-like growing spectrum, `negative` of them < 0.
Eigen::VectorXd GrowingSpectrum(int n, int negative) {
  Eigen::VectorXd mu(n);
  for (int j = 0; j < n; ++j)
    mu(j) = (j + 1.0) * (j + 1.0) - (negative > 0 ? (negative + 0.5) * (negative + 0.5) : 0.0);
  return mu;
}

TEST(BunchKaufmanTest, SolvesIndefiniteSystemsToBackwardStability) {
  // A random symmetric indefinite matrix with eigenvalues -30..30 (no zero):
  // the solve's residual must be at rounding level, ||A x - b|| <= c eps ||A|| ||x||
  // (backward stability of Bunch-Kaufman, Higham, Accuracy and Stability, 11.1.2).
  const int n = 60;
  Eigen::VectorXd mu(n);
  for (int j = 0; j < n; ++j) mu(j) = -30.0 + 60.0 * (j + 0.5) / n;
  const Pencil pencil = MakePencil(mu, 7u);
  const BunchKaufman factorization(pencil.stiffness);
  EXPECT_EQ(factorization.Negative(), n / 2) << "Sylvester: half the eigenvalues are negative";
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Random(n, 3);
  Eigen::MatrixXd x = rhs;
  factorization.SolveInPlace(x);
  const double residual = (pencil.stiffness * x - rhs).norm();
  const double bound = 100.0 * n * 2.2e-16 * pencil.stiffness.norm() * x.norm();
  EXPECT_LT(residual, bound) << "Bunch-Kaufman solve is not backward stable";
}

TEST(BunchKaufmanTest, InertiaOnlyCountsTheSameAndRefusesToSolve) {
  // Sylvester: the inertia is the eigenvalue signs, 20 of 60 negative here,
  // whichever use the factorization was made for.
  const int n = 60;
  Eigen::VectorXd mu(n);
  for (int j = 0; j < n; ++j) mu(j) = -10.0 + 30.0 * (j + 0.5) / n;
  const Pencil pencil = MakePencil(mu, 11u);
  const BunchKaufman inertia_only(pencil.stiffness, BunchKaufman::Use::kInertiaOnly);
  EXPECT_EQ(inertia_only.Negative(), 20);
  EXPECT_EQ(inertia_only.Negative(), BunchKaufman(pencil.stiffness).Negative());
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(n, 1);
  EXPECT_THROW(inertia_only.SolveInPlace(x), std::logic_error);
}

TEST(BunchKaufmanTest, SolvesAMatrixThatNeedsTwoByTwoPivots) {
  // Zero diagonal forces 2x2 pivots; exact solution known.
  Eigen::MatrixXd a(4, 4);
  a << 0, 1, 2, 0, 1, 0, 0, 3, 2, 0, 0, 1, 0, 3, 1, 0;
  const Eigen::VectorXd exact = (Eigen::VectorXd(4) << 1, -2, 3, 0.5).finished();
  Eigen::MatrixXd x = a * exact;
  BunchKaufman(a).SolveInPlace(x);
  EXPECT_LT((x.col(0) - exact).norm(), 1e-14) << "2x2-pivot solve";
}

// Lowest eigenvalues against the dense solver and the exact spectrum. The
// dense reversed-pencil solve is accurate to a few eps relative for the
// lowest values (core/linalg/generalized_eigen.h); the iteration stops on a change
// <= 1e-14 of the largest wanted value, so 1e-12 relative is a 100x margin.
void ExpectMatchesDense(const Pencil& pencil, int count, int expected_negative) {
  const LowestEigenpairs fast = ComputeLowestEigenpairs(pencil.stiffness, pencil.mass, count, Eigen::MatrixXd());
  ASSERT_TRUE(fast.success) << fast.message;
  EXPECT_EQ(fast.negative_count, expected_negative);
  const SymmetricEigenResult dense = SolveGeneralizedSymmetric(pencil.stiffness, pencil.mass, false);
  ASSERT_TRUE(dense.success) << dense.message;
  ASSERT_GE(fast.eigenvalues.size(), count);
  for (int j = 0; j < fast.eigenvalues.size(); ++j) {
    const double scale = std::abs(pencil.exact(j));
    EXPECT_NEAR(fast.eigenvalues(j), dense.eigenvalues(j), 1e-12 * scale) << "mode " << j;
    EXPECT_NEAR(fast.eigenvalues(j), pencil.exact(j), 1e-11 * scale) << "mode " << j << " vs exact";
  }
  // The basis is M-orthonormal (the next call's start).
  const Eigen::MatrixXd gram = fast.basis.transpose() * pencil.mass * fast.basis;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(gram.rows(), gram.cols())).norm(), 1e-10);
}

TEST(LowestEigenpairsTest, DefinitePencilMatchesDenseAndExact) {
  ExpectMatchesDense(MakePencil(GrowingSpectrum(60, 0), 1u), 5, 0);
}

TEST(LowestEigenpairsTest, IndefinitePencilMatchesDenseAndCountsNegatives) {
  // Two negative eigenvalues: wanted = max(5, 2 + 2) lowest.
  ExpectMatchesDense(MakePencil(GrowingSpectrum(60, 2), 2u), 5, 2);
}

// The workspaces hold scratch only: one of each, reused over pencils of
// changing size (n = 160 is past the 128 KiB where Eigen's packing buffers of
// the reduction come from malloc) and definiteness, gives bit for bit what
// fresh calls give, and both match the exact spectrum as above.
TEST(LowestEigenpairsTest, ReusedWorkspacesGiveTheFreshCallsNumbers) {
  LowestEigenpairsWorkspace lowest_workspace;
  GeneralizedEigenWorkspace dense_workspace;
  const std::vector<Pencil> pencils = {MakePencil(GrowingSpectrum(160, 0), 4u), MakePencil(GrowingSpectrum(60, 2), 5u),
                                       MakePencil(GrowingSpectrum(160, 3), 6u)};
  for (const Pencil& pencil : pencils) {
    const LowestEigenpairs fresh = ComputeLowestEigenpairs(pencil.stiffness, pencil.mass, 5, Eigen::MatrixXd());
    const LowestEigenpairs reused =
        ComputeLowestEigenpairs(pencil.stiffness, pencil.mass, 5, Eigen::MatrixXd(), {}, nullptr, &lowest_workspace);
    ASSERT_TRUE(fresh.success && reused.success) << fresh.message << "; " << reused.message;
    EXPECT_EQ(reused.eigenvalues, fresh.eigenvalues);
    EXPECT_EQ(reused.basis, fresh.basis);
    for (const bool vectors : {false, true}) {
      const SymmetricEigenResult dense = SolveGeneralizedSymmetric(pencil.stiffness, pencil.mass, vectors);
      const SymmetricEigenResult again = SolveGeneralizedSymmetric(
          pencil.stiffness, pencil.mass, vectors, std::numeric_limits<double>::quiet_NaN(), 0, {}, &dense_workspace);
      ASSERT_TRUE(dense.success && again.success) << dense.message << "; " << again.message;
      EXPECT_EQ(again.eigenvalues, dense.eigenvalues);
      EXPECT_EQ(again.eigenvectors, dense.eigenvectors);
      for (int j = 0; j < 5; ++j) {
        EXPECT_NEAR(again.eigenvalues(j), pencil.exact(j), 1e-11 * std::abs(pencil.exact(j))) << "mode " << j;
      }
    }
    for (int j = 0; j < 5; ++j) {
      EXPECT_NEAR(reused.eigenvalues(j), pencil.exact(j), 1e-11 * std::abs(pencil.exact(j))) << "mode " << j;
    }
  }
}

TEST(LowestEigenpairsTest, ManyNegativesRaiseTheWantedCount) {
  // Six negative eigenvalues and count 5: at least negative + 2 = 8 are returned.
  const Pencil pencil = MakePencil(GrowingSpectrum(80, 6), 3u);
  const LowestEigenpairs fast = ComputeLowestEigenpairs(pencil.stiffness, pencil.mass, 5, Eigen::MatrixXd());
  ASSERT_TRUE(fast.success) << fast.message;
  EXPECT_EQ(fast.negative_count, 6);
  EXPECT_EQ(fast.eigenvalues.size(), 8);
}

TEST(LowestEigenpairsTest, WarmStartConvergesInFewerIterations) {
  // A nearby pencil's basis (K perturbed by 1e-3 relative) is a better start
  // than random columns: fewer iterations, same values.
  const Pencil pencil = MakePencil(GrowingSpectrum(60, 0), 4u);
  const LowestEigenpairs cold = ComputeLowestEigenpairs(pencil.stiffness, pencil.mass, 5, Eigen::MatrixXd());
  ASSERT_TRUE(cold.success) << cold.message;
  const Eigen::MatrixXd nearby = pencil.stiffness * 1.001 + 1e-3 * pencil.mass;
  const LowestEigenpairs warm = ComputeLowestEigenpairs(nearby, pencil.mass, 5, cold.basis);
  ASSERT_TRUE(warm.success) << warm.message;
  EXPECT_LT(warm.iterations, cold.iterations);
  for (int j = 0; j < 5; ++j) {
    // Exact: mu_j (1.001) + 1e-3 for K' = 1.001 K + 1e-3 M.
    const double expected = 1.001 * pencil.exact(j) + 1e-3;
    EXPECT_NEAR(warm.eigenvalues(j), expected, 1e-11 * expected) << "mode " << j;
  }
}

TEST(LowestEigenpairsTest, RefusesSmallProblemsAndSingularStiffness) {
  const Pencil small = MakePencil(GrowingSpectrum(10, 0), 5u);
  EXPECT_FALSE(ComputeLowestEigenpairs(small.stiffness, small.mass, 5, Eigen::MatrixXd()).success)
      << "2 b > n: the dense solve is the right tool";
  Eigen::MatrixXd singular = Eigen::MatrixXd::Identity(30, 30);
  singular(3, 3) = 0.0;
  LowestEigenpairsOptions any_size;
  any_size.min_size = 0;
  EXPECT_FALSE(
      ComputeLowestEigenpairs(singular, Eigen::MatrixXd::Identity(30, 30), 5, Eigen::MatrixXd(), any_size).success)
      << "a zero pivot cannot be inverted";
}

// The interrupt poll comes before every iteration: a poll that says stop at
// its k-th call ends the solve after k - 1 iterations, status interrupted,
// no values; one that never does changes nothing (the same iterations and
// values as without it).
TEST(LowestEigenpairsTest, APollStopsTheIterationBetweenIterations) {
  const Pencil pencil = MakePencil(GrowingSpectrum(60, 0), 1u);
  const LowestEigenpairs plain = ComputeLowestEigenpairs(pencil.stiffness, pencil.mass, 5, Eigen::MatrixXd());
  ASSERT_TRUE(plain.success) << plain.message;
  ASSERT_GE(plain.iterations, 3);
  EXPECT_EQ(plain.status, RunStatus::kCompleted);
  int polls = 0;
  LowestEigenpairsOptions options;
  options.interrupt_requested = [&polls] { return ++polls < 0; };
  const LowestEigenpairs polled = ComputeLowestEigenpairs(pencil.stiffness, pencil.mass, 5, Eigen::MatrixXd(), options);
  ASSERT_TRUE(polled.success);
  EXPECT_EQ(polled.iterations, plain.iterations);
  EXPECT_TRUE((polled.eigenvalues.array() == plain.eigenvalues.array()).all());
  // One per iteration and one before the certification.
  EXPECT_EQ(polls, plain.iterations + 1);
  polls = 0;
  options.interrupt_requested = [&polls] { return ++polls >= 3; };
  const LowestEigenpairs stopped =
      ComputeLowestEigenpairs(pencil.stiffness, pencil.mass, 5, Eigen::MatrixXd(), options);
  EXPECT_FALSE(stopped.success);
  EXPECT_EQ(stopped.status, RunStatus::kInterrupted);
  EXPECT_EQ(stopped.iterations, 2);
  EXPECT_EQ(stopped.eigenvalues.size(), 0);
}

}  // namespace
}  // namespace platebif
