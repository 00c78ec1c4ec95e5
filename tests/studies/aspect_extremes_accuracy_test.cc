// Plates of extreme aspect at the default tolerance, translation at rest:
// wide ones (c = 20 and 50) on the enriched family ny = nx sqrt(c)
// (EnrichedWidePlateSizes), a narrow one (c = 0.02, nu = 0.499) on the narrow
// family's runs up to 56 x 20: every reported critical load and frequency
// reaches 1e-8, and the estimates hold.
//
// References:
// - nu = 0 (docs/model.md 7): the bending decouples and the plate's first
//   critical load is the strip's, Greenhill's (9/4) j^2, and its lowest
//   frequency the clamped-free beam's, varpi_1^2 = (beta a)^4 with
//   beta a = 1.8751040687119611 (the first root of cos x cosh x = -1): exact.
// - nu = 0.3: enriched runs far beyond the family's pick (12 x 80 at c = 50,
//   20 x 80 at c = 20), computed once by
//     platebif modes --json --scene.kind translation --plate.c C
//       --ritz.basis enriched --ritz.nx NX --ritz.ny NY
//   (c = 20: 16 x 72 and 20 x 80 agree to 3e-11; c = 50: 11 x 78 and 12 x 80
//   to 3e-11, the remaining tail about 1e-10). They contain the picked run's
//   space (Legendre functions in both directions, the same corner
//   functions), so each is an upper bound below the picked value (min-max,
//   docs/model.md 3): the picked value minus the reference is a part of its
//   true error, which the estimate must cover within a factor 2. The same
//   references agree with an independent family, the graded splines 16 x 48
//   (first four critical loads and frequencies within 5e-9 at c = 20 and
//   1.8e-9 at c = 50; its fifth ones stall at 1e-7 .. 1e-6, so they are not
//   used), which the first four values must meet within the tolerance.
// Before the family (square or ny = 1.6 nx runs up to 20 x 32) the default
// stopped at worst estimates of 1.1e-8 (c = 20) and 2.5e-7 (c = 50).
//
// The narrow plate c = 0.02 near the incompressible limit (nu = 0.499): the
// clamped root's layer (c long in xi) needs nx = 48 (the narrow family's
// runs 28 x 12 .. 48 x 18; before, it ended at 40 x 16 with 1.6e-8). ny = 12
// is converged there to 1e-14, nx limits. Reference: enriched 64 x 24 (64 x 16
// and 64 x 24 agree to 1e-15, 56 x 20 and 64 x 24 to 4e-12), an upper bound
// containing the picked space as above. No other family reaches 1e-8 on this plate (graded 40 x 12 loses
// definiteness, graded 24 x 24 is 1e-8 .. 4e-3 off, Legendre 80 x 12 3e-6),
// so this case checks the estimate against the finer enriched run only.

#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "studies/buckled_state_estimate.h"
#include "studies/estimated_modes.h"
#include "studies/trace_discretization.h"

namespace platebif {
namespace {

constexpr double kGreenhill = 7.8373474389434839;
constexpr double kBeamRoot = 1.8751040687119611;

SceneSetup Plate(double c, double nu) {
  SceneSetup setup;
  setup.scene.kind = SceneKind::kTranslation;
  setup.scene.model.kind = SceneKind::kTranslation;
  setup.scene.model.aspect_ratio = c;
  setup.scene.model.poisson_ratio = nu;
  return setup;  // mode_count 5, no ritz sizes: the default tolerance chooses
}

double Relative(double value, double reference) { return (value - reference) / std::abs(reference); }

struct WideReference {
  double c;
  std::vector<double> varpi2, lambda;                // finer enriched runs (above)
  std::vector<double> graded_varpi2, graded_lambda;  // graded 16 x 48, the first four
};

const std::vector<WideReference>& References() {
  static const std::vector<WideReference> references = {
      {20.0,
       {12.345484897049085, 12.479506303641866, 12.93569378737767, 13.712884766525592, 14.840393472380528},
       {7.825689783168749, 7.911540962287886, 8.206204558344531, 8.708302367233012, 9.437245290091429},
       {12.345484926095725, 12.479506357797892, 12.935693839771728, 13.712884828006354},
       {7.825689803252201, 7.9115409991967285, 8.206204592482214, 8.708302405123984}},
      {50.0,
       {12.354625155911988, 12.372029899937834, 12.444959001595253, 12.564672699496434, 12.7331966444972},
       {7.831951309547497, 7.842919980950714, 7.890135507759357, 7.967419625256579, 8.076218979928216},
       {12.354625170988836, 12.372029925143652, 12.444959021654046, 12.564672719596375},
       {7.831951320057276, 7.842919998254328, 7.890135521204371, 7.96741963858277}},
  };
  return references;
}

void ExpectCovered(const std::vector<EstimatedValue>& values, const std::vector<double>& finer,
                   const std::vector<double>& graded, const std::string& what) {
  ASSERT_EQ(values.size(), finer.size()) << what;
  for (size_t k = 0; k < values.size(); ++k) {
    const EstimatedValue& value = values[k];
    const std::string label = what + " " + std::to_string(k + 1);
    ASSERT_TRUE(value.error.Certified()) << label << ": " << value.error.Describe();
    EXPECT_LE(value.error.relative_error, kDefaultTolerance) << label;
    const double known_part = Relative(value.value, finer[k]);
    // An upper bound above the finer run's (rounding aside: 1e-12 relative).
    EXPECT_GE(known_part, -1e-12) << label;
    EXPECT_LE(known_part, 2.0 * value.error.relative_error)
        << label << ": " << known_part << " against the estimate " << value.error.relative_error;
    if (k < graded.size()) {
      EXPECT_LE(std::abs(Relative(value.value, graded[k])), kDefaultTolerance) << label;
    }
  }
}

// The Poisson-free plate's first critical load is Greenhill's and its lowest
// frequency the clamped-free beam's, exactly (docs/model.md 7): both within
// the default tolerance and twice their own estimates.
void ExpectGreenhillAndTheBeam(const EstimatedModes& estimate) {
  ASSERT_EQ(estimate.status, EstimatedModes::Status::kReached) << estimate.Describe();
  const double beam = std::pow(kBeamRoot, 4);
  for (const auto& [value, exact, what] :
       {std::tuple<const EstimatedValue*, double, const char*>{&estimate.critical_loads.front(), kGreenhill, "p_c"},
        {&estimate.frequencies.front(), beam, "varpi_1^2"}}) {
    ASSERT_TRUE(value->error.Certified()) << what << ": " << value->error.Describe();
    const double truth = std::abs(Relative(value->value, exact));
    EXPECT_LE(truth, kDefaultTolerance) << what;
    EXPECT_LE(truth, 2.0 * value->error.relative_error)
        << what << ": " << truth << " against " << value->error.relative_error;
  }
}

TEST(AspectExtremesAccuracy, DefaultReachesTheToleranceAndTheEstimatesCoverTheFinerRuns) {
  for (const WideReference& reference : References()) {
    const EstimatedModes estimate = EstimateModes(Plate(reference.c, 0.3), std::nullopt);
    const std::string what = "c = " + std::to_string(reference.c);
    ASSERT_EQ(estimate.status, EstimatedModes::Status::kReached) << what << ": " << estimate.Describe();
    EXPECT_GT(estimate.ritz.ny, 3 * estimate.ritz.nx) << what << ": the free edges' layers need ny ~ nx sqrt(c)";
    ExpectCovered(estimate.frequencies, reference.varpi2, reference.graded_varpi2, what + " varpi^2");
    ExpectCovered(estimate.critical_loads, reference.lambda, reference.graded_lambda, what + " critical load");
  }
}

// A trace's discretization stays among the aspect's runs: raised along them
// so that the buckled states' four runs have nx >= kBuckledStateMinimumRun
// where the family has such runs (c = 20: up to 12 x 54), kept at the
// choice where it has none (c = 50: the family ends at 10 x 70), never moved
// off them (before: 14 x 69 at c = 50, its critical loads estimated in nx,
// where the plate is converged, "not certified (rate falls)"). Its reported
// values are held to the same finer enriched runs as the choice of `modes`.
TEST(AspectExtremesAccuracy, TraceOnAWidePlateStaysOnItsAspectsRunsAndCoversTheFinerRuns) {
  for (const WideReference& reference : References()) {
    const EstimatedModes estimate = ChooseTraceDiscretization(Plate(reference.c, 0.3), std::nullopt);
    const std::string what = "trace, c = " + std::to_string(reference.c);
    ASSERT_EQ(estimate.status, EstimatedModes::Status::kReached) << what << ": " << estimate.Describe();
    EXPECT_EQ(estimate.family, "enriched") << what;
    EXPECT_GT(estimate.ritz.ny, 3 * estimate.ritz.nx) << what << ": " << estimate.Describe();
    ExpectCovered(estimate.frequencies, reference.varpi2, reference.graded_varpi2, what + " varpi^2");
    ExpectCovered(estimate.critical_loads, reference.lambda, reference.graded_lambda, what + " critical load");
  }
}

TEST(AspectExtremesAccuracy, NarrowPlateNearTheIncompressibleLimitReachesTheToleranceAlongXi) {
  const EstimatedModes estimate = EstimateModes(Plate(0.02, 0.499), std::nullopt);
  ASSERT_EQ(estimate.status, EstimatedModes::Status::kReached) << estimate.Describe();
  EXPECT_GT(estimate.ritz.nx, 40) << estimate.Describe();
  ExpectCovered(estimate.frequencies,
                {9.358268441855621, 367.5189663612521, 2881.9188275089336, 11071.045512291084, 30271.589578049614}, {},
                "varpi^2");
  ExpectCovered(estimate.critical_loads,
                {5.921687711584983, 42.30699255859732, 112.30428060690961, 216.03987559603544, 353.67786734449396}, {},
                "critical load");
}

TEST(AspectExtremesAccuracy, PoissonFreeWidePlateHasTheStripsFirstCriticalLoadAndFrequency) {
  const EstimatedModes estimate = EstimateModes(Plate(50.0, 0.0), std::nullopt);
  ExpectGreenhillAndTheBeam(estimate);
}

// A trace of the Poisson-free c = 50 plate: its first critical load is
// Greenhill's and its lowest frequency the clamped-free beam's, exactly
// (docs/model.md 7), and the trace's own estimates of them, made in ny on the
// wide family's runs, must hold them within the tolerance and twice the estimate.
TEST(AspectExtremesAccuracy, TraceOfAPoissonFreeWidePlateCertifiesGreenhillsLoad) {
  const EstimatedModes estimate = ChooseTraceDiscretization(Plate(50.0, 0.0), std::nullopt);
  ExpectGreenhillAndTheBeam(estimate);
}

// The narrow plate's trace: its choice (on the narrow runs, nx >= 28 for the
// estimate's coarsest) needs no raise for its buckled states, and its family
// ending at it (FamilyEndingAt, which the trace's states are estimated in) is
// the narrow runs themselves, not nx and ny stepped by 2.
TEST(AspectExtremesAccuracy, TraceOfTheNarrowPlateEstimatesOnItsAspectsRuns) {
  SceneSetup setup = Plate(0.02, 0.499);
  const EstimatedModes estimate = ChooseTraceDiscretization(setup, std::nullopt);
  ASSERT_EQ(estimate.status, EstimatedModes::Status::kReached) << estimate.Describe();
  EXPECT_GT(estimate.ritz.nx, 40) << estimate.Describe();
  ExpectCovered(estimate.critical_loads,
                {5.921687711584983, 42.30699255859732, 112.30428060690961, 216.03987559603544, 353.67786734449396}, {},
                "trace critical load");
  setup.ritz = estimate.ritz;
  setup.ritz_sizes_given = true;
  const RefinementFamily family = FamilyEndingAt(setup);
  ASSERT_EQ(family.steps.size(), 4u);
  EXPECT_GE(family.steps.front().nx, kBuckledStateMinimumRun);
  EXPECT_LE(family.steps.front().nx, estimate.ritz.nx - 8) << "the narrow runs step nx by 4 to 8, not by 2";
  EXPECT_EQ(family.steps.back().nx, estimate.ritz.nx);
  EXPECT_EQ(family.steps.back().ny, estimate.ritz.ny);
}

}  // namespace
}  // namespace platebif
