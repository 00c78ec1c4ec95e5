#include "studies/plate_root_layer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "io/report_format.h"
#include "problems/plate_model.h"
#include "problems/trivial_state_modes.h"
#include "settings/accuracy_target.h"
#include "studies/root_layer_series.h"

namespace platebif {
namespace {

constexpr int kSmallestSize = 20;
// Beyond about 26 root layers (with ny = 42) the graded basis loses
// definiteness in double precision (measured: degree 10 holds at 35 x 42, 26
// layers, not at 40 x 42; degree 8 not at 35 x 1, 28 layers); below
// r = -1e-4 the layers then reach less deep.
constexpr int kLargestLayers = 26;
// The layers reach below |r| / kLayerDepth (measured, degree 10: at |r| / 25
// the corrected value is 1.9e-9 from that at |r| / 100 for r = -0.02; at
// r = -0.001, nx = 29, 32, 35 agree to 2e-13 once corrected).
constexpr double kLayerDepth = 50.0;
const int kEtaSizes[] = {30, 34, 38, 42};
// The reported runs' spline degree, and the other degree whose corrected
// value estimates what the correction leaves along xi.
constexpr int kRootLayerDegree = 10;
constexpr int kCrossCheckDegree = 8;
// RefinementFamily::noise of the plate families (studies/estimated_modes.cc).
constexpr double kPlateNoise = 1e-12;

// The first critical load of one run; NaN with *message when it has none.
double FirstCriticalLoad(const PlateModelParameters& plate, const RitzSettings& ritz, double load,
                         const InterruptPoll& interrupt_requested, MatrixArena* arena,
                         GeneralizedEigenWorkspace* workspace, std::string* message) {
  TensorProductBasis basis = MakePlateBasis(ritz, plate, arena);
  const PlateModel model(plate, std::move(basis), arena);
  const TrivialStateModes modes = ComputeTrivialStateModes(model, load, 1, interrupt_requested, workspace);
  if (!modes.success) {
    *message = ritz.Describe() + ": " + modes.message;
    return std::nan("");
  }
  if (modes.critical_loads.empty()) {
    *message = ritz.Describe() + ": no critical speed";
    return std::nan("");
  }
  return modes.critical_loads.front().load;
}

// The strip's first critical speed, converged by its root-layer series
// (studies/root_layer_series.h), and its estimate.
EstimatedValue StripCriticalSpeed(const SceneSetup& setup, const InterruptPoll& interrupt_requested, int* solves) {
  SceneSetup strip = setup;
  strip.plate_model = PlateModelKind::kStrip;
  strip.ritz = MakeRitzSettings(RitzBasisKind::kLegendre, 12, 1, ParitySubspace::kAll);
  strip.ritz_sizes_given = false;
  strip.mode_count = 1;
  if (RootLayerSeries(setup.scene.model.hub_radius_ratio).steps.back().nx >= kRootLayerLargestSize) {
    const double r = setup.scene.model.hub_radius_ratio;
    EstimatedValue speed;
    speed.value = StripSmallHubExpansion(r);
    speed.error = Certified(speed.value, std::max(StripSmallHubExpansionError(r), 1e-15),
                            "the strip's expansion 2 / r^2 + 4 / |r| + 5 + 4 |r|");
    return speed;
  }
  const EstimatedModes modes = EstimateModesToTolerance(strip, kRootLayerDefaultTolerance, interrupt_requested);
  *solves += modes.solves;
  if (modes.critical_loads.empty()) {
    EstimatedValue none;
    none.error = NotCertified(std::nan(""), "the strip's root-layer series found no critical speed");
    return none;
  }
  return modes.critical_loads.front();
}

bool IsFirstSymmetric(const EstimatedValue& value) {
  return value.symmetry == ModeSymmetry::kSymmetric && value.index_in_parity == 1;
}

}  // namespace

double StripSmallHubExpansion(double r) {
  const double a = std::abs(r);
  return 2.0 / (r * r) + 4.0 / a + 5.0 + 4.0 * a;
}

double StripSmallHubExpansionError(double r) { return 0.5 * r * r * r * r; }

bool HasPlateRootLayer(const SceneSetup& setup) {
  const double r = setup.scene.model.hub_radius_ratio;
  return setup.scene.kind == SceneKind::kRotation && setup.plate_model == PlateModelKind::kPlate &&
         setup.ritz.basis != RitzBasisKind::kPaper && setup.ritz.symmetry != ParitySubspace::kAntisymmetric &&
         r < 0.0 && r > -kPlateRootLayerLargestRadius;
}

std::vector<RitzSettings> PlateRootLayerRuns(double hub_radius_ratio, int degree) {
  RitzSettings ritz = MakeRitzSettings(RitzBasisKind::kGraded, kSmallestSize, 1, ParitySubspace::kSymmetric);
  ritz.degree = degree;
  const int layers =
      static_cast<int>(std::ceil(std::log(std::abs(hub_radius_ratio) / kLayerDepth) / std::log(ritz.GradedGrading())));
  ritz.nx = std::max(kSmallestSize, degree - 1 + std::min(layers, kLargestLayers));
  std::vector<RitzSettings> runs;
  for (const int ny : kEtaSizes) {
    ritz.ny = ny;
    runs.push_back(ritz);
  }
  return runs;
}

PlateRootLayerSpeed ComputePlateRootLayerSpeed(const SceneSetup& setup, const InterruptPoll& interrupt_requested) {
  PlateRootLayerSpeed speed;
  const double r = setup.scene.model.hub_radius_ratio;
  const std::vector<RitzSettings> runs = PlateRootLayerRuns(r, kRootLayerDegree);
  MatrixArena arena;  // the runs grow one after another: one scratch (core/linalg/matrix_arena.h)
  GeneralizedEigenWorkspace workspace;
  // One run's first critical speed; false (speed.message says why) when it
  // has none, failed or was interrupted.
  auto solve = [&](const RitzSettings& ritz, double* value) {
    if (StopRequested(interrupt_requested)) {
      speed.interrupted = true;
      return false;
    }
    ++speed.solves;
    *value = FirstCriticalLoad(setup.scene.model, ritz, setup.scene.load, interrupt_requested, &arena, &workspace,
                               &speed.message);
    speed.interrupted = StopRequested(interrupt_requested);
    return std::isfinite(*value) && !speed.interrupted;
  };
  auto strip_of = [](RitzSettings ritz) {
    ritz.ny = 1;
    ritz.symmetry = ParitySubspace::kAll;
    return ritz;
  };
  std::vector<double> sizes, values;
  for (const RitzSettings& ritz : runs) {
    double value = 0.0;
    if (!solve(ritz, &value)) return speed;
    values.push_back(value);
    sizes.push_back(ritz.ny);
  }
  speed.ritz = runs.back();
  RitzSettings other = PlateRootLayerRuns(r, kCrossCheckDegree).back();
  double graded_strip = 0.0, other_plate = 0.0, other_strip = 0.0;
  if (!solve(strip_of(speed.ritz), &graded_strip) || !solve(other, &other_plate) ||
      !solve(strip_of(other), &other_strip)) {
    return speed;
  }
  const EstimatedValue strip = StripCriticalSpeed(setup, interrupt_requested, &speed.solves);
  if (StopRequested(interrupt_requested)) {
    speed.interrupted = true;
    return speed;
  }
  if (!strip.error.Certified()) {
    speed.message = "the strip's critical speed: " + strip.error.reason;
    return speed;
  }
  // The xi mesh's error, the same on the plate's critical mode as on the
  // strip's (its eta-uniform part), taken off.
  speed.found = true;
  speed.uncorrected = values.back();
  speed.value = values.back() - (graded_strip - strip.value);
  const double cross_check = other_plate - (other_strip - strip.value);
  // Graded meshes of growing size need not contain one another: not nested.
  const RefinementError eta =
      EstimateRefinementError(sizes, values, false, std::numeric_limits<double>::infinity(), kPlateNoise);
  if (!eta.Certified()) {
    // The plate's Ritz space holds the eta-uniform functions, on which its
    // energies are the strip's (docs/model.md 3): the strip's speed bounds it.
    speed.error =
        NotCertified(speed.value,
                     "the graded runs along eta (ritz.ny <= 42, the most that stay definite) "
                     "do not resolve the free edges' part of the root layer: " +
                         eta.reason + "; the plate's gamma2 is below the strip's " + FormatForReport(strip.value, 10));
    return speed;
  }
  speed.eta_error = eta.relative_error;
  // Twice the change between the two degrees: the change of a pair is no
  // bound on either (measured: the degree 10 value is 2.6e-9 from the
  // enriched reference at r = -0.01, where the change is 1.2e-9).
  speed.xi_error = 2.0 * std::abs(speed.value - cross_check) / speed.value + strip.error.relative_error;
  speed.error = Certified(speed.value, speed.eta_error + speed.xi_error,
                          "graded root-layer runs (" + speed.ritz.Describe() + "), less the xi mesh's error " +
                              FormatScientific((graded_strip - strip.value) / strip.value, 1) +
                              " on the strip: along eta " + eta.method + ", " + FormatScientific(speed.eta_error, 1) +
                              "; along xi " + FormatScientific(speed.xi_error, 1) + " (against degree " +
                              std::to_string(kCrossCheckDegree) + ", " + other.Describe() + ", corrected alike)");
  return speed;
}

void ResolvePlateRootLayer(const SceneSetup& setup, const InterruptPoll& interrupt_requested, EstimatedModes* result) {
  if (!HasPlateRootLayer(setup)) return;
  if (result->status != EstimatedModes::Status::kReached && result->status != EstimatedModes::Status::kNotReached) {
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  const PlateRootLayerSpeed speed = ComputePlateRootLayerSpeed(setup, interrupt_requested);
  if (speed.interrupted) {
    *result = EstimatedModes();
    result->status = EstimatedModes::Status::kInterrupted;
    result->message = kInterruptedMessage;
    return;
  }
  const std::string reason =
      "the refinement families' runs (ritz.nx <= 40) do not resolve the root boundary layer of width ~|r|" +
      (speed.found ? std::string("") : "; the graded root-layer runs found none either (" + speed.message + ")");
  std::vector<EstimatedValue> loads;
  bool replaced = false;
  for (const EstimatedValue& value : result->critical_loads) {
    if (speed.found && !replaced && IsFirstSymmetric(value)) {
      replaced = true;
      continue;
    }
    EstimatedValue unresolved = value;
    unresolved.error = NotCertified(value.value, reason);
    loads.push_back(unresolved);
  }
  if (speed.found) {
    EstimatedValue first;
    first.value = speed.value;
    first.symmetry = ModeSymmetry::kSymmetric;
    first.index_in_parity = 1;
    first.error = speed.error;
    loads.push_back(first);
  }
  std::stable_sort(loads.begin(), loads.end(),
                   [](const EstimatedValue& a, const EstimatedValue& b) { return a.value < b.value; });
  if (static_cast<int>(loads.size()) > setup.mode_count) loads.resize(setup.mode_count);
  result->critical_loads = loads;
  result->modes.critical_loads.clear();
  for (const EstimatedValue& value : loads) {
    result->modes.critical_loads.push_back({value.value, value.symmetry, Eigen::VectorXd()});
  }
  if (speed.found) result->family += "; the first critical speed from graded root-layer runs";
  result->status = speed.found && result->WorstError() <= result->tolerance ? EstimatedModes::Status::kReached
                                                                            : EstimatedModes::Status::kNotReached;
  if (!speed.found) result->message = reason;
  result->solves += speed.solves;
  result->seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace platebif
