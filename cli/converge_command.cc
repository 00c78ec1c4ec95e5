#include "cli/converge_command.h"
#include "cli/command_io.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include <unistd.h>
#include <string>

#include "cli/converge_report.h"
#include "cli/exit_codes.h"
#include "cli/gnuplot_runner.h"
#include "cli/interrupt_signal.h"
#include "cli/option_parsing.h"
#include "io/atomic_file.h"
#include "io/usage_error.h"
#include "settings/option_values.h"
#include "settings/scene_file.h"
#include "settings/scene_options.h"
#include "settings/tolerance_option.h"
#include "studies/convergence_study.h"
#include "studies/discretization_choice.h"

namespace platebif {
namespace {

namespace po = boost::program_options;

constexpr double kGnuplotTimeoutSeconds = 120.0;

CommandLineSpec ConvergeCommandSpec() {
  CommandLineSpec spec;
  spec.usage =
      "platebif converge --scene FILE [--tol T] [--json] [--plot DIR] [--load-factor F] [--section.key value ...]";
  spec.summary =
      "Speed against accuracy: for the sequence of discretizations the scene's ritz section implies\n"
      "(ritz.ny = 1: the strip, nx = 4, 6, ..., 24; ritz.ny >= 2: the plate, Legendre nx = ny = 4 .. 32\n"
      "graded 10 x 18 .. 20 x 32 and enriched (Legendre + Williams corner functions) 6 x 6 .. 14 x 14\n"
      "in the eta-symmetric subspace, Legendre 4 .. 16 in the full\n"
      "basis), the first critical loads, the lowest varpi^2 at the scene's load and the post-buckled\n"
      "tip deflection at F x p_c, each with its error (difference to the most accurate run, and an\n"
      "estimate from successive refinements), the problem size n, cond(M), cond(K_b) and the time.\n"
      "The scene's own ritz.nx is not used. On a plate the post-buckled solves of the graded basis\n"
      "take most of the time (about 40 s in all); --load-factor 0 skips them (about 4 s).";
  spec.accepts_json = true;
  spec.ignored_file_sections = {"continuation", "output"};
  return spec;
}

// Writes the data and the script into `directory` (created if missing) and runs gnuplot there.
// *data_written: the data and the script are in `directory` (the pictures
// may still have failed).
bool WritePlot(const ConvergeReport& report, const std::string& directory, const std::string& shown_directory,
               bool* data_written, std::string* error) {
  *data_written = false;
  std::error_code code;
  std::filesystem::create_directories(directory, code);
  if (code) {
    *error = "cannot create " + directory + ": " + code.message();
    return false;
  }
  const std::filesystem::path root(directory);
  if (!WriteFileAtomically((root / "convergence.dat").string(), ConvergePlotData(report), error)) return false;
  if (!WriteFileAtomically((root / "convergence.gp").string(),
                           ConvergePlotScript(report, "convergence.dat", "convergence"), error)) {
    return false;
  }
  *data_written = true;
  const std::string gnuplot = FindGnuplot();
  if (gnuplot.empty()) {
    *error = GnuplotMissingMessage() + "; the data and script are in " + shown_directory;
    return false;
  }
  std::string messages;
  if (!RunGnuplot(gnuplot, directory, "convergence.gp", "", kGnuplotTimeoutSeconds, &messages, error)) {
    if (!messages.empty()) *error += ": " + messages;
    return false;
  }
  return true;
}

// What the command line asks of a convergence study.
struct ConvergeRequest {
  ConvergeReport report;
  bool json = false;
  std::string plot_directory;
  ConvergenceStudy::Options options;
};

po::options_description ConvergeCommandOptions(const ConvergenceStudy::Options& defaults) {
  po::options_description described;
  AddSceneOptions(&described);
  AddToleranceOption(&described);
  described.add_options()(
      "plot", po::value<std::string>()->value_name("DIR"),
      "also write the error-against-time picture: DIR/convergence.png and .svg (gnuplot), with its data "
      "convergence.dat and script convergence.gp; DIR is created if missing")(
      "load-factor",
      po::value<double>()->default_value(defaults.post_load_factor, FormatOptionValue(defaults.post_load_factor)),
      "the tip deflection is computed at load-factor x the reference's first critical load; 0 skips it, "
      "otherwise > 1");
  return described;
}

// Fills *request; false when --help was printed. Throws UsageError
// (*sources names the scene file line).
bool ParseConvergeRequest(int argc, char** argv, const CommandIo& io, ConvergeRequest* request,
                          OptionSources* sources) {
  ConvergenceStudy::Options& options = request->options;
  const ParsedCommandLine parsed =
      ParseCommandLine(argc, argv, ConvergeCommandSpec(), ConvergeCommandOptions(options), io.out);
  if (parsed.help_printed) return false;
  *sources = parsed.sources;
  request->json = parsed.json;
  ConvergeReport& report = request->report;
  report.setup = SceneSetupFromOptions(parsed.values);
  if (report.setup.ritz.basis == RitzBasisKind::kPaper) {
    throw UsageError("ritz.basis = paper: has one function, nothing to converge; use ritz.basis = legendre");
  }
  if (const std::optional<double> tolerance = ToleranceFromOptions(parsed.values, report.setup)) {
    report.tolerance = *tolerance;
    options.tolerance = *tolerance;
  }
  options.post_load_factor = parsed.values["load-factor"].as<double>();
  // Above kLargestLoadFactor the buckled plate's deflection, ~ sqrt(F) thicknesses
  // (docs/model.md 4), passes 1e3 and F p_c nears the loads double precision
  // represents (problems/plate_model.h); measured: 1e6 converges in 10 s, 1e308
  // overflowed the load.
  constexpr double kLargestLoadFactor = 1e6;
  if (!(options.post_load_factor == 0.0 ||
        (options.post_load_factor > 1.0 && options.post_load_factor <= kLargestLoadFactor))) {
    throw UsageError("--load-factor " + FormatOptionValue(options.post_load_factor) +
                     ": must be 0 (no post-buckled state) or 1 < F <= " + FormatOptionValue(kLargestLoadFactor));
  }
  request->plot_directory = OptionOr<std::string>(parsed.values, "plot", "");
  return true;
}

// The study, with its progress on a terminal only (a log keeps the report alone).
ConvergenceStudy::Summary RunStudy(const ConvergeRequest& request, const InterruptSignal& interrupt,
                                   const CommandIo& io) {
  ConvergenceStudy::Options options = request.options;
  options.interrupt_requested = interrupt.Poll();
  // Inside the post-buckled solves too: their Newton iterations and every K_T assembly.
  options.post_buckling.interrupt_requested = InterruptSignal::PendingPollIn("assembly");
  if (io.err_is_terminal) {
    options.on_run = [&io](int number, int total, const char* phase, const RitzSettings& ritz) {
      io.err << "\rplatebif converge: " << phase << " run " << number << "/" << total << ": " << ritz.Describe()
             << "\033[K" << std::flush;
    };
  }
  const ConvergenceStudy study(options);
  InterruptSignal::SignalHereIfTesting("converge");
  ConvergenceStudy::Summary summary = study.Run(request.report.setup);
  if (io.err_is_terminal) io.err << "\r\033[K" << std::flush;
  return summary;
}

// The pictures (with --plot) before the report: a signal while gnuplot runs
// stops it, and then nothing is printed and the staging directory goes.
// Returns an exit code.
int WriteConvergeOutputs(const ConvergeRequest& request, std::optional<StagingDirectory>* plot_staging,
                         const CommandIo& io) {
  const ConvergeReport& report = request.report;
  const std::string& plot_directory = request.plot_directory;
  std::string error;
  bool data_written = false, drawn = true;
  if (!plot_directory.empty()) {
    drawn = WritePlot(report, (*plot_staging)->path(), plot_directory, &data_written, &error);
    if (InterruptSignal::Pending()) {
      io.err << "platebif converge: interrupted by " << InterruptSignal::PendingName()
             << " while the pictures were drawn; stopped gnuplot; nothing written\n";
      return kExitInterrupted;
    }
  }
  if (request.json) {
    WriteConvergeJson(report, io.out);
  } else {
    WriteConvergeText(report, io.out);
  }
  if (!plot_directory.empty()) {
    if ((data_written && !(*plot_staging)->Commit(&error)) || !drawn) {
      io.err << "platebif converge: --plot " << plot_directory << ": " << error << "\n";
      return kExitFailure;
    }
    if (!request.json) io.out << "picture written to " << plot_directory << "/convergence.png and .svg\n";
  }
  if (report.summary.status == ConvergenceStudy::Summary::Status::kIncomplete) {
    io.err << "platebif converge: warning: some runs failed: " << report.summary.message << "\n";
  }
  return kExitSuccess;
}

}  // namespace

int RunConvergeCommand(int argc, char** argv, const CommandIo& io) {
  ConvergeRequest request;
  OptionSources sources;  // names the scene file line in a message about its value
  try {
    if (!ParseConvergeRequest(argc, argv, io, &request, &sources)) return 0;
  } catch (const UsageError& error) {
    io.err << "platebif converge: " << sources.Describe(error) << "\n";
    return kExitBadInput;
  }
  // --plot DIR is an output directory (io/atomic_file.h), refused before the work
  // when it is a file or a directory platebif did not write.
  std::optional<StagingDirectory> plot_staging;
  if (!request.plot_directory.empty()) {
    std::string error;
    if (!plot_staging.emplace(request.plot_directory).Open(true, &error)) {
      io.err << "platebif converge: --plot " << request.plot_directory << ": " << error << "\n";
      return plot_staging->refused() ? kExitBadInput : kExitFailure;
    }
  }
  const InterruptSignal interrupt;
  ConvergeReport& report = request.report;
  report.summary = RunStudy(request, interrupt, io);
  if (report.summary.status == ConvergenceStudy::Summary::Status::kInterrupted) {
    // The error estimates need the whole sequence: nothing half-done is printed.
    io.err << "platebif converge: interrupted by " << interrupt.SignalName() << " (" << report.summary.message
           << "); nothing written\n";
    return kExitInterrupted;
  }
  if (!report.summary.IsUsable()) {
    io.err << "platebif converge: numerical failure: " << report.summary.message << "\n";
    return kExitNumerical;
  }
  return WriteConvergeOutputs(request, &plot_staging, io);
}

}  // namespace platebif
