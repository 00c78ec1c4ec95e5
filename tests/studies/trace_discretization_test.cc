#include "studies/trace_discretization.h"

#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "studies/buckled_state_estimate.h"

namespace platebif {
namespace {

// Greenhill's heavy column, docs/model.md 7: (9/4) j^2 with j the first zero
// of J_{-1/3}; the translation strip's and the Poisson-free plate's first
// critical load.
constexpr double kGreenhill = 7.8373474389434839;

SceneSetup Translation(PlateModelKind model, double nu) {
  SceneSetup setup;
  setup.scene.kind = SceneKind::kTranslation;
  setup.scene.model.kind = SceneKind::kTranslation;
  setup.scene.model.aspect_ratio = 1.0;
  setup.scene.model.poisson_ratio = nu;
  setup.plate_model = model;
  setup.mode_count = 3;
  return setup;
}

double RelativeError(double value, double reference) { return std::abs(value - reference) / std::abs(reference); }

// A first critical load certified, within `tolerance` of Greenhill's value and
// within twice its own estimate of it.
void ExpectGreenhillWithin(const EstimatedValue& first, double tolerance) {
  ASSERT_TRUE(first.error.Certified()) << first.error.Describe();
  const double truth = RelativeError(first.value, kGreenhill);
  EXPECT_LE(truth, tolerance) << first.value << " against Greenhill " << kGreenhill;
  EXPECT_LE(truth, 2.0 * first.error.relative_error + 1e-15)
      << "true error " << truth << " against the estimate " << first.error.relative_error;
}

// A loose tolerance lets the strip's critical loads alone stop at a small nx;
// the trace's choice raises it so that the buckled states' family has runs of
// at least kBuckledStateMinimumRun, and its first critical load stays within
// the tolerance of Greenhill's value and of twice its own estimate.
TEST(TraceDiscretization, StripChoiceIsRaisedUntilItsBuckledStatesCanBeEstimated) {
  const SceneSetup setup = Translation(PlateModelKind::kStrip, 0.3);
  constexpr double kTolerance = 1e-6;
  const EstimatedModes modes_choice = EstimateModes(setup, kTolerance);
  ASSERT_EQ(modes_choice.status, EstimatedModes::Status::kReached) << modes_choice.message;
  ASSERT_LT(modes_choice.ritz.nx, kBuckledStateMinimumRun + 6)
      << "this tolerance must leave the critical loads' own choice below the raised size";
  const EstimatedModes trace_choice = ChooseTraceDiscretization(setup, kTolerance);
  ASSERT_EQ(trace_choice.status, EstimatedModes::Status::kReached) << trace_choice.message;
  EXPECT_EQ(trace_choice.ritz.nx, kBuckledStateMinimumRun + 6);
  EXPECT_EQ(trace_choice.tolerance, kTolerance);
  ASSERT_EQ(trace_choice.critical_loads.size(), 3u);
  ExpectGreenhillWithin(trace_choice.critical_loads.front(), kTolerance);
}

// A plate is chosen on its first critical load and lowest frequency only (the
// rest are estimated after the trace): with nu = 0 the first critical load is
// Greenhill's for every c (docs/model.md 7), an exact reference for the value
// the choice is made on, and it is not raised.
TEST(TraceDiscretization, PlateChoiceIsMadeOnTheFirstCriticalLoadAndFrequency) {
  const SceneSetup setup = Translation(PlateModelKind::kPlate, 0.0);
  constexpr double kTolerance = 1e-7;
  const EstimatedModes choice = ChooseTraceDiscretization(setup, kTolerance);
  ASSERT_EQ(choice.status, EstimatedModes::Status::kReached) << choice.message;
  ASSERT_EQ(choice.critical_loads.size(), 1u);
  ASSERT_EQ(choice.frequencies.size(), 1u);
  ExpectGreenhillWithin(choice.critical_loads.front(), kTolerance);
  const EstimatedModes modes_choice = EstimateModes(
      [&] {
        SceneSetup first_only = setup;
        first_only.mode_count = 1;
        return first_only;
      }(),
      kTolerance);
  EXPECT_EQ(choice.ritz.Describe(), modes_choice.ritz.Describe()) << "a plate's choice is not raised";
}

}  // namespace
}  // namespace platebif
