#ifndef PLATEBIF_STUDIES_TRACE_DISCRETIZATION_H_
#define PLATEBIF_STUDIES_TRACE_DISCRETIZATION_H_

#include <optional>

#include "settings/scene_file.h"
#include "studies/estimated_modes.h"

namespace platebif {

// The discretization a trace runs on (docs/accuracy.md "Along the branches"),
// from `tolerance`, the default tolerance or the scene's own ritz sizes
// (EstimateModes), chosen on every value the trivial state reports at the
// scene's load (the lowest setup.mode_count critical loads and frequencies,
// both eta-parities of a plate), then raised so that the buckled states'
// refinement family has runs of at least kBuckledStateMinimumRun, and
// estimated there: a wide or narrow plate's enriched choice along its
// aspect's runs (EnrichedPlateSizes; kept where none of them is that large,
// as at c = 50, whose buckled states are then not certified rather than its
// critical loads), any other to nx = kBuckledStateMinimumRun + 6 (a plate's
// ny by as many functions). The values along the branches are estimated
// after the trace and checked against the same tolerance
// (studies/diagram_state_errors.h). The status and tolerance are those of
// the choice; interrupt_requested as for EstimateModes.
EstimatedModes ChooseTraceDiscretization(const SceneSetup& setup, const std::optional<double>& tolerance,
                                         const InterruptPoll& interrupt_requested = {});

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_TRACE_DISCRETIZATION_H_
