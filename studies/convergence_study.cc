#include "studies/convergence_study.h"

#include "io/report_format.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/Eigenvalues>

#include "problems/plate_model.h"
#include "studies/estimated_modes.h"
#include "studies/refinement_error.h"

namespace platebif {
namespace {

std::string Report(double value) { return FormatForReport(value, 10); }

using Clock = ReportClock;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Largest over smallest eigenvalue of a symmetric positive definite matrix;
// +inf if the smallest computed eigenvalue is not positive.
double ConditionNumber(const Eigen::MatrixXd& matrix) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(matrix, Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success) return std::nan("");
  const double smallest = solver.eigenvalues()(0), largest = solver.eigenvalues()(matrix.rows() - 1);
  return smallest > 0.0 ? largest / smallest : std::numeric_limits<double>::infinity();
}

// The parameters `platebif modes` estimates a run of this series' basis
// with (studies/estimated_modes.h): the rate cap of the corner singularity
// the basis lacks, the noise floor and the smallest estimating size.
RefinementFamily FamilyParameters(const SceneSetup& setup, const DiscretizationSeries& series) {
  if (series.steps.empty()) return RefinementFamily();
  // A series of one function across is the strip's, as ConvergenceSequence
  // reads ritz.ny = 1.
  SceneSetup model = setup;
  if (series.steps.front().ny == 1) model.plate_model = PlateModelKind::kStrip;
  for (const RefinementFamily& family : RefinementFamilies(model)) {
    if (!family.steps.empty() && family.steps.front().basis == series.steps.front().basis) return family;
  }
  return RefinementFamily();
}

// Each run's own estimate, the one `platebif modes` gives at that
// discretization (docs/accuracy.md, "How the estimate is made"): from it and
// the three runs before it in its series, by EstimateRefinementError with the
// family's rate cap and noise floor; NaN when not certified or when fewer
// than four runs (or runs below the family's estimating size) precede it.
// Not three runs through the run itself: three values fit any rate exactly,
// and the graded 20 x 32 plate's fitted nx^-14.9 put its p_c error 4x too low.
void EstimateAlongSeries(const std::vector<int>& members, const RefinementFamily& family,
                         std::vector<ConvergenceRun>* runs, StudiedValue ConvergenceRun::*field, bool upper_bound,
                         bool nested, RefinementEstimate* last_triple) {
  std::vector<int> usable;
  for (const int index : members) {
    if ((*runs)[index].success && std::isfinite(((*runs)[index].*field).value)) usable.push_back(index);
  }
  for (size_t k = 0; k < usable.size(); ++k) {
    StudiedValue& value = (*runs)[usable[k]].*field;
    value.estimate = kNaN;
    if (k < 3 || (*runs)[usable[k - 3]].ritz.nx < family.min_estimating_size) continue;
    std::vector<double> sizes, values;
    for (size_t j = k - 3; j <= k; ++j) {
      sizes.push_back(family.RefinementSize((*runs)[usable[j]].ritz));
      values.push_back(((*runs)[usable[j]].*field).value);
    }
    const RefinementError error =
        EstimateRefinementError(sizes, values, upper_bound && nested, family.max_rate, family.noise);
    if (error.Certified()) value.estimate = error.relative_error;
  }
  // The observed rate of the last three runs (a description, not an estimate).
  if (usable.size() >= 3) {
    const size_t k = usable.size() - 3;
    const double sizes[3] = {family.RefinementSize((*runs)[usable[k]].ritz),
                             family.RefinementSize((*runs)[usable[k + 1]].ritz),
                             family.RefinementSize((*runs)[usable[k + 2]].ritz)};
    const double values[3] = {((*runs)[usable[k]].*field).value, ((*runs)[usable[k + 1]].*field).value,
                              ((*runs)[usable[k + 2]].*field).value};
    *last_triple = EstimateFromRefinements(sizes, values);
  }
  if (!(upper_bound && nested)) return;
  for (size_t k = 1; k < usable.size(); ++k) {
    StudiedValue& current = (*runs)[usable[k]].*field;
    const double previous = ((*runs)[usable[k - 1]].*field).value;
    current.increased = current.value - previous > kRoundingFloor * std::abs(previous);
  }
}

// A run's own estimate stands unless the study's most accurate run of the
// same parity subspace (smallest own estimate) shows it more than twice too
// small: |Q_i - Q_b| - e_b is a lower bound of the true error when e_b bounds
// Q_b's. Then, and for a run without an estimate of its own, the estimate is
// the upper bound |Q_i - Q_b| + e_b (relative). The most accurate run keeps
// its own.
void CrossCheckEstimates(std::vector<ConvergenceRun>* runs, StudiedValue ConvergenceRun::*field) {
  std::vector<double> own;
  for (const ConvergenceRun& run : *runs) own.push_back((run.*field).estimate);
  for (size_t i = 0; i < runs->size(); ++i) {
    StudiedValue& value = (*runs)[i].*field;
    if (!(*runs)[i].success || !std::isfinite(value.value)) continue;
    int best = -1;
    for (size_t j = 0; j < runs->size(); ++j) {
      const ConvergenceRun& other = (*runs)[j];
      if (j == i || !other.success || !std::isfinite((other.*field).value) || !std::isfinite(own[j]) ||
          other.ritz.symmetry != (*runs)[i].ritz.symmetry || !(std::isnan(own[i]) || own[j] < own[i])) {
        continue;
      }
      if (best < 0 || own[j] < own[best]) best = static_cast<int>(j);
    }
    if (best < 0) continue;
    const double reference = ((*runs)[best].*field).value;
    if (reference == 0.0) continue;
    const double gap = std::abs(value.value - reference) / std::abs(reference);
    if (std::isfinite(own[i]) && 2.0 * own[i] >= gap - own[best]) continue;
    value.estimate = gap + own[best];
  }
}

// Refinement estimates of every quantity along every series, then checked
// across the series.
void EstimateSeries(const SceneSetup& setup, const std::vector<DiscretizationSeries>& sequence,
                    const std::vector<std::vector<int>>& members, ConvergenceStudy::Summary* summary) {
  summary->series.clear();
  for (size_t s = 0; s < sequence.size(); ++s) {
    ConvergenceStudy::SeriesReport report;
    report.name = sequence[s].name;
    const RefinementFamily family = FamilyParameters(setup, sequence[s]);
    RefinementEstimate ignored;
    EstimateAlongSeries(members[s], family, &summary->runs, &ConvergenceRun::critical_load, true, sequence[s].nested,
                        &report.critical_load);
    EstimateAlongSeries(members[s], family, &summary->runs, &ConvergenceRun::second_critical_load, true,
                        sequence[s].nested, &ignored);
    EstimateAlongSeries(members[s], family, &summary->runs, &ConvergenceRun::varpi_squared, true, sequence[s].nested,
                        &report.varpi_squared);
    EstimateAlongSeries(members[s], family, &summary->runs, &ConvergenceRun::tip, false, sequence[s].nested,
                        &report.tip);
    summary->series.push_back(report);
  }
  for (StudiedValue ConvergenceRun::*field : {&ConvergenceRun::critical_load, &ConvergenceRun::second_critical_load,
                                              &ConvergenceRun::varpi_squared, &ConvergenceRun::tip}) {
    CrossCheckEstimates(&summary->runs, field);
  }
}

// The run with the smallest finite refinement estimate of `field`; without
// one, for an upper-bound quantity the run with the lowest value (Ritz
// values decrease towards the converged one); -1 if none.
int BestByEstimate(const std::vector<ConvergenceRun>& runs, StudiedValue ConvergenceRun::*field, bool upper_bound) {
  int best = -1;
  for (size_t i = 0; i < runs.size(); ++i) {
    const StudiedValue& value = runs[i].*field;
    if (!runs[i].success || !std::isfinite(value.value) || !std::isfinite(value.estimate)) continue;
    if (best < 0 || value.estimate < (runs[best].*field).estimate) best = static_cast<int>(i);
  }
  if (best >= 0 || !upper_bound) return best;
  for (size_t i = 0; i < runs.size(); ++i) {
    const StudiedValue& value = runs[i].*field;
    if (!runs[i].success || !std::isfinite(value.value)) continue;
    if (best < 0 || value.value < (runs[best].*field).value) best = static_cast<int>(i);
  }
  return best;
}

}  // namespace

bool ConvergenceStudy::Options::IsValid(std::string* error) const {
  if (!(post_load_factor == 0.0 || (post_load_factor > 1.0 && std::isfinite(post_load_factor)))) {
    if (error) {
      *error = "ConvergenceStudy::Options::post_load_factor = " + Report(post_load_factor) +
               ". Violated: post_load_factor = 0 or post_load_factor > 1";
    }
    return false;
  }
  if (!std::isnan(tolerance) && !(tolerance >= 1e-14 && tolerance < 1.0)) {
    if (error) {
      *error = "ConvergenceStudy::Options::tolerance = " + Report(tolerance) + ". Violated: 1e-14 <= tolerance < 1";
    }
    return false;
  }
  return post_buckling.IsValid(error);
}

std::string ConvergenceStudy::ToString(Summary::Status status) { return platebif::ToString(status); }

std::string ConvergenceStudy::Summary::BriefReport() const {
  std::ostringstream out;
  out << ConvergenceStudy::ToString(status) << ": " << runs.size() << " runs in " << Report(seconds_total) << " s";
  if (reference >= 0) out << ", reference " << runs[reference].ritz.Describe();
  if (!warnings.empty()) out << ", " << warnings.size() << " warning(s)";
  return out.str();
}

ConvergenceStudy::ConvergenceStudy(const Options& options) : options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
}

namespace {

using Summary = ConvergenceStudy::Summary;

// What the passes of one study share: its options, the summary they fill,
// the failures met so far, and the interrupt test that marks the summary.
struct StudyPass {
  const ConvergenceStudy::Options& options;
  const SceneSetup& setup;
  Clock::time_point start;
  Summary* summary;
  std::vector<std::string> failures;

  // True (and the summary marked interrupted) when interrupt_requested says stop.
  bool Interrupted() const {
    if (!options.interrupt_requested || !options.interrupt_requested()) return false;
    summary->status = Summary::Status::kInterrupted;
    summary->message = "interrupted after " + std::to_string(summary->runs.size()) + " runs";
    summary->seconds_total = SecondsSince(start);
    return true;
  }
};

// One run of the direct route: the trivial state's two lowest critical loads
// and lowest frequency, and the conditioning of M and K_b; false when
// interrupted (a run stopped midway, in its assembly or eigensolves, is not
// recorded).
bool DirectRun(const std::string& series, const RitzSettings& ritz, StudyPass* pass, ConvergenceRun* run) {
  const SceneSetup& setup = pass->setup;
  run->series = series;
  run->ritz = ritz;
  Clock::time_point phase = Clock::now();
  const PlateModel model(setup.scene.model, MakePlateBasis(ritz, setup.scene.model));
  if (pass->Interrupted()) return false;
  run->size = model.Size();
  const TrivialStateModes modes =
      ComputeTrivialStateModes(model, setup.scene.load, 2, pass->options.interrupt_requested);
  if (pass->Interrupted()) return false;
  run->seconds_direct = SecondsSince(phase);
  run->success = modes.success;
  run->message = modes.message;
  if (modes.success) {
    if (!modes.critical_loads.empty()) {
      run->critical_load.value = modes.critical_loads[0].load;
      run->critical_symmetry = modes.critical_loads[0].symmetry;
    }
    if (modes.critical_loads.size() > 1) run->second_critical_load.value = modes.critical_loads[1].load;
    run->varpi_squared.value = modes.frequencies.front().varpi_squared;
    run->varpi = modes.frequencies.front().Varpi().value_or(std::nan(""));
  } else {
    pass->failures.push_back(ritz.Describe() + ": " + modes.message);
  }
  phase = Clock::now();
  run->mass_condition = ConditionNumber(model.MassMatrix());
  if (pass->Interrupted()) return false;
  run->bending_condition = ConditionNumber(model.BendingMatrix());
  if (pass->Interrupted()) return false;
  run->seconds_condition = SecondsSince(phase);
  return true;
}

// Pass 1: the direct route for every run; *members[s] indexes series s's
// runs. False when interrupted.
bool DirectPass(const std::vector<DiscretizationSeries>& sequence, StudyPass* pass,
                std::vector<std::vector<int>>* members) {
  Summary& summary = *pass->summary;
  int total = 0;
  for (const DiscretizationSeries& series : sequence) total += static_cast<int>(series.steps.size());
  for (size_t s = 0; s < sequence.size(); ++s) {
    for (const RitzSettings& ritz : sequence[s].steps) {
      if (pass->Interrupted()) return false;
      if (pass->options.on_run) pass->options.on_run(static_cast<int>(summary.runs.size()) + 1, total, "direct", ritz);
      ConvergenceRun run;
      if (!DirectRun(sequence[s].name, ritz, pass, &run)) return false;
      (*members)[s].push_back(static_cast<int>(summary.runs.size()));
      summary.runs.push_back(std::move(run));
    }
  }
  for (const ConvergenceRun& run : summary.runs) {
    summary.has_critical_load = summary.has_critical_load || (run.success && std::isfinite(run.critical_load.value));
  }
  return true;
}

// The load the buckled state is computed at comes from the critical-load
// reference, chosen from the direct runs' estimates.
void ChooseReferences(const SceneSetup& setup, const std::vector<DiscretizationSeries>& sequence,
                      const std::vector<std::vector<int>>& members, Summary* summary) {
  EstimateSeries(setup, sequence, members, summary);
  summary->reference_critical_load = BestByEstimate(summary->runs, &ConvergenceRun::critical_load, true);
  summary->reference_second_critical_load = BestByEstimate(summary->runs, &ConvergenceRun::second_critical_load, true);
  summary->reference_varpi_squared = BestByEstimate(summary->runs, &ConvergenceRun::varpi_squared, true);
  summary->reference = summary->has_critical_load ? summary->reference_critical_load : summary->reference_varpi_squared;
}

// Pass 2: the buckled state at one load for every run within the work
// budget. False when interrupted.
bool PostBuckledPass(StudyPass* pass) {
  const ConvergenceStudy::Options& options = pass->options;
  Summary& summary = *pass->summary;
  if (!summary.has_critical_load || !(options.post_load_factor > 0.0)) return true;
  summary.post_load_factor = options.post_load_factor;
  summary.post_load = options.post_load_factor * summary.runs[summary.reference].critical_load.value;
  const PostBuckledSolver solver(options.post_buckling);
  const double budget =
      std::isfinite(options.post_work_budget)
          ? options.post_work_budget
          : DiscretizationWork(MakeRitzSettings(RitzBasisKind::kLegendre, 28, 28, ParitySubspace::kSymmetric));
  int number = 0;
  for (ConvergenceRun& run : summary.runs) {
    ++number;
    if (!run.success || !std::isfinite(run.critical_load.value)) continue;
    if (DiscretizationWork(run.ritz) > budget) {
      run.post_buckling.message = "skipped: its work exceeds the study's budget (that of legendre 28x28 symmetric)";
      continue;
    }
    if (pass->Interrupted()) return false;
    if (options.on_run) options.on_run(number, static_cast<int>(summary.runs.size()), "post-buckled", run.ritz);
    const Clock::time_point phase = Clock::now();
    const PlateModel model(pass->setup.scene.model, MakePlateBasis(run.ritz, pass->setup.scene.model));
    if (pass->Interrupted()) return false;
    run.post_buckling = solver.Solve(model, summary.post_load);
    if (pass->Interrupted()) return false;
    run.seconds_post = SecondsSince(phase);
    if (run.post_buckling.IsUsable()) {
      run.tip.value = run.post_buckling.tip;
    } else {
      pass->failures.push_back(run.ritz.Describe() + ": post-buckled state: " + run.post_buckling.BriefReport());
    }
  }
  return true;
}

// Each value's relative difference to its quantity's reference run.
void DifferencesToReferences(Summary* summary) {
  for (const auto& [field, reference_index] :
       {std::pair<StudiedValue ConvergenceRun::*, int>{&ConvergenceRun::critical_load,
                                                       summary->reference_critical_load},
        {&ConvergenceRun::second_critical_load, summary->reference_second_critical_load},
        {&ConvergenceRun::varpi_squared, summary->reference_varpi_squared},
        {&ConvergenceRun::tip, summary->reference_tip}}) {
    if (reference_index < 0) continue;
    const double target = (summary->runs[reference_index].*field).value;
    const ParitySubspace subspace = summary->runs[reference_index].ritz.symmetry;
    for (size_t i = 0; i < summary->runs.size(); ++i) {
      StudiedValue& value = summary->runs[i].*field;
      value.difference = std::numeric_limits<double>::quiet_NaN();
      // The full basis's second critical load may be the other parity's
      // first (measured: 45.48 against the symmetric 53.97 at c = 1): a
      // different mode, no difference to take.
      if (field == &ConvergenceRun::second_critical_load && summary->runs[i].ritz.symmetry != subspace) continue;
      if (static_cast<int>(i) != reference_index && std::isfinite(value.value) && std::isfinite(target) &&
          target != 0.0) {
        value.difference = std::abs(value.value - target) / std::abs(target);
      }
    }
  }
}

// Ritz values that increased under nested refinement, and a first critical
// mode outside the symmetric subspace.
void CollectWarnings(Summary* summary) {
  for (const ConvergenceRun& run : summary->runs) {
    for (const auto& [field, name] :
         {std::pair<StudiedValue ConvergenceRun::*, const char*>{&ConvergenceRun::critical_load, "first critical load"},
          {&ConvergenceRun::second_critical_load, "second critical load"},
          {&ConvergenceRun::varpi_squared, "lowest varpi^2"}}) {
      if ((run.*field).increased) {
        summary->warnings.push_back(run.ritz.Describe() + ": the " + name + " " + Report((run.*field).value) +
                                    " increased over the previous run of " + run.series +
                                    " (Ritz values of nested spaces must not: ill-conditioning?)");
      }
    }
    if (run.success && run.ritz.symmetry == ParitySubspace::kAll && std::isfinite(run.critical_load.value) &&
        run.ritz.ny > 1 && run.critical_symmetry != ModeSymmetry::kSymmetric) {
      summary->warnings.push_back(run.ritz.Describe() + ": the first critical mode is " +
                                  platebif::ToString(run.critical_symmetry) +
                                  ", so the symmetric subspace does not hold it");
    }
  }
}

// The observed rate at run `index` (from it and the two runs before it in
// its series, sizes as `family` measures them): a description of the pick,
// not its estimate.
RefinementEstimate ObservedRate(const Summary& summary, int index, StudiedValue ConvergenceRun::*field,
                                const RefinementFamily& family) {
  std::vector<int> before;
  for (int i = 0; i <= index; ++i) {
    const ConvergenceRun& run = summary.runs[i];
    if (run.series == summary.runs[index].series && run.success && std::isfinite((run.*field).value)) {
      before.push_back(i);
    }
  }
  if (before.size() < 3) return RefinementEstimate();
  double sizes[3], values[3];
  for (int k = 0; k < 3; ++k) {
    const ConvergenceRun& run = summary.runs[before[before.size() - 3 + k]];
    sizes[k] = family.RefinementSize(run.ritz);
    values[k] = (run.*field).value;
  }
  return EstimateFromRefinements(sizes, values);
}

// --tol on the study's own runs and their estimates (EstimateSeries, the
// same the est column shows): the run of least DiscretizationWork, among the
// ToleranceSequence's series, whose estimate of the controlled quantity is
// <= tolerance; without one, the run with the smallest estimate (reached =
// false); without any estimate, the reference run (estimate NaN).
void ApplyTolerance(const SceneSetup& setup, double tolerance, Summary* summary) {
  std::vector<std::string> names;
  for (const DiscretizationSeries& series : ToleranceSequence(setup)) names.push_back(series.name);
  StudiedValue ConvergenceRun::*field =
      summary->has_critical_load ? &ConvergenceRun::critical_load : &ConvergenceRun::varpi_squared;
  int pick = -1, best = -1;
  DiscretizationChoice& choice = summary->choice;
  choice = DiscretizationChoice();
  choice.tolerance = tolerance;
  for (size_t i = 0; i < summary->runs.size(); ++i) {
    const ConvergenceRun& run = summary->runs[i];
    if (std::find(names.begin(), names.end(), run.series) == names.end()) continue;
    ++choice.solves;
    const double estimate = (run.*field).estimate;
    if (!run.success || !std::isfinite(estimate)) continue;
    if (best < 0 || estimate < (summary->runs[best].*field).estimate) best = static_cast<int>(i);
    if (estimate <= tolerance &&
        (pick < 0 || DiscretizationWork(run.ritz) < DiscretizationWork(summary->runs[pick].ritz))) {
      pick = static_cast<int>(i);
    }
  }
  const int chosen = pick >= 0 ? pick : best >= 0 ? best : summary->reference;
  const ConvergenceRun& run = summary->runs[chosen];
  choice.reached = pick >= 0;
  choice.series = run.series;
  choice.estimated_in = run.ritz;
  choice.value = (run.*field).value;
  choice.estimate = (run.*field).estimate;
  DiscretizationSeries of_pick;
  of_pick.steps = {run.ritz};
  choice.refinement = ObservedRate(*summary, chosen, field, FamilyParameters(setup, of_pick));
  choice.quantity = summary->has_critical_load ? setup.scene.LoadName() : "varpi2";
  summary->tolerance_pick = chosen;
  // As ChooseDiscretization applies it: nx and ny in the scene's own family and subspace.
  summary->choice.ritz = setup.ritz;
  summary->choice.ritz.basis = summary->choice.estimated_in.basis;
  summary->choice.ritz.nx = summary->choice.estimated_in.nx;
  summary->choice.ritz.ny = summary->choice.estimated_in.ny;
  summary->choice.size = MakePlateBasis(summary->choice.ritz, setup.scene.model).Size();
}

// Completed when every run succeeded; else incomplete, the failures listed.
void Conclude(const std::vector<std::string>& failures, Summary* summary) {
  summary->status = failures.empty() ? Summary::Status::kCompleted : Summary::Status::kIncomplete;
  if (failures.empty()) {
    summary->message = "every run succeeded";
  } else {
    summary->message.clear();
    for (const std::string& failure : failures) summary->message += (summary->message.empty() ? "" : "; ") + failure;
  }
}

}  // namespace

ConvergenceStudy::Summary ConvergenceStudy::Run(const SceneSetup& setup) const {
  Summary summary;
  StudyPass pass{options_, setup, Clock::now(), &summary, {}};
  const std::vector<DiscretizationSeries> sequence = ConvergenceSequence(setup);
  if (sequence.empty()) {
    summary.status = Summary::Status::kFailed;
    summary.message = "ritz.basis = " + platebif::ToString(setup.ritz.basis) +
                      " has no refinement sequence (one function); use ritz.basis = legendre";
    return summary;
  }
  std::vector<std::vector<int>> members(sequence.size());
  if (!DirectPass(sequence, &pass, &members)) return summary;
  ChooseReferences(setup, sequence, members, &summary);
  if (summary.reference < 0) {
    summary.status = Summary::Status::kFailed;
    summary.message = "no run succeeded: " + pass.failures.front();
    summary.seconds_total = SecondsSince(pass.start);
    return summary;
  }
  if (!PostBuckledPass(&pass)) return summary;
  // Errors: from successive refinements, then against each quantity's reference.
  EstimateSeries(setup, sequence, members, &summary);
  summary.reference_tip = BestByEstimate(summary.runs, &ConvergenceRun::tip, false);
  DifferencesToReferences(&summary);
  CollectWarnings(&summary);
  if (std::isfinite(options_.tolerance)) ApplyTolerance(setup, options_.tolerance, &summary);
  Conclude(pass.failures, &summary);
  summary.seconds_total = SecondsSince(pass.start);
  return summary;
}

}  // namespace platebif
