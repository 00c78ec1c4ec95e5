#include "cli/modes_command.h"
#include "cli/command_io.h"

#include <algorithm>
#include <iostream>
#include <optional>

#include "cli/exit_codes.h"
#include "cli/interrupt_signal.h"
#include "cli/modes_report.h"
#include "cli/option_parsing.h"
#include "io/atomic_file.h"
#include "io/usage_error.h"
#include "output/shape_sets.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/shape_field.h"
#include "settings/option_table.h"
#include "settings/option_values.h"
#include "settings/scene_file.h"
#include "settings/scene_options.h"
#include "settings/tolerance_option.h"
#include "studies/discretization_choice.h"
#include "studies/estimated_modes.h"

namespace platebif {
namespace {

CommandLineSpec ModesCommandSpec() {
  CommandLineSpec spec;
  spec.usage = "platebif modes --scene FILE [--section.key value ...] [--json]";
  spec.summary =
      "Natural frequencies of the trivial state W = 0 at the scene's load (K_T phi = varpi^2 M phi,\n"
      "Leissa's varpi = omega a^2 sqrt(rho h / D), and Hz for a physical plate) with their\n"
      "eta-symmetry, and the first positive critical loads of the trivial branch\n"
      "((K_b + lambda G) v = 0; lambda = p or gamma2, and A or Omega for a physical plate).";
  spec.accepts_json = true;
  // A scene file shared with `platebif trace` may carry its sections.
  spec.ignored_file_sections = {"continuation", "output"};
  return spec;
}

// A signal during the direct eigensolves: they stop at their next poll, and nothing is printed.
int ModesInterrupted(std::ostream& err) {
  err << "platebif modes: interrupted by " << InterruptSignal::PendingName()
      << " during the direct eigensolve; nothing printed\n";
  return kExitInterrupted;
}

// What the command line asks of modes.
struct ModesRequest {
  ModesReport report;
  bool json = false;
  std::optional<double> tolerance;
  std::string shapes_directory;
  ShapeGrid grid;
};

// Fills *request; false when --help was printed. Throws UsageError
// (*sources names the scene file line).
bool ParseModesRequest(int argc, char** argv, const CommandIo& io, ModesRequest* request, OptionSources* sources) {
  boost::program_options::options_description options;
  AddSceneOptions(&options);
  AddToleranceOption(&options);
  options.add_options()("shapes", boost::program_options::value<std::string>(),
                        "write W(xi, eta) of every vibration and critical mode into DIR as CSV, VTK and coefficients "
                        "(docs/shapes.md)")(
      "output.grid", boost::program_options::value<std::string>(),
      (FindOption(TraceOptionTable(), "output.grid").help + "; command line only for modes").c_str());
  const ParsedCommandLine parsed = ParseCommandLine(argc, argv, ModesCommandSpec(), options, io.out);
  if (parsed.help_printed) return false;
  *sources = parsed.sources;
  request->json = parsed.json;
  request->report.setup = SceneSetupFromOptions(parsed.values);
  request->shapes_directory = OptionOr<std::string>(parsed.values, "shapes", "");
  request->grid = DefaultShapeGrid(request->report.setup.scene.model.aspect_ratio);
  if (const auto text = GivenOption<std::string>(parsed.values, "output.grid")) {
    std::string error;
    if (!ParseShapeGrid(*text, &request->grid, &error)) throw UsageError("output.grid", error);
  }
  request->tolerance = ToleranceFromOptions(parsed.values, request->report.setup);
  return true;
}

// The mode shapes of a full solve at the estimate's discretization, with
// their characters, beside the estimate's values.
void AttachShapes(const PlateModel& model, const TrivialStateModes& shapes, ModesReport* report) {
  if (!shapes.success) return;
  const size_t frequencies = std::min(shapes.frequencies.size(), report->modes.frequencies.size());
  const size_t loads = std::min(shapes.critical_loads.size(), report->modes.critical_loads.size());
  // Characterized together: each edge sample's functional is evaluated once for every mode.
  Eigen::MatrixXd modes(model.Size(), frequencies + loads);
  for (size_t k = 0; k < frequencies; ++k) {
    report->modes.frequencies[k].shape = shapes.frequencies[k].shape;
    modes.col(k) = shapes.frequencies[k].shape;
  }
  for (size_t k = 0; k < loads; ++k) {
    report->modes.critical_loads[k].shape = shapes.critical_loads[k].shape;
    modes.col(frequencies + k) = shapes.critical_loads[k].shape;
  }
  const std::vector<ModeCharacter> characters = CharacterizeModes(model.basis(), modes);
  report->frequency_characters.insert(report->frequency_characters.end(), characters.begin(),
                                      characters.begin() + frequencies);
  report->critical_characters.insert(report->critical_characters.end(), characters.begin() + frequencies,
                                     characters.end());
}

}  // namespace

int RunModesCommand(int argc, char** argv, const CommandIo& io) {
  ModesRequest request;
  OptionSources sources;  // names the scene file line in a message about its value
  try {
    if (!ParseModesRequest(argc, argv, io, &request, &sources)) return 0;
  } catch (const UsageError& error) {
    io.err << "platebif modes: " << sources.Describe(error) << "\n";
    return kExitBadInput;
  }
  ModesReport& report = request.report;
  const std::string& shapes_directory = request.shapes_directory;
  // --shapes DIR is an output directory (io/atomic_file.h), refused before the
  // work when it is a file or a directory platebif did not write; written
  // whole into a hidden sibling and renamed into place.
  std::optional<StagingDirectory> shapes_staging;
  if (!shapes_directory.empty()) {
    std::string error;
    if (!shapes_staging.emplace(shapes_directory).Open(true, &error)) {
      io.err << "platebif modes: --shapes " << shapes_directory << ": " << error << "\n";
      return shapes_staging->refused() ? kExitBadInput : kExitFailure;
    }
  }
  // Every value with its error estimate (studies/estimated_modes.h): from
  // --tol, the default tolerance, or the scene's own ritz sizes.
  // The runs, their assembly and their eigensolves poll the signal (main holds the handler).
  const InterruptPoll interrupted = InterruptSignal::PendingPoll();
  // The estimate's runs and the full solve below share one scratch: its
  // blocks are already at the runs' sizes (bench/RESULTS.md, "Heap settings").
  ModeEstimateScratch scratch;
  report.estimate = EstimateModes(report.setup, request.tolerance, interrupted, &scratch);
  InterruptSignal::SignalHereIfTesting("direct");
  if (InterruptSignal::Pending()) return ModesInterrupted(io.err);
  if (report.estimate.status == EstimatedModes::Status::kFailed) {
    io.err << "platebif modes: numerical failure: " << report.estimate.message << "\n";
    return kExitNumerical;
  }
  report.setup.ritz = report.estimate.ritz;
  report.basis_size = report.estimate.basis_size;
  report.modes = report.estimate.modes;
  if (report.estimate.status == EstimatedModes::Status::kNotReached) {
    io.err << "platebif modes: warning: " << report.estimate.Describe() << "\n";
  }
  // The mode shapes in the scene's own subspace: the estimate's values come
  // from the two parity blocks, which decouple exactly, so the same
  // discretization's full solve lists the same modes in the same order.
  const PlateModel model(report.setup.scene.model,
                         MakePlateBasis(report.setup.ritz, report.setup.scene.model, &scratch.arena), &scratch.arena);
  const TrivialStateModes shapes = ComputeTrivialStateModes(model, report.setup.scene.load, report.setup.mode_count,
                                                            interrupted, &scratch.workspace);
  InterruptSignal::SignalHereIfTesting("shapes");
  if (InterruptSignal::Pending()) return ModesInterrupted(io.err);
  AttachShapes(model, shapes, &report);
  if (!shapes_directory.empty()) {
    const ShapeWriter writer(report.setup.scene, report.setup.ritz, model.basis(), request.grid);
    std::string error;
    // A critical speed from other runs than this basis (a plate's root layer,
    // studies/plate_root_layer.h) has no shape here: not written.
    TrivialStateModes written = report.modes;
    written.critical_loads.erase(std::remove_if(written.critical_loads.begin(), written.critical_loads.end(),
                                                [&](const CriticalLoad& load) { return load.shape.size() == 0; }),
                                 written.critical_loads.end());
    if (!writer.WriteAll(shapes_staging->path(), StraightPlateShapes(written, report.setup.scene.load), &error) ||
        !shapes_staging->Commit(&error)) {
      io.err << "platebif modes: --shapes " << shapes_directory << ": " << error << "\n";
      return kExitFailure;
    }
  }
  if (request.json) {
    WriteModesJson(report, io.out);
  } else {
    WriteModesText(report, io.out);
  }
  return 0;
}

}  // namespace platebif
