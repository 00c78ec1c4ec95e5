#ifndef PLATEBIF_CLI_TRACE_COMMAND_H_
#define PLATEBIF_CLI_TRACE_COMMAND_H_

#include "cli/command_io.h"

namespace platebif {

// platebif trace --scene FILE --out DIR [--force] [--plot] [--quiet | --verbose]
//                [--section.key value ...]:
// traces the trivial branch over the load range, locates and classifies its
// special points, switches onto the buckled branches and writes the diagram
// files into DIR (complete or not at all); with --plot then draws the
// pictures of `platebif plot DIR` (cli/plot_command.h). Progress goes to
// stderr (cli/progress_reporter.h): a status line on a terminal, nothing on
// a pipe; --quiet silences it, --verbose prints every step anywhere.
// Exit codes: 0 complete, 2 bad input, 1 no diagram (the start failed), or
// --plot without gnuplot (checked before tracing), or pictures that could
// not be drawn (the diagram is written), 3 a diagram with an early end or an
// unconverged special point (written, with the reasons in summary.json).
int RunTraceCommand(int argc, char** argv, const CommandIo& io);

}  // namespace platebif

#endif  // PLATEBIF_CLI_TRACE_COMMAND_H_
