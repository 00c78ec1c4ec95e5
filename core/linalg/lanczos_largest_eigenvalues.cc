#include "core/linalg/lanczos_largest_eigenvalues.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/linalg/bunch_kaufman.h"
#include "core/linalg/tridiagonal_eigenvalues.h"

namespace platebif {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

// Solves (T - shift I) x = rhs in place for the symmetric tridiagonal T with
// diagonal `diagonal` and off-diagonal `off`, by Gaussian elimination with
// partial pivoting (LAPACK dgtsv). A zero pivot, which a shift equal to an
// eigenvalue of T can produce, is replaced by `tiny` (the inverse iteration's
// usual perturbation, as LAPACK dstein does). `work` holds 3 n scratch values.
void SolveShiftedTridiagonal(const double* diagonal, const double* off, int n, double shift, double tiny, double* b,
                             double* work) {
  double* d = work;            // pivots
  double* du = work + n;       // first super-diagonal of U
  double* du2 = work + 2 * n;  // second super-diagonal of U (from interchanges)
  for (int i = 0; i < n; ++i) {
    d[i] = diagonal[i] - shift;
    du[i] = i + 1 < n ? off[i] : 0.0;
    du2[i] = 0.0;
  }
  const auto nonzero = [tiny](double pivot) { return pivot != 0.0 ? pivot : tiny; };
  for (int i = 0; i + 1 < n; ++i) {
    const double sub = off[i];  // the sub-diagonal entry below d[i], untouched so far
    if (std::abs(d[i]) >= std::abs(sub)) {
      d[i] = nonzero(d[i]);
      const double factor = sub / d[i];
      d[i + 1] -= factor * du[i];
      b[i + 1] -= factor * b[i];
    } else {
      // Rows i and i + 1 interchanged: row i gains a second super-diagonal entry.
      const double factor = d[i] / sub;
      d[i] = sub;
      const double below = d[i + 1];
      d[i + 1] = du[i] - factor * below;
      if (i + 2 < n) {
        du2[i] = du[i + 1];
        du[i + 1] = -factor * du2[i];
      }
      du[i] = below;
      const double upper = b[i];
      b[i] = b[i + 1];
      b[i + 1] = upper - factor * b[i + 1];
    }
  }
  d[n - 1] = nonzero(d[n - 1]);
  b[n - 1] /= d[n - 1];
  if (n > 1) b[n - 2] = (b[n - 2] - du[n - 2] * b[n - 1]) / d[n - 2];
  for (int i = n - 3; i >= 0; --i) b[i] = (b[i] - du[i] * b[i + 1] - du2[i] * b[i + 2]) / d[i];
}

// |last entry| of the unit eigenvector of T for its eigenvalue `value`, by two
// steps of inverse iteration from a fixed vector. `work` holds 4 n values.
double LastEigenvectorEntry(const Eigen::Ref<const Eigen::VectorXd>& diagonal,
                            const Eigen::Ref<const Eigen::VectorXd>& off, double value, double tiny, double* work) {
  const int n = static_cast<int>(diagonal.size());
  double* x = work + 3 * n;
  std::fill_n(x, n, 1.0);
  for (int step = 0; step < 2; ++step) {
    SolveShiftedTridiagonal(diagonal.data(), off.data(), n, value, tiny, x, work);
    double norm = 0.0;
    for (int i = 0; i < n; ++i) norm += x[i] * x[i];
    norm = std::sqrt(norm);
    if (!(norm > 0.0) || !std::isfinite(norm)) return std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) x[i] /= norm;
  }
  return std::abs(x[n - 1]);
}

// A fixed pseudo-random start (reproducible runs; a generic vector has a
// component along every eigenvector): Weyl's sequence frac(i (sqrt 5 - 1) / 2),
// centred, cheaper to make than a seeded generator at this size. `start`
// replaces it when it is usable. Normalized.
void StartVector(const Eigen::VectorXd& start, Eigen::Ref<Eigen::VectorXd> q0) {
  const Eigen::Index n = q0.size();
  if (start.size() == n && start.allFinite() && start.norm() > 0.0) {
    q0 = start;
  } else {
    for (Eigen::Index i = 0; i < n; ++i) {
      const double golden = 0.6180339887498949 * (i + 1);
      q0(i) = golden - std::floor(golden) - 0.5;
    }
  }
  q0.normalize();
}

// tau: halfway between the count-th largest Ritz value of T_m and the next
// (ritz ascending); the Kato-Temple gap of the last wanted value and the
// certification shift.
double ShiftBelowWanted(const Eigen::VectorXd& ritz, int m, int count) {
  return 0.5 * (ritz(m - count) + ritz(m - count - 1));
}

// The stopping test of the header: Kato-Temple errors of the `count` largest
// Ritz values of T_m (diagonal alpha, off-diagonal beta, m >= count + 1, ritz
// ascending) below tolerance times the largest. beta_m is the last Lanczos
// residual norm. `work` holds 4 m values.
bool WantedRitzValuesConverged(const Eigen::Ref<const Eigen::VectorXd>& diagonal,
                               const Eigen::Ref<const Eigen::VectorXd>& off, double beta_m, const Eigen::VectorXd& ritz,
                               int count, double tolerance, double scale, double* work) {
  const int m = static_cast<int>(diagonal.size());
  // ritz ascending: the wanted ones are ritz(m - count .. m - 1).
  const double largest = std::abs(ritz(m - 1));
  const double tiny = kEpsilon * std::max(largest, scale);
  Eigen::VectorXd residual(count);
  for (int i = 0; i < count; ++i) {
    residual(i) = beta_m * LastEigenvectorEntry(diagonal, off, ritz(m - count + i), tiny, work);
  }
  // Kato-Temple with the neighbours' intervals; below the last wanted
  // value, the certification shift tau (checked by the inertia afterwards).
  const double tau = ShiftBelowWanted(ritz, m, count);
  bool converged = true;
  for (int i = 0; i < count && converged; ++i) {
    const double value = ritz(m - count + i);
    const double below = i == 0 ? tau : ritz(m - count + i - 1) + residual(i - 1);
    const double above =
        i + 1 < count ? ritz(m - count + i + 1) - residual(i + 1) : std::numeric_limits<double>::infinity();
    const double gap = std::min(value - below, above - value);
    const double error = gap > 0.0 ? std::min(residual(i), residual(i) * residual(i) / gap) : residual(i);
    converged = error <= tolerance * largest;
  }
  return converged;
}

// The certification of the header: the inertia of A - tau I counts exactly
// `count` eigenvalues above tau. Empty on success, else the reason. `a` is
// overwritten.
std::string CertificationFailure(Eigen::MatrixXd* a, const Eigen::VectorXd& ritz, int m, int count) {
  const double tau = ShiftBelowWanted(ritz, m, count);
  if (!(tau < ritz(m - count)) || !(tau > ritz(m - count - 1))) {
    return "the wanted values are not separated from the next Ritz value";
  }
  a->diagonal().array() -= tau;
  const BunchKaufman inertia(*a, BunchKaufman::Use::kInertiaOnly);
  if (inertia.Positive() != count || inertia.Zero() != 0) {
    return "inertia above tau counts " + std::to_string(inertia.Positive()) + ", not " + std::to_string(count);
  }
  return "";
}

LargestEigenvalues Interrupted(LargestEigenvalues result) {
  result.status = RunStatus::kInterrupted;
  result.message = kInterruptedMessage;
  return result;
}

}  // namespace

LargestEigenvalues ComputeLargestEigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, int count,
                                             double tolerance, const Eigen::VectorXd& start,
                                             const InterruptPoll& interrupt_requested) {
  LargestEigenvalues result;
  const int n = static_cast<int>(symmetric.rows());
  if (symmetric.cols() != n || count < 1 || count >= n) {
    result.message = "count outside [1, n - 1] or not square";
    return result;
  }
  // The full symmetric matrix from the lower triangle: plain matrix-vector
  // products (faster than Eigen's selfadjoint ones at these sizes).
  Eigen::MatrixXd a = symmetric.selfadjointView<Eigen::Lower>();
  if (!a.allFinite()) {
    result.message = "non-finite entries";
    return result;
  }
  Eigen::MatrixXd q(n, n + 1);
  StartVector(start, q.col(0));
  Eigen::VectorXd alpha(n), beta(n);
  Eigen::VectorXd w(n), coefficients;
  Eigen::VectorXd ritz;
  const double scale = a.cwiseAbs().maxCoeff();
  std::vector<double> work(4 * n);
  if (!(scale > 0.0)) {
    result.message = "zero matrix";
    return result;
  }
  // A check costs a QL iteration on T_m (3-4 us at m = 12, as much as the
  // dozen steps themselves), so the first comes at m = 2 count + 2, where the
  // plate's pencils have always converged (measured: n = 16-40, p from 0 to
  // past p_c), then every second step.
  int next_check = std::min(n, 2 * count + 2);
  bool converged = false;
  for (int j = 0; j < n && !converged; ++j) {
    if (StopRequested(interrupt_requested)) return Interrupted(std::move(result));
    w.noalias() = a * q.col(j);
    alpha(j) = q.col(j).dot(w);
    // Full reorthogonalization, twice ("twice is enough", Parlett ch. 6.9):
    // the three-term recurrence alone loses orthogonality as Ritz values converge.
    for (int pass = 0; pass < 2; ++pass) {
      coefficients.noalias() = q.leftCols(j + 1).transpose() * w;
      w.noalias() -= q.leftCols(j + 1) * coefficients;
    }
    beta(j) = w.norm();
    const int m = j + 1;
    result.steps = m;
    const bool exhausted = m == n || beta(j) <= kEpsilon * scale;
    if (m < next_check && !exhausted) {
      q.col(j + 1) = w / beta(j);
      continue;
    }
    next_check = m + 2;
    if (!ComputeTridiagonalEigenvalues(alpha.head(m), beta.head(m - 1), &ritz)) {
      result.message = "the QL iteration on the Lanczos tridiagonal did not converge";
      return result;
    }
    // m == n: the Krylov space is the whole space, T_n is similar to A.
    if (m == n) break;
    converged = m >= count + 1 && WantedRitzValuesConverged(alpha.head(m), beta.head(m - 1), beta(j), ritz, count,
                                                            tolerance, scale, work.data());
    if (!converged && exhausted) {
      result.message = "the Krylov space was exhausted before the wanted values converged";
      return result;
    }
    if (!converged) q.col(j + 1) = w / beta(j);
  }
  if (StopRequested(interrupt_requested)) return Interrupted(std::move(result));
  // The Lanczos vectors are done with A: the certification shifts it.
  result.message = CertificationFailure(&a, ritz, result.steps, count);
  if (!result.message.empty()) return result;
  result.eigenvalues = ritz.segment(result.steps - count, count);
  result.success = true;
  result.status = RunStatus::kCompleted;
  result.message = "ok";
  return result;
}

}  // namespace platebif
