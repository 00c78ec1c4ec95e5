#include "core/linalg/generalized_eigen.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/linalg/lanczos_largest_eigenvalues.h"
#include "core/linalg/tridiagonal_eigenvalues.h"

namespace platebif {

namespace {

// The workspace's n x n blocks (its MatrixArena's slots).
enum Slot { kStiffnessFactor = 0, kFactor = 1, kShifted = 2, kReduced = 3 };

// A Cholesky factorization made in place in the workspace's storage
// (Eigen::LLT over a Ref): the same algorithm as Eigen::LLT<MatrixXd>, on a
// copy of the matrix in a block kept across calls and sizes.
using InPlaceLlt = Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>>;

InPlaceLlt FactorInto(const Eigen::Ref<const Eigen::MatrixXd>& matrix, Slot slot,
                      GeneralizedEigenWorkspace* workspace) {
  Eigen::Map<Eigen::MatrixXd> storage = workspace->matrices.Matrix(slot, matrix.rows(), matrix.cols());
  storage = matrix;
  return InPlaceLlt(storage);
}

// The workspace's kept blocking of an n x n triangular solve (the blocking
// Eigen's solveInPlace makes for an n x n triangle and right-hand side).
TriangularSolveBuffers::Blocking& SolveBlocking(Eigen::Index n, GeneralizedEigenWorkspace* workspace) {
  return workspace->solve_buffers.For(n, n, n);
}

// C = L^{-1} C L^{-T} in place, L = cholesky.matrixL() (n x n, C n x n): what
// matrixL().solveInPlace(C) and matrixU().solveInPlace<OnTheRight>(C) do, by
// the kernel they call (Eigen 3.4's triangular_solve_matrix, Eigen/src/Core/
// products/TriangularSolverMatrix.h) with the workspace's buffers.
void ReduceInPlace(const InPlaceLlt& cholesky, Eigen::Ref<Eigen::MatrixXd> reduced,
                   GeneralizedEigenWorkspace* workspace) {
  const Eigen::Index n = reduced.rows();
  if (n == 0) return;
  auto& blocking = SolveBlocking(n, workspace);
  const Eigen::Ref<Eigen::MatrixXd>& l = cholesky.matrixLLT();
  // matrixL(): the lower triangle, column-major, solved from the left.
  Eigen::internal::triangular_solve_matrix<double, Eigen::Index, Eigen::OnTheLeft, Eigen::Lower, false, Eigen::ColMajor,
                                           Eigen::ColMajor, 1>::run(n, n, l.data(), l.outerStride(), reduced.data(), 1,
                                                                    reduced.outerStride(), blocking);
  // matrixU() = L^T: the same storage read row-major as an upper triangle, from the right.
  Eigen::internal::triangular_solve_matrix<double, Eigen::Index, Eigen::OnTheRight, Eigen::Upper, false,
                                           Eigen::RowMajor, Eigen::ColMajor, 1>::run(n, n, l.data(), l.outerStride(),
                                                                                     reduced.data(), 1,
                                                                                     reduced.outerStride(), blocking);
}

// W = L^{-T} W in place: what matrixU().solve(W) computes, by the same kernel,
// with the workspace's buffers.
void BackSolveInPlace(const InPlaceLlt& cholesky, Eigen::Ref<Eigen::MatrixXd> vectors,
                      GeneralizedEigenWorkspace* workspace) {
  const Eigen::Index n = vectors.rows();
  if (n == 0) return;
  const Eigen::Ref<Eigen::MatrixXd>& l = cholesky.matrixLLT();
  Eigen::internal::triangular_solve_matrix<double, Eigen::Index, Eigen::OnTheLeft, Eigen::Upper, false, Eigen::RowMajor,
                                           Eigen::ColMajor, 1>::run(n, vectors.cols(), l.data(), l.outerStride(),
                                                                    vectors.data(), 1, vectors.outerStride(),
                                                                    SolveBlocking(n, workspace));
}

// The eigenvalues (ascending) and, in place of `matrix`, the eigenvectors of
// the symmetric `matrix` (its lower triangle): the steps of
// Eigen::SelfAdjointEigenSolver::compute (Eigen 3.4, SelfAdjointEigenSolver.h:
// scaling to unit largest entry, Householder tridiagonalization, implicit
// symmetric QR with the vectors), on the workspace's storage instead of the
// solver object's own. False if the iteration fails.
bool EigenvectorsInPlace(Eigen::Ref<Eigen::MatrixXd> matrix, Eigen::VectorXd* eigenvalues,
                         GeneralizedEigenWorkspace* workspace) {
  const Eigen::Index n = matrix.rows();
  eigenvalues->resize(n);
  if (n == 1) {
    (*eigenvalues)(0) = matrix(0, 0);
    matrix.setOnes();
    return true;
  }
  matrix.triangularView<Eigen::StrictlyUpper>().setZero();
  double scale = matrix.cwiseAbs().maxCoeff();
  if (scale == 0.0) scale = 1.0;
  matrix.triangularView<Eigen::Lower>() /= scale;
  workspace->sub_diagonal.resize(n - 1);
  workspace->householder.resize(n - 1);
  // Eigen's tridiagonalization_inplace_selector, step by step (its own needs a plain matrix type).
  Eigen::internal::tridiagonalization_inplace(matrix, workspace->householder);
  *eigenvalues = matrix.diagonal();
  workspace->sub_diagonal = matrix.diagonal<-1>();
  matrix = Eigen::HouseholderSequence<Eigen::Ref<Eigen::MatrixXd>, Eigen::VectorXd>(matrix, workspace->householder)
               .setLength(n - 1)
               .setShift(1);
  const Eigen::ComputationInfo info = Eigen::internal::computeFromTridiagonal_impl(
      *eigenvalues, workspace->sub_diagonal, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>::m_maxIterations, true,
      matrix);
  *eigenvalues *= scale;
  return info == Eigen::Success;
}

// Relative size below which mu counts as zero, i.e. lambda = -1/mu as infinite:
// a few hundred ulps of the largest |mu|, well above the rounding noise of the
// reduction yet far below any physically meaningful load ratio.
constexpr double kInfiniteLoadRelativeTolerance = 1e-13;

void CheckShapes(const char* function, const char* first_name, const Eigen::Ref<const Eigen::MatrixXd>& first,
                 const char* second_name, const Eigen::Ref<const Eigen::MatrixXd>& second) {
  const auto shape = [](const Eigen::Ref<const Eigen::MatrixXd>& m) {
    return std::to_string(m.rows()) + " x " + std::to_string(m.cols());
  };
  if (first.rows() != first.cols() || second.rows() != second.cols() || first.rows() != second.rows()) {
    throw std::invalid_argument(std::string(function) + ": " + first_name + " is " + shape(first) + ", " + second_name +
                                " is " + shape(second) + ". Violated: both square of the same size");
  }
}

bool LowerTriangleFinite(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = j; i < m.rows(); ++i) {
      if (!std::isfinite(m(i, j))) return false;
    }
  }
  return true;
}

void FixSigns(Eigen::MatrixXd* vectors) {
  for (Eigen::Index j = 0; j < vectors->cols(); ++j) {
    Eigen::Index largest = 0;
    vectors->col(j).cwiseAbs().maxCoeff(&largest);
    if ((*vectors)(largest, j) < 0.0) vectors->col(j) *= -1.0;
  }
}

// S v = mu B v with B = L L^T already factored: the reduction
// C = L^{-1} S L^{-T} of GeneralizedSelfAdjointEigenSolver without its second
// Cholesky factorization. Eigenvalues only: Householder tridiagonalization and
// the rational QL iteration, 2-3x faster than Eigen's QR on the tridiagonal
// (core/linalg/tridiagonal_eigenvalues.h), on C scaled to unit largest entry (as
// SelfAdjointEigenSolver scales) against over- and underflow in the squared
// off-diagonal. With vectors: SelfAdjointEigenSolver on C, and v = L^{-T} w,
// B-orthonormal. False (with *failure set) if the iteration fails.
// largest_count > 0 (eigenvalues only): only the largest_count largest are
// wanted, and ComputeLargestEigenvalues gives them where it certifies them and
// the block is small beside n (below, the whole spectrum is as cheap).
// An interrupt_requested that says stop before the QR iteration gives false
// with result->status = RunStatus::kInterrupted.
bool ReducedPencil(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, const InPlaceLlt& cholesky, bool compute_vectors,
                   SymmetricEigenResult* result, std::string* failure, int largest_count,
                   const InterruptPoll& interrupt_requested, GeneralizedEigenWorkspace* workspace) {
  const Eigen::Index n = symmetric.rows();
  Eigen::Map<Eigen::MatrixXd> reduced = workspace->matrices.Matrix(kReduced, n, n);
  reduced = symmetric.selfadjointView<Eigen::Lower>();
  ReduceInPlace(cholesky, reduced, workspace);
  if (StopRequested(interrupt_requested)) {
    result->status = RunStatus::kInterrupted;
    *failure = kInterruptedMessage;
    return false;
  }
  if (compute_vectors) {
    if (!EigenvectorsInPlace(reduced, &result->eigenvalues, workspace)) {
      *failure = "the symmetric QR iteration did not converge";
      return false;
    }
    BackSolveInPlace(cholesky, reduced, workspace);
    result->eigenvectors = reduced;
    return true;
  }
  const double scale = reduced.cwiseAbs().maxCoeff();
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    result->eigenvalues = Eigen::VectorXd::Zero(reduced.rows());
    if (scale != 0.0) *failure = "the reduced matrix has non-finite entries";
    return scale == 0.0;
  }
  reduced /= scale;
  // Lanczos pays from 2 (2 count + 2) <= n (its first check comes at step
  // 2 count + 2; measured against tridiagonalization + QL, count = 5: 11 vs
  // 20 us at n = 32, 9.3 vs 12 us at n = 24, 8 vs 6 us at n = 16).
  if (largest_count > 0 && 4 * largest_count + 4 <= reduced.rows()) {
    const LargestEigenvalues largest = ComputeLargestEigenvalues(
        reduced, largest_count, 4.0 * std::numeric_limits<double>::epsilon(), Eigen::VectorXd(), interrupt_requested);
    if (largest.status == RunStatus::kInterrupted) {
      result->status = RunStatus::kInterrupted;
      *failure = kInterruptedMessage;
      return false;
    }
    if (largest.success) {
      result->eigenvalues = largest.eigenvalues * scale;
      return true;
    }
  }
  // Tridiagonalized in place (what Eigen::Tridiagonalization does to its own copy).
  workspace->householder.resize(n - 1);
  Eigen::internal::tridiagonalization_inplace(reduced, workspace->householder);
  if (!ComputeTridiagonalEigenvalues(reduced.diagonal(), reduced.diagonal<-1>(), &result->eigenvalues)) {
    *failure = "the rational QL iteration did not converge";
    return false;
  }
  result->eigenvalues *= scale;
  return true;
}

// Shared by both public functions, which differ only in how mu is mapped.
// `definite_name` names the matrix that must be positive definite in messages.
// `factored`, if given, is the Cholesky factorization of `definite` (saves
// factoring it again). `workspace` holds the scratch (not null).
SymmetricEigenResult SolveDefinitePencil(const Eigen::Ref<const Eigen::MatrixXd>& symmetric,
                                         const Eigen::Ref<const Eigen::MatrixXd>& definite, bool compute_vectors,
                                         const std::string& function, const std::string& symmetric_name,
                                         const std::string& definite_name, GeneralizedEigenWorkspace* workspace,
                                         const InPlaceLlt* factored = nullptr, int largest_count = 0,
                                         const InterruptPoll& interrupt_requested = {}) {
  SymmetricEigenResult result;
  if (StopRequested(interrupt_requested)) {
    result.status = RunStatus::kInterrupted;
    result.message = kInterruptedMessage;
    return result;
  }
  if (!LowerTriangleFinite(symmetric) || !LowerTriangleFinite(definite)) {
    result.message =
        function + ": " + symmetric_name + " or " + definite_name + " has a non-finite entry in its lower triangle";
    return result;
  }
  const Eigen::Index n = symmetric.rows();
  if (n == 0) {
    result.eigenvalues.resize(0);
    if (compute_vectors) result.eigenvectors.resize(0, 0);
    result.success = true;
    result.status = RunStatus::kCompleted;
    result.status = RunStatus::kCompleted;
    result.message = "ok";
    return result;
  }
  // The one Cholesky factorization of the definite side: it decides
  // definiteness (a failure is reported, not turned into garbage as
  // GeneralizedSelfAdjointEigenSolver would) and is the reduction's factor.
  std::optional<InPlaceLlt> own;
  if (factored == nullptr) own.emplace(FactorInto(definite, kFactor, workspace));
  const InPlaceLlt& cholesky = factored != nullptr ? *factored : *own;
  if (cholesky.info() != Eigen::Success) {
    result.message =
        function + ": Cholesky factorization of " + definite_name + " failed: it is not symmetric positive definite";
    return result;
  }
  std::string failure;
  if (!ReducedPencil(symmetric, cholesky, compute_vectors, &result, &failure, largest_count, interrupt_requested,
                     workspace)) {
    result.eigenvalues.resize(0);
    result.eigenvectors.resize(0, 0);
    result.message = result.status == RunStatus::kInterrupted ? failure : function + ": " + failure;
    return result;
  }
  if (!result.eigenvalues.allFinite() || (compute_vectors && !result.eigenvectors.allFinite())) {
    result.eigenvalues.resize(0);
    result.eigenvectors.resize(0, 0);
    result.message = function + ": non-finite eigenpairs; " + definite_name + " is too close to singular";
    return result;
  }
  result.success = true;
  result.status = RunStatus::kCompleted;
  result.message = "ok";
  return result;
}

// mu = 1 / sigma - s from the reversed pencil M v = sigma (K + s M) v; the
// vectors are reordered and scaled in the reversed result's own storage.
SymmetricEigenResult FromReversedPencil(SymmetricEigenResult reversed, double shift, bool compute_vectors) {
  const Eigen::Index n = reversed.eigenvalues.size();
  SymmetricEigenResult result;
  result.eigenvalues.resize(n);
  if (compute_vectors) {
    result.eigenvectors = std::move(reversed.eigenvectors);
    for (Eigen::Index j = 0; j < n / 2; ++j) result.eigenvectors.col(j).swap(result.eigenvectors.col(n - 1 - j));
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    // Largest sigma = lowest mu; v^T M v = sigma for a (K + sM)-orthonormal v.
    const double sigma = reversed.eigenvalues(n - 1 - j);
    result.eigenvalues(j) = 1.0 / sigma - shift;
    if (compute_vectors) result.eigenvectors.col(j) /= std::sqrt(sigma);
  }
  if (compute_vectors) FixSigns(&result.eigenvectors);
  result.success = true;
  result.status = RunStatus::kCompleted;
  result.message = "ok";
  return result;
}

}  // namespace

SymmetricEigenResult SolveGeneralizedSymmetric(const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                                               const Eigen::Ref<const Eigen::MatrixXd>& mass, bool compute_vectors,
                                               double lowest_estimate, int lowest_count,
                                               const InterruptPoll& interrupt_requested,
                                               GeneralizedEigenWorkspace* workspace) {
  CheckShapes("SolveGeneralizedSymmetric", "stiffness", stiffness, "mass", mass);
  GeneralizedEigenWorkspace own_workspace;
  if (workspace == nullptr) workspace = &own_workspace;
  // The lowest mu are the reversed pencil's largest sigma (eigenvalues only).
  const int largest_count = compute_vectors || lowest_count < 0 || lowest_count >= stiffness.rows() ? 0 : lowest_count;
  const char* kName = "SolveGeneralizedSymmetric";
  const Eigen::Index n = stiffness.rows();
  if (!LowerTriangleFinite(stiffness) || !LowerTriangleFinite(mass)) {
    return SolveDefinitePencil(stiffness, mass, compute_vectors, kName, "stiffness", "mass", workspace);
  }
  // A shift s >= 0 that makes K + s M positive definite: 0 if K already is.
  // Otherwise the smallest one that works is the accurate one: the reversed
  // pencil's absolute error in mu is about eps (|mu| + s). So s starts at
  // 3 |mu_min| (a nearby point's mu_min if given, else the M-side reduction's
  // estimate) and grows 4x per failed try, each try one Cholesky (a failed
  // factorization stops early). A shift proportional to the largest |mu| (the
  // last resort below) cost the n = 128 strip 1e-6 relative in mu_1 just past
  // p_c, where mu_1 ~ -0.02 and max |mu| ~ 1e14.
  double shift = 0.0;
  const InPlaceLlt stiffness_cholesky = FactorInto(stiffness, kStiffnessFactor, workspace);
  if (stiffness_cholesky.info() != Eigen::Success) {
    const auto try_shifts = [&](double first, int attempts, SymmetricEigenResult* result) {
      double trial = first;
      for (int attempt = 0; attempt < attempts; ++attempt, trial *= 4.0) {
        Eigen::Map<Eigen::MatrixXd> shifted = workspace->matrices.Matrix(kShifted, n, n);
        shifted = stiffness + trial * mass;
        SymmetricEigenResult reversed =
            SolveDefinitePencil(mass, shifted, compute_vectors, kName, "mass", "stiffness + shift * mass", workspace,
                                nullptr, largest_count, interrupt_requested);
        if (reversed.status == RunStatus::kInterrupted) {
          *result = reversed;
          return true;
        }
        if (!reversed.success || (reversed.eigenvalues.array() <= 0.0).any()) continue;
        *result = FromReversedPencil(std::move(reversed), trial, compute_vectors);
        return true;
      }
      return false;
    };
    SymmetricEigenResult result;
    if (std::isfinite(lowest_estimate) && lowest_estimate < 0.0 &&
        try_shifts(3.0 * std::abs(lowest_estimate), 4, &result)) {
      return result;
    }
    SymmetricEigenResult estimate = SolveDefinitePencil(stiffness, mass, false, kName, "stiffness", "mass", workspace,
                                                        nullptr, 0, interrupt_requested);
    if (!estimate.success || estimate.eigenvalues.size() == 0) return estimate;
    const double scale = estimate.eigenvalues.cwiseAbs().maxCoeff();
    // The estimate's own absolute error is ~ eps max |mu|: a most negative mu
    // below that may even come out positive, so the first try is at least that.
    const double resolvable = 64.0 * std::numeric_limits<double>::epsilon() * scale;
    const double first = 3.0 * std::max(std::abs(std::min(estimate.eigenvalues(0), 0.0)), resolvable);
    if (first > 0.0 && try_shifts(first, 8, &result)) return result;
    shift = 2.0 * std::abs(std::min(estimate.eigenvalues(0), 0.0)) + 1e-8 * scale + 1e-300;
  }
  // Reversed pencil M v = sigma (K + s M) v, sigma = 1 / (mu + s). With s = 0
  // the factorization of K made above serves (and K itself is the definite side).
  Eigen::Map<Eigen::MatrixXd> shifted_storage = workspace->matrices.Matrix(kShifted, shift != 0.0 ? n : 0, n);
  if (shift != 0.0) shifted_storage = stiffness + shift * mass;
  const Eigen::Ref<const Eigen::MatrixXd> shifted =
      shift != 0.0 ? Eigen::Ref<const Eigen::MatrixXd>(shifted_storage) : stiffness;
  SymmetricEigenResult reversed =
      SolveDefinitePencil(mass, shifted, compute_vectors, kName, "mass", "stiffness + shift * mass", workspace,
                          shift == 0.0 ? &stiffness_cholesky : nullptr, largest_count, interrupt_requested);
  if (reversed.status == RunStatus::kInterrupted) return reversed;
  if (!reversed.success || (reversed.eigenvalues.array() <= 0.0).any()) {
    // Not definite after all (rounding at the edge): the plain reduction.
    SymmetricEigenResult result =
        SolveDefinitePencil(stiffness, mass, compute_vectors, kName, "stiffness", "mass", workspace);
    if (result.success && compute_vectors) FixSigns(&result.eigenvectors);
    return result;
  }
  return FromReversedPencil(std::move(reversed), shift, compute_vectors);
}

SymmetricEigenResult SolveBucklingEigenproblem(const Eigen::Ref<const Eigen::MatrixXd>& positive_definite,
                                               const Eigen::Ref<const Eigen::MatrixXd>& load_matrix,
                                               bool compute_vectors, const InterruptPoll& interrupt_requested,
                                               GeneralizedEigenWorkspace* workspace) {
  CheckShapes("SolveBucklingEigenproblem", "positive_definite", positive_definite, "load_matrix", load_matrix);
  GeneralizedEigenWorkspace own_workspace;
  // B v = mu A v keeps the definite matrix on the right, where the Cholesky
  // reduction needs it; (A + lambda B) v = 0 then gives lambda = -1 / mu.
  SymmetricEigenResult pencil = SolveDefinitePencil(
      load_matrix, positive_definite, compute_vectors, "SolveBucklingEigenproblem", "load_matrix", "positive_definite",
      workspace != nullptr ? workspace : &own_workspace, nullptr, 0, interrupt_requested);
  if (!pencil.success) return pencil;

  const Eigen::Index n = pencil.eigenvalues.size();
  const double max_abs_mu = n > 0 ? pencil.eigenvalues.cwiseAbs().maxCoeff() : 0.0;
  std::vector<Eigen::Index> finite;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (std::abs(pencil.eigenvalues(j)) > kInfiniteLoadRelativeTolerance * max_abs_mu) {
      finite.push_back(j);
    }
  }
  std::vector<double> lambdas(finite.size());
  for (std::size_t i = 0; i < finite.size(); ++i) lambdas[i] = -1.0 / pencil.eigenvalues(finite[i]);
  std::vector<std::size_t> order(finite.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&lambdas](std::size_t p, std::size_t q) { return lambdas[p] < lambdas[q]; });

  SymmetricEigenResult result;
  const Eigen::Index count = static_cast<Eigen::Index>(order.size());
  result.eigenvalues.resize(count);
  if (compute_vectors) result.eigenvectors.resize(n, count);
  for (Eigen::Index i = 0; i < count; ++i) {
    result.eigenvalues(i) = lambdas[order[i]];
    // The reduction's vectors are already A-orthonormal, v^T A v = 1.
    if (compute_vectors) result.eigenvectors.col(i) = pencil.eigenvectors.col(finite[order[i]]);
  }
  if (compute_vectors) FixSigns(&result.eigenvectors);
  result.success = true;
  result.status = RunStatus::kCompleted;
  result.message = "ok";
  return result;
}

double MassConditionLowerBound(const Eigen::Ref<const Eigen::MatrixXd>& mass) {
  GeneralizedEigenWorkspace workspace;
  return MassConditionLowerBound(mass, &workspace);
}

double MassConditionLowerBound(const Eigen::Ref<const Eigen::MatrixXd>& mass, GeneralizedEigenWorkspace* workspace) {
  if (mass.rows() == 0) return 1.0;
  const InPlaceLlt cholesky = FactorInto(mass, kFactor, workspace);
  if (cholesky.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  // Pivots of D^-1/2 M D^-1/2, D = diag(M): L_ii^2 / M_ii, each <= 1.
  const Eigen::ArrayXd pivots = cholesky.matrixLLT().diagonal().array().square() / mass.diagonal().array();
  const double smallest = pivots.minCoeff();
  if (!(smallest > 0.0)) return std::numeric_limits<double>::infinity();
  return pivots.maxCoeff() / smallest;
}

}  // namespace platebif
