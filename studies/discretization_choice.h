#ifndef PLATEBIF_STUDIES_DISCRETIZATION_CHOICE_H_
#define PLATEBIF_STUDIES_DISCRETIZATION_CHOICE_H_

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/json_writer.h"
#include "problems/plate_basis.h"
#include "settings/scene_file.h"

namespace platebif {

// A sequence of Ritz discretizations of growing size. Nested: each Ritz
// space contains the previous one, so every Ritz critical load and the lowest
// Ritz frequency must not increase along it (min-max principle); a value that
// does is a sign of ill-conditioning.
struct DiscretizationSeries {
  std::string name;                 // "legendre symmetric", ...
  std::vector<RitzSettings> steps;  // increasing size
  bool nested = true;
  // The size N of the refinement rule is ny, not nx: a wide plate's enriched
  // runs, refined mainly across the width (EnrichedWidePlateSizes).
  bool refined_in_ny = false;
  // N of one run: ny when refined_in_ny, else nx.
  double RefinementSize(const RitzSettings& ritz) const { return refined_in_ny ? ritz.ny : ritz.nx; }
};

// Which runs a scene needs, decided by its own ritz section:
//   strip (ritz.ny = 1): the Legendre strip, nx = 4, 6, ..., 24;
//   plate (ritz.ny >= 2): nx = ny = 4, 6, ..., 16, 20, 24, 28, 32 in the
//     eta-symmetric subspace (the first critical mode, the lowest frequency
//     and the buckled state of the first pitchfork are symmetric; with
//     ritz.symmetry = antisymmetric the antisymmetric subspace instead), and,
//     to show that the full basis buys nothing for them at four times the
//     cost, nx = ny = 4, 6, ..., 12, 16 in the full basis when the scene's
//     subspace is `all`.
// ritz.basis = paper (one function) has no sequence: empty.
std::vector<DiscretizationSeries> ConvergenceSequence(const SceneSetup& setup);

// The series --tol walks (the plate's in the symmetric subspace, or the
// antisymmetric one if the scene asks for it; the strip's as above).
//
// When this build has a basis kind named `graded` (a corner-graded spline
// basis, the fast route), plates also get the series `graded symmetric`
// with nx x ny = 10 x 18, 12 x 20, 14 x 24, 16 x 26, 20 x 32 (the steps its
// RitzSettings accept, up to n = 1200), in both sequences. It is not taken
// as nested (a graded mesh need not contain the previous one): its values
// are not flagged when they increase.
//
// Plates also get the series `enriched symmetric` (or antisymmetric): the
// Legendre basis plus the Williams corner functions (ritz.basis = enriched,
// problems/corner_enrichment.h), on the runs of the plate's aspect
// (EnrichedPlateSizes: nx = ny = 6, 8, ..., 14, 16, 20, ..., 32 for
// 0.5 <= c <= 2; wide and narrow plates their own), nested, in both sequences: after the legendre and graded series in
// ConvergenceSequence, first in ToleranceSequence. Its runs are the least
// work (DiscretizationWork) at every accuracy it reaches (3e-10 at 14 x 14,
// 1.4e-12 at 32 x 32 for c = 1, nu = 0.3), so --tol picks it whenever it
// qualifies.
std::vector<DiscretizationSeries> ToleranceSequence(const SceneSetup& setup);

// The error of one run estimated from three successive runs of a series,
// sizes N_0 < N_1 < N_2 (N = nx, functions along xi), values Q_0, Q_1, Q_2.
// With d_1 = Q_0 - Q_1 and d_2 = Q_1 - Q_2:
//   rounding:  |d_2| <= kRoundingFloor |Q_2|: Q has stopped changing beyond
//              rounding, so the error of Q_0 is |d_1| (+ the floor), that of
//              Q_1 and Q_2 the floor;
//   algebraic: d_1, d_2 of one sign and |d_2| < |d_1|: the model
//              Q_k = Q_inf + C N_k^-alpha through the three runs (alpha > 0 by
//              bisection on the ratio d_1 / d_2), error |Q_k - Q_inf|;
//   geometric: the same, when the ratio needs alpha > 60 (exponential
//              convergence, the strip): Q_k = Q_inf + C rho^k with
//              rho = d_2 / d_1 per step;
//   none:      otherwise (no asymptotic regime yet): error NaN.
// Errors are relative to |Q_2|.
struct RefinementEstimate {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  enum class Model { kNone, kRounding, kAlgebraic, kGeometric };
  Model model = Model::kNone;
  double rate = kNaN;                     // alpha (algebraic) or rho (geometric)
  double extrapolated = kNaN;             // Q_inf of the model (Q_2 for rounding)
  double errors[3] = {kNaN, kNaN, kNaN};  // estimated relative errors of Q_0, Q_1, Q_2
  // "algebraic, error ~ nx^-4.12", "geometric, error ratio 0.0031 per step",
  // "at rounding level", "no asymptotic regime".
  std::string Describe() const;
};
std::string ToString(RefinementEstimate::Model model);  // "none", "rounding", "algebraic", "geometric"

// |d| <= kRoundingFloor |Q| counts as rounding (about 45 eps; the strip's
// converged p_c scatters by 2e-15 relative from nx = 10 to 60).
inline constexpr double kRoundingFloor = 1e-14;

RefinementEstimate EstimateFromRefinements(const double sizes[3], const double values[3]);

// The work of a discretization, the measure by which --tol calls one run
// smaller than another: what a trace on it costs, in units of the quartic
// Hessian's sum-factorized tensor product n^2 G (G the distinct xi of the
// quartic's grid, core/ritz/sum_factorized_gram.h), plus the grid's y sums
// and tables, 42 nq ny^2 (nq points, ny eta functions), plus the dense
// factorizations and eigen solves, 2.1 n^3; the weights measured on whole
// traces of the three plate families (studies/discretization_choice.cc).
// A strip keeps the rank update over the points, n^2 nq / 2. +inf for
// settings that are not valid.
double DiscretizationWork(const RitzSettings& ritz);

// The corner-enriched family of a wide plate (c > 2): nx = 6, 7, 8, 9, 10,
// 12, 14, 16, 20, 24 along xi and ny = nx sqrt(c) across the width (rounded
// to even), up to ny <= kEnrichedMaxEtaSize. Why sqrt(c): the free edges'
// layers and the clamped-free corners' singular zones are about a wide, 1/c
// in eta, and the Legendre functions resolve a zone of width w at an end of
// their interval with a number of functions ~ 1/sqrt(w); at equal resolution
// in the isotropic frame (x = a xi, y = a c eta) ny / nx = sqrt(c). Measured
// (translation, nu = 0.3, every critical load and varpi^2 of `modes`): the
// runs needed for 1e-10 are about 16 x 32 at c = 4, 12 x 54 at c = 20,
// 10 x 72 at c = 50, while at c = 50 nx = 10 is converged to 1e-11 and the
// square or ny = 1.6 nx runs stall at 1e-7 (20 x 32). The estimates of this
// family measure the rate in ny (RefinementFamily::rate_in_ny).
std::vector<std::pair<int, int>> EnrichedWidePlateSizes(double aspect_ratio);

// The corner-enriched family's (nx, ny) for a plate of this aspect, the one
// `modes`, `trace` and `converge` refine in: EnrichedWidePlateSizes for
// c > 2 (refined in ny, EnrichedRefinedInNy), nx above ny for c < 0.5 (12 x 8
// .. 56 x 20: the clamped root's layer, c long in xi), nx = ny = 6 .. 32
// otherwise.
std::vector<std::pair<int, int>> EnrichedPlateSizes(double aspect_ratio);
// Whether the enriched family of this aspect measures its rate in ny (c > 2).
bool EnrichedRefinedInNy(double aspect_ratio);
// Whether this aspect has enriched runs of its own, not nx = ny (c > 2 or c < 0.5).
bool EnrichedSizesFollowAspect(double aspect_ratio);

// What --tol picked.
struct DiscretizationChoice {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double tolerance = kNaN;
  bool reached = false;       // estimate <= tolerance (else: the finest run, with its estimate)
  RitzSettings ritz;          // the chosen discretization, in the scene's own subspace
  int size = 0;               // n of `ritz`
  std::string series;         // the series it came from
  RitzSettings estimated_in;  // the run the estimate belongs to (the symmetric subspace for a plate)
  // "p" / "gamma2" (the first critical load), or "varpi2" (the lowest
  // frequency at the scene's load) when the scene has no critical load.
  std::string quantity;
  double value = kNaN;            // that quantity at estimated_in
  double estimate = kNaN;         // its estimated relative error
  RefinementEstimate refinement;  // the three-run estimate it came from
  int solves = 0;                 // direct eigen solves spent
  double seconds = 0.0;
  // One line: "legendre 24x24 all (n = 576): estimated relative error 4.1e-07 in p (<= 1e-06; ...)".
  std::string Describe() const;
};

// The rule of --tol on given series, with the controlled quantity of a run
// supplied by `quantity` (called lazily, smallest run first, at most once per
// run; NaN for a failed run): for each run k, estimate the error of the
// quantity at run k from runs k, k+1, k+2 by EstimateFromRefinements (the
// last two runs of a series: from its last three); pick, over all series,
// the run of least DiscretizationWork whose estimate is <= tolerance; series
// are cut short once their runs are more work than a pick. If no run
// qualifies, the estimated run with the smallest estimate, reached = false.
// Fills everything but quantity; ritz = estimated_in.
DiscretizationChoice ApplyToleranceRule(const std::vector<DiscretizationSeries>& sequence,
                                        const std::function<double(const RitzSettings&)>& quantity, double tolerance);

// The rule of --tol: walk each series of ToleranceSequence(setup); for each
// run k (smallest first), estimate the error of the quantity at run k from
// runs k, k+1, k+2 by EstimateFromRefinements (the last two runs of a
// series: from its last three); pick, over all series, the run
// of least work (DiscretizationWork) whose estimate is <= tolerance.
// Its basis family, nx and ny
// are applied in the scene's own subspace (the first critical load is that
// of the symmetric subspace whenever the first mode is symmetric, which the
// plate's is). If no run qualifies, the estimated run with the smallest
// estimate, reached = false.
// Throws std::invalid_argument for a tolerance outside [1e-14, 1) and for the
// paper basis.
DiscretizationChoice ChooseDiscretization(const SceneSetup& setup, double tolerance);

// The choice as one JSON object (a value: write its Key first): tol, reached,
// quantity, chosen {basis, nx, ny, symmetry, size}, estimated_in {...},
// value, estimate, model, rate, series, solves, seconds, rule.
void WriteJson(const DiscretizationChoice& choice, JsonWriter* json);

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_DISCRETIZATION_CHOICE_H_
