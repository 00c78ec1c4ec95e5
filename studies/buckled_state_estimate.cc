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
  double critical_load = std::numeric_limits<double>::quiet_NaN();  // this run's own lambda_c
  bool below_critical = false;                                      // the load is not above this run's own lambda_c
};

// One run of the family walked along `loads` (ascending, parallel to
// `targets`, whose varpi^2 say how many frequencies to solve).
std::vector<BuckledRun> WalkRun(const SceneSetup& setup, const RitzSettings& ritz,
                                const std::vector<BuckledStateTarget>& targets, const std::vector<double>& loads,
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
        previous.IsUsable() ? solver.Continue(model, previous, loads[i]) : solver.Solve(model, loads[i]);
    run.critical_load = state.critical_load;
    run.below_critical = state.status == PostBuckledSolver::Summary::Status::kBelowCritical;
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

StateErrorEstimate NotCertifiedState(const BuckledStateTarget& target, const std::string& reason) {
  StateErrorEstimate estimate;
  estimate.load = target.load;
  estimate.tip = NotCertified(RefinementError::kNaN, reason);
  estimate.varpi2.assign(target.varpi2.size(), estimate.tip);
  return estimate;
}

std::vector<double> Loads(const std::vector<BuckledStateTarget>& targets) {
  std::vector<double> loads;
  for (const BuckledStateTarget& target : targets) loads.push_back(target.load);
  return loads;
}

// How near its pitchfork a state may be for the propagated error of the
// critical load (its first order) to hold: 2 e <= fraction * delta, e that
// error's estimate. In a nested family the runs' critical loads are upper
// bounds, so the exact distance is delta + e, and along the tip ~ sqrt(delta)
// (concave) the first order bounds the change: fraction 1. Otherwise the
// exact distance may be delta - e, where the first order falls short of the
// change by 1.3 % at fraction 0.1.
double PitchforkShiftFraction(const RefinementFamily& family) { return family.nested ? 1.0 : 0.1; }

// The central difference of the finest run's value about a state uses the
// loads lambda -+ (lambda - lambda_c) / 8: both above the pitchfork, and
// for the tip ~ sqrt(lambda - lambda_c) the difference is within 0.3 % of
// the derivative.
constexpr double kDerivativeStepFraction = 0.125;

// Adds the propagated error of the critical load to a certified estimate
// made at the same distance above each run's own pitchfork: Q(lambda) on a
// run is Q(lambda_c + delta), so an error e of lambda_c moves it by
// |dQ/dlambda| e (docs/model.md 3: the tip grows like sqrt(delta), the
// critical mode's varpi^2 like delta).
RefinementError WithCriticalLoadError(RefinementError error, double value, double lower, double upper, double step,
                                      double critical_error, double relative_critical_error) {
  if (!error.Certified() || error.relative_error == 0.0) return error;
  const double slope = std::abs(upper - lower) / (2.0 * step);
  error.relative_error += slope * critical_error / std::abs(value);
  error.method += " at the same distance above each run's pitchfork, with the critical load's error " +
                  FormatScientific(relative_critical_error, 1) + " propagated";
  return error;
}

// Each run walked at the same distances `deltas` above its own critical load;
// the finest run (the last) also at delta -+ kDerivativeStepFraction delta
// about each, for the derivatives: its runs are 3 i, 3 i + 1, 3 i + 2.
std::vector<std::vector<BuckledRun>> WalkShifted(const SceneSetup& setup, const RefinementFamily& family,
                                                 const std::vector<double>& critical_loads,
                                                 const std::vector<BuckledStateTarget>& targets,
                                                 const std::vector<double>& deltas,
                                                 const InterruptPoll& interrupt_requested) {
  std::vector<std::vector<BuckledRun>> shifted;
  for (size_t r = 0; r < critical_loads.size(); ++r) {
    RitzSettings ritz = family.steps[family.steps.size() - critical_loads.size() + r];
    ritz.symmetry = setup.ritz.symmetry;
    const bool finest = r + 1 == critical_loads.size();
    std::vector<BuckledStateTarget> walked;
    std::vector<double> loads;
    for (size_t i = 0; i < targets.size(); ++i) {
      for (const double offset : {-kDerivativeStepFraction, 0.0, kDerivativeStepFraction}) {
        if (offset != 0.0 && !finest) continue;
        walked.push_back(targets[i]);
        loads.push_back(critical_loads[r] + deltas[i] * (1.0 + offset));
      }
    }
    shifted.push_back(WalkRun(setup, ritz, walked, loads, interrupt_requested));
  }
  return shifted;
}

// The estimate of target i from the shifted walks, with the critical load's
// absolute error `critical_error` propagated.
StateErrorEstimate ShiftedEstimate(const RefinementFamily& family, const std::vector<double>& sizes,
                                   const std::vector<std::vector<BuckledRun>>& shifted, size_t i,
                                   const BuckledStateTarget& target, double delta, const RefinementError& critical,
                                   double critical_error) {
  std::vector<const BuckledRun*> runs;
  for (size_t r = 0; r + 1 < shifted.size(); ++r) runs.push_back(&shifted[r][i]);
  const BuckledRun& lower = shifted.back()[3 * i];
  const BuckledRun& upper = shifted.back()[3 * i + 2];
  runs.push_back(&shifted.back()[3 * i + 1]);
  if (!lower.usable) return NotCertifiedState(target, lower.message);
  if (!upper.usable) return NotCertifiedState(target, upper.message);
  StateErrorEstimate estimate = EstimateTarget(family, sizes, runs, target);
  const double step = kDerivativeStepFraction * delta;
  estimate.tip = WithCriticalLoadError(estimate.tip, std::abs(runs.back()->tip), std::abs(lower.tip),
                                       std::abs(upper.tip), step, critical_error, critical.relative_error);
  for (Eigen::Index k = 0; k < target.varpi2.size(); ++k) {
    estimate.varpi2[k] = WithCriticalLoadError(estimate.varpi2[k], runs.back()->varpi2(k), lower.varpi2(k),
                                               upper.varpi2(k), step, critical_error, critical.relative_error);
  }
  return estimate;
}

// The states that a smaller run has no buckled state at (their load is below
// its own critical load: the states nearest the pitchfork), estimated at the
// same distance delta = lambda - lambda_c above each run's own pitchfork,
// plus the propagated error of the critical load, itself estimated by the
// same four-run rule from the runs' critical loads (nested upper bounds
// where the family is nested). `walks` are the runs at the targets' loads.
std::vector<StateErrorEstimate> EstimateNearPitchfork(const SceneSetup& setup, const RefinementFamily& family,
                                                      const std::vector<double>& sizes,
                                                      const std::vector<std::vector<BuckledRun>>& walks,
                                                      const std::vector<BuckledStateTarget>& targets,
                                                      const InterruptPoll& interrupt_requested) {
  std::vector<StateErrorEstimate> estimates;
  std::vector<double> critical_loads;
  for (const std::vector<BuckledRun>& walk : walks) {
    if (!std::isfinite(walk.front().critical_load)) {
      for (const BuckledStateTarget& target : targets)
        estimates.push_back(NotCertifiedState(target, walk.front().message));
      return estimates;
    }
    critical_loads.push_back(walk.front().critical_load);
  }
  const RefinementError critical =
      EstimateRefinementError(sizes, critical_loads, family.nested, family.max_rate, family.noise);
  const double critical_error = critical.relative_error * std::abs(critical_loads.back());
  // Only the states far enough from the pitchfork are walked.
  std::vector<size_t> walked_index;
  std::vector<BuckledStateTarget> walked;
  std::vector<double> deltas;
  for (const BuckledStateTarget& target : targets) {
    const double delta = target.load - critical_loads.back();
    if (!critical.Certified()) {
      estimates.push_back(
          NotCertifiedState(target, "below a smaller run's critical load, whose own error is " + critical.Describe()));
    } else if (!(2.0 * critical_error <= PitchforkShiftFraction(family) * delta)) {
      estimates.push_back(NotCertifiedState(
          target, "nearer the pitchfork than " +
                      FormatScientific(2.0 * critical_error / PitchforkShiftFraction(family), 1) +
                      " in lambda, where the critical load's error " + critical.Describe() + " dominates"));
    } else {
      walked_index.push_back(estimates.size());
      estimates.emplace_back();
      walked.push_back(target);
      deltas.push_back(delta);
    }
  }
  if (walked.empty()) return estimates;
  const std::vector<std::vector<BuckledRun>> shifted =
      WalkShifted(setup, family, critical_loads, walked, deltas, interrupt_requested);
  for (size_t j = 0; j < walked.size(); ++j) {
    estimates[walked_index[j]] =
        ShiftedEstimate(family, sizes, shifted, j, walked[j], deltas[j], critical, critical_error);
  }
  return estimates;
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
    runs.push_back(WalkRun(setup, ritz, targets, Loads(targets), interrupt_requested));
    sizes.push_back(ritz.nx);
  }
  std::vector<BuckledStateTarget> near;  // below a smaller run's own critical load
  std::vector<size_t> near_index;
  for (size_t i = 0; i < targets.size(); ++i) {
    std::vector<const BuckledRun*> at_target;
    bool below = false;
    for (const std::vector<BuckledRun>& run : runs) {
      at_target.push_back(&run[i]);
      below = below || run[i].below_critical;
    }
    estimates.push_back(EstimateTarget(family, sizes, at_target, targets[i]));
    if (below && targets[i].load > runs.back()[i].critical_load) {
      near.push_back(targets[i]);
      near_index.push_back(i);
    }
  }
  if (near.empty()) return estimates;
  const std::vector<StateErrorEstimate> shifted =
      EstimateNearPitchfork(setup, family, sizes, runs, near, interrupt_requested);
  for (size_t j = 0; j < near.size(); ++j) estimates[near_index[j]] = shifted[j];
  return estimates;
}

}  // namespace platebif
