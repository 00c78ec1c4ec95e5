#ifndef PLATEBIF_STUDIES_POLISHED_BRANCH_STATES_H_
#define PLATEBIF_STUDIES_POLISHED_BRANCH_STATES_H_

#include "continuation/bifurcation_diagram.h"
#include "problems/plate_model.h"

namespace platebif {

// The continuation's corrector stops at its residual tolerance, which near a
// pitchfork leaves a buckled state far from the discretization's own
// equilibrium: the Jacobian's critical eigenvalue vanishes like
// delta = lambda - lambda_c (docs/model.md 3: Koiter), so a residual r moves
// the state by about r / delta along the critical mode (measured: the panel
// trace's first buckled point, 0.024 above its pitchfork at residual 6.9e-11,
// had varpi_1^2 8.1e-7 off the same basis's state polished to rounding, the
// refinement family's own differences 4e-9). Every buckled state of
// `diagram` is polished to rounding at its load (PolishToRounding), its
// frequencies solved again at the polished state and its residual measured
// there, so that the written values are the discretization's own.
// The trivial states (q = 0, an exact equilibrium) are left as they are.
// An interrupt stops it: the points not reached keep the corrector's
// converged states.
void PolishBranchStates(const PlateModel& model, BifurcationDiagram* diagram, const InterruptPoll& interrupt_requested);

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_POLISHED_BRANCH_STATES_H_
