#include "problems/plate_basis.h"

#include "io/report_format.h"
#include "problems/corner_enrichment.h"

#include <algorithm>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace platebif {

std::string ToString(RitzBasisKind kind) {
  switch (kind) {
    case RitzBasisKind::kLegendre: return "legendre";
    case RitzBasisKind::kPaper: return "paper";
    case RitzBasisKind::kGraded: return "graded";
    case RitzBasisKind::kEnriched: return "enriched";
  }
  return "unknown";
}

bool FromString(const std::string& name, RitzBasisKind* kind) {
  for (const RitzBasisKind candidate :
       {RitzBasisKind::kLegendre, RitzBasisKind::kPaper, RitzBasisKind::kGraded, RitzBasisKind::kEnriched}) {
    if (name == ToString(candidate)) {
      *kind = candidate;
      return true;
    }
  }
  return false;
}

bool RitzSettings::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (!kRitzSizeRule.Holds(nx)) return fail("ritz.nx = " + std::to_string(nx) + ": " + kRitzSizeRule.Rule("nx"));
  if (!kRitzSizeRule.Holds(ny)) return fail("ritz.ny = " + std::to_string(ny) + ": " + kRitzSizeRule.Rule("ny"));
  if (basis == RitzBasisKind::kPaper && !kPaperSizeRule.Holds(nx)) {
    return fail("ritz.nx = " + std::to_string(nx) + ": the paper basis is the single assumed mode, so ritz.nx " +
                kPaperSizeRule.Rule("ritz.nx"));
  }
  if (!kGradedDegreeRule.Holds(degree)) {
    return fail("ritz.degree = " + std::to_string(degree) + ": " + kGradedDegreeRule.Rule("degree"));
  }
  if (!kGradedGradingRule.Holds(grading)) {
    return fail("ritz.grading = " + FormatForReport(grading, 17) + ": " + kGradedGradingRule.Rule("grading"));
  }
  if (basis == RitzBasisKind::kGraded) {
    const int p = GradedDegree();
    if (nx < p - 1) {
      return fail("ritz.nx = " + std::to_string(nx) + ": the graded basis of degree " + std::to_string(p) +
                  " needs ritz.nx >= degree - 1 = " + std::to_string(p - 1));
    }
    if (ny != 1 && ny < p + 2) {
      return fail("ritz.ny = " + std::to_string(ny) + ": the graded basis of degree " + std::to_string(p) +
                  " needs ritz.ny = 1 (strip) or ritz.ny >= degree + 2 = " + std::to_string(p + 2));
    }
    // Layers of width grading^k that underflow or merge with their
    // neighbours in double precision leave no strictly increasing breakpoints.
    const bool representable = GradedClampedFreeOptions(nx, p, GradedGrading()).IsValid(nullptr) &&
                               (ny == 1 || GradedFreeFreeOptions(ny, p, GradedGrading()).IsValid(nullptr));
    if (!representable) {
      return fail("ritz.grading = " + FormatForReport(grading, 17) +
                  ": the graded layers' widths grading^k underflow or merge in double precision at ritz.nx = " +
                  std::to_string(nx) + ", ritz.ny = " + std::to_string(ny) +
                  "; use a grading closer to 1 (0 gives the default " + FormatForReport(kGradedDefaultGrading, 15) +
                  ") or fewer functions");
    }
  }
  if (basis == RitzBasisKind::kEnriched) {
    if (!kPlateEtaSizeRule.Holds(ny)) {
      return fail("ritz.ny = " + std::to_string(ny) +
                  ": the enriched basis is for plates (its corner functions vary along eta); it needs " +
                  kPlateEtaSizeRule.Statement("ritz.ny"));
    }
    for (const auto& [name, value, limit] :
         {std::tuple<const char*, int, int>{"nx", nx, kEnrichedMaxSize}, {"ny", ny, kEnrichedMaxEtaSize}}) {
      if (value > limit) {
        return fail(std::string("ritz.") + name + " = " + std::to_string(value) + ": the enriched basis needs ritz." +
                    name + " <= " + std::to_string(limit) + " (beyond, its dense eigensolves cost seconds)");
      }
    }
  }
  if (symmetry == ParitySubspace::kAntisymmetric && !kPlateEtaSizeRule.Holds(ny)) {
    return fail("ritz.ny = " + std::to_string(ny) + ": the antisymmetric subspace needs " +
                kPlateEtaSizeRule.Statement("ritz.ny") + " (g_1 is the first odd eta function)");
  }
  return true;
}

std::string RitzSettings::Describe() const {
  int selected = 0;
  for (int j = 0; j < ny; ++j) {
    if (symmetry == ParitySubspace::kAll || (symmetry == ParitySubspace::kSymmetric) == (j % 2 == 0)) {
      ++selected;
    }
  }
  std::string graded, enriched;
  int size = nx * selected;
  if (basis == RitzBasisKind::kGraded) {
    std::ostringstream out;
    out << " p" << GradedDegree() << " sigma " << GradedGrading();
    graded = out.str();
  }
  // The corner functions' number depends on nu (2 per parity for nu = 0.3): not known here.
  if (basis == RitzBasisKind::kEnriched) enriched = " + corners";
  return ToString(basis) + graded + " " + std::to_string(nx) + "x" + std::to_string(ny) + " " + ToString(symmetry) +
         " (n = " + std::to_string(size) + enriched + ")";
}

RitzSettings MakeRitzSettings(RitzBasisKind basis, int nx, int ny, ParitySubspace symmetry) {
  RitzSettings ritz;
  ritz.basis = basis;
  ritz.nx = nx;
  ritz.ny = ny;
  ritz.symmetry = symmetry;
  return ritz;
}

TensorProductBasis MakePlateBasis(const RitzSettings& settings) {
  if (settings.basis == RitzBasisKind::kEnriched) {
    throw std::invalid_argument(
        "MakePlateBasis: the enriched basis needs the plate's nu and c; "
        "call MakePlateBasis(settings, plate)");
  }
  return MakePlateBasis(settings, PlateModelParameters());
}

CornerEnrichment::Options EnrichedCornerOptions(const RitzSettings& settings, const PlateModelParameters& plate) {
  CornerEnrichment::Options options;
  options.poisson_ratio = plate.poisson_ratio;
  options.aspect_ratio = plate.aspect_ratio;
  // The outer blocks pair the corner functions with polynomials of degree
  // ~ nx + 1 in xi and ny in eta over half the plate.
  options.outer_points = std::max(options.outer_points, std::max(settings.nx, settings.ny) / 2 + 10);
  // With the tensor space projected out (MakePlateBasis) the corner functions
  // carry polynomials of the tensor degree (xi: nx + 1, eta: ny - 1): products
  // of two need max(nx + 2, ny) points on [0, 1], of four first derivatives
  // max(2 nx + 1, 2 ny - 1); two more for margin.
  options.polynomial_points = std::max(settings.nx + 2, settings.ny) + 2;
  options.quartic_polynomial_points = std::max(2 * settings.nx + 1, 2 * settings.ny - 1) + 2;
  // The X, Y multiples gain ~10 % in the antisymmetric p_c at 28 x 28 for 3x
  // the corner functions, some of which fall below the projection's drop
  // tolerance (which would break nesting): left out.
  options.with_coordinate_multiples = false;
  return options;
}

ProjectedEnrichment::Options EnrichedProjectionOptions(const PlateModelParameters& plate) {
  // The plate's isotropic H^2 seminorm plus L^2 in the physical frame
  // (x = xi, y = c eta; docs/model.md 3): the corner functions are made
  // orthogonal to the polynomials in the norm of the bending energy, and
  // the eta derivatives weigh 1/c^2 per order, as in K_b.
  const double c2 = plate.aspect_ratio * plate.aspect_ratio;
  ProjectedEnrichment::Options options;
  options.inner_product = {{Derivative2D::kValue, 1.0},
                           {Derivative2D::kXX, 1.0},
                           {Derivative2D::kXY, 2.0 / c2},
                           {Derivative2D::kYY, 1.0 / (c2 * c2)}};
  return options;
}

namespace {

// The 1D families of a discretization and, for the enriched basis, its corner
// functions as they are (before the tensor space is projected out of them).
struct PlateBasisParts {
  std::shared_ptr<const RitzFamily1D> x_family;
  std::shared_ptr<const RitzFamily1D> y_family;
  std::shared_ptr<const CornerEnrichment> corners;
};

PlateBasisParts MakePlateBasisParts(const RitzSettings& settings, const PlateModelParameters& plate) {
  std::string error;
  if (!settings.IsValid(&error)) throw std::invalid_argument(error);
  PlateBasisParts parts;
  if (settings.basis == RitzBasisKind::kPaper) {
    parts.x_family = std::make_shared<PolynomialFamily>(PaperAssumedModeFamily());
  } else if (settings.basis == RitzBasisKind::kGraded) {
    parts.x_family = std::make_shared<BSplineFamily>(
        GradedClampedFreeOptions(settings.nx, settings.GradedDegree(), settings.GradedGrading()));
  } else {
    parts.x_family = std::make_shared<PolynomialFamily>(ClampedFreeLegendreFamily(settings.nx));
  }
  if (settings.basis == RitzBasisKind::kGraded && settings.ny > 1) {
    parts.y_family = std::make_shared<BSplineFamily>(
        GradedFreeFreeOptions(settings.ny, settings.GradedDegree(), settings.GradedGrading()));
  } else {
    parts.y_family = std::make_shared<PolynomialFamily>(FreeFreeLegendreFamily(settings.ny));
  }
  if (settings.basis == RitzBasisKind::kEnriched) {
    if (!plate.IsValid(&error)) throw std::invalid_argument(error);
    parts.corners = std::make_shared<CornerEnrichment>(EnrichedCornerOptions(settings, plate));
  }
  return parts;
}

}  // namespace

TensorProductBasis MakePlateBasis(const RitzSettings& settings, const PlateModelParameters& plate, MatrixArena* arena) {
  const PlateBasisParts parts = MakePlateBasisParts(settings, plate);
  std::shared_ptr<const EnrichmentFunctions> enrichment;
  if (parts.corners) {
    enrichment = std::make_shared<ProjectedEnrichment>(parts.x_family, parts.y_family, parts.corners,
                                                       EnrichedProjectionOptions(plate), arena);
  }
  return TensorProductBasis(parts.x_family, parts.y_family, settings.symmetry, enrichment);
}

TensorProductBasis MakePlateBasisLayout(const RitzSettings& settings, const PlateModelParameters& plate) {
  const PlateBasisParts parts = MakePlateBasisParts(settings, plate);
  return TensorProductBasis(parts.x_family, parts.y_family, settings.symmetry, parts.corners);
}

BSplineFamily::Options GradedClampedFreeOptions(int size, int degree, double grading, int tip_layers,
                                                int uniform_spans) {
  BSplineFamily::Options options;
  options.degree = degree;
  const int layers = size - degree + 1 - tip_layers - (uniform_spans - 1);
  if (tip_layers < 0 || uniform_spans < 1 || layers < 0) {
    throw std::invalid_argument(
        "GradedClampedFreeOptions: size = " + std::to_string(size) + ", tip_layers = " + std::to_string(tip_layers) +
        ", uniform_spans = " + std::to_string(uniform_spans) +
        ". Violated: tip_layers >= 0, uniform_spans >= 1, size >= degree - 2 + " +
        "tip_layers + uniform_spans = " + std::to_string(degree - 2 + tip_layers + uniform_spans));
  }
  options.breakpoints = GeometricBreakpoints(uniform_spans, layers, grading, GradedEnds::kLeft);
  options.left_clamp_order = 2;  // W = W_xi = 0 on the clamped edge
  // The free tip xi = 1 is refined by truncated powers (core/ritz/bspline_family.h),
  // inside the last span [x_(S-1), 1].
  const double last_span = 1.0 - options.breakpoints[options.breakpoints.size() - 2];
  options.right_refinement = GeometricLayers(last_span, tip_layers, grading, GradedEnds::kRight);
  options.representation = BSplineFamily::Options::Representation::kModal;
  options.name = "graded-clamped-free";
  return options;
}

BSplineFamily::Options GradedFreeFreeOptions(int size, int degree, double grading) {
  BSplineFamily::Options options;
  options.degree = degree;
  const int spans = (size - degree) % 2 == 0 ? 2 : 3;
  const int layers = (size - degree - spans) / 2;
  if (size < degree + 2) {
    throw std::invalid_argument("GradedFreeFreeOptions: size = " + std::to_string(size) +
                                ". Violated: size >= degree + 2 = " + std::to_string(degree + 2));
  }
  options.breakpoints = GeometricBreakpoints(spans, 0, grading, GradedEnds::kBoth);
  options.left_refinement = GeometricLayers(1.0 / spans, layers, grading, GradedEnds::kLeft);
  options.right_refinement = GeometricLayers(1.0 / spans, layers, grading, GradedEnds::kRight);
  options.symmetrize = true;
  options.representation = BSplineFamily::Options::Representation::kModal;
  options.name = "graded-free-free";
  return options;
}

}  // namespace platebif
