#include "studies/trace_discretization.h"

#include <algorithm>

#include "studies/buckled_state_estimate.h"

namespace platebif {
namespace {

// The strip's choice raised to the smallest size whose family has runs of
// at least kBuckledStateMinimumRun (ChooseTraceDiscretization); a plate, a
// scene with its own sizes, a choice already that large, or one that failed
// or was interrupted is returned as it is.
EstimatedModes RaisedForBuckledStates(const SceneSetup& setup, const EstimatedModes& chosen) {
  constexpr int kRaisedSize = kBuckledStateMinimumRun + 6;
  if (setup.ritz_sizes_given || setup.plate_model != PlateModelKind::kStrip || chosen.ritz.nx >= kRaisedSize ||
      (chosen.status != EstimatedModes::Status::kReached && chosen.status != EstimatedModes::Status::kNotReached)) {
    return chosen;
  }
  SceneSetup raised = setup;
  raised.ritz = chosen.ritz;
  raised.ritz.nx = kRaisedSize;
  raised.ritz_sizes_given = true;
  raised.mode_count = TraceChoiceModeCount(setup);
  EstimatedModes estimate = EstimateModesAt(raised);
  if (estimate.status != EstimatedModes::Status::kExplicit) return chosen;
  estimate.tolerance = chosen.tolerance;
  estimate.status = estimate.WorstError() <= chosen.tolerance ? EstimatedModes::Status::kReached
                                                              : EstimatedModes::Status::kNotReached;
  return estimate;
}

}  // namespace

int TraceChoiceModeCount(const SceneSetup& setup) {
  return setup.plate_model == PlateModelKind::kStrip ? setup.mode_count : std::min(setup.mode_count, 1);
}

EstimatedModes ChooseTraceDiscretization(const SceneSetup& setup, const std::optional<double>& tolerance,
                                         const InterruptPoll& interrupt_requested) {
  SceneSetup chosen_on = setup;
  chosen_on.mode_count = TraceChoiceModeCount(setup);
  return RaisedForBuckledStates(setup, EstimateModes(chosen_on, tolerance, interrupt_requested));
}

}  // namespace platebif
