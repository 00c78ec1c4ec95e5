#ifndef PLATEBIF_CLI_SWEEP_COMMAND_H_
#define PLATEBIF_CLI_SWEEP_COMMAND_H_

#include "cli/command_io.h"

namespace platebif {

// platebif sweep --scene FILE --vary KEY=SPEC [--vary ...] [--zip] [--command modes|trace|locus]
//                --out DIR [--jobs N] [--force] [--quiet] [-- options for every case]
// platebif sweep ... --emit DIR        (record the sweep and write GNU parallel and Slurm scripts)
// platebif sweep --out DIR --case K    (run case K of the sweep recorded in DIR)
// platebif sweep --gather DIR          (the table of the records in DIR)
//
// Every case of the grid run in this process on a pool of threads, a record
// per case, one tidy table (docs/sweeps.md). argv[0] is "sweep". Returns 0
// when every case is done, 3 when some failed (their rows say why), 130 when
// interrupted (a rerun resumes), 2 for bad sweep input, 1 when the directory
// cannot be written.
int RunSweepCommand(int argc, char** argv, const CommandIo& io);

}  // namespace platebif

#endif  // PLATEBIF_CLI_SWEEP_COMMAND_H_
