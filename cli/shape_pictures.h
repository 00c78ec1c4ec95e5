#ifndef PLATEBIF_CLI_SHAPE_PICTURES_H_
#define PLATEBIF_CLI_SHAPE_PICTURES_H_

#include <string>

#include "cli/command_io.h"

namespace platebif {

// Draws the pictures of a shapes directory (index.json, docs/shapes.md) with
// gnuplot: writes DIRECTORY/shapes.gp atomically (output/shape_plot_script.h),
// runs it there and moves each finished picture into place (complete or
// keeping its old version). Reports on stdout, errors on stderr prefixed
// with `command`. Returns 0, 2 (a malformed index), 1 (gnuplot missing or
// failing) or 130 (SIGINT or SIGTERM while gnuplot ran: it is stopped, no
// picture changed). `shown_directory` names DIRECTORY in the messages when
// that is a staging directory (empty: DIRECTORY itself).
int RenderShapePictures(const std::string& directory, const std::string& command, const CommandIo& io,
                        const std::string& shown_directory = "");

}  // namespace platebif

#endif  // PLATEBIF_CLI_SHAPE_PICTURES_H_
