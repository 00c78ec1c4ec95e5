// The rotating plate on a small internal hub (studies/plate_root_layer.h):
// the first critical speed against an independent basis family, the
// corner-enriched Legendre basis (problems/corner_enrichment.h) refined far
// beyond what the command runs.

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "core/ritz/projected_enrichment.h"
#include "core/ritz/ritz_family.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/trivial_state_modes.h"
#include "settings/accuracy_target.h"
#include "studies/estimated_modes.h"
#include "studies/plate_root_layer.h"
#include "tests/problems/strip_ode_reference.h"
#include "tests/studies/rotation_setup.h"

namespace platebif {
namespace {

SceneSetup SmallHubPlate(double r) {
  SceneSetup setup = RotationSetup(r, 12, 12);
  setup.scene.model.aspect_ratio = 1.0;
  setup.scene.model.poisson_ratio = 0.3;
  setup.plate_model = PlateModelKind::kPlate;
  return setup;
}

// The enriched basis in the symmetric subspace at sizes beyond
// RitzSettings' limit of 40 (built as MakePlateBasis does).
double EnrichedFirstCriticalSpeed(const SceneSetup& setup, int nx, int ny) {
  const RitzSettings ritz = MakeRitzSettings(RitzBasisKind::kEnriched, nx, ny, ParitySubspace::kSymmetric);
  const auto x_family = std::make_shared<PolynomialFamily>(ClampedFreeLegendreFamily(nx));
  const auto y_family = std::make_shared<PolynomialFamily>(FreeFreeLegendreFamily(ny));
  const auto corners = std::make_shared<CornerEnrichment>(EnrichedCornerOptions(ritz, setup.scene.model));
  const auto enrichment =
      std::make_shared<ProjectedEnrichment>(x_family, y_family, corners, EnrichedProjectionOptions(setup.scene.model));
  const PlateModel model(setup.scene.model,
                         TensorProductBasis(x_family, y_family, ParitySubspace::kSymmetric, enrichment));
  const TrivialStateModes modes = ComputeTrivialStateModes(model, 0.0, 1);
  if (!modes.success || modes.critical_loads.empty()) return std::nan("");
  return modes.critical_loads.front().load;
}

// The enriched basis converged along eta and xi as far as double precision
// and minutes allow (DISABLED_EnrichedReference prints these; c = 1,
// nu = 0.3, symmetric subspace). Each is a Ritz upper bound, and the
// changes of the last refinements bound what is left:
//   r = -0.02: 40x64 5198.29070090652, 48x56 5198.29069047049 (along xi
//              1.0e-5: with the ratio 0.18 of r = -0.01, a tail of 2.3e-6;
//              along eta at nx = 40, 4.6e-9);
//   r = -0.01: 48x56 20391.7327160509, 56x56 20391.7326155198,
//              64x56 20391.7325974179, 64x64 20391.732592249 (along xi
//              changes 1.0e-4, 1.8e-5: ratio 0.18, a geometric tail of
//              4e-6; along eta 5.2e-6, at nx = 40 falling by 0.2 per step:
//              a tail of 1.3e-6).
// The references: the finest run less the geometric tail of its last
// change, with that tail (and the eta change) as their own uncertainty.
struct EnrichedReference {
  double r;
  double value;
  double uncertainty;  // relative
};
constexpr EnrichedReference kEnrichedReferences[] = {
    {-0.02, 5198.29069047049 - 2.3e-6, 1.0e-9},
    {-0.01, 20391.732592249 - 5.3e-6, 5.0e-10},
};

TEST(PlateRootLayer, FirstCriticalSpeedAgainstTheEnrichedBasis) {
  // The default tolerance's answer (the graded root-layer runs, corrected by
  // the strip) within 1e-8 of the enriched reference, and its estimate at
  // least half its true error (beyond the reference's own uncertainty).
  for (const EnrichedReference& reference : kEnrichedReferences) {
    const SceneSetup setup = SmallHubPlate(reference.r);
    ASSERT_TRUE(HasPlateRootLayer(setup));
    const PlateRootLayerSpeed speed = ComputePlateRootLayerSpeed(setup);
    ASSERT_TRUE(speed.found) << "r = " << reference.r << ": " << speed.message;
    ASSERT_TRUE(speed.error.Certified()) << "r = " << reference.r << ": " << speed.error.reason;
    const double error = std::abs(speed.value - reference.value) / reference.value;
    EXPECT_LE(error, kDefaultTolerance) << "r = " << reference.r << ": " << speed.value;
    EXPECT_LE(error - reference.uncertainty, 2.0 * speed.error.relative_error)
        << "r = " << reference.r << ": the estimate is optimistic, " << speed.error.method;
    EXPECT_LE(speed.error.relative_error, kDefaultTolerance) << speed.error.method;
    // Uncorrected, the graded value is an upper bound several times further off.
    EXPECT_GT(speed.uncorrected, reference.value);
  }
}

TEST(PlateRootLayer, FoundAndBelowTheStripDownToAThousandth) {
  // The plate's Ritz space holds the eta-uniform functions, on which its
  // energies are the strip's (docs/model.md 3): its critical speed is at most
  // the strip's (the 50-digit ODE values of tests/problems/strip_ode_reference.h),
  // lower by about 0.13 / |r| (measured above: 13.31 at r = -0.01).
  const struct {
    double r;
    double strip;
  } cases[] = {{-0.005, 80805.019992543808}, {-0.001, 2004005.0039997405}};
  for (const auto& tabulated : cases) {
    const PlateRootLayerSpeed speed = ComputePlateRootLayerSpeed(SmallHubPlate(tabulated.r));
    ASSERT_TRUE(speed.found) << "r = " << tabulated.r << ": " << speed.message;
    ASSERT_TRUE(speed.error.Certified()) << speed.error.reason;
    EXPECT_LT(speed.value * (1.0 - speed.error.relative_error), tabulated.strip);
    const double shift = (tabulated.strip - speed.value) * std::abs(tabulated.r);
    EXPECT_GT(shift, 0.10) << "r = " << tabulated.r;
    EXPECT_LT(shift, 0.16) << "r = " << tabulated.r;
    EXPECT_LE(speed.error.relative_error, 2e-8) << speed.error.method;
  }
}

TEST(PlateRootLayer, ModesMarksTheUnresolvedCriticalLoadsNotCertified) {
  // At r = -0.01 the refinement families list five critical loads from runs
  // that do not resolve the layer: the first becomes the root-layer value,
  // the others are not certified, and the tolerance is not reached.
  const SceneSetup setup = SmallHubPlate(-0.01);
  const EstimatedModes modes = EstimateModes(setup, std::nullopt);
  ASSERT_EQ(modes.status, EstimatedModes::Status::kNotReached) << modes.Describe();
  ASSERT_FALSE(modes.critical_loads.empty());
  const EstimatedValue& first = modes.critical_loads.front();
  ASSERT_TRUE(first.error.Certified()) << first.error.reason;
  EXPECT_NEAR(first.value, kEnrichedReferences[1].value, 1e-8 * first.value);
  for (size_t k = 1; k < modes.critical_loads.size(); ++k) {
    EXPECT_FALSE(modes.critical_loads[k].error.Certified()) << "critical load " << k + 1;
  }
}

TEST(PlateRootLayer, WithoutPoissonCouplingTheStripsSpeed) {
  // nu = 0: the bending energy separates and the eta-uniform functions
  // decouple, so the plate's first critical speed is exactly the strip's
  // (docs/model.md 6), the 50-digit ODE value. The graded runs hold the
  // strip's xi mesh error, which the correction takes off.
  for (const strip_ode::SmallHubCriticalSpeed& tabulated : strip_ode::kSmallHubCriticalSpeeds) {
    const double r = std::stod(tabulated.hub_radius_ratio);
    if (r != -0.005 && r != -0.001) continue;
    const double reference = std::stod(tabulated.gamma2);
    SceneSetup setup = SmallHubPlate(r);
    setup.scene.model.poisson_ratio = 0.0;
    const PlateRootLayerSpeed speed = ComputePlateRootLayerSpeed(setup);
    ASSERT_TRUE(speed.found) << "r = " << r << ": " << speed.message;
    ASSERT_TRUE(speed.error.Certified()) << speed.error.reason;
    const double error = std::abs(speed.value / reference - 1.0);
    EXPECT_LE(error, 1e-10) << "r = " << r << ": " << speed.value;
    EXPECT_LE(error, 2.0 * speed.error.relative_error) << "r = " << r << ": " << speed.error.method;
  }
}

TEST(PlateRootLayer, StripExpansionWithinItsBoundOfTheOdeReference) {
  // The 50-digit ODE values (tests/problems/strip_ode_reference.h); the bound
  // is meant for |r| < 1/2500 and holds with room from r = -0.02 on.
  for (const strip_ode::SmallHubCriticalSpeed& tabulated : strip_ode::kSmallHubCriticalSpeeds) {
    const double r = std::stod(tabulated.hub_radius_ratio);
    const double reference = std::stod(tabulated.gamma2);
    EXPECT_LE(std::abs(StripSmallHubExpansion(r) / reference - 1.0), StripSmallHubExpansionError(r)) << "r = " << r;
  }
}

TEST(PlateRootLayer, OnlyRotatingPlatesOnASmallInternalHub) {
  SceneSetup setup = SmallHubPlate(-0.01);
  EXPECT_TRUE(HasPlateRootLayer(setup));
  setup.scene.model.hub_radius_ratio = 0.0;
  EXPECT_FALSE(HasPlateRootLayer(setup));
  setup.scene.model.hub_radius_ratio = -0.05;
  EXPECT_FALSE(HasPlateRootLayer(setup));
  setup = SmallHubPlate(-0.01);
  setup.plate_model = PlateModelKind::kStrip;
  EXPECT_FALSE(HasPlateRootLayer(setup));
  setup = SmallHubPlate(-0.01);
  setup.ritz.symmetry = ParitySubspace::kAntisymmetric;
  EXPECT_FALSE(HasPlateRootLayer(setup));
}

// Prints the enriched references (minutes):
//   build/platebif_studies_tests --gtest_also_run_disabled_tests
//     --gtest_filter='PlateRootLayer.DISABLED_EnrichedReference'   (one line)
TEST(PlateRootLayer, DISABLED_EnrichedReference) {
  struct Run {
    double r;
    int nx, ny;
  };
  for (const Run& run : {Run{-0.02, 40, 64}, Run{-0.02, 48, 56}, Run{-0.01, 48, 56}, Run{-0.01, 56, 56},
                         Run{-0.01, 64, 56}, Run{-0.01, 64, 64}}) {
    std::printf("r = %g enriched %dx%d symmetric: %.15g\n", run.r, run.nx, run.ny,
                EnrichedFirstCriticalSpeed(SmallHubPlate(run.r), run.nx, run.ny));
    std::fflush(stdout);
  }
}

}  // namespace
}  // namespace platebif
