#include "continuation/spectral_analysis.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/linalg/generalized_eigen.h"
#include "core/linalg/symmetric_inertia.h"

namespace platebif {

SpectralAnalysis AnalyzeSpectrum(const ParameterizedSystem& system, const Eigen::Ref<const Eigen::MatrixXd>& jacobian,
                                 bool compute_vectors, bool use_mass) {
  SpectralAnalysis analysis;
  const int n = static_cast<int>(jacobian.rows());
  if (system.IsJacobianSymmetric()) {
    const Eigen::MatrixXd* mass = use_mass ? system.MassMatrix() : nullptr;
    SymmetricEigenResult result;
    if (mass != nullptr) {
      result = SolveGeneralizedSymmetric(jacobian, *mass, compute_vectors);
    } else {
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(
          jacobian, compute_vectors ? Eigen::ComputeEigenvectors : Eigen::EigenvaluesOnly);
      result.success = solver.info() == Eigen::Success;
      result.message = result.success ? "ok" : "symmetric eigensolver did not converge";
      if (result.success) {
        result.eigenvalues = solver.eigenvalues();
        if (compute_vectors) result.eigenvectors = solver.eigenvectors();
      }
    }
    analysis.success = result.success;
    analysis.message = result.message;
    if (!result.success) return analysis;
    analysis.eigenvalues = std::move(result.eigenvalues);
    analysis.eigenvectors = std::move(result.eigenvectors);
  } else {
    // M^{-1} J for a non-symmetric system with a mass matrix.
    Eigen::MatrixXd matrix = jacobian;
    const Eigen::MatrixXd* mass = use_mass ? system.MassMatrix() : nullptr;
    if (mass != nullptr) matrix = mass->llt().solve(matrix);
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(matrix, compute_vectors);
    analysis.success = solver.info() == Eigen::Success;
    analysis.message = analysis.success ? "ok" : "eigensolver did not converge";
    if (!analysis.success) return analysis;
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    const Eigen::VectorXcd& values = solver.eigenvalues();
    std::sort(order.begin(), order.end(), [&](int a, int b) { return values(a).real() < values(b).real(); });
    analysis.eigenvalues.resize(n);
    if (compute_vectors) analysis.eigenvectors.resize(n, n);
    for (int k = 0; k < n; ++k) {
      analysis.eigenvalues(k) = values(order[k]).real();
      if (compute_vectors) {
        Eigen::VectorXd v = solver.eigenvectors().col(order[k]).real();
        if (v.norm() > 0.0) v.normalize();
        analysis.eigenvectors.col(k) = v;
      }
    }
  }
  analysis.negative_count = static_cast<int>((analysis.eigenvalues.array() < 0.0).count());
  return analysis;
}

int NegativeEigenvalueCount(const ParameterizedSystem& system, const Eigen::Ref<const Eigen::MatrixXd>& jacobian) {
  // Sylvester: the pencil (J, M) with M positive definite has the inertia of J.
  if (system.IsJacobianSymmetric()) return ComputeInertia(jacobian).negative;
  return AnalyzeSpectrum(system, jacobian, false).negative_count;
}

}  // namespace platebif
