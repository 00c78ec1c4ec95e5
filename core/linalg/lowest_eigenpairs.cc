#include "core/linalg/lowest_eigenpairs.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/linalg/bunch_kaufman.h"

namespace platebif {

namespace {

// Start block: the previous basis, padded with seeded random columns (a fixed
// seed keeps runs reproducible).
Eigen::MatrixXd StartBlock(const Eigen::MatrixXd& start, int n, int b) {
  Eigen::MatrixXd x(n, b);
  int from_start = 0;
  if (start.rows() == n) {
    from_start = std::min<int>(b, static_cast<int>(start.cols()));
    x.leftCols(from_start) = start.leftCols(from_start);
  }
  if (from_start < b) {
    std::mt19937 generator(12345);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (int j = from_start; j < b; ++j) {
      for (int i = 0; i < n; ++i) x(i, j) = uniform(generator);
    }
  }
  return x;
}

// One step of subspace iteration with Rayleigh-Ritz: W = K^{-1} M X, then the
// projected pencil (W^T K W, W^T M W) gives the Ritz values theta and the new
// block X = W Y (with M X kept beside it). An empty string on success.
std::string SubspaceIterationStep(const BunchKaufman& factorization, const Eigen::Ref<const Eigen::MatrixXd>& mass,
                                  Eigen::MatrixXd* x, Eigen::MatrixXd* mx, Eigen::MatrixXd* w, Eigen::MatrixXd* mw,
                                  Eigen::VectorXd* theta, TriangularSolveBuffers* solve_buffers) {
  *w = *mx;
  factorization.SolveInPlace(*w, solve_buffers);  // W = K^{-1} M X
  mw->noalias() = mass.selfadjointView<Eigen::Lower>() * *w;
  Eigen::MatrixXd a = w->transpose() * *mx;  // = W^T K W
  Eigen::MatrixXd bb = w->transpose() * *mw;
  a = 0.5 * (a + a.transpose()).eval();
  bb = 0.5 * (bb + bb.transpose()).eval();
  // Diagonal scaling: near a zero mu one column of W is huge.
  const Eigen::VectorXd scale = bb.diagonal().cwiseSqrt().cwiseInverse();
  if (!scale.allFinite()) return "Rayleigh-Ritz: a block column vanished";
  a = scale.asDiagonal() * a * scale.asDiagonal();
  bb = scale.asDiagonal() * bb * scale.asDiagonal();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(a, bb,
                                                                       Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (ritz.info() != Eigen::Success || !ritz.eigenvalues().allFinite()) {
    return "Rayleigh-Ritz: the projected pencil could not be solved";
  }
  *theta = ritz.eigenvalues();
  const Eigen::MatrixXd y = scale.asDiagonal() * ritz.eigenvectors();
  x->noalias() = *w * y;
  mx->noalias() = *mw * y;
  return "";
}

// Certification; an empty string when it holds. Ritz values are upper bounds,
// theta_j >= mu_j: a missed negative mu shows as fewer negative Ritz values
// than negative pivots. Then tau between the last wanted and the next Ritz
// value: exactly `wanted` eigenvalues below it means none was missed below the
// wanted ones.
std::string CertifyRitzValues(const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                              const Eigen::Ref<const Eigen::MatrixXd>& mass, const Eigen::VectorXd& theta, int wanted,
                              int negative_count, LowestEigenpairsWorkspace* workspace) {
  const int negative_ritz = static_cast<int>((theta.array() < 0.0).count());
  if (negative_ritz != negative_count) return "Ritz values miss a negative eigenvalue";
  const double tau = theta(wanted - 1) + 0.3 * (theta(wanted) - theta(wanted - 1));
  workspace->shifted = stiffness - tau * mass;
  BunchKaufman& at_tau = workspace->at_shift;
  at_tau.Compute(workspace->shifted, BunchKaufman::Use::kInertiaOnly);
  if (at_tau.Negative() != wanted) {
    return "inertia at tau = " + std::to_string(tau) + " counts " + std::to_string(at_tau.Negative()) +
           " eigenvalues below it, not " + std::to_string(wanted);
  }
  return "";
}

LowestEigenpairs Interrupted(LowestEigenpairs result) {
  result.status = RunStatus::kInterrupted;
  result.message = kInterruptedMessage;
  return result;
}

}  // namespace

LowestEigenpairs ComputeLowestEigenpairs(const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                                         const Eigen::Ref<const Eigen::MatrixXd>& mass, int count,
                                         const Eigen::MatrixXd& start, const LowestEigenpairsOptions& options,
                                         const BunchKaufman* factored, LowestEigenpairsWorkspace* workspace) {
  LowestEigenpairsWorkspace own_workspace;
  if (workspace == nullptr) workspace = &own_workspace;
  LowestEigenpairs result;
  const int n = static_cast<int>(stiffness.rows());
  if (count < 1 || mass.rows() != n || mass.cols() != n || stiffness.cols() != n) {
    result.message = "ComputeLowestEigenpairs: bad shapes or count";
    return result;
  }
  if (n < options.min_size) {
    // Refused at every point of a small system: no formatting on this path.
    result.message = "n below min_size: the dense solve is faster";
    return result;
  }
  // Shift 0: the factorization that counts the negative mu is also the
  // shift-invert operator.
  const bool use_factored = factored != nullptr && factored->Size() == n;
  if (!use_factored) workspace->factorization.Compute(stiffness);
  const BunchKaufman& factorization = use_factored ? *factored : workspace->factorization;
  result.negative_count = factorization.Negative();
  if (!(factorization.SmallestPivotMagnitude() > 0.0) || !std::isfinite(factorization.SmallestPivotMagnitude())) {
    result.message = "K is singular (or not finite) in floating point";
    return result;
  }
  const int wanted = std::min(n, std::max(count, result.negative_count + 2));
  const int b = wanted + std::max(options.guard_vectors, 1);
  if (2 * b > n) {
    result.message = "block of " + std::to_string(b) + " too large for n = " + std::to_string(n);
    return result;
  }

  Eigen::MatrixXd x = StartBlock(start, n, b);
  Eigen::MatrixXd mx = mass.selfadjointView<Eigen::Lower>() * x;
  Eigen::MatrixXd w(n, b), mw(n, b);
  Eigen::VectorXd theta, previous;
  bool converged = false;
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    if (StopRequested(options.interrupt_requested)) return Interrupted(std::move(result));
    result.iterations = iteration;
    result.message = SubspaceIterationStep(factorization, mass, &x, &mx, &w, &mw, &theta, &workspace->solve_buffers);
    if (!result.message.empty()) return result;
    if (iteration >= 2) {
      const double size = theta.head(wanted).cwiseAbs().maxCoeff();
      const double change = (theta.head(wanted) - previous.head(wanted)).cwiseAbs().maxCoeff();
      if (change <= options.tolerance * size) {
        converged = true;
        break;
      }
    }
    previous = theta;
  }
  if (!converged) {
    result.message = "no convergence in " + std::to_string(options.max_iterations) + " iterations";
    return result;
  }
  if (StopRequested(options.interrupt_requested)) return Interrupted(std::move(result));
  result.message = CertifyRitzValues(stiffness, mass, theta, wanted, result.negative_count, workspace);
  if (!result.message.empty()) return result;
  result.eigenvalues = theta.head(wanted);
  result.basis = std::move(x);
  result.success = true;
  result.status = RunStatus::kCompleted;
  result.message = "ok";
  return result;
}

}  // namespace platebif
