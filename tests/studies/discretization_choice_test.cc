#include "studies/discretization_choice.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/ritz/sum_factorized_gram.h"
#include "problems/plate_basis.h"
#include "studies/estimated_modes.h"

namespace platebif {
namespace {

constexpr double kGreenhill = 7.8373474389434839;  // (9/4) j^2, j the first zero of J_{-1/3}

TEST(EstimateFromRefinements, RecoversAnAlgebraicRate) {
  const double sizes[3] = {8.0, 10.0, 12.0};
  double values[3];
  for (int k = 0; k < 3; ++k) values[k] = 2.0 + 3.0 * std::pow(sizes[k], -4.0);
  const RefinementEstimate estimate = EstimateFromRefinements(sizes, values);
  ASSERT_EQ(estimate.model, RefinementEstimate::Model::kAlgebraic) << estimate.Describe();
  EXPECT_NEAR(estimate.rate, 4.0, 1e-8);
  EXPECT_NEAR(estimate.extrapolated, 2.0, 1e-12);
  for (int k = 0; k < 3; ++k) {
    const double exact = 3.0 * std::pow(sizes[k], -4.0) / values[2];
    EXPECT_NEAR(estimate.errors[k], exact, 1e-8 * exact) << "run " << k;
  }
  EXPECT_EQ(estimate.Describe(), "algebraic, error ~ nx^-4.00");
}

// A ratio of 1000 per step of 2 at nx ~ 20 needs alpha ~ 72 > 60 (at nx ~ 4 an
// algebraic alpha ~ 17 would fit as well: then the estimates agree).
TEST(EstimateFromRefinements, SwitchesToGeometricForExponentialConvergence) {
  const double sizes[3] = {20.0, 22.0, 24.0};
  const double values[3] = {2.0 + 0.5, 2.0 + 0.5e-3, 2.0 + 0.5e-6};
  const RefinementEstimate estimate = EstimateFromRefinements(sizes, values);
  ASSERT_EQ(estimate.model, RefinementEstimate::Model::kGeometric) << estimate.Describe();
  EXPECT_NEAR(estimate.rate, 1e-3, 1e-9);
  EXPECT_NEAR(estimate.errors[0], 0.5 / values[2], 1e-9);
  EXPECT_NEAR(estimate.errors[2], 0.5e-6 / values[2], 1e-12);
}

TEST(EstimateFromRefinements, RecognizesRoundingAndRefusesNonAsymptoticData) {
  const double sizes[3] = {10.0, 12.0, 14.0};
  const double converged[3] = {kGreenhill * (1 + 3e-15), kGreenhill * (1 - 2e-15), kGreenhill};
  const RefinementEstimate rounding = EstimateFromRefinements(sizes, converged);
  EXPECT_EQ(rounding.model, RefinementEstimate::Model::kRounding);
  EXPECT_LE(rounding.errors[0], 2.0 * kRoundingFloor);
  const double growing[3] = {1.0, 0.99, 0.97};  // differences grow: no asymptotic regime yet
  const RefinementEstimate none = EstimateFromRefinements(sizes, growing);
  EXPECT_EQ(none.model, RefinementEstimate::Model::kNone);
  EXPECT_TRUE(std::isnan(none.errors[0]));
  const double unsizes[3] = {10.0, 10.0, 12.0};
  EXPECT_THROW(EstimateFromRefinements(unsizes, growing), std::invalid_argument);
}

// The work of a run counts the quartic grid PlateModel builds: G and nq from
// the sum factorization of the tabulated grid itself (an independent count of
// what DiscretizationWork derives from the rules), with the weights of its
// fit, n^2 G + 42 nq ny^2 + 2.1 n^3 (docs/accuracy.md).
TEST(DiscretizationWork, CountsTheQuarticGridPlateModelBuilds) {
  for (const RitzSettings& ritz : {MakeRitzSettings(RitzBasisKind::kEnriched, 12, 12, ParitySubspace::kAll),
                                   MakeRitzSettings(RitzBasisKind::kEnriched, 10, 10, ParitySubspace::kSymmetric),
                                   MakeRitzSettings(RitzBasisKind::kLegendre, 12, 12, ParitySubspace::kAll),
                                   MakeRitzSettings(RitzBasisKind::kGraded, 10, 18, ParitySubspace::kSymmetric)}) {
    const TensorProductBasis basis = MakePlateBasis(ritz, PlateModelParameters());
    const TensorGridTables grid =
        basis.enrichment() ? basis.TabulateBlocks(basis.enrichment()->QuarticRule())
                           : basis.Tabulate(basis.x_family().ExactRule(4, 0), basis.y_family().ExactRule(4, 0));
    const SumFactorizedGram factorized(basis, grid);
    const double n = basis.Size(), ny = basis.y_selected_size();
    const double expected =
        n * n * factorized.GroupCount() + 42.0 * factorized.PointCount() * ny * ny + 2.1 * n * n * n;
    EXPECT_NEAR(DiscretizationWork(ritz), expected, 1e-12 * expected) << ritz.Describe();
  }
  EXPECT_TRUE(std::isinf(DiscretizationWork(MakeRitzSettings(RitzBasisKind::kLegendre, 0, 0, ParitySubspace::kAll))));
}

// DiscretizationWork counts an enriched run's functions on its layout
// (MakePlateBasisLayout: the corner functions before the projection) instead
// of building it; the count is the built basis's (the projection drops none
// of the corner functions) for every enriched run a mode estimate weighs: the
// square, narrow and wide families' sizes in both parity subspaces and the
// full one, which DiscretizationWork takes on the default plate.
TEST(DiscretizationWork, CountsEveryEnrichedRunAsTheBuiltBasis) {
  for (const double c : {1.0, 0.25, 50.0}) {
    SceneSetup setup;
    setup.scene.model.aspect_ratio = c;
    for (const RefinementFamily& family : RefinementFamilies(setup)) {
      if (family.name != "enriched") continue;
      for (const RitzSettings& step : family.steps) {
        for (const ParitySubspace parity :
             {ParitySubspace::kSymmetric, ParitySubspace::kAntisymmetric, ParitySubspace::kAll}) {
          RitzSettings ritz = step;
          ritz.symmetry = parity;
          const TensorProductBasis built = MakePlateBasis(ritz, PlateModelParameters());
          const TensorProductBasis layout = MakePlateBasisLayout(ritz, PlateModelParameters());
          EXPECT_EQ(layout.Size(), built.Size()) << ritz.Describe() << " (c = " << c << "'s family)";
          EXPECT_EQ(layout.y_selected_size(), built.y_selected_size()) << ritz.Describe();
          EXPECT_EQ(layout.enrichment()->QuarticRule().PointCount(), built.enrichment()->QuarticRule().PointCount())
              << ritz.Describe();
        }
      }
    }
  }
}

// The work orders runs as the CPU time of whole traces of the shipped panel
// does (measured, one run each, docs/accuracy.md): enriched 16 x 16 2.7 s,
// Legendre 20 x 20 3.4 s, enriched 20 x 20 6.6 s, enriched 24 x 24 15.6 s,
// Legendre 28 x 28 18.2 s, graded 16 x 26 27.9 s, Legendre 32 x 32 39.8 s.
TEST(DiscretizationWork, OrdersRunsAsTheirMeasuredTraceTimes) {
  const std::vector<RitzSettings> by_time = {MakeRitzSettings(RitzBasisKind::kEnriched, 16, 16, ParitySubspace::kAll),
                                             MakeRitzSettings(RitzBasisKind::kLegendre, 20, 20, ParitySubspace::kAll),
                                             MakeRitzSettings(RitzBasisKind::kEnriched, 20, 20, ParitySubspace::kAll),
                                             MakeRitzSettings(RitzBasisKind::kEnriched, 24, 24, ParitySubspace::kAll),
                                             MakeRitzSettings(RitzBasisKind::kLegendre, 28, 28, ParitySubspace::kAll),
                                             MakeRitzSettings(RitzBasisKind::kGraded, 16, 26, ParitySubspace::kAll),
                                             MakeRitzSettings(RitzBasisKind::kLegendre, 32, 32, ParitySubspace::kAll)};
  for (size_t k = 1; k < by_time.size(); ++k) {
    EXPECT_LT(DiscretizationWork(by_time[k - 1]), DiscretizationWork(by_time[k]))
        << by_time[k - 1].Describe() << " against " << by_time[k].Describe();
  }
  // Enriched 24 x 24 against Legendre 32 x 32: measured 15.6 / 39.8 = 0.39;
  // within the fit's scatter of up to 20 % per run, so 40 % for a ratio.
  const double ratio = DiscretizationWork(by_time[3]) / DiscretizationWork(by_time[6]);
  EXPECT_NEAR(ratio, 15.6 / 39.8, 0.4 * 15.6 / 39.8);
}

// The rule picks the smallest run whose own estimate is within the
// tolerance, and accepts the last two runs' estimates from the last three.
TEST(ApplyToleranceRule, PicksTheSmallestQualifyingRun) {
  DiscretizationSeries series;
  series.name = "synthetic";
  for (int nx = 4; nx <= 12; nx += 2) {
    RitzSettings ritz;
    ritz.nx = nx;
    series.steps.push_back(ritz);
  }
  int calls = 0;
  const auto quantity = [&](const RitzSettings& ritz) {
    ++calls;
    return 1.0 + std::pow(ritz.nx, -6.0);
  };
  const DiscretizationChoice loose = ApplyToleranceRule({series}, quantity, 1e-4);
  EXPECT_TRUE(loose.reached);
  EXPECT_EQ(loose.ritz.nx, 6) << "6^-6 = 2.1e-5 <= 1e-4 < 4^-6";
  EXPECT_EQ(calls, 4) << "runs 6, 8, 10 estimate run 6; nothing beyond is computed";
  const DiscretizationChoice tight = ApplyToleranceRule({series}, quantity, 5e-7);
  EXPECT_TRUE(tight.reached);
  EXPECT_EQ(tight.ritz.nx, 12) << "12^-6 = 3.3e-7: the last run, estimated from the last three";
  const DiscretizationChoice unreachable = ApplyToleranceRule({series}, quantity, 1e-9);
  EXPECT_FALSE(unreachable.reached);
  EXPECT_EQ(unreachable.ritz.nx, 12);
  EXPECT_NEAR(unreachable.estimate, std::pow(12.0, -6.0), 1e-12);
}

// The strip reaches 1e-12 relative against Greenhill
// with at most 16 functions, and --tol 1e-12 finds such a run.
TEST(ChooseDiscretization, StripReachesGreenhillToTwelveDigitsWithAtMostSixteenFunctions) {
  SceneSetup setup;
  setup.scene.kind = SceneKind::kTranslation;
  setup.scene.model.kind = SceneKind::kTranslation;
  setup.scene.model.aspect_ratio = 0.5;
  setup.ritz.ny = 1;
  const DiscretizationChoice choice = ChooseDiscretization(setup, 1e-12);
  ASSERT_TRUE(choice.reached) << choice.Describe();
  EXPECT_LE(choice.size, 16);
  EXPECT_EQ(choice.quantity, "p");
  EXPECT_LT(std::abs(choice.value - kGreenhill) / kGreenhill, 1e-12) << choice.Describe();
  EXPECT_EQ(choice.ritz.ny, 1) << "a strip scene stays a strip";
}

TEST(ChooseDiscretization, RestSceneControlsTheLowestFrequency) {
  SceneSetup setup;  // rest, c = 1, nu = 0.3
  setup.ritz.ny = 1;
  const DiscretizationChoice choice = ChooseDiscretization(setup, 1e-10);
  ASSERT_TRUE(choice.reached) << choice.Describe();
  EXPECT_EQ(choice.quantity, "varpi2");
  EXPECT_NEAR(std::sqrt(choice.value), 3.51602, 1e-5) << "docs/model.md 7: clamped-free beam";
}

// --tol 1e-8 on the c = 1, nu = 0.3 plate takes the
// corner-enriched route, and the value it certifies is within 1e-8 of the
// reference 7.62158561908 (docs/graded_basis.md, "Reference value").
TEST(ChooseDiscretization, PlateToleranceTakesTheCornerEnrichedRoute) {
  SceneSetup setup;
  setup.scene.kind = SceneKind::kTranslation;
  setup.scene.model.kind = SceneKind::kTranslation;
  setup.scene.model.aspect_ratio = 1.0;
  setup.ritz.nx = 12;
  setup.ritz.ny = 12;
  setup.ritz.symmetry = ParitySubspace::kSymmetric;
  const DiscretizationChoice choice = ChooseDiscretization(setup, 1e-8);
  ASSERT_TRUE(choice.reached) << choice.Describe();
  EXPECT_EQ(choice.ritz.basis, RitzBasisKind::kEnriched) << choice.Describe();
  EXPECT_EQ(choice.series, "enriched symmetric");
  constexpr double kPlateCriticalLoad = 7.62158561908;
  EXPECT_LT(std::abs(choice.value - kPlateCriticalLoad) / kPlateCriticalLoad, 1e-8) << choice.Describe();
  // Measured: 10 x 10 + 2 corner functions (n = 52), estimated 7.8e-9, true 7.9e-9.
  EXPECT_LE(choice.size, 52) << choice.Describe();
  EXPECT_EQ(choice.ritz.symmetry, ParitySubspace::kSymmetric) << "the scene's subspace is kept";
}

// A wide plate (c = 50, nu = 0.3) takes the enriched runs of its aspect,
// ny ~ nx sqrt(c) refined in ny (EnrichedWidePlateSizes), and what --tol 1e-8
// certifies holds: at nu = 0 the first critical load is Greenhill's exactly
// (docs/model.md 7); at nu = 0.3 the enriched 12 x 80 run
// (tests/studies/aspect_extremes_accuracy_test.cc: the same family, a nested
// upper bound containing every run of the series, converged to about 1e-10).
// The square runs stall near 1e-7 at this aspect (EnrichedWidePlateSizes).
TEST(ChooseDiscretization, WidePlateToleranceTakesItsAspectsRunsRefinedAcrossTheWidth) {
  for (const auto& [nu, reference] : {std::pair<double, double>{0.0, kGreenhill}, {0.3, 7.831951309547497}}) {
    SceneSetup setup;
    setup.scene.kind = SceneKind::kTranslation;
    setup.scene.model.kind = SceneKind::kTranslation;
    setup.scene.model.aspect_ratio = 50.0;
    setup.scene.model.poisson_ratio = nu;
    setup.ritz.nx = 12;
    setup.ritz.ny = 12;
    setup.ritz.symmetry = ParitySubspace::kSymmetric;
    const DiscretizationChoice choice = ChooseDiscretization(setup, 1e-8);
    const std::string what = "nu = " + std::to_string(nu) + ": " + choice.Describe();
    ASSERT_TRUE(choice.reached) << what;
    // At nu = 0 the critical mode is eta-independent, so the square Legendre
    // runs hold it exactly and may be less work.
    if (nu > 0.0) {
      EXPECT_EQ(choice.series, "enriched symmetric") << what;
      EXPECT_GT(choice.ritz.ny, 3 * choice.ritz.nx) << what;
    }
    const double truth = std::abs(choice.value - reference) / reference;
    EXPECT_LE(truth, 1e-8) << what;
    EXPECT_LE(truth, 2.0 * choice.estimate + 1e-12) << what << ": true error " << truth;
  }
}

}  // namespace
}  // namespace platebif
