#ifndef PLATEBIF_PROBLEMS_PLATE_BASIS_H_
#define PLATEBIF_PROBLEMS_PLATE_BASIS_H_

#include <string>

#include "core/ritz/bspline_family.h"
#include "core/ritz/projected_enrichment.h"
#include "core/ritz/tensor_product_basis.h"
#include "io/value_rule.h"
#include "problems/corner_enrichment.h"
#include "problems/plate_model.h"

namespace platebif {

// Which 1D family runs along xi (root to tip).
enum class RitzBasisKind {
  kLegendre,  // clamped-free integrated Legendre in xi (core/ritz/ritz_family.h), the default
  kPaper,     // the paper's single assumed mode xi^4 - 4 xi^3 + 6 xi^2 (docs/model.md 4); nx = 1
  // "graded": splines on meshes graded geometrically towards the clamped-free
  // corners (docs/graded_basis.md), in both xi and eta; for the corner
  // singularity (Williams) that limits the Legendre basis to algebraic convergence.
  kGraded,
  // "enriched": the legendre tensor basis plus the Williams corner functions
  // of the clamped-free corners (problems/corner_enrichment.h,
  // docs/graded_basis.md): the singular terms the polynomials converge to only
  // algebraically are in the space, so p_c converges much faster per function.
  kEnriched,
};
std::string ToString(RitzBasisKind kind);
bool FromString(const std::string& name, RitzBasisKind* kind);

// Defaults of the graded basis, chosen by measurement (docs/graded_basis.md).
inline constexpr int kGradedDefaultDegree = 8;
// ritz.degree's range when given (0 means kGradedDefaultDegree).
inline constexpr int kGradedMinDegree = 2;
inline constexpr int kGradedMaxDegree = 20;
// The largest ritz.nx and ritz.ny, and RitzSettings::IsValid's rule on both
// (each an integer), which the option layer states.
inline constexpr int kMaxRitzFunctions = 200;
inline constexpr ValueRule kRitzSizeRule = Between(1, kMaxRitzFunctions);
// The paper basis is the single assumed mode: RitzSettings::IsValid's rule on its ritz.nx.
inline constexpr ValueRule kPaperSizeRule = Exactly(1);
// ritz.ny of a plate (W varies along eta: at least the two lowest eta
// functions; the enriched basis and the antisymmetric subspace need it too)
// and of the strip (W independent of eta), which RitzSettings::IsValid and
// the option layer state (docs/model.md 3).
inline constexpr ValueRule kPlateEtaSizeRule = AtLeast(2);
inline constexpr ValueRule kStripEtaSizeRule = Exactly(1);
inline constexpr double kGradedDefaultGrading = 0.6;
// RitzSettings::IsValid's rules on ritz.degree and ritz.grading, which the
// option layer states (io/value_rule.h); 0 means the default.
inline constexpr ValueRule kGradedDegreeRule = ZeroOrBetween(kGradedMinDegree, kGradedMaxDegree);
inline constexpr ValueRule kGradedGradingRule = ZeroOrStrictlyBetween(0.0, 1.0);
// The enriched basis allows nx up to this. Its corner functions come
// within ~1e-6 (relative, L2) of the polynomials at 16 x 16; with the
// polynomials projected out of them pointwise (core/ritz/projected_enrichment.h)
// the Gram matrices stay definite in double precision (measured to 40 x 40
// over -0.9 <= nu <= 0.499, 0.02 <= c <= 50); the limit is the cost
// (n ~ 800 per parity at 40 x 40; docs/graded_basis.md). nx beyond 40 is for
// narrow plates, whose clamped root's layer is c long in xi (c = 0.02,
// nu = 0.499: 48 .. 64 x 16 definite, converging to 1e-11).
inline constexpr int kEnrichedMaxSize = 64;
// ny may go further: a wide plate's free-edge zones are 1/c wide in eta and
// need ny ~ nx sqrt(c) (c = 50: 10 x 72, n = 720 + corners, definite and
// converged to 1e-10; studies/discretization_choice.h EnrichedWidePlateSizes).
inline constexpr int kEnrichedMaxEtaSize = 80;

// The Ritz discretization of the plate: W = sum_{i < nx, j in subspace(ny)} q_ij f_i(xi) g_j(eta),
// g_j the free-free Legendre family in eta (g_0 = 1: ny = 1 is the strip).
//
// The graded basis (kGraded; core/ritz/bspline_family.h, docs/graded_basis.md),
// with p = degree and sigma = grading:
//  - xi: clamped-free splines of degree p, C^{p-1}, on [0, 1] with the
//    breakpoints sigma^k, k = 1..L_x (geometric layers towards the clamped
//    edge xi = 0), W = W' = 0 at xi = 0: nx = L_x + p - 1 functions, so
//    nx >= p - 1 (nx = p - 1: one polynomial span, no layers);
//  - eta: free-free splines of degree p on 2 equal spans (3 when ny - p is
//    odd) plus L_y geometric layers next to each free edge (knots
//    h sigma^k and 1 - h sigma^k, h = the span length), symmetrized about
//    eta = 1/2: ny = S_y + p + 2 L_y functions, so ny >= p + 2. ny = 1 keeps
//    the single constant function (the strip), as for legendre;
//  - both as the modes of the 1D beam pencil (BSplineFamily kModal), so the
//    plate's matrices stay well conditioned on these meshes.
// Raising nx (ny) adds layers: the mesh reaches further into the corner.
struct RitzSettings {
  RitzBasisKind basis = RitzBasisKind::kLegendre;
  int nx = 12;  // functions along xi, >= 1 (exactly 1 for the paper basis)
  int ny = 1;   // eta functions before the symmetry selection, >= 1
  ParitySubspace symmetry = ParitySubspace::kAll;
  // Graded basis only: spline degree p, 2 <= p <= 20 (0 = kGradedDefaultDegree).
  int degree = 0;
  // Graded basis only: length ratio sigma of neighbouring spans in the graded
  // layers, 0 < sigma < 1 (0 = kGradedDefaultGrading).
  double grading = 0.0;

  // The graded basis's degree and grading with the defaults resolved.
  int GradedDegree() const { return degree == 0 ? kGradedDefaultDegree : degree; }
  double GradedGrading() const { return grading == 0.0 ? kGradedDefaultGrading : grading; }
  // Messages name the option (ritz.nx, ...), the value and the rule.
  bool IsValid(std::string* error) const;
  // "legendre 12x1 all (n = 12)"; "enriched 10x10 symmetric (n = 50 + corners)".
  std::string Describe() const;
};

// The discretization of a basis kind and size, degree and grading at their defaults.
RitzSettings MakeRitzSettings(RitzBasisKind basis, int nx, int ny, ParitySubspace symmetry);

// Throws std::invalid_argument when !settings.IsValid(). The enriched basis's
// corner functions depend on the plate (Poisson's ratio, aspect ratio):
// `plate` gives them; the one-argument form throws std::invalid_argument for
// the enriched basis. arena, if given, holds the enriched basis's projection
// scratch (ProjectedEnrichment).
TensorProductBasis MakePlateBasis(const RitzSettings& settings, const PlateModelParameters& plate,
                                  MatrixArena* arena = nullptr);
TensorProductBasis MakePlateBasis(const RitzSettings& settings);
// The same basis's layout without the enriched basis's projection: its
// corner functions as they are, before the tensor space is projected out of
// them (ProjectedEnrichment's Gram matrices, long-double Cholesky factor and
// eigensolve: the cost of building an enriched basis, some MB of scratch at
// nx = 32). The families, the subspace and the enrichment's quadrature are
// MakePlateBasis's; Size() counts every corner function the projection keeps
// (it drops none of these, tests/problems/plate_basis_test.cc). For counting
// and cost estimates (studies/discretization_choice.h DiscretizationWork),
// not for evaluating. Throws as MakePlateBasis.
TensorProductBasis MakePlateBasisLayout(const RitzSettings& settings, const PlateModelParameters& plate);

// The graded basis's 1D families (see RitzSettings), for tests and benchmarks.
// Throw std::invalid_argument below the minimum sizes. tip_layers > 0 also
// grades xi towards the free tip (the free-free tip corners' singularity,
// problems/williams_corner.h kFreeFree): that many of the `size` functions are
// truncated powers at the knots 1 - h grading^k, k = tip_layers..1, h the
// last span's length; uniform_spans > 1 splits [0, 1] into that many equal
// spans before the root layers go into the first (each span adds a function);
// the ritz settings use neither.
BSplineFamily::Options GradedClampedFreeOptions(int size, int degree, double grading, int tip_layers = 0,
                                                int uniform_spans = 1);
BSplineFamily::Options GradedFreeFreeOptions(int size, int degree, double grading);
// The enriched basis's corner functions for a plate (nu, c from `plate`).
CornerEnrichment::Options EnrichedCornerOptions(const RitzSettings& settings, const PlateModelParameters& plate);
// How the enriched basis projects the polynomials out of its corner functions
// (core/ritz/projected_enrichment.h): the plate's bending-energy-like norm.
ProjectedEnrichment::Options EnrichedProjectionOptions(const PlateModelParameters& plate);

}  // namespace platebif

#endif  // PLATEBIF_PROBLEMS_PLATE_BASIS_H_
