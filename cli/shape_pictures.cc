#include "cli/shape_pictures.h"
#include "cli/command_io.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "cli/exit_codes.h"
#include "cli/gnuplot_runner.h"
#include "cli/interrupt_signal.h"
#include "io/atomic_file.h"
#include "io/usage_error.h"
#include "output/shape_plot_script.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;

// More pictures than the diagram's: 60 seconds for a trace's ~60 shapes.
constexpr double kShapeGnuplotTimeoutSeconds = 120.0;

}  // namespace

int RenderShapePictures(const std::string& directory, const std::string& command, const CommandIo& io,
                        const std::string& shown_directory) {
  const std::string shown = shown_directory.empty() ? directory : shown_directory;
  ShapePlotScript script;
  try {
    script = MakeShapePlotScript(ReadShapeIndex(directory));
  } catch (const UsageError& error) {
    io.err << command << ": " << error.what() << "\n";
    return 2;
  }
  const fs::path root(directory);
  std::string error;
  if (!WriteFileAtomically((root / "shapes.gp").string(), script.text, &error)) {
    io.err << command << ": cannot write the shapes script: " << error << "\n";
    return 1;
  }
  const std::string gnuplot = FindGnuplot();
  if (gnuplot.empty()) {
    io.err << command << ": " << GnuplotMissingMessage() << "\n";
    return 1;
  }
  const std::string staging_name = ".shape-staging-" + std::to_string(getpid());
  const fs::path staging = root / staging_name;
  std::error_code code;
  fs::remove_all(staging, code);
  if (!fs::create_directory(staging, code)) {
    io.err << command << ": cannot create " << staging.string() << ": " << code.message() << "\n";
    return 1;
  }
  std::string messages, problem;
  const bool ran = RunGnuplot(gnuplot, directory, "shapes.gp", "output_prefix = '" + staging_name + "/'",
                              kShapeGnuplotTimeoutSeconds, &messages, &problem);
  int result = 0;
  if (!ran && InterruptSignal::Pending()) {
    io.err << command << ": " << problem << "; no shape picture was changed\n";
    result = kExitInterrupted;
  } else if (!ran) {
    io.err << command << ": " << problem << " on " << (fs::path(shown) / "shapes.gp").string() << "\n" << messages;
    result = 1;
  } else {
    for (const std::string& picture : script.outputs) {
      fs::rename(staging / picture, root / picture, code);
      if (code) {
        io.err << command << ": cannot move " << picture << " into " << shown << ": " << code.message() << "\n";
        result = 1;
        break;
      }
    }
  }
  fs::remove_all(staging, code);
  if (result == 0) {
    io.out << "shape pictures written to " << shown << ": " << script.outputs.size()
           << " (gallery.png and one per shape)\n";
  }
  return result;
}

}  // namespace platebif
