#ifndef PLATEBIF_CLI_CONVERGE_COMMAND_H_
#define PLATEBIF_CLI_CONVERGE_COMMAND_H_

#include "cli/command_io.h"

namespace platebif {

// platebif converge --scene FILE [--tol T] [--json] [--plot DIR] [--load-factor F] [--section.key value ...]
//
// Speed against accuracy for a scene: the sequence of
// discretizations the scene's ritz section implies (ConvergenceSequence),
// each with the first critical loads, the lowest varpi^2 at the scene's load,
// the post-buckled tip deflection at F x p_c (F = 1.5 by default), their
// errors, n, cond(M), cond(K_b) and the time (studies/convergence_study.h).
// --tol marks the run the --tol rule of modes and trace would pick; --plot
// writes DIR/convergence.dat, convergence.gp, convergence.png and .svg.
// argv[0] is "converge". Exit codes: 0 success, 2 bad input, 1 no run
// succeeded or the plot failed, 3 some runs failed (the others reported).
int RunConvergeCommand(int argc, char** argv, const CommandIo& io);

}  // namespace platebif

#endif  // PLATEBIF_CLI_CONVERGE_COMMAND_H_
