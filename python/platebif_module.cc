// platebif._platebif: the extension under the Python package platebif
// (python/platebif/, docs/python.md). It runs platebif commands in this
// process, exactly as the executable does, and checks scenes with the
// commands' own parser; the package turns the commands' outputs into objects.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "cli/command_dispatch.h"
#include "cli/command_io.h"
#include "cli/interrupt_signal.h"
#include "cli/option_parsing.h"
#include "io/heap_tuning.h"
#include "io/usage_error.h"
#include "settings/scene_options.h"
#include "settings/trace_options.h"

namespace py = pybind11;

namespace platebif {
namespace {

// One command with its report and messages captured: (exit code, report, messages).
// The GIL is released for the whole run, so other Python threads go on (and
// may run commands of their own at the same time: RunPlatebifCommand is
// thread-safe). SIGINT and SIGTERM are the platebif handlers' while it runs:
// Ctrl-C stops the command at its next safe point with exit code 130, a
// second one ends the process (cli/interrupt_signal.h); Python's own handler
// is back when the outermost run returns.
std::tuple<int, std::string, std::string> Run(const std::vector<std::string>& arguments) {
  std::ostringstream out;
  std::ostringstream err;
  int code = 0;
  {
    const py::gil_scoped_release release;
    const InterruptSignal interrupt;
    code = RunPlatebifCommand(arguments, CommandIo{out, err});
  }
  return {code, out.str(), err.str()};
}

// The scene options of every command (the scene, plate, motion, ritz, modes
// sections and trace's continuation and output), parsed and validated as the
// commands do (cli/option_parsing.h, settings/scene_options.h). Returns the
// message a command would print after "platebif CMD: ", empty when valid.
std::string CheckScene(const std::vector<std::string>& arguments) {
  std::vector<const char*> argv = {"scene"};
  for (const std::string& argument : arguments) argv.push_back(argument.c_str());
  CommandLineSpec spec;
  spec.usage = "platebif.Scene";
  OptionSources sources;
  std::ostringstream help;
  try {
    boost::program_options::options_description options;
    AddSceneOptions(&options);
    AddTraceOptions(&options);
    const ParsedCommandLine parsed = ParseCommandLine(static_cast<int>(argv.size()), argv.data(), spec, options, help);
    sources = parsed.sources;
    SceneSetupFromOptions(parsed.values);
  } catch (const UsageError& error) {
    return sources.Describe(error);
  }
  return "";
}

}  // namespace
}  // namespace platebif

PYBIND11_MODULE(_platebif, module) {
  // The CLI's heap setting (io/heap_tuning.h): the commands' large temporaries
  // stay in the heap, as in the executable, so a run costs the same here.
  platebif::KeepLargeBlocksOnHeap();
  module.doc() = "platebif commands run in-process (the engine under the platebif package)";
  module.def("run", &platebif::Run, py::arg("arguments"),
             "run(arguments) -> (exit_code, report, messages): one platebif command, the arguments as after "
             "'platebif' on a command line; the GIL is released and Ctrl-C stops the command (exit code 130)");
  module.def("check_scene", &platebif::CheckScene, py::arg("arguments"),
             "check_scene(arguments) -> message: the scene options (--section.key value, --scene FILE) checked "
             "by the commands' parser; '' when valid");
}
