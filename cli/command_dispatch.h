#ifndef PLATEBIF_CLI_COMMAND_DISPATCH_H_
#define PLATEBIF_CLI_COMMAND_DISPATCH_H_

#include <string>
#include <vector>

#include "cli/command_io.h"

namespace platebif {

// One platebif command run in this process: `arguments` are what follows
// `platebif` on a command line ("modes", "--scene", "FILE", ...), the report
// goes to io.out and every message to io.err, exactly as the executable
// prints them, and the return value is the documented exit code
// (docs/exit_codes.md). Usage errors, internal errors and an unknown command
// become their messages and codes here; nothing escapes as an exception.
//
// Commands keep no state between calls and share none while they run, so
// several may run at once on different threads (the sweep and the Python
// module do); the one process-wide thing is the interrupt flag
// (cli/interrupt_signal.h), which stops them all at their next safe point.
int RunPlatebifCommand(const std::vector<std::string>& arguments, const CommandIo& io);

// "platebif modes|trace|..." usage and the command list, as `platebif --help` prints it.
void PrintPlatebifUsage(std::ostream& out);

}  // namespace platebif

#endif  // PLATEBIF_CLI_COMMAND_DISPATCH_H_
