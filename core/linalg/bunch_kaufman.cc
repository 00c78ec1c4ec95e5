#include "core/linalg/bunch_kaufman.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace platebif {

namespace {

// Bunch-Kaufman threshold: minimizes the bound on element growth per step.
const double kBunchKaufmanAlpha = (1.0 + std::sqrt(17.0)) / 8.0;

// Only the lower triangle of `s` is live, so a symmetric interchange of rows
// and columns p < q must move entries between rows and columns (as LAPACK's
// dsytf2 does). Rows p and q are swapped in full left of column p: those
// columns hold the finished columns of L (and the pivot column when the
// partner of a 2x2 pivot moves), so at the end the stored L is that of
// P A P^T with P the product of all interchanges.
void SymmetricSwapLower(int p, int q, Eigen::MatrixXd* s) {
  if (p == q) return;
  Eigen::MatrixXd& m = *s;
  const int n = static_cast<int>(m.rows());
  for (int j = 0; j < p; ++j) std::swap(m(p, j), m(q, j));
  std::swap(m(p, p), m(q, q));
  for (int i = q + 1; i < n; ++i) std::swap(m(i, p), m(i, q));
  for (int j = p + 1; j < q; ++j) std::swap(m(j, p), m(q, j));
}

// The Bunch-Kaufman decision once the pivot column's largest off-diagonal
// magnitude lambda (at row r) exceeds |a_kk| / alpha: sigma is the largest
// off-diagonal magnitude in row/column r of the active block.
enum class PivotKind { kKeepDiagonal, kSwapRToDiagonal, kTwoByTwoWithR };

PivotKind ChoosePivot(double abs_akk, double lambda, double sigma, double abs_arr) {
  // a_kk is large enough relative to the growth it would cause: keep it.
  if (abs_akk * sigma >= kBunchKaufmanAlpha * lambda * lambda) return PivotKind::kKeepDiagonal;
  if (abs_arr >= kBunchKaufmanAlpha * sigma) return PivotKind::kSwapRToDiagonal;
  return PivotKind::kTwoByTwoWithR;
}

}  // namespace

bool BunchKaufman::Options::IsValid(std::string* error) const {
  if (panel_columns < 2) {
    *error =
        "BunchKaufman::Options::panel_columns = " + std::to_string(panel_columns) + ". Violated: panel_columns >= 2";
    return false;
  }
  if (blocked_from_order < 0) {
    *error = "BunchKaufman::Options::blocked_from_order = " + std::to_string(blocked_from_order) +
             ". Violated: blocked_from_order >= 0";
    return false;
  }
  return true;
}

void BunchKaufman::Compute(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, Use use) {
  Compute(symmetric, use, Options());
}

void BunchKaufman::Compute(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, Use use, const Options& options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  if (symmetric.rows() != symmetric.cols()) {
    throw std::invalid_argument("BunchKaufman::Compute: matrix is " + std::to_string(symmetric.rows()) + " x " +
                                std::to_string(symmetric.cols()) + ". Violated: rows == cols");
  }
  factor_ = symmetric;
  const int n = static_cast<int>(factor_.rows());
  solves_allowed_ = use == Use::kInertiaAndSolves;
  swaps_.clear();
  block_start_.clear();
  block_size_.clear();
  block_offdiagonal_.clear();
  pivot_eigenvalues_.clear();
  // At most one entry per index: no reallocation inside the factorization
  // (the growing vectors were 7% of a 16-unknown trace).
  swaps_.reserve(n);
  block_start_.reserve(n);
  block_size_.reserve(n);
  block_offdiagonal_.reserve(n);
  pivot_eigenvalues_.reserve(n);
  max_abs_ = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) max_abs_ = std::max(max_abs_, std::abs(factor_(i, j)));
  }
  int k = 0;
  if (n >= options.blocked_from_order) {
    // As dsytrf: panels while more than one panel's width is left, so that
    // every panel is followed by a trailing update worth a matrix product.
    Eigen::MatrixXd w(n, options.panel_columns);
    while (n - k > options.panel_columns) k = FactorPanel(k, options.panel_columns, &w);
  }
  FactorUnblocked(k);
}

void BunchKaufman::RecordOneByOne(int k, double d) {
  block_start_.push_back(k);
  block_size_.push_back(1);
  block_offdiagonal_.push_back(0.0);
  pivot_eigenvalues_.push_back(d);
}

void BunchKaufman::RecordTwoByTwo(int k, double a, double b, double c) {
  // The Bunch-Kaufman tests guarantee |a c| < alpha^2 b^2 < b^2, so
  // det E < 0: one eigenvalue of each sign.
  const double mean = 0.5 * (a + c);
  const double radius = std::hypot(0.5 * (a - c), b);
  // The larger-magnitude eigenvalue without cancellation, the other from det.
  const double large = mean >= 0.0 ? mean + radius : mean - radius;
  const double small = (a * c - b * b) / large;
  block_start_.push_back(k);
  block_size_.push_back(2);
  block_offdiagonal_.push_back(b);
  pivot_eigenvalues_.push_back(large);
  pivot_eigenvalues_.push_back(small);
}

void BunchKaufman::FactorUnblocked(int k) {
  Eigen::MatrixXd& s = factor_;
  const int n = static_cast<int>(s.rows());
  while (k < n) {
    // lambda = max off-diagonal magnitude in the pivot column, at row r.
    double lambda = 0.0;
    int r = k;
    for (int i = k + 1; i < n; ++i) {
      if (std::abs(s(i, k)) > lambda) {
        lambda = std::abs(s(i, k));
        r = i;
      }
    }
    const double abs_akk = std::abs(s(k, k));

    PivotKind kind = PivotKind::kKeepDiagonal;
    if (lambda > 0.0 && abs_akk < kBunchKaufmanAlpha * lambda) {
      double sigma = 0.0;
      for (int j = k; j < r; ++j) sigma = std::max(sigma, std::abs(s(r, j)));
      for (int i = r + 1; i < n; ++i) sigma = std::max(sigma, std::abs(s(i, r)));
      kind = ChoosePivot(abs_akk, lambda, sigma, std::abs(s(r, r)));
    }
    std::pair<int, int> swap{k, k};
    if (kind == PivotKind::kSwapRToDiagonal) swap = {k, r};
    if (kind == PivotKind::kTwoByTwoWithR) swap = {k + 1, r};
    SymmetricSwapLower(swap.first, swap.second, &s);
    swaps_.push_back(swap);

    if (kind != PivotKind::kTwoByTwoWithR) {
      const double d = s(k, k);
      RecordOneByOne(k, d);
      // d == 0 only when the whole column is zero (lambda == 0): no update,
      // and the zero column is its own L column times 0.
      if (d != 0.0) {
        for (int j = k + 1; j < n; ++j) {
          const double multiplier = s(j, k) / d;
          if (multiplier != 0.0) {
            for (int i = j; i < n; ++i) s(i, j) -= s(i, k) * multiplier;
          }
          // Column j was the last reader of s(j, k): it becomes L(j, k).
          s(j, k) = multiplier;
        }
      }
      k += 1;
      continue;
    }
    // The step records one interchange; a 2x2 pivot takes two indices.
    swaps_.push_back({k + 1, k + 1});

    // 2x2 pivot E = [a b; b c].
    const double a = s(k, k);
    const double b = s(k + 1, k);
    const double c = s(k + 1, k + 1);
    RecordTwoByTwo(k, a, b, c);
    s(k + 1, k) = 0.0;  // L's entry; b lives in block_offdiagonal_

    // Schur complement S -= C E^{-1} C^T, in LAPACK dsytf2's scaled form,
    // which divides by the largest entry b rather than by the small det;
    // (wk, wkp1) is row j of C E^{-1}, i.e. of L.
    const double d11 = c / b;
    const double d22 = a / b;
    const double d21 = (1.0 / (d11 * d22 - 1.0)) / b;
    for (int j = k + 2; j < n; ++j) {
      const double wk = d21 * (d11 * s(j, k) - s(j, k + 1));
      const double wkp1 = d21 * (d22 * s(j, k + 1) - s(j, k));
      for (int i = j; i < n; ++i) s(i, j) -= s(i, k) * wk + s(i, k + 1) * wkp1;
      s(j, k) = wk;
      s(j, k + 1) = wkp1;
    }
    k += 2;
  }
}

// About 100 lines in one piece on purpose: a statement-by-statement
// transcription of LAPACK dlasyf's lower case (pivot search, interchange,
// lazy column update, 2x2 block), whose parts share a dozen loop variables;
// kept whole so that it reads against the reference side by side.
int BunchKaufman::FactorPanel(int first, int panel_columns, Eigen::MatrixXd* w_scratch) {
  Eigen::MatrixXd& s = factor_;
  Eigen::MatrixXd& w = *w_scratch;
  const int n = static_cast<int>(s.rows());
  int k = first;
  // Columns of s left of `first` and those of the panel hold L, with every
  // interchange applied to whole rows; columns of the trailing matrix hold A
  // as it was before this panel (lazy: the panel's updates are applied only to
  // the columns it reads, in w). Column k - first of w is dlasyf's W(:, k) =
  // (L D)(:, k), i.e. column k of the Schur complement at step k.
  // The panel stops one short of its width unless a 2x2 pivot fills it: a
  // candidate pivot row r needs the next column of w.
  while (k - first < panel_columns - 1 && k < n) {
    const int done = k - first;  // panel columns already factored
    const int active = n - k;
    auto updated_k = w.col(done).tail(active);
    updated_k = s.col(k).tail(active);
    if (done > 0) updated_k.noalias() -= s.block(k, first, active, done) * w.row(k).head(done).transpose();

    double lambda = 0.0;
    int r = k;
    for (int i = 1; i < active; ++i) {
      if (std::abs(updated_k(i)) > lambda) {
        lambda = std::abs(updated_k(i));
        r = k + i;
      }
    }
    const double abs_akk = std::abs(updated_k(0));

    PivotKind kind = PivotKind::kKeepDiagonal;
    if (lambda > 0.0 && abs_akk < kBunchKaufmanAlpha * lambda) {
      // Column r of the Schur complement: row r of the lower triangle up to
      // the diagonal, then column r, updated like column k.
      auto updated_r = w.col(done + 1).tail(active);
      updated_r.head(r - k) = s.row(r).segment(k, r - k).transpose();
      updated_r.tail(n - r) = s.col(r).tail(n - r);
      if (done > 0) updated_r.noalias() -= s.block(k, first, active, done) * w.row(r).head(done).transpose();
      double sigma = 0.0;
      for (int i = 0; i < active; ++i) {
        if (i != r - k) sigma = std::max(sigma, std::abs(updated_r(i)));
      }
      kind = ChoosePivot(abs_akk, lambda, sigma, std::abs(updated_r(r - k)));
      if (kind == PivotKind::kSwapRToDiagonal) updated_k = updated_r;
    }
    // kk: the index that trades places with r (k, or k + 1 for a 2x2 pivot).
    const int kk = kind == PivotKind::kTwoByTwoWithR ? k + 1 : k;
    const int kp = kind == PivotKind::kKeepDiagonal ? kk : r;
    if (kp != kk) {
      // Column kp of the (not yet updated) trailing matrix takes the original
      // column kk; the original column kp is the updated one already in w.
      s(kp, kp) = s(kk, kk);
      for (int j = kk + 1; j < kp; ++j) s(kp, j) = s(j, kk);
      for (int i = kp + 1; i < n; ++i) s(i, kp) = s(i, kk);
      // Whole rows of the finished L (earlier panels too: P stays explicit)
      // and of w up to the pivot columns.
      for (int j = 0; j < kk; ++j) std::swap(s(kk, j), s(kp, j));
      w.row(kk).head(kk - first + 1).swap(w.row(kp).head(kk - first + 1));
    }
    swaps_.push_back({kk, kp});

    if (kind != PivotKind::kTwoByTwoWithR) {
      const double d = updated_k(0);
      RecordOneByOne(k, d);
      s(k, k) = d;
      // d == 0 only for a zero column (lambda == 0): L's column is that zero.
      if (d != 0.0) {
        s.col(k).tail(active - 1) = updated_k.tail(active - 1) / d;
      } else {
        s.col(k).tail(active - 1) = updated_k.tail(active - 1);
      }
      k += 1;
      continue;
    }
    swaps_.push_back({k + 1, k + 1});
    auto updated_k1 = w.col(done + 1).tail(active);
    const double a = updated_k(0);
    const double b = updated_k(1);
    const double c = updated_k1(1);
    RecordTwoByTwo(k, a, b, c);
    // (L(:, k) L(:, k + 1)) = (W(:, k) W(:, k + 1)) E^{-1}, in dlasyf's scaled form.
    const double d11 = c / b;
    const double d22 = a / b;
    const double d21 = (1.0 / (d11 * d22 - 1.0)) / b;
    for (int i = 2; i < active; ++i) {
      s(k + i, k) = d21 * (d11 * updated_k(i) - updated_k1(i));
      s(k + i, k + 1) = d21 * (d22 * updated_k1(i) - updated_k(i));
    }
    s(k, k) = a;
    s(k + 1, k) = 0.0;  // L's entry; b lives in block_offdiagonal_
    s(k + 1, k + 1) = c;
    k += 2;
  }
  // A22 -= L21 D L21^T = L21 W21^T, lower triangle only, as one product.
  const int factored = k - first;
  const int rest = n - k;
  if (rest > 0 && factored > 0) {
    s.bottomRightCorner(rest, rest).triangularView<Eigen::Lower>() -=
        s.block(k, first, rest, factored) * w.block(k, 0, rest, factored).transpose();
  }
  return k;
}

int BunchKaufman::Negative(double zero_threshold) const {
  return static_cast<int>(std::count_if(pivot_eigenvalues_.begin(), pivot_eigenvalues_.end(),
                                        [&](double d) { return std::abs(d) > zero_threshold && d < 0.0; }));
}

int BunchKaufman::Zero(double zero_threshold) const {
  return static_cast<int>(std::count_if(pivot_eigenvalues_.begin(), pivot_eigenvalues_.end(),
                                        [&](double d) { return std::abs(d) <= zero_threshold; }));
}

int BunchKaufman::Positive(double zero_threshold) const {
  return static_cast<int>(std::count_if(pivot_eigenvalues_.begin(), pivot_eigenvalues_.end(),
                                        [&](double d) { return std::abs(d) > zero_threshold && d > 0.0; }));
}

double BunchKaufman::SmallestPivotMagnitude() const {
  double smallest = std::numeric_limits<double>::infinity();
  for (const double d : pivot_eigenvalues_) smallest = std::min(smallest, std::abs(d));
  return pivot_eigenvalues_.empty() ? 0.0 : smallest;
}

void BunchKaufman::SolveInPlace(Eigen::Ref<Eigen::MatrixXd> x) const {
  TriangularSolveBuffers buffers;  // this call's: what Eigen's own solveInPlace would allocate
  SolveInPlace(x, &buffers);
}

void BunchKaufman::SolveInPlace(Eigen::Ref<Eigen::MatrixXd> x, TriangularSolveBuffers* buffers) const {
  if (!solves_allowed_) {
    throw std::logic_error("BunchKaufman::SolveInPlace: factored with Use::kInertiaOnly");
  }
  const Eigen::MatrixXd& s = factor_;
  const Eigen::Index n = s.rows();
  if (n == 0 || x.cols() == 0) return;
  // x <- P x.
  for (const auto& [p, q] : swaps_) {
    if (p != q) x.row(p).swap(x.row(q));
  }
  // L^{-1} x: what s.triangularView<Eigen::UnitLower>().solveInPlace(x) runs
  // (the unit-lower view reads only below the diagonal, where factor_ holds
  // L), by its kernel with the kept buffers.
  Eigen::internal::triangular_solve_matrix<double, Eigen::Index, Eigen::OnTheLeft, Eigen::UnitLower, false,
                                           Eigen::ColMajor, Eigen::ColMajor, 1>::run(n, x.cols(), s.data(),
                                                                                     s.outerStride(), x.data(), 1,
                                                                                     x.outerStride(),
                                                                                     buffers->For(n, x.cols(), n));
  for (size_t block = 0; block < block_start_.size(); ++block) {
    const int k = block_start_[block];
    if (block_size_[block] == 1) {
      x.row(k) /= s(k, k);
    } else {
      const double a = s(k, k), b = block_offdiagonal_[block], c = s(k + 1, k + 1);
      const double det = a * c - b * b;
      const Eigen::RowVectorXd first = x.row(k), second = x.row(k + 1);
      x.row(k) = (c * first - b * second) / det;
      x.row(k + 1) = (a * second - b * first) / det;
    }
  }
  // L^{-T} x: the transposed view, the same storage read row-major as a unit upper triangle.
  Eigen::internal::triangular_solve_matrix<double, Eigen::Index, Eigen::OnTheLeft, Eigen::UnitUpper, false,
                                           Eigen::RowMajor, Eigen::ColMajor, 1>::run(n, x.cols(), s.data(),
                                                                                     s.outerStride(), x.data(), 1,
                                                                                     x.outerStride(),
                                                                                     buffers->For(n, x.cols(), n));
  // x <- P^T x.
  for (size_t step = swaps_.size(); step-- > 0;) {
    const auto& [p, q] = swaps_[step];
    if (p != q) x.row(p).swap(x.row(q));
  }
}

}  // namespace platebif
