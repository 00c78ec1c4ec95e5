#include "studies/plate_root_layer.h"

#include <algorithm>
#include <cmath>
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
// The other degree (than kPlateRootLayerDegree) whose corrected value
// estimates what the correction leaves along xi.
constexpr int kCrossCheckDegree = 8;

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

namespace {

// PlateRootLayerCorrection of the run `finest` (value: its first critical speed).
CriticalLoadCorrection CorrectByTheStrip(const SceneSetup& setup, const RitzSettings& finest, double value,
                                         const InterruptPoll& interrupt_requested) {
  CriticalLoadCorrection correction;
  MatrixArena arena;  // the runs grow one after another: one scratch (core/linalg/matrix_arena.h)
  GeneralizedEigenWorkspace workspace;
  // One run's first critical speed; false (correction.message says why) when
  // it has none, failed or was interrupted.
  auto solve = [&](const RitzSettings& ritz, double* speed) {
    if (StopRequested(interrupt_requested)) {
      correction.interrupted = true;
      return false;
    }
    ++correction.solves;
    *speed = FirstCriticalLoad(setup.scene.model, ritz, setup.scene.load, interrupt_requested, &arena, &workspace,
                               &correction.message);
    correction.interrupted = StopRequested(interrupt_requested);
    return std::isfinite(*speed) && !correction.interrupted;
  };
  auto strip_of = [](RitzSettings ritz) {
    ritz.ny = 1;
    ritz.symmetry = ParitySubspace::kAll;
    return ritz;
  };
  RitzSettings other = PlateRootLayerRuns(setup.scene.model.hub_radius_ratio, kCrossCheckDegree).back();
  other.symmetry = finest.symmetry;
  double graded_strip = 0.0, other_plate = 0.0, other_strip = 0.0;
  if (!solve(strip_of(finest), &graded_strip) || !solve(other, &other_plate) || !solve(strip_of(other), &other_strip)) {
    return correction;
  }
  const EstimatedValue strip = StripCriticalSpeed(setup, interrupt_requested, &correction.solves);
  if (StopRequested(interrupt_requested)) {
    correction.interrupted = true;
    return correction;
  }
  if (!strip.error.Certified()) {
    correction.message = "the strip's critical speed: " + strip.error.reason;
    return correction;
  }
  // The xi mesh's error, the same on the plate's critical mode as on the
  // strip's (its eta-uniform part), taken off.
  correction.success = true;
  correction.correction = graded_strip - strip.value;
  const double corrected = value - correction.correction;
  const double cross_check = other_plate - (other_strip - strip.value);
  // Twice the change between the two degrees: the change of a pair is no
  // bound on either (measured: the degree 10 value is 2.6e-9 from the
  // enriched reference at r = -0.01, where the change is 1.2e-9).
  correction.relative_error = 2.0 * std::abs(corrected - cross_check) / corrected + strip.error.relative_error;
  correction.method = "less the xi mesh's error " + FormatScientific(correction.correction / strip.value, 1) +
                      " on the strip; along xi " + FormatScientific(correction.relative_error, 1) +
                      " (against degree " + std::to_string(kCrossCheckDegree) + ", " + other.Describe() +
                      ", corrected alike)";
  // The plate's Ritz space holds the eta-uniform functions, on which its
  // energies are the strip's (docs/model.md 3): the strip's speed bounds it.
  correction.uncertified_note =
      "; the graded runs along eta (ritz.ny <= 42, the most that stay definite) do not resolve the free edges' part "
      "of the root layer; the plate's gamma2 is below the strip's " +
      FormatForReport(strip.value, 10);
  return correction;
}

}  // namespace

CriticalLoadCorrector PlateRootLayerCorrection(const SceneSetup& setup) {
  return [setup](const RitzSettings& finest, double value, const InterruptPoll& interrupt_requested) {
    return CorrectByTheStrip(setup, finest, value, interrupt_requested);
  };
}

PlateRootLayerSpeed ComputePlateRootLayerSpeed(const SceneSetup& setup, const InterruptPoll& interrupt_requested) {
  PlateRootLayerSpeed speed;
  const std::vector<RefinementFamily> families = RefinementFamilies(setup);
  const auto family = std::find_if(families.begin(), families.end(),
                                   [](const RefinementFamily& each) { return each.first_critical_load_only; });
  if (family == families.end()) {
    speed.message = "not a rotating plate on a small internal hub";
    return speed;
  }
  // All its runs: no tolerance stops them early.
  const FamilyCriticalLoad load =
      EstimateFamilyCriticalLoad(setup, *family, ParitySubspace::kSymmetric, 0.0, interrupt_requested);
  speed.found = load.found;
  speed.interrupted = load.interrupted;
  speed.message = load.message;
  speed.ritz = load.ritz;
  speed.uncorrected = load.uncorrected;
  speed.value = load.value.value;
  speed.error = load.value.error;
  speed.solves = load.solves;
  return speed;
}

}  // namespace platebif
