#ifndef PLATEBIF_CLI_TRACE_COMMAND_H_
#define PLATEBIF_CLI_TRACE_COMMAND_H_

namespace platebif {

// platebif trace --scene FILE --out DIR [--force] [--section.key value ...]:
// traces the trivial branch over the load range, locates and classifies its
// special points, switches onto the buckled branches and writes the diagram
// files into DIR (complete or not at all). Exit codes: 0 complete, 2 bad
// input, 1 no diagram (the start failed), 3 a diagram with an early end or an
// unconverged special point (written, with the reasons in summary.json).
int RunTraceCommand(int argc, char** argv);

}  // namespace platebif

#endif  // PLATEBIF_CLI_TRACE_COMMAND_H_
