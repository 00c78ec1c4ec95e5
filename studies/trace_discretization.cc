#include "studies/trace_discretization.h"

#include <utility>
#include <vector>

#include "studies/buckled_state_estimate.h"
#include "studies/discretization_choice.h"

namespace platebif {
namespace {

// The size the choice is raised to (ChooseTraceDiscretization), nullopt to
// keep it. A wide or narrow plate's enriched choice stays among its aspect's
// runs (EnrichedPlateSizes, the family its values were estimated in): the
// first from the choice on whose family's four runs (FamilyEndingAt) have
// nx >= kBuckledStateMinimumRun, or the choice itself if there is none: a run
// off that family (nx raised to 14 at c = 50, ny by as many) refines in nx,
// where the plate is converged, and cannot certify its critical loads. Any
// other choice: nx = kBuckledStateMinimumRun + 6, and for a plate ny by as
// many functions.
std::optional<RitzSettings> RaisedSize(const SceneSetup& setup, const RitzSettings& chosen) {
  SceneSetup at_choice = setup;
  at_choice.ritz = chosen;
  const int aspect_index = AspectFamilyIndex(at_choice);
  if (aspect_index >= 0) {
    // The enriched family's runs (RefinementFamilies), as (nx, ny).
    const std::vector<std::pair<int, int>> steps = EnrichedPlateSizes(setup.scene.model.aspect_ratio);
    for (size_t step = aspect_index; step < steps.size(); ++step) {
      if (step + 1 < kRunsPerEstimate || steps[step + 1 - kRunsPerEstimate].first < kBuckledStateMinimumRun) continue;
      if (static_cast<int>(step) == aspect_index) return std::nullopt;
      RitzSettings raised = chosen;
      raised.nx = steps[step].first;
      raised.ny = steps[step].second;
      return raised;
    }
    return std::nullopt;
  }
  constexpr int kRaisedSize = kBuckledStateMinimumRun + 2 * (kRunsPerEstimate - 1);
  if (chosen.nx >= kRaisedSize) return std::nullopt;
  RitzSettings raised = chosen;
  if (setup.plate_model == PlateModelKind::kPlate) raised.ny += kRaisedSize - chosen.nx;
  raised.nx = kRaisedSize;
  return raised;
}

// The choice raised (RaisedSize) so that its buckled states can be
// estimated, and estimated there; a scene with its own sizes, a choice that
// needs no raise, or one that failed or was interrupted is returned as it is.
EstimatedModes RaisedForBuckledStates(const SceneSetup& setup, const EstimatedModes& chosen) {
  if (setup.ritz_sizes_given ||
      (chosen.status != EstimatedModes::Status::kReached && chosen.status != EstimatedModes::Status::kNotReached)) {
    return chosen;
  }
  const std::optional<RitzSettings> size = RaisedSize(setup, chosen.ritz);
  if (!size) return chosen;
  SceneSetup raised = setup;
  raised.ritz = *size;
  raised.ritz_sizes_given = true;
  EstimatedModes estimate = EstimateModesAt(raised);
  if (estimate.status != EstimatedModes::Status::kExplicit) return chosen;
  estimate.tolerance = chosen.tolerance;
  estimate.status = estimate.WorstError() <= chosen.tolerance ? EstimatedModes::Status::kReached
                                                              : EstimatedModes::Status::kNotReached;
  estimate.solves += chosen.solves;
  estimate.seconds += chosen.seconds;
  return estimate;
}

}  // namespace

EstimatedModes ChooseTraceDiscretization(const SceneSetup& setup, const std::optional<double>& tolerance,
                                         const InterruptPoll& interrupt_requested) {
  return RaisedForBuckledStates(setup, EstimateModes(setup, tolerance, interrupt_requested));
}

}  // namespace platebif
