#include "studies/trivial_branch_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/linalg/generalized_eigen.h"
#include "io/report_format.h"
#include "problems/plate_model.h"
#include "studies/estimated_modes.h"

namespace platebif {
namespace {

// The finest run is the trace's discretization: both are direct solves of
// one pencil, so they agree to rounding; 1e-6 of the largest |varpi^2| is a
// different pencil, not rounding.
constexpr double kSamePencilTolerance = 1e-6;

}  // namespace

std::vector<StateErrorEstimate> EstimateTrivialStates(const SceneSetup& setup, const std::vector<double>& loads,
                                                      const std::vector<Eigen::VectorXd>& varpi2,
                                                      const InterruptPoll& interrupt_requested) {
  std::vector<StateErrorEstimate> estimates(loads.size());
  for (size_t i = 0; i < loads.size(); ++i) {
    estimates[i].load = loads[i];
    estimates[i].tip = Certified(0.0, 0.0, "the trivial state (W = 0)");
  }
  const auto all = [&](const std::string& reason) {
    for (size_t i = 0; i < loads.size(); ++i)
      estimates[i].varpi2.assign(varpi2[i].size(), NotCertified(RefinementError::kNaN, reason));
    return estimates;
  };
  if (StopRequested(interrupt_requested)) return all(kInterruptedMessage);
  const RefinementFamily family = FamilyEndingAt(setup);
  if (family.steps.size() < 4 || setup.ritz.basis == RitzBasisKind::kPaper) {
    return all("the basis is too small to estimate its error (the three runs below it do not exist)");
  }
  if (family.steps[family.steps.size() - 4].nx < family.min_estimating_size) {
    return all("runs too coarse to show an asymptotic regime");
  }
  std::vector<double> sizes;
  // values[i][run](k): varpi_k^2 of run `run` at loads[i].
  std::vector<std::vector<Eigen::VectorXd>> values(loads.size());
  // Each run's pencils share one size: one stiffness and one eigensolver
  // scratch per run, not per load (the same numbers; bench/RESULTS.md, "Heap settings").
  Eigen::MatrixXd stiffness;
  GeneralizedEigenWorkspace workspace;
  for (size_t step = family.steps.size() - 4; step < family.steps.size(); ++step) {
    if (StopRequested(interrupt_requested)) return all(kInterruptedMessage);
    RitzSettings ritz = family.steps[step];
    ritz.symmetry = setup.ritz.symmetry;
    const PlateModel model(setup.scene.model, MakePlateBasis(ritz, setup.scene.model));
    sizes.push_back(family.RefinementSize(ritz));
    for (size_t i = 0; i < loads.size(); ++i) {
      if (varpi2[i].size() > model.Size()) {
        return all(ritz.Describe() + " has " + std::to_string(model.Size()) + " frequencies, fewer than the " +
                   std::to_string(varpi2[i].size()) + " reported");
      }
      stiffness = model.BendingMatrix() + loads[i] * model.LoadMatrix();
      const SymmetricEigenResult spectrum = SolveGeneralizedSymmetric(
          stiffness, model.MassMatrix(), false, std::numeric_limits<double>::quiet_NaN(), 0, {}, &workspace);
      if (!spectrum.success) return all("the frequencies of " + ritz.Describe() + ": " + spectrum.message);
      values[i].push_back(spectrum.eigenvalues.head(varpi2[i].size()));
    }
  }
  for (size_t i = 0; i < loads.size(); ++i) {
    const Eigen::VectorXd& finest = values[i].back();
    const std::string problem = FrequencyMismatch(finest, varpi2[i], kSamePencilTolerance);
    for (Eigen::Index k = 0; k < varpi2[i].size(); ++k) {
      if (!problem.empty()) {
        estimates[i].varpi2.push_back(NotCertified(RefinementError::kNaN, problem));
        continue;
      }
      std::vector<double> series;
      for (const Eigen::VectorXd& run : values[i]) series.push_back(run(k));
      // Converged runs of the strip's higher frequencies scatter by up to
      // 4e-13 along the branch (measured, nx = 22 .. 28), more than the 1e-14
      // its critical loads do: the states' noise level, kStateEstimateNoise.
      const double noise = std::max(family.noise, kStateEstimateNoise);
      estimates[i].varpi2.push_back(EstimateRefinementError(sizes, series, family.nested, family.max_rate, noise));
    }
  }
  return estimates;
}

}  // namespace platebif
