#include "studies/estimated_modes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "io/report_format.h"
#include "problems/plate_model.h"
#include "problems/williams_corner.h"
#include "studies/discretization_choice.h"
#include "studies/plate_root_layer.h"
#include "studies/root_layer_series.h"

namespace platebif {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// RefinementFamily::noise of the plate families: five times the 2.1e-13
// offset from Greenhill's value that the enriched basis converges to at
// nu = 0 (tests/problems/estimated_modes_test.cc).
constexpr double kPlateNoise = 1e-12;
constexpr int kPlateMinEstimatingSize = 6;
constexpr double kRootLayerNoise = 2e-12;  // RefinementFamily::min_estimating_size

// The strip converges geometrically; its fifth critical load and frequency
// need about twice the functions of the first (measured: nx = 40 brings the
// fifth critical load of the translation strip to rounding).
constexpr int kStripMaxSize = 48;
// The plate's Legendre family, nx = ny (the enriched family's runs follow
// the plate's aspect: EnrichedPlateSizes, studies/discretization_choice.h).
const std::vector<int> kLegendreSizes = {4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30, 32};
// The graded splines need more functions across the free edges than along
// xi (docs/graded_basis.md).
const std::vector<std::pair<int, int>> kGradedSizes = {{10, 18}, {12, 20}, {14, 24}, {16, 26}, {20, 32}};

std::string Scientific(double value, int digits = 1) { return FormatScientific(value, digits); }

std::vector<ParitySubspace> ParitySubspaces(const SceneSetup& setup) {
  if (setup.plate_model == PlateModelKind::kStrip) return {ParitySubspace::kAll};
  if (setup.ritz.symmetry == ParitySubspace::kAll) return {ParitySubspace::kSymmetric, ParitySubspace::kAntisymmetric};
  return {setup.ritz.symmetry};
}

RitzSettings WithSymmetry(RitzSettings ritz, ParitySubspace symmetry) {
  ritz.symmetry = symmetry;
  return ritz;
}

// The values of one run in one parity subspace.
struct ParityRun {
  bool success = false;
  std::string message;
  int size = 0;
  std::vector<NaturalFrequency> frequencies;
  std::vector<CriticalLoad> critical_loads;
};

// An interrupt_requested that says stop (polled before the assembly, after
// it and inside the solves) gives success = false; the callers read the poll.
// arena holds the basis's and the model's construction scratch, workspace the
// eigensolves' scratch, both shared by the runs of a family.
ParityRun ComputeParityRun(const SceneSetup& setup, const RitzSettings& ritz, const InterruptPoll& interrupt_requested,
                           MatrixArena* arena, GeneralizedEigenWorkspace* workspace) {
  ParityRun run;
  if (!ritz.IsValid(nullptr)) {
    run.message = "not a valid discretization: " + ritz.Describe();
    return run;
  }
  run.message = kInterruptedMessage;
  if (StopRequested(interrupt_requested)) return run;
  TensorProductBasis basis = MakePlateBasis(ritz, setup.scene.model, arena);
  if (StopRequested(interrupt_requested)) return run;
  const PlateModel model(setup.scene.model, std::move(basis), arena);
  run.size = model.Size();
  const TrivialStateModes modes =
      ComputeTrivialStateModes(model, setup.scene.load, setup.mode_count, interrupt_requested, workspace);
  run.success = modes.success;
  run.message = modes.message;
  run.frequencies = modes.frequencies;
  run.critical_loads = modes.critical_loads;
  return run;
}

// Runs of one family, computed once each.
class FamilyRuns {
 public:
  FamilyRuns(const SceneSetup& setup, const RefinementFamily& family, const InterruptPoll& interrupt_requested,
             ModeEstimateScratch* scratch)
      : setup_(setup), family_(family), interrupt_requested_(interrupt_requested), scratch_(scratch) {}

  const ParityRun& Run(size_t step, ParitySubspace parity) {
    const auto key = std::make_pair(step, static_cast<int>(parity));
    auto found = runs_.find(key);
    if (found == runs_.end()) {
      found = runs_
                  .emplace(key, ComputeParityRun(setup_, WithSymmetry(family_.steps[step], parity),
                                                 interrupt_requested_, &scratch_->arena, &scratch_->workspace))
                  .first;
      ++solves_;
    }
    return found->second;
  }
  int solves() const { return solves_; }
  bool Interrupted() const { return StopRequested(interrupt_requested_); }

 private:
  const SceneSetup& setup_;
  const RefinementFamily& family_;
  const InterruptPoll& interrupt_requested_;
  std::map<std::pair<size_t, int>, ParityRun> runs_;
  int solves_ = 0;
  ModeEstimateScratch* scratch_;  // not owned
};

enum class Quantity { kFrequency, kCriticalLoad };

double ValueOf(const ParityRun& run, Quantity quantity, size_t index) {
  if (!run.success) return kNaN;
  if (quantity == Quantity::kFrequency) {
    return index < run.frequencies.size() ? run.frequencies[index].varpi_squared : kNaN;
  }
  return index < run.critical_loads.size() ? run.critical_loads[index].load : kNaN;
}

// Candidates of one parity at the family's step `last`: each value of the
// finest run with its estimate from the runs last - 3 .. last.
std::vector<EstimatedValue> EstimateParity(FamilyRuns* runs, const RefinementFamily& family, size_t last,
                                           ParitySubspace parity, Quantity quantity, const std::string& too_small) {
  const ParityRun& finest = runs->Run(last, parity);
  std::vector<EstimatedValue> estimated;
  if (!finest.success) return estimated;
  const size_t count = quantity == Quantity::kFrequency ? finest.frequencies.size() : finest.critical_loads.size();
  for (size_t index = 0; index < count; ++index) {
    EstimatedValue value;
    value.index_in_parity = static_cast<int>(index) + 1;
    if (quantity == Quantity::kFrequency) {
      value.value = finest.frequencies[index].varpi_squared;
      value.symmetry = finest.frequencies[index].symmetry;
    } else {
      value.value = finest.critical_loads[index].load;
      value.symmetry = finest.critical_loads[index].symmetry;
    }
    if (!too_small.empty() || last + 1 < kRunsPerEstimate) {
      value.error.value = value.value;
      value.error.reason = too_small.empty() ? "fewer than four runs" : too_small;
    } else if (family.steps[last + 1 - kRunsPerEstimate].nx < family.min_estimating_size) {
      value.error.value = value.value;
      value.error.reason = "runs too coarse to show an asymptotic regime (every run of the estimate needs nx >= " +
                           std::to_string(family.min_estimating_size) + ")";
    } else {
      std::vector<double> sizes, values;
      for (size_t step = last + 1 - kRunsPerEstimate; step <= last; ++step) {
        sizes.push_back(family.RefinementSize(family.steps[step]));
        values.push_back(ValueOf(runs->Run(step, parity), quantity, index));
      }
      value.error = EstimateRefinementError(sizes, values, family.nested, family.max_rate, family.noise);
    }
    estimated.push_back(value);
  }
  return estimated;
}

// The lowest `count` values over the parities, ascending.
std::vector<EstimatedValue> Merge(std::vector<EstimatedValue> values, int count) {
  std::stable_sort(values.begin(), values.end(),
                   [](const EstimatedValue& a, const EstimatedValue& b) { return a.value < b.value; });
  if (static_cast<int>(values.size()) > count) values.resize(count);
  return values;
}

// A narrow plate's clamped root holds its anticlastic curvature in a layer
// about b long (docs/model.md 3: the width terms grow as c^-4), which the
// corner-enriched runs resolve only once the coarsest of an estimate has
// nx^2 c >= kEnrichedRootLayerResolution. Below it their sequence looks
// asymptotic and the estimate falls short of the error (measured against the
// graded 24 x 24 and enriched 28 x 28 runs, which agree to 3e-8: 1.4 to 3.7
// times at c = 0.007 to 0.0185, nx^2 c = 0.5 to 1.4; covered from 2.3 on;
// tests/cli/narrow_plate_estimate_test.cc). The Legendre and graded
// families' estimates covered every case of the same sweep.
constexpr double kEnrichedRootLayerResolution = 2.0;

// Why the enriched runs ending at `last` cannot estimate a narrow plate's
// error, "" if they can.
std::string UnresolvedRootLayer(const SceneSetup& setup, const RefinementFamily& family, size_t last) {
  if (setup.plate_model != PlateModelKind::kPlate || last + 1 < kRunsPerEstimate) return "";
  const RitzSettings& coarsest = family.steps[last + 1 - kRunsPerEstimate];
  const double c = setup.scene.model.aspect_ratio;
  if (coarsest.basis != RitzBasisKind::kEnriched || coarsest.nx * coarsest.nx * c >= kEnrichedRootLayerResolution) {
    return "";
  }
  return "plate.c = " + FormatForReport(c, 3) +
         " is narrow for the enriched runs (ritz.nx = " + std::to_string(coarsest.nx) + " .. " +
         std::to_string(family.steps[last].nx) +
         "): their estimate is not certified below nx^2 c = " + FormatForReport(kEnrichedRootLayerResolution, 3) +
         " for the coarsest (the clamped root's layer, about b long); ritz.basis graded or a larger ritz.nx";
}

// The family's runs do not resolve the critical loads (unresolved_critical_loads).
void MarkUnresolvedCriticalLoads(const RefinementFamily& family, std::vector<EstimatedValue>* critical_loads) {
  if (family.unresolved_critical_loads.empty()) return;
  for (EstimatedValue& value : *critical_loads) {
    value.error = NotCertified(value.value, family.unresolved_critical_loads);
  }
}

// The largest estimate of the values the family resolves (EstimatedModes::WorstError
// without the critical loads of a family that does not resolve them).
double WorstResolvedError(const EstimatedModes& candidate, const RefinementFamily& family) {
  if (family.unresolved_critical_loads.empty()) return candidate.WorstError();
  EstimatedModes frequencies_only = candidate;
  frequencies_only.critical_loads.clear();
  return frequencies_only.WorstError();
}

// The reported values of the family's step `last`.
EstimatedModes Assemble(const SceneSetup& setup, FamilyRuns* runs, const RefinementFamily& family, size_t last,
                        std::string too_small) {
  if (too_small.empty()) too_small = UnresolvedRootLayer(setup, family, last);
  EstimatedModes result;
  result.family = family.name;
  result.ritz = family.steps[last];
  result.ritz.symmetry = setup.plate_model == PlateModelKind::kStrip ? ParitySubspace::kAll : setup.ritz.symmetry;
  std::vector<EstimatedValue> frequencies, critical_loads;
  bool success = true;
  for (const ParitySubspace parity : ParitySubspaces(setup)) {
    const ParityRun& run = runs->Run(last, parity);
    if (!run.success) {
      success = false;
      result.message = run.message;
      continue;
    }
    result.basis_size += run.size;
    for (EstimatedValue& value : EstimateParity(runs, family, last, parity, Quantity::kFrequency, too_small)) {
      frequencies.push_back(value);
    }
    for (EstimatedValue& value : EstimateParity(runs, family, last, parity, Quantity::kCriticalLoad, too_small)) {
      critical_loads.push_back(value);
    }
  }
  if (!success) return result;
  MarkUnresolvedCriticalLoads(family, &critical_loads);
  result.frequencies = Merge(frequencies, setup.mode_count);
  result.critical_loads = Merge(critical_loads, setup.mode_count);
  for (const EstimatedValue& value : result.frequencies) {
    result.modes.frequencies.push_back({value.value, value.symmetry, Eigen::VectorXd()});
  }
  for (const EstimatedValue& value : result.critical_loads) {
    result.modes.critical_loads.push_back({value.value, value.symmetry, Eigen::VectorXd()});
  }
  result.modes.success = true;
  result.modes.status = RunStatus::kCompleted;
  result.modes.message = "ok";
  result.status = EstimatedModes::Status::kExplicit;
  result.message = "ok";
  return result;
}

double RunWork(const RefinementFamily& family, size_t step, const SceneSetup& setup) {
  double work = 0.0;
  for (const ParitySubspace parity : ParitySubspaces(setup)) {
    work += DiscretizationWork(WithSymmetry(family.steps[step], parity));
  }
  return work;
}

// docs/accuracy.md: the Williams exponents m of the plate's corners
// (problems/williams_corner.h); a basis that lacks rho^m converges in
// eigenvalues like nx^-4 (Re m - 1). The enriched basis holds every
// clamped-free exponent with Re m below its cut-off, so the next one of the
// root corners, or the free-free tip corners' leading one (no basis
// enriches those; nu = 0.3: m = 2.757, rate 7.0, below the root corners'
// next 9.9), sets its rate, whichever is slower.
double SingularRate(const SceneSetup& setup, bool enriched) {
  const double nu = setup.scene.model.poisson_ratio;
  const double cutoff =
      enriched ? EnrichedCornerOptions(MakeRitzSettings(RitzBasisKind::kEnriched, 6, 6, ParitySubspace::kAll),
                                       setup.scene.model)
                     .max_real_part
               : 1.0;
  double rate = std::numeric_limits<double>::infinity();
  for (const WilliamsExponent& exponent : WilliamsExponents(nu, 12.0)) {
    if (exponent.m.real() > cutoff + 1e-12) {
      rate = 4.0 * (exponent.m.real() - 1.0);
      break;
    }
  }
  const std::vector<WilliamsExponent> tip = WilliamsExponents(nu, 12.0, WedgeEdges::kFreeFree);
  if (!tip.empty()) rate = std::min(rate, 4.0 * (tip.front().m.real() - 1.0));
  return rate;
}

RefinementFamily PlateFamily(const std::string& name, RitzBasisKind basis,
                             const std::vector<std::pair<int, int>>& sizes) {
  RefinementFamily family;
  family.name = name;
  family.noise = kPlateNoise;
  family.min_estimating_size = kPlateMinEstimatingSize;
  for (const auto& [nx, ny] : sizes) family.steps.push_back(MakeRitzSettings(basis, nx, ny, ParitySubspace::kAll));
  return family;
}

// The small hub's graded runs along eta (PlateRootLayerRuns), in the
// symmetric subspace, where the first critical speed lies.
RefinementFamily PlateRootLayerFamily(const SceneSetup& setup) {
  RefinementFamily family;
  family.name = "graded root-layer";
  family.steps = PlateRootLayerRuns(setup.scene.model.hub_radius_ratio);
  family.nested = false;  // graded meshes of growing size need not contain one another
  family.max_rate = std::numeric_limits<double>::infinity();
  family.noise = kPlateNoise;
  family.min_estimating_size = kPlateMinEstimatingSize;
  family.rate_in_ny = true;  // the runs refine along eta only
  family.parities = {ParitySubspace::kSymmetric};
  family.first_critical_load_only = true;
  family.correction = PlateRootLayerCorrection(setup);
  return family;
}

constexpr char kUnresolvedRootLayer[] =
    "the refinement families' runs (ritz.nx <= 40) do not resolve the root boundary layer of width ~|r|";

std::vector<std::pair<int, int>> Square(const std::vector<int>& sizes) {
  std::vector<std::pair<int, int>> pairs;
  for (const int size : sizes) pairs.emplace_back(size, size);
  return pairs;
}

}  // namespace

std::string ToString(EstimatedModes::Status status) {
  switch (status) {
    case EstimatedModes::Status::kReached: return "reached";
    case EstimatedModes::Status::kNotReached: return "not_reached";
    case EstimatedModes::Status::kExplicit: return "explicit";
    case EstimatedModes::Status::kFailed: return "failed";
    case EstimatedModes::Status::kInterrupted: return "interrupted";
  }
  return "unknown";
}

std::vector<RefinementFamily> RefinementFamilies(const SceneSetup& setup) {
  if (setup.ritz.basis == RitzBasisKind::kPaper) return {};
  if (setup.plate_model == PlateModelKind::kStrip) {
    // A small internal hub's root boundary layer needs nx ~ 4 / sqrt(|r|)
    // (studies/root_layer_series.h).
    if (const std::optional<DiscretizationSeries> layer = RootLayerSeriesFor(setup)) {
      RefinementFamily family;
      family.name = layer->name;
      family.steps = layer->steps;
      family.nested = layer->nested;
      // The pencil's rounding at gamma_c^2 ~ 2 / r^2: 1e-12 relative at
      // r = -0.001 (nx = 126 .. 140 scatter by 8e-13 about the ODE reference).
      family.noise = kRootLayerNoise;
      return {family};
    }
    std::vector<int> sizes;
    for (int nx = 4; nx <= kStripMaxSize; nx += 2) sizes.push_back(nx);
    RefinementFamily strip;
    strip.name = "legendre strip";
    for (const int nx : sizes)
      strip.steps.push_back(MakeRitzSettings(RitzBasisKind::kLegendre, nx, 1, ParitySubspace::kAll));
    return {strip};
  }
  std::vector<RefinementFamily> families;
  const double c = setup.scene.model.aspect_ratio;
  families.push_back(PlateFamily("enriched", RitzBasisKind::kEnriched, EnrichedPlateSizes(c)));
  families.back().rate_in_ny = EnrichedRefinedInNy(c);
  families.back().max_rate = SingularRate(setup, true);
  families.push_back(PlateFamily("legendre", RitzBasisKind::kLegendre, Square(kLegendreSizes)));
  families.back().max_rate = SingularRate(setup, false);
  RefinementFamily graded;
  graded.name = "graded";
  graded.nested = false;  // graded meshes of growing size need not contain one another
  graded.noise = kPlateNoise;
  graded.min_estimating_size = kPlateMinEstimatingSize;
  // Graded spans resolve the leading singularity only partly: twice the
  // polynomial rate, a bound its measured rates stay below (docs/graded_basis.md).
  graded.max_rate = 2.0 * SingularRate(setup, false);
  for (const auto& [nx, ny] : kGradedSizes) {
    const RitzSettings ritz = MakeRitzSettings(RitzBasisKind::kGraded, nx, ny, ParitySubspace::kAll);
    if (ritz.IsValid(nullptr)) graded.steps.push_back(ritz);
  }
  if (graded.steps.size() >= kRunsPerEstimate) families.push_back(graded);
  if (HasPlateRootLayer(setup)) {
    // A small internal hub's root boundary layer (studies/plate_root_layer.h):
    // the families above do not resolve it, the graded root-layer runs its
    // first critical speed, corrected by the strip.
    for (RefinementFamily& family : families) family.unresolved_critical_loads = kUnresolvedRootLayer;
    families.push_back(PlateRootLayerFamily(setup));
  }
  return families;
}

int AspectFamilyIndex(const SceneSetup& setup) {
  const double c = setup.scene.model.aspect_ratio;
  if (setup.plate_model != PlateModelKind::kPlate || setup.ritz.basis != RitzBasisKind::kEnriched ||
      !EnrichedSizesFollowAspect(c)) {
    return -1;
  }
  const std::vector<std::pair<int, int>> sizes = EnrichedPlateSizes(c);
  const auto found = std::find(sizes.begin(), sizes.end(), std::make_pair(setup.ritz.nx, setup.ritz.ny));
  return found == sizes.end() ? -1 : static_cast<int>(found - sizes.begin());
}

RefinementFamily FamilyEndingAt(const SceneSetup& setup) {
  const int aspect_index = AspectFamilyIndex(setup);
  if (aspect_index + 1 >= kRunsPerEstimate) {
    // The runs `modes` refines this plate in (RefinementFamilies), as many
    // as an estimate takes.
    RefinementFamily family = RefinementFamilies(setup).front();
    family.steps.erase(family.steps.begin() + aspect_index + 1, family.steps.end());
    family.steps.erase(family.steps.begin(), family.steps.end() - kRunsPerEstimate);
    return family;
  }
  RefinementFamily family;
  family.name = ToString(setup.ritz.basis) + (setup.plate_model == PlateModelKind::kStrip ? " strip" : "");
  family.nested = setup.ritz.basis != RitzBasisKind::kGraded;
  if (setup.plate_model == PlateModelKind::kPlate) {
    family.noise = kPlateNoise;
    family.min_estimating_size = kPlateMinEstimatingSize;
    family.max_rate = setup.ritz.basis == RitzBasisKind::kGraded
                          ? 2.0 * SingularRate(setup, false)
                          : SingularRate(setup, setup.ritz.basis == RitzBasisKind::kEnriched);
  }
  for (int shift = 2 * (kRunsPerEstimate - 1); shift >= 0; shift -= 2) {
    RitzSettings ritz = setup.ritz;
    ritz.symmetry = ParitySubspace::kAll;
    ritz.nx -= shift;
    if (setup.plate_model == PlateModelKind::kPlate) ritz.ny -= shift;
    if (shift > 0 && !ritz.IsValid(nullptr)) continue;
    family.steps.push_back(ritz);
  }
  return family;
}

double EstimatedModes::WorstError() const {
  double worst = 0.0;
  for (const std::vector<EstimatedValue>* list : {&frequencies, &critical_loads}) {
    for (const EstimatedValue& value : *list) {
      if (!value.error.Certified()) return std::numeric_limits<double>::infinity();
      worst = std::max(worst, value.error.relative_error);
    }
  }
  return worst;
}

std::string EstimatedModes::Describe() const {
  std::ostringstream out;
  out << ritz.Describe() << " [" << family << "]: ";
  const double worst = WorstError();
  switch (status) {
    case Status::kReached:
      out << "every reported value within " << Scientific(tolerance, 0) << " (worst estimate " << Scientific(worst)
          << ")";
      break;
    case Status::kNotReached:
      out << "tolerance " << Scientific(tolerance, 0) << " NOT reached by the refinement families; the best run, "
          << (std::isfinite(worst) ? "worst estimate " + Scientific(worst) : std::string("some values not certified"));
      break;
    case Status::kExplicit:
      out << "the scene's own discretization, "
          << (std::isfinite(worst) ? "worst estimate " + Scientific(worst) : std::string("some values not certified"));
      break;
    case Status::kFailed: out << "failed: " << message; break;
    case Status::kInterrupted: out << "interrupted"; break;
  }
  out << "; " << solves << " solves, " << Scientific(seconds) << " s";
  return out.str();
}

FamilyCriticalLoad EstimateFamilyCriticalLoad(const SceneSetup& setup, const RefinementFamily& family,
                                              ParitySubspace parity, double tolerance,
                                              const InterruptPoll& interrupt_requested, ModeEstimateScratch* scratch) {
  FamilyCriticalLoad load;  // the latest candidate; a later run that fails leaves it as it is
  ModeEstimateScratch own;
  FamilyRuns runs(setup, family, interrupt_requested, scratch != nullptr ? scratch : &own);
  int correction_solves = 0;
  for (size_t step = 0; step < family.steps.size(); ++step) {
    const RitzSettings ritz = WithSymmetry(family.steps[step], parity);
    const ParityRun& run = runs.Run(step, parity);
    load.solves = runs.solves() + correction_solves;
    load.interrupted = runs.Interrupted();
    if (load.interrupted) return load;
    if (!run.success || run.critical_loads.empty()) {
      if (!load.found) load.message = ritz.Describe() + ": " + (run.success ? "no critical speed" : run.message);
      return load;
    }
    if (step + 1 < kRunsPerEstimate) continue;
    EstimatedValue value = EstimateParity(&runs, family, step, parity, Quantity::kCriticalLoad, "").front();
    const double uncorrected = value.value;
    if (family.correction) {
      const CriticalLoadCorrection correction = family.correction(ritz, uncorrected, interrupt_requested);
      correction_solves += correction.solves;
      load.solves = runs.solves() + correction_solves;
      load.interrupted = correction.interrupted;
      if (!correction.success) {
        if (!load.found) load.message = correction.message;
        return load;
      }
      const RefinementError refinement = value.error;
      value.value = uncorrected - correction.correction;
      value.error =
          refinement.Certified()
              ? Certified(value.value, refinement.relative_error + correction.relative_error,
                          family.name + " runs (" + ritz.Describe() + "), " + correction.method + "; refinement " +
                              refinement.method + ", " + Scientific(refinement.relative_error))
              : NotCertified(value.value, family.name + " runs (" + ritz.Describe() + "): " + refinement.reason +
                                              correction.uncertified_note);
    }
    load.found = true;
    load.ritz = ritz;
    load.uncorrected = uncorrected;
    load.value = value;
    if (value.error.Certified() && value.error.relative_error <= tolerance) break;
  }
  return load;
}

namespace {

// The cheapest run of the families that resolve every value they report
// (not first_critical_load_only), as EstimateModesToTolerance says; its
// tolerance and time are the caller's to set.
EstimatedModes ChooseAmongFamilies(const SceneSetup& setup, const std::vector<RefinementFamily>& families,
                                   double tolerance, const InterruptPoll& interrupt_requested,
                                   ModeEstimateScratch* scratch) {
  std::optional<EstimatedModes> reached, best;
  double reached_work = std::numeric_limits<double>::infinity();
  double best_worst = std::numeric_limits<double>::infinity();
  int solves = 0;
  bool interrupted = false;
  std::string first_failure;  // the first failed run and why, for a result with no run
  ModeEstimateScratch own;
  for (const RefinementFamily& family : families) {
    if (family.first_critical_load_only) continue;
    FamilyRuns runs(setup, family, interrupt_requested, scratch != nullptr ? scratch : &own);
    for (size_t step = 0; step < family.steps.size(); ++step) {
      if (RunWork(family, step, setup) >= reached_work) break;
      bool failed = false;
      for (const ParitySubspace parity : ParitySubspaces(setup)) {
        const ParityRun& run = runs.Run(step, parity);
        if (!run.success && !failed && first_failure.empty()) {
          first_failure = family.steps[step].Describe() + ": " + run.message;
        }
        failed = failed || !run.success;
      }
      interrupted = runs.Interrupted();
      if (failed || interrupted) break;  // larger runs of a family that fails fail too (conditioning)
      if (step + 1 < kRunsPerEstimate) continue;
      EstimatedModes candidate = Assemble(setup, &runs, family, step, "");
      const double worst = WorstResolvedError(candidate, family);
      if (worst <= tolerance) {
        reached = candidate;
        reached_work = RunWork(family, step, setup);
        break;
      }
      if (!best || worst < best_worst || (!std::isfinite(best_worst) && !std::isfinite(worst))) {
        best = candidate;
        best_worst = worst;
      }
    }
    solves += runs.solves();
    if (interrupted) break;
  }
  EstimatedModes result;
  if (interrupted) {
    result.status = EstimatedModes::Status::kInterrupted;
    result.message = kInterruptedMessage;
  } else if (reached) {
    result = *reached;
    result.status = EstimatedModes::Status::kReached;
  } else if (best) {
    result = *best;
    result.status = EstimatedModes::Status::kNotReached;
  } else {
    result.status = EstimatedModes::Status::kFailed;
    result.message = "no run of the refinement families succeeded; the first, " + first_failure;
  }
  result.solves = solves;
  return result;
}

// `load` (of a first_critical_load_only family) in the place of the first
// critical load of its parity in `result`, the list kept ascending and
// setup.mode_count long; not found, the result says why.
void TakeFirstCriticalLoad(const SceneSetup& setup, const RefinementFamily& family, const FamilyCriticalLoad& load,
                           EstimatedModes* result) {
  result->solves += load.solves;
  if (!load.found) {
    if (!result->critical_loads.empty()) {
      result->message = result->critical_loads.front().error.reason + "; the " + family.name +
                        " runs found none either (" + load.message + ")";
    } else {
      result->message = "the " + family.name + " runs found no critical load (" + load.message + ")";
    }
    return;
  }
  std::vector<EstimatedValue> loads;
  const ModeSymmetry symmetry = load.value.symmetry;
  bool replaced = false;
  for (const EstimatedValue& value : result->critical_loads) {
    if (!replaced && value.symmetry == symmetry && value.index_in_parity == 1) {
      replaced = true;
      continue;
    }
    loads.push_back(value);
  }
  loads.push_back(load.value);
  result->critical_loads = Merge(loads, setup.mode_count);
  result->modes.critical_loads.clear();
  for (const EstimatedValue& value : result->critical_loads) {
    result->modes.critical_loads.push_back({value.value, value.symmetry, Eigen::VectorXd()});
  }
  result->family += "; the first critical load from " + family.name + " runs";
}

}  // namespace

EstimatedModes EstimateModesToTolerance(const SceneSetup& setup, double tolerance,
                                        const InterruptPoll& interrupt_requested, ModeEstimateScratch* scratch) {
  if (!(tolerance >= kMinTolerance && tolerance <= kMaxTolerance)) {
    throw std::invalid_argument("EstimateModesToTolerance: tolerance = " + Scientific(tolerance) +
                                ". Violated: 1e-13 <= tolerance <= 0.1");
  }
  const std::vector<RefinementFamily> families = RefinementFamilies(setup);
  if (families.empty()) throw std::invalid_argument("EstimateModesToTolerance: the paper basis has no refinement");
  const auto start = std::chrono::steady_clock::now();
  EstimatedModes result = ChooseAmongFamilies(setup, families, tolerance, interrupt_requested, scratch);
  for (const RefinementFamily& family : families) {
    if (!family.first_critical_load_only) continue;
    if (result.status != EstimatedModes::Status::kReached && result.status != EstimatedModes::Status::kNotReached) {
      break;
    }
    for (const ParitySubspace parity : family.parities) {
      const FamilyCriticalLoad load =
          EstimateFamilyCriticalLoad(setup, family, parity, tolerance, interrupt_requested, scratch);
      if (load.interrupted) {
        result = EstimatedModes();
        result.status = EstimatedModes::Status::kInterrupted;
        result.message = kInterruptedMessage;
        break;
      }
      TakeFirstCriticalLoad(setup, family, load, &result);
      result.status = load.found && result.WorstError() <= tolerance ? EstimatedModes::Status::kReached
                                                                     : EstimatedModes::Status::kNotReached;
    }
  }
  result.tolerance = tolerance;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

EstimatedModes EstimateModesAt(const SceneSetup& setup, const InterruptPoll& interrupt_requested,
                               ModeEstimateScratch* scratch) {
  const auto start = std::chrono::steady_clock::now();
  RefinementFamily family = FamilyEndingAt(setup);
  std::string too_small;
  if (setup.ritz.basis == RitzBasisKind::kPaper) {
    too_small = "one assumed function (ritz.basis = paper): nothing to refine";
  } else if (static_cast<int>(family.steps.size()) < kRunsPerEstimate) {
    too_small = "the basis is too small to estimate its error (the three runs below it do not exist)";
  }
  ModeEstimateScratch own;
  FamilyRuns runs(setup, family, interrupt_requested, scratch != nullptr ? scratch : &own);
  EstimatedModes result = Assemble(setup, &runs, family, family.steps.size() - 1, too_small);
  result.status = result.modes.success ? EstimatedModes::Status::kExplicit : EstimatedModes::Status::kFailed;
  if (runs.Interrupted()) {
    result = EstimatedModes();
    result.status = EstimatedModes::Status::kInterrupted;
    result.message = kInterruptedMessage;
  }
  result.solves = runs.solves();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

EstimatedModes EstimateModes(const SceneSetup& setup, const std::optional<double>& tolerance,
                             const InterruptPoll& interrupt_requested, ModeEstimateScratch* scratch) {
  if (!tolerance && (setup.ritz_sizes_given || setup.ritz.basis == RitzBasisKind::kPaper)) {
    return EstimateModesAt(setup, interrupt_requested, scratch);
  }
  return EstimateModesToTolerance(setup, tolerance.value_or(kDefaultTolerance), interrupt_requested, scratch);
}

}  // namespace platebif
