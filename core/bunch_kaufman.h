#ifndef PLATEBIF_CORE_BUNCH_KAUFMAN_H_
#define PLATEBIF_CORE_BUNCH_KAUFMAN_H_

#include <utility>
#include <vector>

#include <Eigen/Dense>

namespace platebif {

// Bunch-Kaufman factorization P A P^T = L D L^T of a symmetric, possibly
// indefinite matrix, with 1x1 and 2x2 pivots (Golub & Van Loan, Matrix
// Computations, 4th ed., sec. 4.4.4; alpha = (1 + sqrt(17)) / 8 bounds the
// element growth, so the factorization is backward stable). It gives both the
// Sylvester inertia (the signs of the eigenvalues of D's blocks) and solves
// with A, which is what shift-invert iterations need: one n^3 / 3 factorization
// serves the eigenvalue count below a shift and every solve at that shift.
//
// Only the lower triangle of A (diagonal included) is read. Factors are kept
// in LAPACK dsytf2's lower form (columns of L unscaled by D^{-1}).
// The caller checks finiteness; non-finite input gives non-finite results.
class BunchKaufman {
 public:
  // What the factorization will be used for: the inertia alone skips forming
  // the explicit L (an n x n pass that doubled the inertia-only cost at n = 72).
  enum class Use { kInertiaAndSolves, kInertiaOnly };

  BunchKaufman() = default;
  explicit BunchKaufman(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, Use use = Use::kInertiaAndSolves) {
    Compute(symmetric, use);
  }

  void Compute(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, Use use = Use::kInertiaAndSolves);

  // Eigenvalue signs of the blocks of D: a pivot d counts as zero when
  // |d| <= zero_threshold (absolute; 0 counts exact zeros only).
  int Negative(double zero_threshold = 0.0) const;
  int Zero(double zero_threshold = 0.0) const;
  int Positive(double zero_threshold = 0.0) const;
  // max_{i >= j} |A_ij| of the factored matrix (for relative thresholds).
  double MaxAbsEntry() const { return max_abs_; }
  // Smallest |eigenvalue| of D's blocks: 0 means A is singular in floating
  // point and Solve must not be used.
  double SmallestPivotMagnitude() const;

  // Overwrites the columns of rhs with A^{-1} rhs. Requires a non-zero
  // smallest pivot and Use::kInertiaAndSolves (throws std::logic_error otherwise).
  void SolveInPlace(Eigen::Ref<Eigen::MatrixXd> rhs) const;

  int Size() const { return static_cast<int>(factor_.rows()); }

 private:
  Eigen::MatrixXd factor_;
  // L of P A P^T = L D L^T, unit lower triangular, explicit so that solves
  // are two blocked triangular solves (BLAS-3 speed for a block of columns).
  Eigen::MatrixXd unit_lower_;  // empty for Use::kInertiaOnly
  // One entry per step: the interchange (p, q) made before it (p == q: none).
  std::vector<std::pair<int, int>> swaps_;
  // Start index of every pivot block, and its size (1 or 2).
  std::vector<int> block_start_;
  std::vector<int> block_size_;
  // The eigenvalues of every pivot block (one or two per block, in order).
  std::vector<double> pivot_eigenvalues_;
  double max_abs_ = 0.0;
};

}  // namespace platebif

#endif  // PLATEBIF_CORE_BUNCH_KAUFMAN_H_
