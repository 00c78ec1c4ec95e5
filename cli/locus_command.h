#ifndef PLATEBIF_CLI_LOCUS_COMMAND_H_
#define PLATEBIF_CLI_LOCUS_COMMAND_H_

#include "cli/command_io.h"

namespace platebif {

// platebif locus --scene FILE --out DIR --vary r|c|nu --from MU0 --to MU1:
// the k-th pitchfork of the trivial branch continued in r, c or nu, with
// mode interactions, the softening threshold and kappa sign changes located;
// writes locus.csv and summary.json into DIR. Exit codes as for trace.
int RunLocusCommand(int argc, char** argv, const CommandIo& io);

}  // namespace platebif

#endif  // PLATEBIF_CLI_LOCUS_COMMAND_H_
