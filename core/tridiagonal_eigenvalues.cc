#include "core/tridiagonal_eigenvalues.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace platebif {

namespace {

// Eigenvalues of the tridiagonal (d, e) above x: positive pivots of the
// LDL^T factorization of T - x I (Sylvester), with an exact zero pivot
// replaced by a tiny negative one as in LAPACK's dstebz.
Eigen::Index CountAbove(const Eigen::Ref<const Eigen::VectorXd>& d, const Eigen::Ref<const Eigen::VectorXd>& e,
                        double x, double tiny_pivot) {
  Eigen::Index above = 0;
  double pivot = 1.0;
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    pivot = (d(i) - x) - (i > 0 ? e(i - 1) * e(i - 1) / pivot : 0.0);
    if (pivot == 0.0) pivot = -tiny_pivot;
    if (pivot > 0.0) ++above;
  }
  return above;
}

}  // namespace

bool ComputeTridiagonalEigenvalues(const Eigen::Ref<const Eigen::VectorXd>& diagonal,
                                   const Eigen::Ref<const Eigen::VectorXd>& sub_diagonal,
                                   Eigen::VectorXd* eigenvalues, int largest_wanted) {
  const Eigen::Index n = diagonal.size();
  if (n > 0 && sub_diagonal.size() != n - 1) {
    throw std::invalid_argument("ComputeTridiagonalEigenvalues: " + std::to_string(n) +
                                " diagonal and " + std::to_string(sub_diagonal.size()) +
                                " sub-diagonal entries. Violated: sub-diagonal has n - 1");
  }
  Eigen::VectorXd& d = *eigenvalues;
  d = diagonal;
  if (n <= 1) return true;
  // e2(i) = e_i^2 couples d(i) and d(i + 1); e2(n - 1) = 0 stops every search.
  Eigen::VectorXd e2(n);
  e2.head(n - 1) = sub_diagonal.cwiseAbs2();
  e2(n - 1) = 0.0;
  constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
  // ||T||_inf of the input, for the certification margin of a partial solve.
  double matrix_norm = 0.0;
  if (largest_wanted > 0 && largest_wanted < n) {
    for (Eigen::Index i = 0; i < n; ++i) {
      matrix_norm = std::max(matrix_norm, std::abs(diagonal(i)) + (i > 0 ? std::abs(sub_diagonal(i - 1)) : 0.0) +
                                              (i + 1 < n ? std::abs(sub_diagonal(i)) : 0.0));
    }
  }
  constexpr int kMaxIterations = 30;  // per eigenvalue, as EISPACK
  double shift_sum = 0.0;             // f: the accumulated origin shift
  double norm_estimate = 0.0;         // t: the largest |d(l)| + |e(l)| met so far
  double tiny = 0.0;                  // b = eps t: the deflation tolerance for e
  double tiny_squared = 0.0;          // c = b^2: for the squared e
  for (Eigen::Index l = 0; l < n; ++l) {
    const double h_bound = std::abs(d(l)) + std::sqrt(e2(l));
    if (norm_estimate <= h_bound) {
      norm_estimate = h_bound;
      tiny = kEpsilon * norm_estimate;
      tiny_squared = tiny * tiny;
    }
    // The first negligible squared sub-diagonal entry at or below l.
    Eigen::Index m = l;
    while (e2(m) > tiny_squared) ++m;
    if (m != l) {
      for (int iteration = 0;; ++iteration) {
        if (iteration == kMaxIterations) return false;
        // Wilkinson-type shift from the leading 2 x 2 block.
        double s = std::sqrt(e2(l));
        double g = d(l);
        double p = (d(l + 1) - g) / (2.0 * s);
        double r = std::hypot(p, 1.0);
        d(l) = s / (p + std::copysign(r, p));
        double h = g - d(l);
        for (Eigen::Index i = l + 1; i < n; ++i) d(i) -= h;
        shift_sum += h;
        // Rational QL sweep from m - 1 up to l.
        g = d(m);
        if (g == 0.0) g = tiny;
        h = g;
        s = 0.0;
        for (Eigen::Index i = m - 1; i >= l; --i) {
          p = g * h;
          r = p + e2(i);
          e2(i + 1) = s * r;
          s = e2(i) / r;
          d(i + 1) = h + s * (h + d(i));
          g = d(i) - e2(i) / g;
          if (g == 0.0) g = tiny;
          h = g * p / r;
        }
        e2(l) = s * g;
        d(l) = h;
        // Converged when the new e(l)^2 is negligible (guarding underflow).
        if (h == 0.0 || std::abs(e2(l)) <= std::abs(tiny_squared / h)) break;
        e2(l) *= h;
        if (e2(l) == 0.0) break;
      }
    }
    // Insert the converged eigenvalue into the ascending d(0..l - 1).
    const double value = d(l) + shift_sum;
    Eigen::Index i = l;
    while (i > 0 && value < d(i - 1)) {
      d(i) = d(i - 1);
      --i;
    }
    d(i) = value;
    // d(0..l) are converged and ascending; the rest are still being iterated.
    if (largest_wanted > 0 && largest_wanted < n && l + 1 >= largest_wanted && l + 1 < n) {
      // Margin: the QL backward error, a few eps ||T|| per sweep (l + 1 sweeps so far, 8x room).
      const double margin = 8.0 * kEpsilon * static_cast<double>(l + 1) * matrix_norm;
      if (CountAbove(diagonal, sub_diagonal, d(0) - margin, kEpsilon * matrix_norm) == l + 1 &&
          std::isfinite(d(0))) {
        const Eigen::VectorXd largest = d.segment(l + 1 - largest_wanted, largest_wanted);
        d = largest;
        return d.allFinite();
      }
    }
  }
  if (largest_wanted > 0 && largest_wanted < n) {
    const Eigen::VectorXd largest = d.tail(largest_wanted);
    d = largest;
  }
  return d.allFinite();
}

}  // namespace platebif
