#include "studies/buckled_state_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/linalg/generalized_eigen.h"
#include "io/report_format.h"
#include "problems/plate_model.h"
#include "problems/post_buckled_state.h"
#include "studies/estimated_modes.h"

namespace platebif {
namespace {

// How closely the finest run of the family must reproduce the trace's own
// state on the same discretization: both are Newton solutions of one system
// to residual tolerances near 1e-10 (relative), so a difference above 1e-6
// is another equilibrium, not the corrector's tolerance.
constexpr double kSameStateTolerance = 1e-6;

// |tip| below this fraction of ||q||_inf is zero by the eta-antisymmetry of
// the state (W(1, 1/2) = 0 on the centre line), not a value with an error.
constexpr double kZeroTipFraction = 1e-12;

double Noise(const RefinementFamily& family) { return std::max(family.noise, kStateEstimateNoise); }

// No buckled value is known better than its solves' scatter: a certified
// estimate is at least twice the noise level.
RefinementError Floored(RefinementError error, const RefinementFamily& family) {
  if (error.Certified()) error.relative_error = std::max(error.relative_error, 2.0 * Noise(family));
  return error;
}

// One run of the family at the target: its tip, ||q|| and lowest varpi^2.
struct BuckledRun {
  bool usable = false;
  std::string message;
  double tip = 0.0;
  double state_norm = 0.0;
  double state_max = 0.0;
  Eigen::VectorXd varpi2;
};

// One run of the family walked along the targets' loads.
std::vector<BuckledRun> WalkRun(const SceneSetup& setup, const RitzSettings& ritz,
                                const std::vector<BuckledStateTarget>& targets,
                                const InterruptPoll& interrupt_requested) {
  std::vector<BuckledRun> runs(targets.size());
  PostBuckledSolver::Options options;
  options.near_critical_load = targets.front().critical_load;
  options.compute_morse_index = false;  // only the tip and the frequencies are estimated
  // Inside each solve's iterations and K_T assemblies too.
  options.interrupt_requested = interrupt_requested;
  const PostBuckledSolver solver(options);
  const PlateModel model(setup.scene.model, MakePlateBasis(ritz, setup.scene.model));
  PostBuckledSolver::Summary previous;
  for (size_t i = 0; i < targets.size(); ++i) {
    BuckledRun& run = runs[i];
    if (StopRequested(interrupt_requested)) {
      run.message = kInterruptedMessage;
      continue;
    }
    const BuckledStateTarget& target = targets[i];
    const PostBuckledSolver::Summary state =
        previous.IsUsable() ? solver.Continue(model, previous, target.load) : solver.Solve(model, target.load);
    if (state.status == PostBuckledSolver::Summary::Status::kInterrupted) {
      run.message = kInterruptedMessage;
      continue;
    }
    if (!state.IsUsable()) {
      run.message = "the buckled state of " + ritz.Describe() + " at this load: " + state.BriefReport();
      continue;
    }
    previous = state;
    const int count = static_cast<int>(target.varpi2.size());
    if (count > model.Size()) {
      run.message = ritz.Describe() + " has " + std::to_string(model.Size()) + " frequencies, fewer than the " +
                    std::to_string(count) + " reported";
      continue;
    }
    run.tip = state.tip;
    run.state_norm = state.state.norm();
    run.state_max = state.state.lpNorm<Eigen::Infinity>();
    if (count > 0) {
      Eigen::MatrixXd hessian(model.Size(), model.Size());
      PlateModel::Workspace workspace;
      if (!model.Hessian(state.state, target.load, hessian, &workspace, interrupt_requested)) {
        run.message = kInterruptedMessage;
        continue;
      }
      const SymmetricEigenResult spectrum = SolveGeneralizedSymmetric(hessian, model.MassMatrix(), false);
      if (!spectrum.success) {
        run.message = "the frequencies of " + ritz.Describe() + " at this state: " + spectrum.message;
        continue;
      }
      run.varpi2 = spectrum.eigenvalues.head(count);
    }
    run.usable = true;
  }
  return runs;
}

double RelativeGap(double a, double b) { return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300}); }

// The finest run is the trace's own discretization: "" if it reproduces the
// trace's state, else why not.
std::string SameStateProblem(const BuckledRun& finest, const BuckledStateTarget& target) {
  if (RelativeGap(std::abs(finest.tip), std::abs(target.tip)) > kSameStateTolerance &&
      std::abs(finest.tip - std::abs(target.tip)) > kZeroTipFraction * finest.state_max) {
    return "the family's buckled state is another equilibrium than the branch's (tip " +
           FormatForReport(finest.tip, 10) + " against " + FormatForReport(std::abs(target.tip), 10) + ")";
  }
  if (RelativeGap(finest.state_norm, target.state_norm) > kSameStateTolerance) {
    return "the family's buckled state is another equilibrium than the branch's (||q|| " +
           FormatForReport(finest.state_norm, 10) + " against " + FormatForReport(target.state_norm, 10) + ")";
  }
  return FrequencyMismatch(finest.varpi2.head(target.varpi2.size()), target.varpi2, kSameStateTolerance,
                           " at its buckled state");
}

}  // namespace

double StateErrorEstimate::WorstError() const {
  double worst = tip.Certified() ? tip.relative_error : std::numeric_limits<double>::infinity();
  for (const RefinementError& error : varpi2) {
    worst = std::max(worst, error.Certified() ? error.relative_error : std::numeric_limits<double>::infinity());
  }
  return worst;
}

std::string StateErrorEstimate::Describe() const {
  // The trivial state's tip is zero exactly (W = 0), with error 0.
  const bool exact_zero = tip.Certified() && tip.value == 0.0 && tip.relative_error == 0.0;
  std::string text = exact_zero ? "tip 0 exactly" : "tip " + tip.Describe();
  if (varpi2.empty()) return text;
  double worst = 0.0;
  for (const RefinementError& error : varpi2) {
    if (!error.Certified()) return text + ", varpi^2 " + error.Describe();
    worst = std::max(worst, error.relative_error);
  }
  return text + ", varpi^2 <= " + FormatScientific(worst, 1);
}

namespace {

// The estimate of one target from its four runs (ascending size).
StateErrorEstimate EstimateTarget(const RefinementFamily& family, const std::vector<double>& sizes,
                                  const std::vector<const BuckledRun*>& runs, const BuckledStateTarget& target) {
  StateErrorEstimate estimate;
  estimate.load = target.load;
  const auto all = [&](const RefinementError& error) {
    estimate.tip = error;
    estimate.varpi2.assign(target.varpi2.size(), error);
    return estimate;
  };
  for (const BuckledRun* run : runs) {
    if (!run->usable) return all(NotCertified(RefinementError::kNaN, run->message));
  }
  const BuckledRun& finest = *runs.back();
  const std::string problem = SameStateProblem(finest, target);
  if (!problem.empty()) return all(NotCertified(RefinementError::kNaN, problem));
  std::vector<double> values;
  if (std::abs(finest.tip) <= kZeroTipFraction * finest.state_max) {
    estimate.tip = Certified(0.0, 0.0, "zero by the eta-antisymmetry of the state (W(1, 1/2) = 0 on the centre line)");
  } else {
    for (const BuckledRun* run : runs) values.push_back(std::abs(run->tip));
    estimate.tip = Floored(EstimateRefinementError(sizes, values, false, family.max_rate, Noise(family)), family);
  }
  for (Eigen::Index k = 0; k < target.varpi2.size(); ++k) {
    values.clear();
    for (const BuckledRun* run : runs) values.push_back(run->varpi2(k));
    estimate.varpi2.push_back(
        Floored(EstimateRefinementError(sizes, values, false, family.max_rate, Noise(family)), family));
  }
  return estimate;
}

}  // namespace

std::vector<StateErrorEstimate> EstimateBuckledBranch(const SceneSetup& setup,
                                                      const std::vector<BuckledStateTarget>& targets,
                                                      const InterruptPoll& interrupt_requested) {
  std::vector<StateErrorEstimate> estimates;
  if (targets.empty()) return estimates;
  const auto all = [&](const std::string& reason) {
    for (const BuckledStateTarget& target : targets) {
      StateErrorEstimate estimate;
      estimate.load = target.load;
      estimate.tip = NotCertified(RefinementError::kNaN, reason);
      estimate.varpi2.assign(target.varpi2.size(), estimate.tip);
      estimates.push_back(estimate);
    }
    return estimates;
  };
  if (StopRequested(interrupt_requested)) return all(kInterruptedMessage);
  const RefinementFamily family = FamilyEndingAt(setup);
  if (family.steps.size() < 4 || setup.ritz.basis == RitzBasisKind::kPaper) {
    return all("the basis is too small to estimate its error (the three runs below it do not exist)");
  }
  const int smallest = family.steps[family.steps.size() - 4].nx;
  if (smallest < std::max(family.min_estimating_size, kBuckledStateMinimumRun)) {
    return all(
        "runs too coarse to show an asymptotic regime (the smallest of the four, nx = " + std::to_string(smallest) +
        ", is below " + std::to_string(std::max(family.min_estimating_size, kBuckledStateMinimumRun)) + ")");
  }
  std::vector<double> sizes;
  std::vector<std::vector<BuckledRun>> runs;
  for (size_t step = family.steps.size() - 4; step < family.steps.size(); ++step) {
    RitzSettings ritz = family.steps[step];
    ritz.symmetry = setup.ritz.symmetry;
    runs.push_back(WalkRun(setup, ritz, targets, interrupt_requested));
    sizes.push_back(family.RefinementSize(ritz));
  }
  for (size_t i = 0; i < targets.size(); ++i) {
    std::vector<const BuckledRun*> at_target;
    for (const std::vector<BuckledRun>& run : runs) at_target.push_back(&run[i]);
    estimates.push_back(EstimateTarget(family, sizes, at_target, targets[i]));
  }
  return estimates;
}

}  // namespace platebif
