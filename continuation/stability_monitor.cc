#include "continuation/stability_monitor.h"

#include <algorithm>

#include "continuation/spectral_analysis.h"
#include "core/linalg/generalized_eigen.h"
#include "core/linalg/lowest_eigenpairs.h"

namespace platebif {

StabilityMonitor::StabilityMonitor(const ParameterizedSystem& system, int eigenvalue_count, bool enabled,
                                   InterruptPoll interrupt_requested)
    : system_(system),
      eigenvalue_count_(eigenvalue_count),
      enabled_(enabled),
      interrupt_requested_(std::move(interrupt_requested)) {}

void StabilityMonitor::Observe(const PointLinearization& at_point, BranchPoint* point, bool may_stop) {
  stopped_ = false;
  current_poll_ = may_stop ? interrupt_requested_ : InterruptPoll();
  if (!enabled_) {
    point->morse_index = 0;
    point->eigenvalues.resize(0);
    return;
  }
  // Sylvester: the pencil (J, M) has J's inertia, whichever factorization reads it.
  const bool factored = at_point.has_factorization && system_.IsJacobianSymmetric();
  if (eigenvalue_count_ == 0) {
    point->morse_index = MorseIndex(at_point, factored);
    point->eigenvalues.resize(0);
    return;
  }
  if (system_.IsJacobianSymmetric() && system_.MassMatrix() != nullptr &&
      ObserveSymmetricPencil(at_point, factored, point)) {
    return;
  }
  ObserveFullSpectrum(at_point, factored, point);
}

int StabilityMonitor::MorseIndex(const PointLinearization& at_point, bool factored) const {
  return factored ? at_point.factorization.Negative() : NegativeEigenvalueCount(system_, at_point.jacobian);
}

bool StabilityMonitor::ObserveSymmetricPencil(const PointLinearization& at_point, bool factored, BranchPoint* point) {
  const Eigen::MatrixXd& jacobian = at_point.jacobian;
  const Eigen::MatrixXd& mass = *system_.MassMatrix();
  const int n = static_cast<int>(jacobian.rows());
  // Certified or not used: the dense solve below is the fallback (small n,
  // J singular in floating point, a count the Ritz values do not explain).
  LowestEigenpairsOptions options;
  options.interrupt_requested = current_poll_;
  const LowestEigenpairs lowest =
      ComputeLowestEigenpairs(jacobian, mass, eigenvalue_count_, warm_basis_, options,
                              factored ? &at_point.factorization : nullptr, &lowest_workspace_);
  if (lowest.status == RunStatus::kInterrupted) return stopped_ = true;  // Interrupted(): the point is dropped
  if (lowest.success) {
    warm_basis_ = lowest.basis;
    point->morse_index = lowest.negative_count;
    point->eigenvalues = lowest.eigenvalues;
    return true;
  }
  warm_basis_.resize(0, 0);
  // Dense, with the previous point's lowest eigenvalue as the shift hint
  // (no second eigensolve for an indefinite J; core/linalg/generalized_eigen.h).
  point->morse_index = MorseIndex(at_point, factored);
  const int kept = std::min<int>(n, std::max(eigenvalue_count_, point->morse_index + 2));
  const SymmetricEigenResult dense =
      SolveGeneralizedSymmetric(jacobian, mass, false, previous_lowest_, kept, current_poll_, &dense_workspace_);
  if (dense.status == RunStatus::kInterrupted) return stopped_ = true;
  if (dense.success && dense.eigenvalues.size() >= kept) {
    point->eigenvalues = dense.eigenvalues.head(kept);
    previous_lowest_ = dense.eigenvalues(0);
    return true;
  }
  return false;
}

void StabilityMonitor::ObserveFullSpectrum(const PointLinearization& at_point, bool factored,
                                           BranchPoint* point) const {
  const int n = static_cast<int>(at_point.jacobian.rows());
  const SpectralAnalysis spectrum = AnalyzeSpectrum(system_, at_point.jacobian, false);
  if (!spectrum.success) {
    point->morse_index = MorseIndex(at_point, factored);
    point->eigenvalues.resize(0);
    return;
  }
  point->morse_index = spectrum.negative_count;
  const int kept = std::min<int>(n, std::max(eigenvalue_count_, spectrum.negative_count + 2));
  point->eigenvalues = spectrum.eigenvalues.head(kept);
}

}  // namespace platebif
