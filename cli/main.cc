// platebif <command> [options]: the executable over cli/command_dispatch.h.

#include <string>
#include <vector>

#include "cli/command_dispatch.h"
#include "cli/command_io.h"
#include "cli/interrupt_signal.h"
#include "io/heap_tuning.h"

int main(int argc, char** argv) {
  platebif::KeepLargeBlocksOnHeap();
  // Held for the whole run: a SIGINT or SIGTERM in a phase that cannot stop
  // is kept, and the command ends at its next safe point with exit 130.
  const platebif::InterruptSignal interrupt;
  return platebif::RunPlatebifCommand(std::vector<std::string>(argv + 1, argv + argc), platebif::CommandIo::Process());
}
