#ifndef PLATEBIF_CORE_LINALG_BUNCH_KAUFMAN_H_
#define PLATEBIF_CORE_LINALG_BUNCH_KAUFMAN_H_

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "core/linalg/triangular_solve_buffers.h"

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
// in LAPACK's lower form (dsytf2/dsytrf: unit L below the diagonal, D's
// diagonal on it), except that every interchange is applied to whole rows of L,
// so that P is explicit and solves are two triangular solves on the stored factor.
// The caller checks finiteness; non-finite input gives non-finite results.
//
// Hand-written rather than LAPACK dsytrf/dsytrs because it is faster at the
// sizes platebif factors: bench/library_comparison.cc (BM_Inertia,
// BM_FactorSolve; Debian's reference LAPACK 3.11, the strip's K_b + 1.5 p_c G)
// measured dsytrf / this = 1.8x at n = 48, 2.4x at 64, 3.1x at 96, 4.2x at
// 128 and 5.4x at 200 for the inertia (factor + one solve: 1.7x .. 5.0x);
// at n <= 24 dsytrf takes 0-26% less time (0.06 us at n = 8), solutions
// agreeing to 5e-16 relative (bench/RESULTS.md).
//
// Orders n >= Options::blocked_from_order are factored by LAPACK dsytrf/dlasyf's
// blocked algorithm: a panel of columns is factored with the same pivot tests
// while the updates of its own columns are kept lazily, then the trailing lower
// triangle takes one rank-(panel width) matrix-matrix update. Pivot choices
// can differ from the unblocked ones only where the rounding of the lazily
// updated columns decides a near-tie of the pivot tests, as in LAPACK.
class BunchKaufman {
 public:
  // What the factorization will be used for. The factor is the same either
  // way; kInertiaOnly only makes SolveInPlace refuse to run.
  enum class Use { kInertiaAndSolves, kInertiaOnly };

  struct Options {
    // nb of LAPACK dlasyf: columns per panel, of which nb - 1 or nb are factored
    // before each rank-nb update of the trailing matrix. Range: nb >= 2.
    // Measured (SSE2 build, plate matrices K_b + 1.5 p_c G, nb = 8..64):
    // 32 is within 4% of the fastest width at every n in 40..200 but n = 56 (10%).
    int panel_columns = 32;
    // Orders n below this are factored column by column (dsytf2). Measured
    // crossover: the blocked path is 1.2x faster at n = 40 and 2% slower at
    // n = 24 (nb = 16); with nb = 32 it cannot differ below n = 33. Range: >= 0.
    int blocked_from_order = 40;

    // False (with the reason in *error) when a field is out of its range.
    bool IsValid(std::string* error) const;
  };

  // Overloads rather than a default Options argument: a nested struct's
  // default member initializers are not usable before the class is complete.
  BunchKaufman() = default;
  explicit BunchKaufman(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, Use use = Use::kInertiaAndSolves) {
    Compute(symmetric, use);
  }
  BunchKaufman(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, Use use, const Options& options) {
    Compute(symmetric, use, options);
  }

  // Throws std::invalid_argument when options are not valid or symmetric is not square.
  void Compute(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, Use use = Use::kInertiaAndSolves);
  void Compute(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, Use use, const Options& options);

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
  // The same with the triangular solves' packing buffers kept in `buffers`
  // (core/linalg/triangular_solve_buffers.h), for a caller that solves
  // blocks of one shape again and again (a subspace iteration); not null.
  // The same numbers.
  void SolveInPlace(Eigen::Ref<Eigen::MatrixXd> rhs, TriangularSolveBuffers* buffers) const;

  int Size() const { return static_cast<int>(factor_.rows()); }

 private:
  // Pivot steps from column k to the end, one column (or two) at a time.
  void FactorUnblocked(int k);
  // One dlasyf panel from column k, at most `panel_columns` wide, then the
  // update of the trailing matrix; returns the first column left to factor.
  // w is n x panel_columns scratch (dlasyf's W = L D of the panel's columns).
  int FactorPanel(int k, int panel_columns, Eigen::MatrixXd* w);
  // Records the pivot block [a b; b c] (2x2) or d (1x1) at column k.
  void RecordOneByOne(int k, double d);
  void RecordTwoByTwo(int k, double a, double b, double c);

  // Strictly below the diagonal: the unit L of P A P^T = L D L^T (zero at
  // (k + 1, k) of a 2x2 block, whose D entry is kept in block_offdiagonal_).
  // On the diagonal: the diagonal of D.
  Eigen::MatrixXd factor_;
  // False only after Use::kInertiaOnly (a default-constructed object solves 0 x 0).
  bool solves_allowed_ = true;
  // One entry per step: the interchange (p, q) made before it (p == q: none).
  std::vector<std::pair<int, int>> swaps_;
  // Start index of every pivot block, its size (1 or 2), and D(k + 1, k) (0 for 1x1).
  std::vector<int> block_start_;
  std::vector<int> block_size_;
  std::vector<double> block_offdiagonal_;
  // The eigenvalues of every pivot block (one or two per block, in order).
  std::vector<double> pivot_eigenvalues_;
  double max_abs_ = 0.0;
};

}  // namespace platebif

#endif  // PLATEBIF_CORE_LINALG_BUNCH_KAUFMAN_H_
