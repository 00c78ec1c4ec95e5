#ifndef PLATEBIF_CLI_PLOT_COMMAND_H_
#define PLATEBIF_CLI_PLOT_COMMAND_H_

#include <string>

#include "cli/command_io.h"

#include "output/plot_script.h"

namespace platebif {

// platebif plot DIR [--load dimensionless|physical] [--campbell]
//               [--format png,svg] [--frequencies K]:
// draws the pictures of a `platebif trace` output directory with gnuplot,
// from its files only (output/plot_script.h), and leaves the script
// DIR/plot.gp beside them. Exit codes: 0 drawn, 2 bad input (options, or a
// directory that is not a trace output), 1 gnuplot missing or failing.
int RunPlotCommand(int argc, char** argv, const CommandIo& io);

// The body of `platebif plot` for an already parsed request (also used by
// `platebif trace --plot`): reads DIR, writes DIR/plot.gp atomically, runs
// gnuplot and moves each finished picture into DIR atomically (a picture is
// complete or keeps its old version). Reports on stdout, errors on stderr
// prefixed with `command` ("platebif plot"). Returns the exit code above,
// or 130 when SIGINT or SIGTERM stopped gnuplot (no picture changed).
// `shown_directory` names DIR in the messages when DIR is a staging
// directory (trace --plot draws before the rename that publishes its
// result); empty: DIR itself.
int RenderPictures(const std::string& directory, const PlotOptions& options, const std::string& command,
                   const CommandIo& io, const std::string& shown_directory = "");

}  // namespace platebif

#endif  // PLATEBIF_CLI_PLOT_COMMAND_H_
