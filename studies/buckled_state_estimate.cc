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
#include "studies/state_rounding_floor.h"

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
  double perturbation = 0.0;    // ResidualPerturbation of the state (measured runs only)
  double varpi2_largest = 0.0;  // the largest |varpi^2| of its dense eigensolve
};

// One run of the family walked along `loads` (ascending, parallel to
// `targets`, whose varpi^2 say how many frequencies to solve). `measured`:
// each state's ResidualPerturbation too (the finest run, for the rounding
// floor).
std::vector<BuckledRun> WalkRun(const SceneSetup& setup, const RitzSettings& ritz,
                                const std::vector<BuckledStateTarget>& targets, const std::vector<double>& loads,
                                bool measured, const InterruptPoll& interrupt_requested) {
  std::vector<BuckledRun> runs(targets.size());
  PostBuckledSolver::Options options;
  options.near_critical_load = targets.front().critical_load;
  options.compute_morse_index = false;  // only the tip and the frequencies are estimated
  // Inside each solve's iterations and K_T assemblies too.
  options.interrupt_requested = interrupt_requested;
  const PostBuckledSolver solver(options);
  const PlateModel model(setup.scene.model, MakePlateBasis(ritz, setup.scene.model));
  PostBuckledSolver::Summary previous;
  // K_T and its assembly's scratch, reused by every target's polish.
  Eigen::MatrixXd hessian(model.Size(), model.Size());
  PlateModel::Workspace workspace;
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
    const int count = static_cast<int>(target.varpi2.size());
    if (count > model.Size()) {
      run.message = ritz.Describe() + " has " + std::to_string(model.Size()) + " frequencies, fewer than the " +
                    std::to_string(count) + " reported";
      continue;
    }
    // Polished to rounding (the solver stops at its residual tolerance, which near the
    // pitchfork leaves errors far above rounding), K_T left at the polished state and the
    // run's own load: a shifted or a difference walk's differs from the target's.
    Eigen::VectorXd polished = state.state;
    if (!PolishToRounding(model, loads[i], &polished, &hessian, &workspace, interrupt_requested)) {
      run.message = kInterruptedMessage;
      continue;
    }
    previous = state;
    previous.state = polished;
    run.tip = model.TipDeflection(polished);
    run.state_norm = polished.norm();
    run.state_max = polished.lpNorm<Eigen::Infinity>();
    if (measured) run.perturbation = ResidualPerturbation(model, polished, loads[i], hessian);
    if (count > 0) {
      const SymmetricEigenResult spectrum = SolveGeneralizedSymmetric(hessian, model.MassMatrix(), false);
      if (!spectrum.success) {
        run.message = "the frequencies of " + ritz.Describe() + " at this state: " + spectrum.message;
        continue;
      }
      run.varpi2 = spectrum.eigenvalues.head(count);
      run.varpi2_largest = spectrum.eigenvalues.cwiseAbs().maxCoeff();
    }
    run.usable = true;
  }
  return runs;
}

double RelativeGap(double a, double b) { return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300}); }

// The finest run is the trace's own discretization: "" if it reproduces the
// trace's state, else why not.
std::string SameStateProblem(const BuckledRun& finest, const BuckledStateTarget& target) {
  // Near the pitchfork two solves of one state differ by their rounding
  // (the trace's and the family's take other Newton paths): a hundred times
  // the rounding floor's size is still the same state, another equilibrium
  // is of the order of one away.
  const StateRoundingFloor floor = RoundingFloorAt(finest.critical_load, target.load, finest.perturbation);
  double rounding = floor.load_shift / floor.delta;
  if (finest.varpi2.size() > 0)
    rounding = std::max(rounding, EigenRoundingFloor(finest.varpi2, finest.varpi2.size() - 1));
  const double tolerance = std::max(kSameStateTolerance, 100.0 * rounding);
  if (RelativeGap(std::abs(finest.tip), std::abs(target.tip)) > tolerance &&
      std::abs(finest.tip - std::abs(target.tip)) > kZeroTipFraction * finest.state_max) {
    return "the family's buckled state is another equilibrium than the branch's (tip " +
           FormatForReport(finest.tip, 10) + " against " + FormatForReport(std::abs(target.tip), 10) + ")";
  }
  if (RelativeGap(finest.state_norm, target.state_norm) > tolerance) {
    return "the family's buckled state is another equilibrium than the branch's (||q|| " +
           FormatForReport(finest.state_norm, 10) + " against " + FormatForReport(target.state_norm, 10) + ")";
  }
  return FrequencyMismatch(finest.varpi2.head(target.varpi2.size()), target.varpi2, tolerance, " at its buckled state");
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

// The runs are polished to rounding and the trace's state is not: the gap
// between the reported value and the finest run's (the same discretization)
// is added to the estimate of the finest run's value.
RefinementError WithReportedGap(RefinementError error, double reported, double finest) {
  if (!error.Certified() || error.relative_error == 0.0) return error;
  error.relative_error += std::abs(reported - finest) / std::abs(finest);
  return error;
}

// The estimate of one target from its four runs (ascending size).
StateErrorEstimate EstimateTarget(const RefinementFamily& family, const std::vector<double>& sizes,
                                  const std::vector<const BuckledRun*>& runs, const BuckledStateTarget& target,
                                  double tolerance) {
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
    estimate.tip =
        WithReportedGap(Floored(EstimateRefinementError(sizes, values, false, family.max_rate, Noise(family)), family),
                        std::abs(target.tip), std::abs(finest.tip));
  }
  for (Eigen::Index k = 0; k < target.varpi2.size(); ++k) {
    values.clear();
    for (const BuckledRun* run : runs) values.push_back(run->varpi2(k));
    // The finest run's eigensolve rounding, which near the pitchfork exceeds the noise level.
    const RefinementError error =
        WithReportedGap(Floored(EstimateRefinementError(sizes, values, false, family.max_rate, Noise(family)), family),
                        target.varpi2(k), finest.varpi2(k));
    estimate.varpi2.push_back(WithEigenRoundingFloor(error, finest.varpi2, k, finest.varpi2_largest, tolerance));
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

// Adds the propagated error of the critical load to a certified estimate
// made at the same distance above each run's own pitchfork: Q(lambda) on a
// run is Q(lambda_c + delta), so an error e of lambda_c moves it by
// |dQ/dlambda| e (docs/model.md 3: the tip grows like sqrt(delta), the
// critical mode's varpi^2 like delta).
RefinementError WithCriticalLoadError(RefinementError error, double value, double slope, double critical_error,
                                      double relative_critical_error) {
  if (!error.Certified() || error.relative_error == 0.0) return error;
  error.relative_error += slope * critical_error / std::abs(value);
  error.method += " at the same distance above each run's pitchfork, with the critical load's error " +
                  FormatScientific(relative_critical_error, 1) + " propagated";
  return error;
}

// The finest run's state at a target and its neighbours at delta -+
// kRoundingSlopeStepFraction delta, for the slopes dQ / dlambda.
struct FinestStates {
  const BuckledRun* at = nullptr;
  const BuckledRun* lower = nullptr;
  const BuckledRun* upper = nullptr;
};

// Adds to a target's estimate the propagated error of the critical load
// (absolute `critical_error`, 0 for none) and the rounding floor of the
// finest run's state, both through the slopes of its central difference.
StateErrorEstimate WithLoadShifts(StateErrorEstimate estimate, const FinestStates& finest,
                                  const BuckledStateTarget& target, const RefinementError& critical,
                                  double critical_error, double tolerance) {
  if (!finest.lower->usable) return NotCertifiedState(target, finest.lower->message);
  if (!finest.upper->usable) return NotCertifiedState(target, finest.upper->message);
  const StateRoundingFloor floor = RoundingFloorAt(finest.at->critical_load, target.load, finest.at->perturbation);
  const double step = kRoundingSlopeStepFraction * floor.delta;
  const auto shifted = [&](RefinementError error, double value, double lower, double upper) {
    const double slope = RoundingSlope(lower, upper, step);
    if (critical_error > 0.0) {
      error = WithCriticalLoadError(error, value, slope, critical_error, critical.relative_error);
    }
    return WithRoundingFloor(error, value, slope, floor, tolerance);
  };
  estimate.tip =
      shifted(estimate.tip, std::abs(finest.at->tip), std::abs(finest.lower->tip), std::abs(finest.upper->tip));
  for (Eigen::Index k = 0; k < target.varpi2.size(); ++k) {
    estimate.varpi2[k] =
        shifted(estimate.varpi2[k], finest.at->varpi2(k), finest.lower->varpi2(k), finest.upper->varpi2(k));
  }
  return estimate;
}

// The loads of a run walked at `deltas` above `critical_load`; with
// `differences`, each also at delta -+ kRoundingSlopeStepFraction delta
// (the loads 3 i, 3 i + 1, 3 i + 2 for target i).
std::vector<double> LoadsAbove(double critical_load, const std::vector<double>& deltas, bool differences) {
  std::vector<double> loads;
  for (const double delta : deltas) {
    for (const double offset : {-kRoundingSlopeStepFraction, 0.0, kRoundingSlopeStepFraction}) {
      if (offset != 0.0 && !differences) continue;
      loads.push_back(critical_load + delta * (1.0 + offset));
    }
  }
  return loads;
}

// Each target repeated as often as a walk visits it per load.
std::vector<BuckledStateTarget> Repeated(const std::vector<BuckledStateTarget>& targets, int times) {
  std::vector<BuckledStateTarget> repeated;
  for (const BuckledStateTarget& target : targets) repeated.insert(repeated.end(), times, target);
  return repeated;
}

// Each run walked at the same distances `deltas` above its own critical load;
// the finest run (the last) also at delta -+ kRoundingSlopeStepFraction delta
// about each, for the slopes: its runs are 3 i, 3 i + 1, 3 i + 2.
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
    shifted.push_back(WalkRun(setup, ritz, Repeated(targets, finest ? 3 : 1),
                              LoadsAbove(critical_loads[r], deltas, finest), finest, interrupt_requested));
  }
  return shifted;
}

// The estimate of target i from the shifted walks, with the critical load's
// absolute error `critical_error` propagated and the rounding floor added.
StateErrorEstimate ShiftedEstimate(const RefinementFamily& family, const std::vector<double>& sizes,
                                   const std::vector<std::vector<BuckledRun>>& shifted, size_t i,
                                   const BuckledStateTarget& target, const RefinementError& critical,
                                   double critical_error, double tolerance) {
  std::vector<const BuckledRun*> runs;
  for (size_t r = 0; r + 1 < shifted.size(); ++r) runs.push_back(&shifted[r][i]);
  runs.push_back(&shifted.back()[3 * i + 1]);
  const FinestStates finest{runs.back(), &shifted.back()[3 * i], &shifted.back()[3 * i + 2]};
  return WithLoadShifts(EstimateTarget(family, sizes, runs, target, tolerance), finest, target, critical,
                        critical_error, tolerance);
}

// The states that a smaller run has no buckled state at (their load is below
// its own critical load: the states nearest the pitchfork), estimated at the
// same distance delta = lambda - lambda_c above each run's own pitchfork,
// plus the propagated error of the critical load, itself estimated by the
// same four-run rule from the runs' critical loads (nested upper bounds
// where the family is nested), plus the rounding floor. `walks` are the runs
// at the targets' loads.
std::vector<StateErrorEstimate> EstimateNearPitchfork(const SceneSetup& setup, const RefinementFamily& family,
                                                      const std::vector<double>& sizes,
                                                      const std::vector<std::vector<BuckledRun>>& walks,
                                                      const std::vector<BuckledStateTarget>& targets, double tolerance,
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
        ShiftedEstimate(family, sizes, shifted, j, walked[j], critical, critical_error, tolerance);
  }
  return estimates;
}

// Whether the rounding floor of a state of the finest run can reach the
// noise floor of its estimates: the floor's share is about e / (2 delta)
// for the tip and e / delta for the critical mode's varpi^2 (docs/model.md
// 3), the others' less; below kStateEstimateNoise it is covered by Floored.
bool RoundingFloorMatters(const BuckledRun& finest, double load) {
  if (!finest.usable) return false;
  const StateRoundingFloor floor = RoundingFloorAt(finest.critical_load, load, finest.perturbation);
  return floor.load_shift > kStateEstimateNoise * floor.delta;
}

// The rounding floor of the targets walked at their own loads: where it
// matters, the finest run is walked at lambda -+ kRoundingSlopeStepFraction
// delta about each for the slopes. `indices` are the targets concerned.
void AddRoundingFloors(const SceneSetup& setup, const RefinementFamily& family, const std::vector<BuckledRun>& finest,
                       const std::vector<BuckledStateTarget>& targets, const std::vector<size_t>& indices,
                       double tolerance, const InterruptPoll& interrupt_requested,
                       std::vector<StateErrorEstimate>* estimates) {
  std::vector<BuckledStateTarget> walked;
  std::vector<double> loads;
  for (const size_t i : indices) {
    const double delta = targets[i].load - finest[i].critical_load;
    walked.insert(walked.end(), 2, targets[i]);
    loads.push_back(targets[i].load - kRoundingSlopeStepFraction * delta);
    loads.push_back(targets[i].load + kRoundingSlopeStepFraction * delta);
  }
  if (walked.empty()) return;
  RitzSettings ritz = family.steps.back();
  ritz.symmetry = setup.ritz.symmetry;
  const std::vector<BuckledRun> neighbours = WalkRun(setup, ritz, walked, loads, false, interrupt_requested);
  for (size_t j = 0; j < indices.size(); ++j) {
    const size_t i = indices[j];
    const FinestStates states{&finest[i], &neighbours[2 * j], &neighbours[2 * j + 1]};
    (*estimates)[i] = WithLoadShifts((*estimates)[i], states, targets[i], RefinementError(), 0.0, tolerance);
  }
}

}  // namespace

std::vector<StateErrorEstimate> EstimateBuckledBranch(const SceneSetup& setup,
                                                      const std::vector<BuckledStateTarget>& targets,
                                                      const InterruptPoll& interrupt_requested, double tolerance) {
  std::vector<StateErrorEstimate> estimates;
  if (targets.empty()) return estimates;
  const auto all = [&](const std::string& reason) {
    for (const BuckledStateTarget& target : targets) estimates.push_back(NotCertifiedState(target, reason));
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
    runs.push_back(WalkRun(setup, ritz, targets, Loads(targets), step + 1 == family.steps.size(), interrupt_requested));
    sizes.push_back(family.RefinementSize(ritz));
  }
  std::vector<BuckledStateTarget> near;  // below a smaller run's own critical load
  std::vector<size_t> near_index;
  std::vector<size_t> floored;  // at their own loads, where the rounding floor matters
  for (size_t i = 0; i < targets.size(); ++i) {
    std::vector<const BuckledRun*> at_target;
    bool below = false;
    for (const std::vector<BuckledRun>& run : runs) {
      at_target.push_back(&run[i]);
      below = below || run[i].below_critical;
    }
    estimates.push_back(EstimateTarget(family, sizes, at_target, targets[i], tolerance));
    if (below && targets[i].load > runs.back()[i].critical_load) {
      near.push_back(targets[i]);
      near_index.push_back(i);
    } else if (RoundingFloorMatters(runs.back()[i], targets[i].load)) {
      floored.push_back(i);
    }
  }
  AddRoundingFloors(setup, family, runs.back(), targets, floored, tolerance, interrupt_requested, &estimates);
  if (near.empty()) return estimates;
  const std::vector<StateErrorEstimate> shifted =
      EstimateNearPitchfork(setup, family, sizes, runs, near, tolerance, interrupt_requested);
  for (size_t j = 0; j < near.size(); ++j) estimates[near_index[j]] = shifted[j];
  return estimates;
}

}  // namespace platebif
