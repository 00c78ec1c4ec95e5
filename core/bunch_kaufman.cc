#include "core/bunch_kaufman.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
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

}  // namespace

void BunchKaufman::Compute(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, Use use) {
  factor_ = symmetric;
  Eigen::MatrixXd& s = factor_;
  const int n = static_cast<int>(s.rows());
  swaps_.clear();
  block_start_.clear();
  block_size_.clear();
  pivot_eigenvalues_.clear();
  max_abs_ = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) max_abs_ = std::max(max_abs_, std::abs(s(i, j)));
  }
  int k = 0;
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

    bool two_by_two = false;
    std::pair<int, int> swap{k, k};
    if (lambda > 0.0 && abs_akk < kBunchKaufmanAlpha * lambda) {
      // sigma = max off-diagonal magnitude in row/column r of the active block.
      double sigma = 0.0;
      for (int j = k; j < r; ++j) sigma = std::max(sigma, std::abs(s(r, j)));
      for (int i = r + 1; i < n; ++i) sigma = std::max(sigma, std::abs(s(i, r)));
      if (abs_akk * sigma >= kBunchKaufmanAlpha * lambda * lambda) {
        // a_kk is large enough relative to the growth it would cause: keep it.
      } else if (std::abs(s(r, r)) >= kBunchKaufmanAlpha * sigma) {
        swap = {k, r};
      } else {
        swap = {k + 1, r};
        two_by_two = true;
      }
    }
    SymmetricSwapLower(swap.first, swap.second, &s);
    swaps_.push_back(swap);
    block_start_.push_back(k);

    if (!two_by_two) {
      const double d = s(k, k);
      pivot_eigenvalues_.push_back(d);
      block_size_.push_back(1);
      // d == 0 only when the whole column is zero (lambda == 0): no update.
      if (d != 0.0) {
        for (int j = k + 1; j < n; ++j) {
          const double multiplier = s(j, k) / d;
          if (multiplier == 0.0) continue;
          for (int i = j; i < n; ++i) s(i, j) -= s(i, k) * multiplier;
        }
      }
      k += 1;
      continue;
    }
    // The step records one interchange; a 2x2 pivot takes two indices.
    swaps_.push_back({k + 1, k + 1});

    // 2x2 pivot E = [a b; b c]. The Bunch-Kaufman tests guarantee
    // |a c| < alpha^2 b^2 < b^2, so det E < 0: one eigenvalue of each sign.
    const double a = s(k, k);
    const double b = s(k + 1, k);
    const double c = s(k + 1, k + 1);
    const double mean = 0.5 * (a + c);
    const double radius = std::hypot(0.5 * (a - c), b);
    // The larger-magnitude eigenvalue without cancellation, the other from det.
    const double large = mean >= 0.0 ? mean + radius : mean - radius;
    const double small = (a * c - b * b) / large;
    pivot_eigenvalues_.push_back(large);
    pivot_eigenvalues_.push_back(small);
    block_size_.push_back(2);

    // Schur complement S -= C E^{-1} C^T, in LAPACK dsytf2's scaled form,
    // which divides by the largest entry b rather than by the small det.
    const double d11 = c / b;
    const double d22 = a / b;
    const double d21 = (1.0 / (d11 * d22 - 1.0)) / b;
    for (int j = k + 2; j < n; ++j) {
      const double wk = d21 * (d11 * s(j, k) - s(j, k + 1));
      const double wkp1 = d21 * (d22 * s(j, k + 1) - s(j, k));
      for (int i = j; i < n; ++i) s(i, j) -= s(i, k) * wk + s(i, k + 1) * wkp1;
    }
    k += 2;
  }
  // Explicit unit L: the stored columns C are L D, so L = C D^{-1} per block.
  if (use == Use::kInertiaOnly) {
    unit_lower_.resize(0, 0);
    return;
  }
  unit_lower_ = Eigen::MatrixXd::Identity(n, n);
  for (size_t block = 0; block < block_start_.size(); ++block) {
    const int start = block_start_[block];
    if (block_size_[block] == 1) {
      const int rest = n - start - 1;
      if (rest > 0) unit_lower_.col(start).tail(rest) = s.col(start).tail(rest) / s(start, start);
    } else {
      const int rest = n - start - 2;
      if (rest <= 0) continue;
      const double a = s(start, start), b = s(start + 1, start), c = s(start + 1, start + 1);
      const double det = a * c - b * b;
      const Eigen::VectorXd first = s.col(start).tail(rest), second = s.col(start + 1).tail(rest);
      unit_lower_.col(start).tail(rest) = (c * first - b * second) / det;
      unit_lower_.col(start + 1).tail(rest) = (a * second - b * first) / det;
    }
  }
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
  if (unit_lower_.rows() != factor_.rows()) {
    throw std::logic_error("BunchKaufman::SolveInPlace: factored with Use::kInertiaOnly");
  }
  const Eigen::MatrixXd& s = factor_;
  // x <- P x.
  for (const auto& [p, q] : swaps_) {
    if (p != q) x.row(p).swap(x.row(q));
  }
  unit_lower_.triangularView<Eigen::UnitLower>().solveInPlace(x);
  for (size_t block = 0; block < block_start_.size(); ++block) {
    const int k = block_start_[block];
    if (block_size_[block] == 1) {
      x.row(k) /= s(k, k);
    } else {
      const double a = s(k, k), b = s(k + 1, k), c = s(k + 1, k + 1);
      const double det = a * c - b * b;
      const Eigen::RowVectorXd first = x.row(k), second = x.row(k + 1);
      x.row(k) = (c * first - b * second) / det;
      x.row(k + 1) = (a * second - b * first) / det;
    }
  }
  unit_lower_.transpose().triangularView<Eigen::UnitUpper>().solveInPlace(x);
  // x <- P^T x.
  for (size_t step = swaps_.size(); step-- > 0;) {
    const auto& [p, q] = swaps_[step];
    if (p != q) x.row(p).swap(x.row(q));
  }
}

}  // namespace platebif
