#include "studies/trace_discretization.h"

#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/trivial_state_modes.h"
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

// The strip at nx = 40: the Legendre strip converges geometrically and is at
// rounding there (docs/accuracy.md), a family independent of the plate's
// corner-enriched basis.
TrivialStateModes StripReference(double load, int count) {
  PlateModelParameters strip;
  strip.kind = SceneKind::kTranslation;
  const PlateModel model(
      strip, MakePlateBasis(MakeRitzSettings(RitzBasisKind::kLegendre, 40, 1, ParitySubspace::kAll), strip));
  return ComputeTrivialStateModes(model, load, count);
}

// A plate is chosen on every value the trivial state reports, both parities:
// the panel's c = 0.5 with nu = 0 at the shipped scene's p = 3.3696. With
// nu = 0 an eta-independent W satisfies the free-edge conditions exactly
// (docs/model.md 7), so the strip's critical loads and frequencies are the
// plate's symmetric ones (measured: this plate's five lowest symmetric
// critical loads and three lowest symmetric varpi^2 are cylindrical; the
// fourth symmetric varpi^2 is not).
TEST(TraceDiscretization, PlateChoiceCoversEveryReportedValueOfBothParities) {
  SceneSetup setup = Translation(PlateModelKind::kPlate, 0.0);
  setup.scene.model.aspect_ratio = 0.5;
  setup.scene.load = 3.3696;
  setup.mode_count = 5;
  constexpr double kTolerance = 1e-8;
  const EstimatedModes choice = ChooseTraceDiscretization(setup, kTolerance);
  ASSERT_EQ(choice.status, EstimatedModes::Status::kReached) << choice.Describe();
  ASSERT_EQ(choice.critical_loads.size(), 5u);
  ASSERT_EQ(choice.frequencies.size(), 5u);
  const TrivialStateModes strip = StripReference(setup.scene.load, 5);
  ASSERT_TRUE(strip.success) << strip.message;
  int antisymmetric = 0, compared = 0;
  for (const std::vector<EstimatedValue>* list : {&choice.critical_loads, &choice.frequencies}) {
    const bool critical = list == &choice.critical_loads;
    for (const EstimatedValue& value : *list) {
      ASSERT_TRUE(value.error.Certified()) << value.value << ": " << value.error.Describe();
      EXPECT_LE(value.error.relative_error, kTolerance) << value.value;
      if (value.symmetry != ModeSymmetry::kSymmetric) {
        ++antisymmetric;
        continue;
      }
      if (!critical && value.index_in_parity > 3) continue;
      const double reference = critical ? strip.critical_loads[value.index_in_parity - 1].load
                                        : strip.frequencies[value.index_in_parity - 1].varpi_squared;
      const double truth = RelativeError(value.value, reference);
      EXPECT_LE(truth, kTolerance) << value.value << " against the strip's " << reference;
      EXPECT_LE(truth, 2.0 * value.error.relative_error + 1e-15)
          << value.value << ": true error " << truth << ", estimate " << value.error.relative_error;
      ++compared;
    }
  }
  EXPECT_GT(antisymmetric, 0) << "the choice covers the antisymmetric values too";
  EXPECT_GE(compared, 4);
}

// A loose tolerance lets a plate's values alone stop at a small basis; the
// trace's choice raises nx (and ny by as many) to kBuckledStateMinimumRun + 6
// so that its buckled states can be estimated, and its first critical load,
// Greenhill's for nu = 0 (docs/model.md 7), stays within the tolerance and
// twice its own estimate.
TEST(TraceDiscretization, PlateChoiceIsRaisedUntilItsBuckledStatesCanBeEstimated) {
  SceneSetup setup = Translation(PlateModelKind::kPlate, 0.0);
  setup.mode_count = 1;
  constexpr double kTolerance = 1e-4;
  const EstimatedModes modes_choice = EstimateModes(setup, kTolerance);
  ASSERT_EQ(modes_choice.status, EstimatedModes::Status::kReached) << modes_choice.Describe();
  ASSERT_LT(modes_choice.ritz.nx, kBuckledStateMinimumRun + 6)
      << "this tolerance must leave the values' own choice below the raised size";
  const EstimatedModes trace_choice = ChooseTraceDiscretization(setup, kTolerance);
  ASSERT_EQ(trace_choice.status, EstimatedModes::Status::kReached) << trace_choice.Describe();
  EXPECT_EQ(trace_choice.ritz.nx, kBuckledStateMinimumRun + 6);
  EXPECT_EQ(trace_choice.ritz.ny - modes_choice.ritz.ny, trace_choice.ritz.nx - modes_choice.ritz.nx);
  EXPECT_EQ(trace_choice.ritz.basis, modes_choice.ritz.basis);
  ASSERT_EQ(trace_choice.critical_loads.size(), 1u);
  ExpectGreenhillWithin(trace_choice.critical_loads.front(), kTolerance);
}

}  // namespace
}  // namespace platebif
