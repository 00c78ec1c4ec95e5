#include "studies/convergence_study.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/problems/plate_reference_values.h"

namespace platebif {
namespace {

constexpr double kGreenhill = 7.8373474389434839;  // (9/4) j^2, j the first zero of J_{-1/3}

SceneSetup TranslationSetup(double aspect_ratio, int ny) {
  SceneSetup setup;
  setup.scene.kind = SceneKind::kTranslation;
  setup.scene.model.kind = SceneKind::kTranslation;
  setup.scene.model.aspect_ratio = aspect_ratio;
  setup.scene.load = 3.3696;
  setup.ritz.ny = ny;
  return setup;
}

TEST(ConvergenceStudy, StripDecreasesToGreenhillAndStaysThere) {
  ConvergenceStudy::Options options;
  options.tolerance = 1e-12;
  const ConvergenceStudy::Summary summary = ConvergenceStudy(options).Run(TranslationSetup(0.5, 1));
  ASSERT_EQ(summary.status, ConvergenceStudy::Summary::Status::kCompleted) << summary.message;
  ASSERT_EQ(summary.runs.size(), 11u) << "nx = 4, 6, ..., 24";
  EXPECT_TRUE(summary.warnings.empty()) << summary.warnings.front();
  for (size_t i = 0; i < summary.runs.size(); ++i) {
    const ConvergenceRun& run = summary.runs[i];
    EXPECT_FALSE(run.critical_load.increased) << run.ritz.Describe();
    if (i > 0) {
      EXPECT_LE(run.critical_load.value, summary.runs[i - 1].critical_load.value * (1 + kRoundingFloor));
    }
    if (run.ritz.nx >= 10) {
      EXPECT_LT(std::abs(run.critical_load.value - kGreenhill) / kGreenhill, 1e-12) << run.ritz.Describe();
    }
    EXPECT_EQ(run.post_buckling.status, PostBuckledSolver::Summary::Status::kConverged) << run.ritz.Describe();
    EXPECT_EQ(run.post_buckling.morse_index, 0);
  }
  // The refinement estimate of a coarse run is close to its true error.
  const ConvergenceRun& coarse = summary.runs[1];  // nx = 6
  const double true_error = std::abs(coarse.critical_load.value - kGreenhill) / kGreenhill;
  EXPECT_NEAR(coarse.critical_load.estimate, true_error, 0.05 * true_error);
  EXPECT_NEAR(summary.post_load, 1.5 * kGreenhill, 1e-12);
  ASSERT_GE(summary.tolerance_pick, 0);
  EXPECT_EQ(summary.runs[summary.tolerance_pick].ritz.nx, 10);
  EXPECT_TRUE(summary.choice.reached);
  // The buckled tip at 1.5 p_c converges too (the strip is smooth: exponentially).
  EXPECT_LT(summary.runs[6].tip.difference, 1e-12) << "nx = 16";
}

TEST(ConvergenceStudy, PlateShowsSymmetricAndFullBasesAgreeing) {
  ConvergenceStudy::Options options;
  options.post_load_factor = 0.0;
  SceneSetup setup = TranslationSetup(1.0, 8);
  const ConvergenceStudy::Summary summary = ConvergenceStudy(options).Run(setup);
  ASSERT_TRUE(summary.IsUsable()) << summary.message;
  std::vector<std::string> names;
  for (const ConvergenceStudy::SeriesReport& series : summary.series) names.push_back(series.name);
  EXPECT_EQ(names,
            (std::vector<std::string>{"legendre symmetric", "graded symmetric", "enriched symmetric", "legendre all"}));
  EXPECT_TRUE(summary.warnings.empty()) << summary.warnings.front();
  // Equal nx = ny: the first critical load of the full basis is the symmetric one.
  for (const ConvergenceRun& full : summary.runs) {
    if (full.series != "legendre all") continue;
    EXPECT_EQ(full.critical_symmetry, ModeSymmetry::kSymmetric);
    for (const ConvergenceRun& symmetric : summary.runs) {
      if (symmetric.series == "legendre symmetric" && symmetric.ritz.nx == full.ritz.nx) {
        EXPECT_NEAR(full.critical_load.value, symmetric.critical_load.value, 1e-13 * symmetric.critical_load.value);
        EXPECT_EQ(2 * symmetric.size, full.size);
      }
    }
  }
  // The reference is the lowest upper bound over all series.
  for (const ConvergenceRun& run : summary.runs) {
    EXPECT_GE(run.critical_load.value, summary.runs[summary.reference].critical_load.value) << run.ritz.Describe();
  }
  EXPECT_EQ(summary.series[0].critical_load.model, RefinementEstimate::Model::kAlgebraic)
      << "the corner singularities make the polynomial plate converge algebraically";
  // Independent families agree: the polynomial 32 x 32 is within its estimated
  // error of the enriched reference. Its estimate is the one modes gives at
  // 32 x 32 (from 20 .. 32, the rate capped by the corner singularity the
  // polynomials lack): 3.9e-7 for a difference of 2.5e-7, a bound (point 4's
  // factor 2) and not more than three times the difference.
  for (const ConvergenceRun& run : summary.runs) {
    if (run.series == "legendre symmetric" && run.ritz.nx == 32) {
      EXPECT_LT(run.critical_load.difference, 3e-7);
      EXPECT_LE(run.critical_load.difference, 2.0 * run.critical_load.estimate);
      EXPECT_LE(run.critical_load.estimate, 3.0 * run.critical_load.difference);
    }
  }
  EXPECT_TRUE(std::isnan(summary.post_load));
}

// Every estimate of the study bounds the true error within point 4's factor
// 2, against the committed reference of the c = 1, nu = 0.3 plate (graded
// splines of degree 14 .. 16, five families agreeing to 2.6e-12 relative,
// tests/problems/plate_reference_values.h), for p_c, and for varpi_1^2 at
// rest against its graded upper bound (good to 3e-9 in varpi, so 6e-9 in
// varpi^2). The graded 20 x 32 run was the counter-example: its three-run
// estimate (rate nx^-14.9 fitted through 14 x 24, 16 x 26, 20 x 32) was
// 1.1e-9 against a true error of 4.3e-9.
TEST(ConvergenceStudy, EveryPlateEstimateBoundsTheTrueError) {
  ConvergenceStudy::Options options;
  options.post_load_factor = 0.0;
  SceneSetup setup = TranslationSetup(1.0, 8);
  setup.scene.model.poisson_ratio = 0.3;
  setup.scene.load = 0.0;
  const ConvergenceStudy::Summary summary = ConvergenceStudy(options).Run(setup);
  ASSERT_TRUE(summary.IsUsable()) << summary.message;
  const double critical = plate_reference::kSymmetricCriticalLoad;
  const double critical_slack = plate_reference::kSymmetricCriticalLoadUncertainty / critical;
  const double varpi2 = std::pow(plate_reference::kVarpiUpperBound[0], 2);
  const double varpi2_slack = 2.0 * plate_reference::kVarpiGradedError[0];
  int checked = 0;
  bool graded_checked = false;
  for (const ConvergenceRun& run : summary.runs) {
    if (run.ritz.symmetry != ParitySubspace::kSymmetric || !run.success) continue;
    const std::string what = run.ritz.Describe();
    if (std::isfinite(run.critical_load.estimate)) {
      const double error = std::abs(run.critical_load.value - critical) / critical;
      EXPECT_LE(error, 2.0 * run.critical_load.estimate + critical_slack)
          << what << ": p_c " << run.critical_load.value << ", estimate " << run.critical_load.estimate;
      ++checked;
      graded_checked = graded_checked || (run.ritz.basis == RitzBasisKind::kGraded && run.ritz.nx == 20);
    }
    if (std::isfinite(run.varpi_squared.estimate)) {
      const double error = std::abs(run.varpi_squared.value - varpi2) / varpi2;
      EXPECT_LE(error, 2.0 * run.varpi_squared.estimate + varpi2_slack)
          << what << ": varpi_1^2 " << run.varpi_squared.value << ", estimate " << run.varpi_squared.estimate;
    }
  }
  EXPECT_TRUE(graded_checked) << "the graded 20 x 32 run carries no estimate";
  EXPECT_GE(checked, 20);
}

// converge --tol on a wide plate (c = 50, nu = 0.3): its enriched series
// runs on the aspect's runs, estimated in ny, and the pick reaches the
// tolerance within twice its own estimate against the enriched 12 x 80 run
// 7.831951309547497 (tests/studies/aspect_extremes_accuracy_test.cc: the same
// family, a nested upper bound containing every run of the series, converged
// to about 1e-10). The square runs stall near 1e-7 at this aspect
// (studies/discretization_choice.h EnrichedWidePlateSizes); at nu = 0 the
// critical mode is eta-independent and the square Legendre runs hold it.
TEST(ConvergenceStudy, WidePlateToleranceIsReachedOnItsAspectsRuns) {
  ConvergenceStudy::Options options;
  options.post_load_factor = 0.0;
  options.tolerance = 1e-8;
  SceneSetup setup = TranslationSetup(50.0, 8);
  setup.scene.model.poisson_ratio = 0.3;
  setup.scene.load = 0.0;
  setup.ritz.symmetry = ParitySubspace::kSymmetric;
  constexpr double kFinerEnriched = 7.831951309547497;
  const ConvergenceStudy::Summary summary = ConvergenceStudy(options).Run(setup);
  ASSERT_TRUE(summary.IsUsable()) << summary.message;
  ASSERT_TRUE(summary.choice.reached) << summary.choice.Describe();
  const ConvergenceRun& pick = summary.runs[summary.tolerance_pick];
  EXPECT_EQ(pick.series, "enriched symmetric") << summary.choice.Describe();
  EXPECT_GT(pick.ritz.ny, 3 * pick.ritz.nx) << summary.choice.Describe();
  const double truth = (pick.critical_load.value - kFinerEnriched) / kFinerEnriched;
  EXPECT_GE(truth, -1e-12) << "an upper bound above the finer run's";
  EXPECT_LE(truth, options.tolerance) << summary.choice.Describe();
  EXPECT_LE(truth, 2.0 * pick.critical_load.estimate) << "estimate " << pick.critical_load.estimate;
}

}  // namespace
}  // namespace platebif
