#ifndef PLATEBIF_STUDIES_TRACE_DISCRETIZATION_H_
#define PLATEBIF_STUDIES_TRACE_DISCRETIZATION_H_

#include <optional>

#include "settings/scene_file.h"
#include "studies/estimated_modes.h"

namespace platebif {

// The discretization a trace runs on (docs/accuracy.md "Along the branches"),
// from `tolerance`, the default tolerance or the scene's own ritz sizes
// (EstimateModes), chosen on the trivial state's values at the scene's load:
//   - the strip: every reported critical load and frequency (its series
//     converges geometrically: nx = 24 gives five to 1e-10 at microseconds
//     per step), then raised to nx = kBuckledStateMinimumRun + 6 when the
//     choice is smaller, so that the buckled states' refinement family has
//     runs of at least kBuckledStateMinimumRun (a few functions more), and
//     estimated there;
//   - a plate: the first critical load and the lowest frequency (all five
//     frequencies of the shipped panel to 1e-8 need enriched 24 x 24, minutes
//     of continuation); the other values are estimated after the trace and
//     checked against the same tolerance (studies/diagram_state_errors.h).
// The status and tolerance are those of the choice; interrupt_requested as
// for EstimateModes.
EstimatedModes ChooseTraceDiscretization(const SceneSetup& setup, const std::optional<double>& tolerance,
                                         const InterruptPoll& interrupt_requested = {});

// The number of the lowest critical loads and frequencies the choice above
// is made on: setup.mode_count for the strip, at most 1 for a plate.
int TraceChoiceModeCount(const SceneSetup& setup);

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_TRACE_DISCRETIZATION_H_
