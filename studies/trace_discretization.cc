#include "studies/trace_discretization.h"

#include "studies/buckled_state_estimate.h"

namespace platebif {
namespace {

// The choice raised to the smallest size whose family has runs of at least
// kBuckledStateMinimumRun (ChooseTraceDiscretization): nx, and for a plate ny
// by as many functions; a scene with its own sizes, a choice already that
// large, or one that failed or was interrupted is returned as it is.
EstimatedModes RaisedForBuckledStates(const SceneSetup& setup, const EstimatedModes& chosen) {
  constexpr int kRaisedSize = kBuckledStateMinimumRun + 6;
  if (setup.ritz_sizes_given || chosen.ritz.nx >= kRaisedSize ||
      (chosen.status != EstimatedModes::Status::kReached && chosen.status != EstimatedModes::Status::kNotReached)) {
    return chosen;
  }
  SceneSetup raised = setup;
  raised.ritz = chosen.ritz;
  if (setup.plate_model == PlateModelKind::kPlate) raised.ritz.ny += kRaisedSize - chosen.ritz.nx;
  raised.ritz.nx = kRaisedSize;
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
