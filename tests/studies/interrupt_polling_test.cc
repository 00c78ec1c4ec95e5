// The long inner loops poll their InterruptPoll (core/run_status.h): the
// dense eigensolves between their stages, the trivial state between its two
// eigensolves, the refinement families before each run and after its
// assembly, the convergence study within its runs. A poll that says stop at
// its k-th call, for every k, ends each computation early with an
// "interrupted" result: no values, and fewer runs than the full computation.

#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "core/linalg/generalized_eigen.h"
#include "core/run_status.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/trivial_state_modes.h"
#include "studies/convergence_study.h"
#include "studies/estimated_modes.h"

namespace platebif {
namespace {

constexpr double kGreenhill = 7.8373474389434839;  // (9/4) j^2, j the first zero of J_{-1/3} (docs/model.md 7)

// Says stop from its `stop_at`-th call on (never for stop_at = 0); counts its calls.
struct CountingPoll {
  int stop_at = 0;
  int calls = 0;
  InterruptPoll Poll() {
    return [this] { return ++calls >= stop_at && stop_at > 0; };
  }
};

SceneSetup TranslationStrip() {
  SceneSetup setup;
  setup.scene.kind = SceneKind::kTranslation;
  setup.scene.model.kind = SceneKind::kTranslation;
  setup.scene.model.aspect_ratio = 0.5;
  setup.scene.load = 3.3696;
  setup.plate_model = PlateModelKind::kStrip;
  setup.ritz.ny = 1;
  setup.mode_count = 1;
  return setup;
}

// K = diag(1, 4, 9, 16), M = I: mu_j = j^2 exactly.
TEST(InterruptPolling, TheDenseSolveStopsAtEveryPollAndIsUnchangedByOneThatNeverSays) {
  const Eigen::MatrixXd stiffness = Eigen::Vector4d(1.0, 4.0, 9.0, 16.0).asDiagonal();
  const Eigen::MatrixXd mass = Eigen::MatrixXd::Identity(4, 4);
  CountingPoll never;
  const SymmetricEigenResult whole = SolveGeneralizedSymmetric(stiffness, mass, true, std::nan(""), 0, never.Poll());
  ASSERT_TRUE(whole.success) << whole.message;
  EXPECT_EQ(whole.status, RunStatus::kCompleted);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(whole.eigenvalues(j), (j + 1.0) * (j + 1.0), 1e-13 * 16.0);
  ASSERT_GE(never.calls, 2) << "polled before and after the reduction";
  for (int k = 1; k <= never.calls; ++k) {
    CountingPoll stop{k};
    const SymmetricEigenResult result = SolveGeneralizedSymmetric(stiffness, mass, true, std::nan(""), 0, stop.Poll());
    EXPECT_FALSE(result.success) << "stop at poll " << k;
    EXPECT_EQ(result.status, RunStatus::kInterrupted);
    EXPECT_EQ(stop.calls, k) << "no poll after the stop";
  }
}

// The one-mode translation strip of the paper basis: varpi_1^2 = 162/13 -
// (81/52) p and p_c = 8 (docs/model.md 4).
TEST(InterruptPolling, TheTrivialStateStopsBetweenAndInsideItsTwoEigensolves) {
  PlateModelParameters parameters;
  parameters.kind = SceneKind::kTranslation;
  RitzSettings ritz;
  ritz.basis = RitzBasisKind::kLegendre;
  ritz.nx = 6;
  ritz.ny = 1;
  const PlateModel model(parameters, MakePlateBasis(ritz));
  CountingPoll never;
  const TrivialStateModes whole = ComputeTrivialStateModes(model, 0.0, 1, never.Poll());
  ASSERT_TRUE(whole.success) << whole.message;
  EXPECT_EQ(whole.status, RunStatus::kCompleted);
  ASSERT_EQ(whole.critical_loads.size(), 1u);
  EXPECT_NEAR(whole.critical_loads[0].load, kGreenhill, 1e-3 * kGreenhill) << "nx = 6 is within 1e-3 of Greenhill";
  ASSERT_GE(never.calls, 4) << "polled inside both eigensolves";
  for (int k = 1; k <= never.calls; ++k) {
    CountingPoll stop{k};
    const TrivialStateModes result = ComputeTrivialStateModes(model, 0.0, 1, stop.Poll());
    EXPECT_FALSE(result.success) << "stop at poll " << k;
    EXPECT_EQ(result.status, RunStatus::kInterrupted);
    EXPECT_TRUE(result.frequencies.empty());
    EXPECT_TRUE(result.critical_loads.empty());
  }
}

TEST(InterruptPolling, TheRefinementFamiliesStopBeforeTheirLastRun) {
  const SceneSetup setup = TranslationStrip();
  CountingPoll never;
  const EstimatedModes whole = EstimateModesToTolerance(setup, 1e-12, never.Poll());
  ASSERT_EQ(whole.status, EstimatedModes::Status::kReached) << whole.message;
  ASSERT_FALSE(whole.critical_loads.empty());
  EXPECT_NEAR(whole.critical_loads[0].value, kGreenhill, 1e-12 * kGreenhill);
  for (const int k : {1, 2, 3, never.calls / 2, never.calls}) {
    CountingPoll stop{k};
    const EstimatedModes result = EstimateModesToTolerance(setup, 1e-12, stop.Poll());
    EXPECT_EQ(result.status, EstimatedModes::Status::kInterrupted) << "stop at poll " << k;
    EXPECT_TRUE(result.critical_loads.empty());
    EXPECT_LE(result.solves, whole.solves);
    EXPECT_LE(stop.calls, k + 1) << "nothing computed after the stop (one poll more reads it)";
  }
}

TEST(InterruptPolling, TheConvergenceStudyStopsWithinARunAndRecordsFewerRuns) {
  ConvergenceStudy::Options options;
  options.post_load_factor = 0.0;
  CountingPoll never;
  options.interrupt_requested = never.Poll();
  const ConvergenceStudy::Summary whole = ConvergenceStudy(options).Run(TranslationStrip());
  ASSERT_EQ(whole.status, ConvergenceStudy::Summary::Status::kCompleted) << whole.message;
  ASSERT_EQ(whole.runs.size(), 11u) << "nx = 4, 6, ..., 24";
  EXPECT_NEAR(whole.runs.back().critical_load.value, kGreenhill, 1e-12 * kGreenhill);
  const int polls_per_run = never.calls / static_cast<int>(whole.runs.size());
  ASSERT_GE(polls_per_run, 3) << "before the run, after its assembly, inside its eigensolves";
  for (const int k : {1, 2, 3, polls_per_run + 2, never.calls / 2}) {
    CountingPoll stop{k};
    options.interrupt_requested = stop.Poll();
    const ConvergenceStudy::Summary result = ConvergenceStudy(options).Run(TranslationStrip());
    EXPECT_EQ(result.status, ConvergenceStudy::Summary::Status::kInterrupted) << "stop at poll " << k;
    EXPECT_LT(result.runs.size(), whole.runs.size());
    EXPECT_LE(static_cast<int>(result.runs.size()), (k - 1) / polls_per_run) << "a run stopped midway is not kept";
  }
}

}  // namespace
}  // namespace platebif
