#include "cli/command_dispatch.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "cli/converge_command.h"
#include "cli/exit_codes.h"
#include "cli/interrupt_signal.h"
#include "cli/locus_command.h"
#include "cli/modes_command.h"
#include "cli/plot_command.h"
#include "cli/sweep_command.h"
#include "cli/trace_command.h"
#include "io/message_text.h"
#include "io/usage_error.h"

namespace platebif {
namespace {

struct Command {
  const char* name;
  const char* summary;
  // argv[0] is the command's name; returns the process exit code.
  int (*run)(int argc, char** argv, const CommandIo& io);
};

std::vector<Command> Commands() {
  return {
      {"modes", "natural frequencies and critical loads of the trivial state (the direct route)", RunModesCommand},
      {"trace", "continuation of the equilibria in the load: branches, special points, diagram files", RunTraceCommand},
      {"locus", "the pitchfork's critical load continued in r, c or nu: softening threshold, mode interactions",
       RunLocusCommand},
      {"plot", "pictures of a trace's output directory with gnuplot: bifurcation and frequency diagrams",
       RunPlotCommand},
      {"converge", "speed against accuracy: critical loads, frequency, buckled tip over a refinement sequence",
       RunConvergeCommand},
      {"sweep", "a command over a grid of scene options on every core: one tidy table, resumable, or emitted",
       RunSweepCommand},
  };
}

// Boost.Program_options parses argc/argv: the arguments as the C array a
// main() receives (the strings stay owned by the copy).
int RunWithArgv(const Command& command, std::vector<std::string> arguments, const CommandIo& io) {
  std::vector<char*> argv;
  argv.reserve(arguments.size() + 1);
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  return command.run(static_cast<int>(arguments.size()), argv.data(), io);
}

int RunNamedCommand(const Command& command, const std::vector<std::string>& arguments, const CommandIo& io) {
  const std::string name = command.name;
  try {
    const int code = RunWithArgv(command, arguments, io);
    if (!InterruptSignal::Pending() || code == kExitInterrupted) return code;
    io.err << "platebif " << name << ": interrupted by " << InterruptSignal::PendingName()
           << " (it arrived where the command could not stop; what it wrote is complete)\n";
    return kExitInterrupted;
  } catch (const UsageError& error) {
    io.err << "platebif " << name << ": " << ReadableMessage(error.what()) << "\n";
    return kExitBadInput;
  } catch (const std::exception& error) {
    // A broken invariant (STYLE.md tier 1): not the user's fault, so not exit code 2.
    io.err << "platebif " << name << ": internal error: " << error.what() << "\n";
    return kExitFailure;
  }
}

}  // namespace

void PrintPlatebifUsage(std::ostream& out) {
  out << "usage: platebif <command> [options]\n"
         "       platebif <command> --help\n"
         "       platebif --version\n\n"
         "A continuation and bifurcation engine for a thin cantilever plate on a moving hub.\n\n"
         "commands:\n";
  for (const Command& command : Commands()) {
    out << "  " << command.name << std::string(10 - std::min<std::size_t>(9, std::strlen(command.name)), ' ')
        << command.summary << "\n";
  }
}

int RunPlatebifCommand(const std::vector<std::string>& arguments, const CommandIo& io) {
  if (arguments.empty()) {
    // Nothing asked for: a usage error, so scripts notice.
    PrintPlatebifUsage(io.err);
    return kExitBadInput;
  }
  const std::string& name = arguments.front();
  if (name == "--help" || name == "-h" || name == "help") {
    PrintPlatebifUsage(io.out);
    return 0;
  }
  if (name == "--version") {
    // PLATEBIF_VERSION is the VERSION of CMakeLists.txt's project() (set there for this target).
    io.out << "platebif " << PLATEBIF_VERSION << "\n";
    return 0;
  }
  for (const Command& command : Commands()) {
    if (name == command.name) return RunNamedCommand(command, arguments, io);
  }
  io.err << "platebif: unknown command '" << name << "'; commands are:";
  for (const Command& command : Commands()) io.err << " " << command.name;
  io.err << " (see platebif --help)\n";
  return kExitBadInput;
}

}  // namespace platebif
