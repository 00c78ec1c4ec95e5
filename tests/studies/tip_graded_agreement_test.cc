// The corner-enriched family's values and error estimates for the c = 1,
// nu = 0.3 plate against the tip-graded spline family
// (tests/problems/plate_reference_values.h kTipGraded*), a converged run of a
// different basis: both eta-parities, the first critical load of each and
// the frequencies at rest varpi_1..5.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "studies/estimated_modes.h"
#include "tests/problems/plate_reference_values.h"

namespace platebif {
namespace {

namespace ref = plate_reference;

EstimatedModes EnrichedEstimate(SceneKind kind, int size, int mode_count) {
  SceneSetup setup;
  setup.scene.kind = kind;
  setup.scene.model.kind = kind;
  setup.scene.model.aspect_ratio = 1.0;
  setup.scene.model.poisson_ratio = 0.3;
  setup.mode_count = mode_count;
  setup.ritz = MakeRitzSettings(RitzBasisKind::kEnriched, size, size, ParitySubspace::kAll);
  setup.ritz_sizes_given = true;
  return EstimateModesAt(setup);
}

// value.error must bound |value - reference| / reference within a factor 2,
// and the reference's own uncertainty must be below the true error's
// tolerance (else the check could not fail for the right reason).
void ExpectBoundedByTwiceTheEstimate(const EstimatedValue& value, double reference, double reference_uncertainty,
                                     const std::string& what) {
  ASSERT_TRUE(value.error.Certified()) << what << ": " << value.error.Describe();
  const double truth = std::abs(value.value - reference) / reference;
  EXPECT_LE(truth, 2.0 * value.error.relative_error + reference_uncertainty)
      << what << ": " << value.value << " against the tip-graded " << reference << ", true error " << truth
      << ", estimate " << value.error.relative_error << " (" << value.error.method << ")";
}

const EstimatedValue* Find(const std::vector<EstimatedValue>& values, ModeSymmetry symmetry, int index) {
  for (const EstimatedValue& value : values) {
    if (value.symmetry == symmetry && value.index_in_parity == index) return &value;
  }
  return nullptr;
}

TEST(TipGradedAgreement, EnrichedCriticalLoadsOfBothParitiesWithinTwiceTheirEstimates) {
  for (const int size : ref::kTipGradedCheckedSizes) {
    const EstimatedModes estimate = EnrichedEstimate(SceneKind::kTranslation, size, 2);
    ASSERT_EQ(estimate.status, EstimatedModes::Status::kExplicit) << estimate.message;
    const EstimatedValue* symmetric = Find(estimate.critical_loads, ModeSymmetry::kSymmetric, 1);
    const EstimatedValue* antisymmetric = Find(estimate.critical_loads, ModeSymmetry::kAntisymmetric, 1);
    ASSERT_TRUE(symmetric && antisymmetric);
    const std::string at = " at " + std::to_string(size) + " x " + std::to_string(size);
    ExpectBoundedByTwiceTheEstimate(*symmetric, ref::kTipGradedSymmetricCriticalLoad, ref::kTipGradedUncertainty,
                                    "symmetric p_c" + at);
    ExpectBoundedByTwiceTheEstimate(*antisymmetric, ref::kTipGradedAntisymmetricCriticalLoad,
                                    ref::kTipGradedUncertainty, "antisymmetric p_c" + at);
  }
}

TEST(TipGradedAgreement, EnrichedFrequenciesAtRestWithinTwiceTheirEstimates) {
  // varpi_1..5: symmetric #1, antisymmetric #1, symmetric #2, #3, antisymmetric #2.
  const ModeSymmetry symmetry[5] = {ModeSymmetry::kSymmetric, ModeSymmetry::kAntisymmetric, ModeSymmetry::kSymmetric,
                                    ModeSymmetry::kSymmetric, ModeSymmetry::kAntisymmetric};
  const int index[5] = {1, 1, 2, 3, 2};
  for (const int size : ref::kTipGradedCheckedSizes) {
    const EstimatedModes estimate = EnrichedEstimate(SceneKind::kRest, size, 5);
    ASSERT_EQ(estimate.status, EstimatedModes::Status::kExplicit) << estimate.message;
    for (int k = 0; k < 5; ++k) {
      const std::string what =
          "varpi_" + std::to_string(k + 1) + "^2 at " + std::to_string(size) + " x " + std::to_string(size);
      const EstimatedValue* value = Find(estimate.frequencies, symmetry[k], index[k]);
      ASSERT_NE(value, nullptr) << what;
      // The estimate is of varpi^2: compare squares (twice varpi's relative uncertainty).
      const double reference = ref::kTipGradedVarpi[k] * ref::kTipGradedVarpi[k];
      ExpectBoundedByTwiceTheEstimate(*value, reference, 2.0 * ref::kTipGradedUncertainty, what);
    }
  }
}

}  // namespace
}  // namespace platebif
