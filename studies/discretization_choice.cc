#include "studies/discretization_choice.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "io/report_format.h"
#include "io/usage_error.h"
#include "problems/plate_model.h"
#include "problems/trivial_state_modes.h"
#include "settings/option_values.h"
#include "studies/estimated_modes.h"
#include "studies/refinement_error.h"
#include "studies/root_layer_series.h"

namespace platebif {
namespace {

// nx = ny of the plate's Legendre series.
const std::vector<int> kLegendrePlateSizes = {4, 6, 8, 10, 12, 14, 16, 20, 24, 28, 32};
// The graded basis needs more functions across the free edges than along
// xi: at c = 1, nu = 0.3 the eta layers saturate at about ny = nx + 10
// (measured: 16 x 26 = 16 x 28 to 3e-11, 12 x 20 = 12 x 24 to 2e-11).
const std::vector<std::pair<int, int>> kGradedSizes = {{10, 18}, {12, 20}, {14, 24}, {16, 26}, {20, 32}};
// nx = ny of the enriched series (Legendre + Williams corner functions, the
// polynomials projected out of them): at c = 1, nu = 0.3 (symmetric): 6.0e-6,
// 1.4e-7, 7.9e-9, 1.2e-9, 3.3e-10 at 6 .. 14 (docs/graded_basis.md). Its mass
// matrix stays definite up to the basis's limit kEnrichedMaxSize = 40
// (measured at c = 1, nu = 0.3, both parities: cond(M) 2.9e8 at 16 x 16,
// 7.4e9 at 24, 7.4e10 at 32, 4.4e11 at 40, every critical load and varpi^2
// decreasing with the size).
const std::vector<int> kEnrichedPlateSizes = {6, 8, 10, 12, 14, 16, 20, 24, 28, 32};
// The enriched runs of a narrow plate (c < 0.5): nx above ny (measured:
// c = 0.02 reaches 1e-9 at 40 x 16 for nu = 0.3; at nu = 0.499 the clamp's
// layer needs nx = 48, ny = 12 being converged there to 1e-14; ny keeps
// growing with nx, as c = 0.25 needs 56 x 20 for 3e-10: runs of one ny would
// not see its error).
const std::vector<std::pair<int, int>> kEnrichedNarrowSizes = {{12, 8},  {16, 10}, {20, 12}, {28, 12},
                                                               {32, 14}, {40, 16}, {48, 18}, {56, 20}};
// Plates wider than this refine the enriched runs in ny, narrower than
// kNarrowAspect along xi (EnrichedPlateSizes).
constexpr double kWideAspect = 2.0;
constexpr double kNarrowAspect = 0.5;
// No run of a series beyond this many functions (dense solves of n^3).
constexpr int kMaxSeriesSize = 1200;
// DiscretizationWork's weights, in units of the quartic Hessian's tensor
// product n^2 G: fitted (least squares in relative error) to the CPU time of
// whole traces of the shipped panel (trivial branch, pitchfork, buckled
// halves, the estimates of every written state) at enriched 16, 20, 24,
// Legendre 20, 28, 32 and graded 16 x 26, each within 20 % of the fit
// (docs/accuracy.md, the table after "Measured"). The grid term (the y sums per
// xi group, the grid's tables and products) weighs 42 nq ny^2, the dense
// factorizations and eigen solves 2.1 n^3.
constexpr double kGridWorkPerPoint = 42.0;
constexpr double kDenseWorkPerCube = 2.1;

std::string Scientific(double value, int digits = 2) { return FormatScientific(value, digits); }

DiscretizationSeries PlateSeries(const std::string& name, const std::vector<int>& sizes, ParitySubspace symmetry) {
  DiscretizationSeries series;
  series.name = name;
  for (const int n : sizes) series.steps.push_back(MakeRitzSettings(RitzBasisKind::kLegendre, n, n, symmetry));
  return series;
}

DiscretizationSeries StripSeries() {
  DiscretizationSeries series;
  series.name = "legendre strip";
  for (int nx = 4; nx <= 24; nx += 2)
    series.steps.push_back(MakeRitzSettings(RitzBasisKind::kLegendre, nx, 1, ParitySubspace::kAll));
  return series;
}

// The plate subspace that holds the first critical mode of the scene's subspace.
ParitySubspace EstimationSubspace(const SceneSetup& setup) {
  return setup.ritz.symmetry == ParitySubspace::kAntisymmetric ? ParitySubspace::kAntisymmetric
                                                               : ParitySubspace::kSymmetric;
}

// n of a discretization (the family decides how nx and ny map to functions;
// the enriched basis's corner count depends on nu: the default plate's
// unless `plate` is given).
int BasisSize(const RitzSettings& ritz, const PlateModelParameters& plate = PlateModelParameters()) {
  if (!ritz.IsValid(nullptr)) return std::numeric_limits<int>::max();
  return MakePlateBasis(ritz, plate).Size();
}

}  // namespace

namespace {

// The quartic's grid as PlateModel builds it (problems/plate_model.cc): its
// point count nq and its number G of distinct xi (SumFactorizedGram's groups).
struct QuarticGridSize {
  double points = 0.0;
  double groups = 0.0;
};

QuarticGridSize QuarticGridOf(const TensorProductBasis& basis) {
  QuarticGridSize size;
  if (const EnrichmentFunctions* enrichment = basis.enrichment()) {
    const BlockQuadrature2D rule = enrichment->QuarticRule();
    const bool mirrored = rule.lower_half && basis.subspace() == ParitySubspace::kAll;
    std::vector<double> xi;
    for (const BlockQuadrature2D::Block& block : rule.blocks) xi.insert(xi.end(), block.x.begin(), block.x.end());
    std::sort(xi.begin(), xi.end());
    size.groups = static_cast<double>(std::unique(xi.begin(), xi.end()) - xi.begin());
    size.points = (mirrored ? 2.0 : 1.0) * rule.PointCount();
    return size;
  }
  size.groups = static_cast<double>(basis.x_family().ExactRule(4, 0).points.size());
  size.points = size.groups * static_cast<double>(basis.y_family().ExactRule(4, 0).points.size());
  return size;
}

}  // namespace

double DiscretizationWork(const RitzSettings& ritz) {
  if (!ritz.IsValid(nullptr)) return std::numeric_limits<double>::infinity();
  // Counted, not built (problems/plate_basis.h): an enriched basis's projection is the cost of the basis itself.
  const TensorProductBasis basis = MakePlateBasisLayout(ritz, PlateModelParameters());
  const QuarticGridSize grid = QuarticGridOf(basis);
  const double n = basis.Size();
  const double ny = basis.y_selected_size();
  // The quartic Hessian's product of the pairs' x factors and the groups' y
  // sums, 4 G n^2 flops (core/ritz/sum_factorized_gram.h), is the unit; a
  // strip (one eta function, G = nq) has the rank update over the points,
  // 2 nq n^2 flops.
  const double quartic =
      ny > 1.0 ? n * n * grid.groups + kGridWorkPerPoint * grid.points * ny * ny : 0.5 * n * n * grid.points;
  return quartic + kDenseWorkPerCube * n * n * n;
}

std::vector<std::pair<int, int>> EnrichedWidePlateSizes(double aspect_ratio) {
  const double stretch = std::sqrt(std::max(aspect_ratio, 1.0));
  std::vector<std::pair<int, int>> sizes;
  for (const int nx : {6, 7, 8, 9, 10, 12, 14, 16, 20, 24}) {
    const int ny = 2 * static_cast<int>(std::lround(0.5 * nx * stretch));
    if (ny > kEnrichedMaxEtaSize) break;
    sizes.emplace_back(nx, ny);
  }
  return sizes;
}

std::vector<std::pair<int, int>> EnrichedPlateSizes(double aspect_ratio) {
  if (EnrichedRefinedInNy(aspect_ratio)) return EnrichedWidePlateSizes(aspect_ratio);
  if (EnrichedSizesFollowAspect(aspect_ratio)) return kEnrichedNarrowSizes;
  std::vector<std::pair<int, int>> sizes;
  for (const int n : kEnrichedPlateSizes) sizes.emplace_back(n, n);
  return sizes;
}

bool EnrichedRefinedInNy(double aspect_ratio) { return aspect_ratio > kWideAspect; }

bool EnrichedSizesFollowAspect(double aspect_ratio) {
  return aspect_ratio > kWideAspect || aspect_ratio < kNarrowAspect;
}

namespace {

// The quantities --tol may control at one run: the first positive critical
// load, and the lowest varpi^2 at the scene's load. NaN on failure.
struct ControlledValues {
  bool has_critical = false;
  double critical = std::nan("");
  double varpi_squared = std::nan("");
};

ControlledValues ComputeControlledValues(const SceneSetup& setup, const RitzSettings& ritz) {
  const PlateModel model(setup.scene.model, MakePlateBasis(ritz, setup.scene.model));
  const TrivialStateModes modes = ComputeTrivialStateModes(model, setup.scene.load, 1);
  ControlledValues values;
  if (!modes.success) return values;
  values.has_critical = !modes.critical_loads.empty();
  if (values.has_critical) values.critical = modes.critical_loads.front().load;
  values.varpi_squared = modes.frequencies.front().varpi_squared;
  return values;
}

}  // namespace

std::string ToString(RefinementEstimate::Model model) {
  switch (model) {
    case RefinementEstimate::Model::kNone: return "none";
    case RefinementEstimate::Model::kRounding: return "rounding";
    case RefinementEstimate::Model::kAlgebraic: return "algebraic";
    case RefinementEstimate::Model::kGeometric: return "geometric";
  }
  return "unknown";
}

std::string RefinementEstimate::Describe() const {
  char buffer[96];
  switch (model) {
    case Model::kNone: return "no asymptotic regime";
    case Model::kRounding: return "at rounding level";
    case Model::kAlgebraic: std::snprintf(buffer, sizeof(buffer), "algebraic, error ~ nx^-%.2f", rate); return buffer;
    case Model::kGeometric:
      std::snprintf(buffer, sizeof(buffer), "geometric, error ratio %.2g per step", rate);
      return buffer;
  }
  return "unknown";
}

RefinementEstimate EstimateFromRefinements(const double sizes[3], const double values[3]) {
  RefinementEstimate estimate;
  if (!(sizes[0] > 0.0 && sizes[0] < sizes[1] && sizes[1] < sizes[2])) {
    throw std::invalid_argument("EstimateFromRefinements: sizes " + std::to_string(sizes[0]) + ", " +
                                std::to_string(sizes[1]) + ", " + std::to_string(sizes[2]) +
                                ". Violated: 0 < N_0 < N_1 < N_2");
  }
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(values[k])) return estimate;
  }
  const double scale = std::abs(values[2]);
  if (scale == 0.0) return estimate;
  const double d1 = values[0] - values[1], d2 = values[1] - values[2];
  if (std::abs(d2) <= kRoundingFloor * scale) {
    estimate.model = RefinementEstimate::Model::kRounding;
    estimate.extrapolated = values[2];
    estimate.errors[0] = std::abs(d1) / scale + kRoundingFloor;
    estimate.errors[1] = estimate.errors[2] = kRoundingFloor;
    return estimate;
  }
  if (!(d1 * d2 > 0.0 && std::abs(d2) < std::abs(d1))) return estimate;
  const double alpha = AlgebraicRate(sizes[0], sizes[1], sizes[2], d1 / d2);
  if (std::isnan(alpha)) return estimate;
  if (std::isinf(alpha)) {
    const double rho = d2 / d1;
    const double amplitude = d1 / (1.0 - rho);  // Q_k - Q_inf = amplitude rho^k
    estimate.model = RefinementEstimate::Model::kGeometric;
    estimate.rate = rho;
    estimate.extrapolated = values[2] - amplitude * rho * rho;
    for (int k = 0; k < 3; ++k) estimate.errors[k] = std::abs(amplitude * std::pow(rho, k)) / scale;
    return estimate;
  }
  const double amplitude = d1 / (std::pow(sizes[0], -alpha) - std::pow(sizes[1], -alpha));
  estimate.model = RefinementEstimate::Model::kAlgebraic;
  estimate.rate = alpha;
  estimate.extrapolated = values[2] - amplitude * std::pow(sizes[2], -alpha);
  for (int k = 0; k < 3; ++k) estimate.errors[k] = std::abs(amplitude * std::pow(sizes[k], -alpha)) / scale;
  return estimate;
}

namespace {

// The corner-graded basis (the fast route for plates), when this build has
// it: a basis kind is just another series.
std::optional<DiscretizationSeries> GradedSeries(ParitySubspace subspace) {
  RitzBasisKind graded;
  if (!FromString("graded", &graded)) return std::nullopt;
  DiscretizationSeries series;
  series.name = "graded " + ToString(subspace);
  // Graded meshes of growing size need not contain one another.
  series.nested = false;
  for (const auto& [nx, ny] : kGradedSizes) {
    const RitzSettings ritz = MakeRitzSettings(graded, nx, ny, subspace);
    if (ritz.IsValid(nullptr) && BasisSize(ritz) <= kMaxSeriesSize) series.steps.push_back(ritz);
  }
  if (series.steps.size() < 3) return std::nullopt;
  return series;
}

// The corner-enriched basis (the fast route for plates): Legendre plus the
// same Williams corner functions at every size, so its spaces are nested; on
// the runs of the plate's aspect (EnrichedPlateSizes).
DiscretizationSeries EnrichedSeries(const SceneSetup& setup, ParitySubspace subspace) {
  DiscretizationSeries series;
  series.name = "enriched " + ToString(subspace);
  const double c = setup.scene.model.aspect_ratio;
  series.refined_in_ny = EnrichedRefinedInNy(c);
  for (const auto& [nx, ny] : EnrichedPlateSizes(c))
    series.steps.push_back(MakeRitzSettings(RitzBasisKind::kEnriched, nx, ny, subspace));
  return series;
}

std::vector<DiscretizationSeries> PlateSequence(const SceneSetup& setup, bool with_full_basis) {
  std::vector<DiscretizationSeries> sequence;
  const ParitySubspace subspace = EstimationSubspace(setup);
  sequence.push_back(PlateSeries("legendre " + ToString(subspace), kLegendrePlateSizes, subspace));
  if (const std::optional<DiscretizationSeries> graded = GradedSeries(subspace)) sequence.push_back(*graded);
  sequence.push_back(EnrichedSeries(setup, subspace));
  if (with_full_basis && setup.ritz.symmetry == ParitySubspace::kAll) {
    sequence.push_back(PlateSeries("legendre all", {4, 6, 8, 10, 12, 16}, ParitySubspace::kAll));
  }
  return sequence;
}

}  // namespace

std::vector<DiscretizationSeries> ConvergenceSequence(const SceneSetup& setup) {
  if (setup.ritz.basis == RitzBasisKind::kPaper) return {};
  // The rotating strip's root boundary layer (studies/root_layer_series.h).
  if (const std::optional<DiscretizationSeries> layer = RootLayerSeriesFor(setup)) return {*layer};
  if (setup.ritz.ny == 1) return {StripSeries()};
  return PlateSequence(setup, true);
}

std::vector<DiscretizationSeries> ToleranceSequence(const SceneSetup& setup) {
  if (setup.ritz.basis == RitzBasisKind::kPaper) return {};
  // The rotating strip's root boundary layer (studies/root_layer_series.h).
  if (const std::optional<DiscretizationSeries> layer = RootLayerSeriesFor(setup)) return {*layer};
  if (setup.ritz.ny == 1) return {StripSeries()};
  // The enriched series first: its pick is the least work, so the others
  // are cut short after their first runs (ApplyToleranceRule).
  std::vector<DiscretizationSeries> sequence = PlateSequence(setup, false);
  std::rotate(sequence.begin(), sequence.end() - 1, sequence.end());
  return sequence;
}

std::string DiscretizationChoice::Describe() const {
  std::ostringstream out;
  out << ritz.Describe() << ": estimated relative error " << Scientific(estimate) << " in " << quantity
      << (reached ? " <= " : " > ") << Scientific(tolerance, 0);
  if (!reached) out << " (tolerance not reached by the sequence; using its best run)";
  out << " [" << series << ", from successive refinements: " << refinement.Describe() << "; " << solves
      << " direct solves, " << Scientific(seconds) << " s]";
  return out.str();
}

DiscretizationChoice ApplyToleranceRule(const std::vector<DiscretizationSeries>& sequence,
                                        const std::function<double(const RitzSettings&)>& quantity, double tolerance) {
  if (!(tolerance >= 1e-14 && tolerance < 1.0)) {
    throw std::invalid_argument("ApplyToleranceRule: tolerance = " + Scientific(tolerance) +
                                ". Violated: 1e-14 <= tolerance < 1");
  }
  if (sequence.empty() || sequence.front().steps.empty()) {
    throw std::invalid_argument("ApplyToleranceRule: an empty sequence. Violated: at least one run");
  }
  DiscretizationChoice choice;
  choice.tolerance = tolerance;
  choice.series = sequence.front().name;
  choice.estimated_in = sequence.front().steps.back();
  double best_estimate = std::numeric_limits<double>::infinity();
  double chosen_work = std::numeric_limits<double>::infinity();
  for (const DiscretizationSeries& series : sequence) {
    std::vector<double> values;
    for (size_t k = 0; k < series.steps.size(); ++k) {
      if (k >= 2 && DiscretizationWork(series.steps[k - 2]) >= chosen_work) break;
      values.push_back(quantity(series.steps[k]));
      ++choice.solves;
      if (k < 2) continue;
      const double sizes[3] = {series.RefinementSize(series.steps[k - 2]), series.RefinementSize(series.steps[k - 1]),
                               series.RefinementSize(series.steps[k])};
      const double triple[3] = {values[k - 2], values[k - 1], values[k]};
      const RefinementEstimate refinement = EstimateFromRefinements(sizes, triple);
      const auto take = [&](int offset, bool reached) {
        choice.reached = reached;
        choice.series = series.name;
        choice.estimated_in = series.steps[k - 2 + offset];
        choice.value = triple[offset];
        choice.estimate = refinement.errors[offset];
        choice.refinement = refinement;
      };
      if (refinement.errors[0] <= tolerance) {
        take(0, true);
        chosen_work = DiscretizationWork(series.steps[k - 2]);
        break;
      }
      if (!choice.reached) {
        for (int offset = 0; offset < 3; ++offset) {
          if (refinement.errors[offset] < best_estimate) {
            best_estimate = refinement.errors[offset];
            take(offset, false);
          }
        }
      }
      // The last two runs of a series have no two successors: their
      // estimates come from the last three runs.
      if (k + 1 == series.steps.size()) {
        for (int offset = 1; offset < 3; ++offset) {
          const double work = DiscretizationWork(series.steps[k - 2 + offset]);
          if (refinement.errors[offset] <= tolerance && work < chosen_work) {
            take(offset, true);
            chosen_work = work;
            break;
          }
        }
      }
    }
  }
  // The best run's own estimate may be within the tolerance even though no
  // run qualified by the rule's order: then it is reached.
  if (!choice.reached && choice.estimate <= tolerance) choice.reached = true;
  choice.ritz = choice.estimated_in;
  choice.size = BasisSize(choice.ritz);
  return choice;
}

DiscretizationChoice ChooseDiscretization(const SceneSetup& setup, double tolerance) {
  const std::vector<DiscretizationSeries> sequence = ToleranceSequence(setup);
  if (sequence.empty()) {
    throw std::invalid_argument("ChooseDiscretization: ritz.basis = paper has no refinement sequence");
  }
  const auto start = std::chrono::steady_clock::now();
  // Decided by the first run: a scene with a critical load controls it.
  std::optional<bool> critical;
  const auto quantity = [&](const RitzSettings& run) {
    const ControlledValues computed = ComputeControlledValues(setup, run);
    if (!critical) critical = computed.has_critical;
    return *critical ? computed.critical : computed.varpi_squared;
  };
  DiscretizationChoice choice = ApplyToleranceRule(sequence, quantity, tolerance);
  choice.quantity = critical.value_or(false) ? setup.scene.LoadName() : "varpi2";
  choice.ritz = setup.ritz;
  choice.ritz.basis = choice.estimated_in.basis;
  choice.ritz.nx = choice.estimated_in.nx;
  choice.ritz.ny = choice.estimated_in.ny;
  choice.size = BasisSize(choice.ritz, setup.scene.model);
  choice.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return choice;
}

void WriteJson(const DiscretizationChoice& choice, JsonWriter* json) {
  const auto finite = [](double value) { return std::isfinite(value) ? std::optional<double>(value) : std::nullopt; };
  const auto ritz = [&](const std::string& key, const RitzSettings& settings) {
    json->Key(key);
    json->BeginObject();
    json->Field("basis", ToString(settings.basis));
    json->Field("nx", settings.nx);
    json->Field("ny", settings.ny);
    json->Field("symmetry", ToString(settings.symmetry));
    json->Field("size", BasisSize(settings));
    if (settings.basis == RitzBasisKind::kGraded) {
      json->Field("degree", settings.GradedDegree());
      json->Field("grading", settings.GradedGrading());
    }
    json->EndObject();
  };
  json->BeginObject();
  json->Field("tol", choice.tolerance);
  json->Field("reached", choice.reached);
  json->Field("quantity", choice.quantity);
  ritz("chosen", choice.ritz);
  ritz("estimated_in", choice.estimated_in);
  json->Field("value", finite(choice.value));
  json->Field("estimate", finite(choice.estimate));
  json->Field("model", ToString(choice.refinement.model));
  json->Field("rate", finite(choice.refinement.rate));
  json->Field("series", choice.series);
  json->Field("solves", choice.solves);
  json->Field("seconds", choice.seconds);
  json->Field(
      "rule",
      "the run of least work (a trace's cost, n^2 G + 42 nq ny^2 + 2.1 n^3) whose relative error, estimated from it "
      "and the next two runs of its series (Q = Q_inf + C nx^-alpha), is <= tol");
  json->EndObject();
}

}  // namespace platebif
