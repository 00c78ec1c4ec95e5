#include "core/symmetric_inertia.h"

#include <algorithm>
#include <cmath>
#include <sstream>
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
// columns include the pivot column when the partner of a 2x2 pivot moves.
void SymmetricSwapLower(int p, int q, Eigen::MatrixXd* s) {
  if (p == q) return;
  Eigen::MatrixXd& m = *s;
  const int n = static_cast<int>(m.rows());
  for (int j = 0; j < p; ++j) std::swap(m(p, j), m(q, j));
  std::swap(m(p, p), m(q, q));
  for (int i = q + 1; i < n; ++i) std::swap(m(i, p), m(i, q));
  for (int j = p + 1; j < q; ++j) std::swap(m(j, p), m(q, j));
}

void Classify(double pivot, double zero_threshold, Inertia* inertia) {
  if (std::abs(pivot) <= zero_threshold) {
    ++inertia->zero;
  } else if (pivot < 0.0) {
    ++inertia->negative;
  } else {
    ++inertia->positive;
  }
}

}  // namespace

std::string Inertia::ToString() const {
  std::ostringstream out;
  out << "Inertia(negative = " << negative << ", zero = " << zero << ", positive = " << positive
      << ")";
  return out.str();
}

bool operator==(const Inertia& a, const Inertia& b) {
  return a.negative == b.negative && a.zero == b.zero && a.positive == b.positive;
}

bool operator!=(const Inertia& a, const Inertia& b) { return !(a == b); }

Inertia ComputeInertia(const Eigen::Ref<const Eigen::MatrixXd>& symmetric_matrix,
                       double relative_zero_tolerance) {
  if (symmetric_matrix.rows() != symmetric_matrix.cols()) {
    throw std::invalid_argument("ComputeInertia: matrix is " +
                                std::to_string(symmetric_matrix.rows()) + " x " +
                                std::to_string(symmetric_matrix.cols()) +
                                ". Violated: rows == cols");
  }
  if (!(relative_zero_tolerance >= 0.0) || !std::isfinite(relative_zero_tolerance)) {
    std::ostringstream message;
    message << "ComputeInertia: relative_zero_tolerance = " << relative_zero_tolerance
            << ". Violated: 0 <= relative_zero_tolerance < inf";
    throw std::invalid_argument(message.str());
  }
  const int n = static_cast<int>(symmetric_matrix.rows());
  Eigen::MatrixXd s = symmetric_matrix;

  double max_abs = 0.0;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      if (!std::isfinite(s(i, j))) {
        throw std::invalid_argument("ComputeInertia: entry (" + std::to_string(i) + ", " +
                                    std::to_string(j) + ") is not finite. Violated: all "
                                    "entries of the lower triangle finite");
      }
      max_abs = std::max(max_abs, std::abs(s(i, j)));
    }
  }
  const double zero_threshold = relative_zero_tolerance * max_abs;

  Inertia inertia;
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
    if (lambda > 0.0 && abs_akk < kBunchKaufmanAlpha * lambda) {
      // sigma = max off-diagonal magnitude in row/column r of the active block.
      double sigma = 0.0;
      for (int j = k; j < r; ++j) sigma = std::max(sigma, std::abs(s(r, j)));
      for (int i = r + 1; i < n; ++i) sigma = std::max(sigma, std::abs(s(i, r)));
      if (abs_akk * sigma >= kBunchKaufmanAlpha * lambda * lambda) {
        // a_kk is large enough relative to the growth it would cause: keep it.
      } else if (std::abs(s(r, r)) >= kBunchKaufmanAlpha * sigma) {
        SymmetricSwapLower(k, r, &s);
      } else {
        SymmetricSwapLower(k + 1, r, &s);
        two_by_two = true;
      }
    }

    if (!two_by_two) {
      const double d = s(k, k);
      Classify(d, zero_threshold, &inertia);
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
    Classify(large, zero_threshold, &inertia);
    Classify(small, zero_threshold, &inertia);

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
  return inertia;
}

}  // namespace platebif
