#ifndef PLATEBIF_CLI_MODES_COMMAND_H_
#define PLATEBIF_CLI_MODES_COMMAND_H_

#include "cli/command_io.h"

namespace platebif {

// platebif modes --scene FILE [--section.key value ...] [--json]
//
// The direct route: the lowest modes.count natural
// frequencies of the trivial state at the scene's load, K_T(0, lambda) phi =
// varpi^2 M phi, and the first modes.count positive critical loads of the
// trivial branch, (K_b + lambda G) v = 0. argv[0] is "modes".
// Returns 0 on success (and for --help), 2 for bad input (UsageError: the
// message goes to stderr), 1 for a numerical failure (with its reason).
int RunModesCommand(int argc, char** argv, const CommandIo& io);

}  // namespace platebif

#endif  // PLATEBIF_CLI_MODES_COMMAND_H_
