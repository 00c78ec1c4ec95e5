#include "core/linalg/bunch_kaufman.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include <gtest/gtest.h>

#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/scene_kind.h"

namespace platebif {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// Backward stability (Higham, Accuracy and Stability of Numerical Algorithms,
// 2nd ed., Thm. 11.3 and sec. 11.1.2): the computed x solves (A + dA) x = b with
// ||dA|| <= p(n) rho_n u ||A||, rho_n the growth factor of Bunch-Kaufman with
// alpha = (1 + sqrt 17) / 8, so ||A x - b|| / (||A|| ||x||) <= p(n) rho_n u.
// With p(n) ~ n and n <= 200, n u <= 200 * 1.1e-16 = 2.2e-14: 1e-13 leaves a
// factor 4.5 for the growth factor, which is O(1) on these matrices (the
// worst-case bound 2.57^(n-1) is never approached in practice, and the
// errors of the 2 n^2 operations per entry are not all of one sign).
constexpr double kBackwardErrorBound = 1e-13;

const BunchKaufman::Options& Unblocked() {
  static const BunchKaufman::Options options = [] {
    BunchKaufman::Options o;
    o.blocked_from_order = std::numeric_limits<int>::max();
    return o;
  }();
  return options;
}

// The blocked path at every order, with a panel width that the small test
// sizes exceed several times (and an odd one, so that 2x2 pivots straddle).
BunchKaufman::Options Blocked(int panel_columns) {
  BunchKaufman::Options options;
  options.blocked_from_order = 0;
  options.panel_columns = panel_columns;
  return options;
}

struct ReferenceInertia {
  int negative = 0, zero = 0, positive = 0;
  double norm = 0.0;  // ||A||_2 = max |eigenvalue|
};

// Eigenvalue signs from the symmetric eigensolver; |lambda| <= zero_magnitude
// counts as zero. Fails the test when an eigenvalue lies in the ambiguous
// band between rounding level and min_nonzero_magnitude.
ReferenceInertia EigenvalueSigns(const Eigen::MatrixXd& a, double min_nonzero_magnitude) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(a, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd& values = solver.eigenvalues();
  ReferenceInertia reference;
  reference.norm = values.size() == 0 ? 0.0 : values.cwiseAbs().maxCoeff();
  const double zero_magnitude = 100.0 * a.rows() * kEpsilon * reference.norm;
  for (int j = 0; j < values.size(); ++j) {
    const double magnitude = std::abs(values(j));
    if (magnitude <= zero_magnitude) {
      ++reference.zero;
      continue;
    }
    EXPECT_GE(magnitude, min_nonzero_magnitude) << "eigenvalue " << values(j) << " is too close to 0 for a reference";
    (values(j) < 0.0 ? reference.negative : reference.positive) += 1;
  }
  return reference;
}

// max over columns of ||A x - b|| / (||A|| ||x||), A's norm given.
double BackwardError(const Eigen::MatrixXd& a, double a_norm, const Eigen::MatrixXd& x, const Eigen::MatrixXd& b) {
  double worst = 0.0;
  for (int j = 0; j < b.cols(); ++j) {
    worst = std::max(worst, (a * x.col(j) - b.col(j)).norm() / (a_norm * x.col(j).norm()));
  }
  return worst;
}

// Checks the inertia against the eigenvalue signs and, for nonsingular a, the
// solve's backward error; `what` names the matrix in failure messages.
void ExpectInertiaAndSolve(const Eigen::MatrixXd& a, const BunchKaufman::Options& options, double min_nonzero_magnitude,
                           const std::string& what) {
  const int n = static_cast<int>(a.rows());
  const ReferenceInertia reference = EigenvalueSigns(a, min_nonzero_magnitude);
  const BunchKaufman factorization(a, BunchKaufman::Use::kInertiaAndSolves, options);
  ASSERT_EQ(factorization.Size(), n);
  EXPECT_EQ(factorization.Negative(), reference.negative) << what << ": negative count vs eigenvalue signs";
  EXPECT_EQ(factorization.Zero(), reference.zero) << what << ": exact-zero pivots vs zero eigenvalues";
  EXPECT_EQ(factorization.Positive(), reference.positive) << what << ": positive count vs eigenvalue signs";
  const BunchKaufman inertia_only(a, BunchKaufman::Use::kInertiaOnly, options);
  EXPECT_EQ(inertia_only.Negative(), factorization.Negative()) << what << ": kInertiaOnly counts differently";
  EXPECT_EQ(inertia_only.Zero(), factorization.Zero()) << what;
  if (reference.zero > 0 || n == 0) return;
  std::mt19937 generator(1234u + n);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd b(n, 3);
  for (int j = 0; j < b.cols(); ++j) {
    for (int i = 0; i < n; ++i) b(i, j) = uniform(generator);
  }
  Eigen::MatrixXd x = b;
  factorization.SolveInPlace(x);
  EXPECT_LE(BackwardError(a, reference.norm, x, b), kBackwardErrorBound) << what << ": solve not backward stable";
}

// Q diag(mu) Q^T with Q a seeded random orthogonal matrix: the eigenvalues are mu.
Eigen::MatrixXd WithSpectrum(const Eigen::VectorXd& mu, unsigned seed) {
  const int n = static_cast<int>(mu.size());
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd random(n, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) random(i, j) = normal(generator);
  }
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(random).householderQ();
  Eigen::MatrixXd a = q * mu.asDiagonal() * q.transpose();
  return 0.5 * (a + a.transpose());
}

// Eigenvalues of random sign and magnitude in [0.5, 2]: indefinite, and at
// least 0.5 / (n eps) from an ambiguous sign.
Eigen::VectorXd RandomIndefiniteSpectrum(int n, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> magnitude(0.5, 2.0);
  std::bernoulli_distribution negative(0.4);
  Eigen::VectorXd mu(n);
  for (int j = 0; j < n; ++j) mu(j) = (negative(generator) ? -1.0 : 1.0) * magnitude(generator);
  return mu;
}

// [0 B; B^T 0] with B = I + small: every diagonal entry is zero, so the first
// pivot (and, with no diagonal growing in, most others) must be 2x2. The
// eigenvalues are +-(singular values of B), all in [0.5, 1.5].
Eigen::MatrixXd ZeroDiagonalSaddle(int half, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd b = Eigen::MatrixXd::Identity(half, half);
  for (int j = 0; j < half; ++j) {
    for (int i = 0; i < half; ++i) b(i, j) += 0.4 * uniform(generator) / std::sqrt(half);
  }
  // Interleave the two halves so that the 2x2 pivots pair distant indices.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * half, 2 * half);
  for (int j = 0; j < half; ++j) {
    for (int i = 0; i < half; ++i) {
      a(2 * i, 2 * j + 1) = b(i, j);
      a(2 * j + 1, 2 * i) = b(i, j);
    }
  }
  return a;
}

TEST(BunchKaufmanTest, InertiaMatchesEigenvalueSignsAndSolvesAreBackwardStableForOrders1To200) {
  // Every order: the unblocked path below the crossover, then sizes around
  // the panel width (32) and its multiples, with the default options.
  for (int n = 1; n <= 200; ++n) {
    const Eigen::MatrixXd a = WithSpectrum(RandomIndefiniteSpectrum(n, 100u + n), 7u * n);
    ExpectInertiaAndSolve(a, BunchKaufman::Options(), 0.4, "random indefinite, n = " + std::to_string(n));
  }
}

TEST(BunchKaufmanTest, BlockedAndUnblockedAgreeOnTheSameMatrices) {
  // Forced blocked path with narrow panels (2x2 pivots at panel edges happen
  // often) against the unblocked path; both against the eigenvalue signs.
  for (const int n : {1, 2, 3, 5, 8, 17, 31, 32, 33, 47, 48, 49, 63, 64, 65, 72, 97, 128, 129, 200}) {
    const Eigen::MatrixXd a = WithSpectrum(RandomIndefiniteSpectrum(n, 300u + n), 11u * n);
    const BunchKaufman unblocked(a, BunchKaufman::Use::kInertiaAndSolves, Unblocked());
    for (const int panel_columns : {2, 3, 5, 8, 32}) {
      const std::string what = "n = " + std::to_string(n) + ", panel_columns = " + std::to_string(panel_columns);
      const BunchKaufman blocked(a, BunchKaufman::Use::kInertiaAndSolves, Blocked(panel_columns));
      EXPECT_EQ(blocked.Negative(), unblocked.Negative()) << what;
      EXPECT_EQ(blocked.Positive(), unblocked.Positive()) << what;
      EXPECT_EQ(blocked.MaxAbsEntry(), unblocked.MaxAbsEntry()) << what;
      ExpectInertiaAndSolve(a, Blocked(panel_columns), 0.4, what);
    }
  }
}

TEST(BunchKaufmanTest, BlockedPathReadsOnlyTheLowerTriangle) {
  // NaN above the diagonal would reach every pivot if it were ever read.
  const int n = 90;
  const Eigen::MatrixXd a = WithSpectrum(RandomIndefiniteSpectrum(n, 77u), 78u);
  Eigen::MatrixXd lower_only = a;
  lower_only.triangularView<Eigen::StrictlyUpper>().setConstant(std::numeric_limits<double>::quiet_NaN());
  for (const BunchKaufman::Options& options : {BunchKaufman::Options(), Blocked(5)}) {
    const BunchKaufman full(a, BunchKaufman::Use::kInertiaAndSolves, options);
    const BunchKaufman lower(lower_only, BunchKaufman::Use::kInertiaAndSolves, options);
    EXPECT_EQ(lower.Negative(), full.Negative());
    EXPECT_EQ(lower.Positive(), full.Positive());
    Eigen::MatrixXd x_full = Eigen::MatrixXd::Ones(n, 2), x_lower = x_full;
    full.SolveInPlace(x_full);
    lower.SolveInPlace(x_lower);
    EXPECT_EQ(x_lower, x_full) << "panel_columns = " << options.panel_columns;
  }
}

TEST(BunchKaufmanTest, ZeroDiagonalForcesTwoByTwoPivotsOnBothPaths) {
  for (const int half : {1, 2, 16, 24, 25, 36, 64, 100}) {
    const Eigen::MatrixXd a = ZeroDiagonalSaddle(half, 17u + half);
    const std::string what = "saddle, n = " + std::to_string(2 * half);
    for (const BunchKaufman::Options& options : {Unblocked(), BunchKaufman::Options(), Blocked(4), Blocked(7)}) {
      ExpectInertiaAndSolve(a, options, 0.4, what + ", panel_columns = " + std::to_string(options.panel_columns));
      EXPECT_EQ(BunchKaufman(a, BunchKaufman::Use::kInertiaOnly, options).Negative(), half)
          << what << ": eigenvalues +-sigma(B), half of them negative";
    }
  }
}

TEST(BunchKaufmanTest, ExactZeroColumnsGiveExactZeroPivots) {
  // A nonsingular indefinite core with zero rows and columns spliced in: each
  // zero column stays exactly zero through the updates and becomes a zero
  // 1x1 pivot, so Zero() counts them exactly and the rest keeps its signs.
  for (const int n : {4, 33, 60, 150}) {
    const int zeros = std::max(1, n / 10);
    const int core_order = n - zeros;
    const Eigen::VectorXd mu = RandomIndefiniteSpectrum(core_order, 500u + n);
    const Eigen::MatrixXd core = WithSpectrum(mu, 13u * n);
    std::vector<int> core_index;  // the non-zero rows: all but every (n / zeros)-th
    for (int i = 0, zero_seen = 0; i < n; ++i) {
      if (zero_seen < zeros && i % (n / zeros) == 1) {
        ++zero_seen;
      } else {
        core_index.push_back(i);
      }
    }
    ASSERT_EQ(static_cast<int>(core_index.size()), core_order);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < core_order; ++j) {
      for (int i = 0; i < core_order; ++i) a(core_index[i], core_index[j]) = core(i, j);
    }
    for (const BunchKaufman::Options& options : {Unblocked(), BunchKaufman::Options(), Blocked(3), Blocked(8)}) {
      const std::string what =
          "n = " + std::to_string(n) + ", panel_columns = " + std::to_string(options.panel_columns);
      const BunchKaufman factorization(a, BunchKaufman::Use::kInertiaOnly, options);
      EXPECT_EQ(factorization.Zero(), zeros) << what;
      EXPECT_EQ(factorization.Negative(), (mu.array() < 0.0).count()) << what;
      EXPECT_EQ(factorization.SmallestPivotMagnitude(), 0.0) << what << ": singular";
      ExpectInertiaAndSolve(a, options, 0.4, what);
    }
  }
}

TEST(BunchKaufmanTest, DiagonalMatricesPivotOnTheirEntries) {
  for (const int n : {1, 7, 50, 80}) {
    Eigen::VectorXd diagonal(n);
    for (int i = 0; i < n; ++i) diagonal(i) = (i % 3 == 0 ? -1.0 : 1.0) * (1.0 + i);
    const Eigen::MatrixXd a = diagonal.asDiagonal();
    for (const BunchKaufman::Options& options : {Unblocked(), BunchKaufman::Options(), Blocked(6)}) {
      const std::string what = "diagonal, n = " + std::to_string(n);
      ExpectInertiaAndSolve(a, options, 0.5, what);
      const BunchKaufman factorization(a, BunchKaufman::Use::kInertiaAndSolves, options);
      EXPECT_EQ(factorization.SmallestPivotMagnitude(), 1.0) << what << ": the pivots are the entries";
      Eigen::MatrixXd x = Eigen::MatrixXd::Ones(n, 2);
      factorization.SolveInPlace(x);
      for (int i = 0; i < n; ++i) EXPECT_EQ(x(i, 1), 1.0 / diagonal(i)) << what << ", row " << i;
    }
  }
}

// The strip of bench/generalized_eigen_benchmark.cc (translation scene, nu =
// 0.3, nx Legendre functions): K_b + t G for t below and above the first
// buckling loads, the matrices whose inertia is the Morse index.
TEST(BunchKaufmanTest, PlateStiffnessInertiaMatchesEigenvalueSigns) {
  for (const int nx : {16, 40, 72}) {
    PlateModelParameters parameters;
    parameters.kind = SceneKind::kTranslation;
    parameters.aspect_ratio = 1.0;
    parameters.poisson_ratio = 0.3;
    RitzSettings ritz;
    ritz.nx = nx;
    ritz.ny = 1;
    ritz.symmetry = ParitySubspace::kAll;
    const PlateModel model(parameters, MakePlateBasis(ritz));
    for (const double load : {0.0, 1.5 * 7.837347438943, 60.0}) {
      const Eigen::MatrixXd a = model.BendingMatrix() + load * model.LoadMatrix();
      const double norm =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a, Eigen::EigenvaluesOnly).eigenvalues().cwiseAbs().maxCoeff();
      // Signs are unambiguous when every eigenvalue clears the solver's own
      // error (n eps ||A||) by a wide margin.
      const double min_nonzero = 1e3 * nx * kEpsilon * norm;
      for (const BunchKaufman::Options& options : {Unblocked(), BunchKaufman::Options(), Blocked(5)}) {
        ExpectInertiaAndSolve(a, options, min_nonzero,
                              "plate nx = " + std::to_string(nx) + ", load = " + std::to_string(load) +
                                  ", panel_columns = " + std::to_string(options.panel_columns));
      }
    }
  }
}

// A subspace iteration's solves with kept packing buffers
// (core/linalg/triangular_solve_buffers.h): blocks of two widths in turn
// through one TriangularSolveBuffers (each change of shape makes the buffers
// anew) solve A X = B backward stably, with the bits of a call that makes its
// own buffers (the same kernel and blocking at every n; n = 300 runs the
// blocked path of both the factorization and the solves).
TEST(BunchKaufmanTest, KeptSolveBuffersGiveTheBitsOfFreshOnes) {
  const int n = 300;
  const Eigen::MatrixXd a = WithSpectrum(RandomIndefiniteSpectrum(n, 77u), 78u);
  const double a_norm = EigenvalueSigns(a, 0.0).norm;
  const BunchKaufman factorization(a);
  std::mt19937 generator(79u);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  TriangularSolveBuffers buffers;
  for (const int width : {10, 3, 10, 10, 1}) {
    Eigen::MatrixXd b(n, width);
    for (int j = 0; j < width; ++j) {
      for (int i = 0; i < n; ++i) b(i, j) = uniform(generator);
    }
    Eigen::MatrixXd kept = b, fresh = b;
    factorization.SolveInPlace(kept, &buffers);
    factorization.SolveInPlace(fresh);
    EXPECT_LE(BackwardError(a, a_norm, kept, b), kBackwardErrorBound) << width << " columns";
    EXPECT_EQ((kept - fresh).cwiseAbs().maxCoeff(), 0.0) << width << " columns: kept buffers changed the bits";
  }
}

TEST(BunchKaufmanTest, RejectsInvalidOptionsAndNonSquareMatrices) {
  BunchKaufman::Options options;
  options.panel_columns = 1;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "BunchKaufman::Options::panel_columns = 1. Violated: panel_columns >= 2");
  options = BunchKaufman::Options();
  options.blocked_from_order = -1;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "BunchKaufman::Options::blocked_from_order = -1. Violated: blocked_from_order >= 0");
  EXPECT_THROW(BunchKaufman(Eigen::MatrixXd::Identity(3, 3), BunchKaufman::Use::kInertiaOnly, options),
               std::invalid_argument);
  EXPECT_THROW(BunchKaufman(Eigen::MatrixXd::Zero(3, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace platebif
