#include "cli/trace_command.h"
#include "cli/command_io.h"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cli/exit_codes.h"
#include "cli/gnuplot_runner.h"
#include "cli/interrupt_signal.h"
#include "cli/modes_report.h"
#include "cli/option_parsing.h"
#include "cli/plot_command.h"
#include "cli/progress_reporter.h"
#include "continuation/bifurcation_diagram.h"
#include "continuation/diagram_writer.h"
#include "continuation/user_point_locator.h"
#include "io/atomic_file.h"
#include "io/report_format.h"
#include "io/usage_error.h"
#include "output/scene_json.h"
#include "output/shape_sets.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/plate_observables.h"
#include "problems/plate_presentation.h"
#include "problems/plate_system.h"
#include "problems/trivial_state_modes.h"
#include "settings/option_values.h"
#include "settings/scene_file.h"
#include "settings/scene_options.h"
#include "settings/tolerance_option.h"
#include "settings/trace_options.h"
#include "settings/trace_settings.h"
#include "studies/buckled_tip_estimate.h"
#include "studies/discretization_choice.h"
#include "studies/estimated_modes.h"

namespace platebif {
namespace {

// What trace certifies of the trivial branch: its first critical load (the
// pitchfork its buckled branches leave from) and its lowest frequency at the
// scene's load. Two of each double the basis (the antisymmetric second
// frequency converges slowly) and make the trace 20 times slower.
constexpr int kTraceEstimatedModes = 1;

namespace po = boost::program_options;

CommandLineSpec TraceCommandSpec() {
  CommandLineSpec spec;
  spec.usage =
      "platebif trace --scene FILE --out DIR [--force] [--plot] [--quiet | --verbose] [--section.key value ...]";
  spec.summary =
      "Pseudo-arclength continuation of the plate's equilibria in the load (p or A in translation,\n"
      "gamma2 or Omega in rotation): the trivial branch W = 0, every change of its Morse index\n"
      "located and classified, both buckled halves of each pitchfork, and the lowest natural\n"
      "frequencies along every branch. Writes branch CSVs, summary.json and an AUTO-style table;\n"
      "with --plot also the pictures of platebif plot. Progress goes to stderr when it is a terminal.";
  return spec;
}

// Progress on stderr: a status line on a terminal, nothing on a pipe unless --verbose.
ProgressReporter::Options ProgressOptions(const Scene& scene, bool quiet, bool verbose, const CommandIo& io) {
  ProgressReporter::Options options;
  options.verbosity = quiet     ? ProgressReporter::Verbosity::kQuiet
                      : verbose ? ProgressReporter::Verbosity::kVerbose
                                : ProgressReporter::Verbosity::kNormal;
  options.terminal = io.err_is_terminal;
  options.columns = io.err_columns > 0 ? io.err_columns : 80;
  options.load_name = scene.LoadName();
  if (scene.has_physical_plate) {
    options.physical_load = [scene](double lambda) { return scene.PhysicalLoad(lambda); };
    options.physical_name = scene.PhysicalLoadName();
    options.physical_unit = scene.PhysicalLoadUnit();
  }
  return options;
}

void WriteSceneHeader(const SceneSetup& setup, const TraceSettings& settings, const PlateModel& model,
                      const TrivialStateModes& direct, double direct_seconds, JsonWriter* json) {
  const Scene& scene = setup.scene;
  WriteSceneJson(scene, json);
  WriteDiscretizationJson(setup.plate_model, setup.ritz, model.Size(), json);
  json->Key("continuation");
  json->BeginObject();
  json->Field("parameter", ToString(settings.parameter));
  json->Field("from", settings.from);
  json->Field("to", settings.to);
  json->Field("lambda_from", settings.lambda_from);
  json->Field("lambda_to", settings.lambda_to);
  json->Field("lambda_start", settings.lambda_start);
  json->Field("tol", settings.builder.location.tolerance);
  json->Field("residual_tol", settings.builder.continuation.newton.residual_tolerance);
  json->Field("ds", settings.builder.continuation.ds_initial);
  json->Field("ds_min", settings.builder.continuation.ds_min);
  json->Field("ds_max", settings.builder.continuation.ds_max);
  json->Field("max_points", settings.builder.continuation.max_points);
  json->Field("max_steps", settings.builder.continuation.max_steps);
  json->Field("depth", settings.builder.max_depth);
  json->Field("mirror", settings.builder.mirror_symmetric_halves);
  json->EndObject();
  // The direct route (platebif modes) at the same discretization, for comparison.
  json->Key("direct_critical_loads");
  json->BeginArray();
  for (const CriticalLoad& load : direct.critical_loads) {
    json->BeginObject();
    json->Field("lambda", load.load);
    json->Field("physical", scene.PhysicalLoad(load.load));
    json->Field("symmetry", ToString(load.symmetry));
    json->EndObject();
  }
  json->EndArray();
  json->Field("direct_solve_s", direct_seconds);
}

// The discretization error of a pitchfork of the trivial branch: the
// estimate of the critical load it was located at (the same number to the
// location precision); nullptr for other special points.
const RefinementError* CriticalLoadError(const EstimatedModes& estimate, const SpecialPoint& point) {
  if (point.branch != 0 || point.type != SpecialPointType::kPitchfork) return nullptr;
  const RefinementError* nearest = nullptr;
  double distance = std::numeric_limits<double>::infinity();
  for (const EstimatedValue& value : estimate.critical_loads) {
    const double gap = std::abs(value.value - point.parameter);
    if (gap < distance) {
      distance = gap;
      nearest = &value.error;
    }
  }
  const double scale = std::max(std::abs(point.parameter), 1.0);
  return distance <= std::max(1e3 * point.precision, 1e-8) * scale ? nearest : nullptr;
}

// The tip error of a first pitchfork's buckled branch end (bif1+, bif1-).
struct BranchTipError {
  int branch = -1;
  std::string label;
  double load = 0.0;
  RefinementError error;
};

bool IsFirstPitchforkBranch(const Branch& branch) { return branch.label == "bif1+" || branch.label == "bif1-"; }

// docs/accuracy.md: the end states of the first pitchfork's buckled branches
// carry the estimate of their tip; the other branches' states none.
std::vector<BranchTipError> EstimateBranchTips(const SceneSetup& setup, const BifurcationDiagram& diagram) {
  std::vector<BranchTipError> errors;
  for (const Branch& branch : diagram.branches) {
    if (!IsFirstPitchforkBranch(branch) || branch.points.empty()) continue;
    BranchTipError entry;
    entry.branch = branch.id;
    entry.label = branch.label;
    entry.load = branch.points.back().parameter;
    const auto same_load = [&](const BranchTipError& other) { return other.load == entry.load; };
    const auto found = std::find_if(errors.begin(), errors.end(), same_load);
    entry.error = found != errors.end() ? found->error : EstimateBuckledTip(setup, entry.load);
    errors.push_back(entry);
  }
  return errors;
}

std::string BranchTipErrorText(const Branch& branch, const std::vector<BranchTipError>& errors) {
  for (const BranchTipError& entry : errors) {
    if (entry.branch == branch.id) return ", tip error estimate " + entry.error.Describe();
  }
  return branch.label == "primary" ? "" : ", tip error not estimated";
}

// summary.json "accuracy": the discretization's error estimates of the
// trivial branch's critical loads and frequencies at the scene's load
// (docs/accuracy.md); the buckled branches' states carry none.
void WriteAccuracyJson(const EstimatedModes& estimate, const std::vector<BranchTipError>& tip_errors,
                       JsonWriter* json) {
  json->Key("accuracy");
  json->BeginObject();
  json->Field("status", ToString(estimate.status));
  json->Field("tolerance",
              std::isfinite(estimate.tolerance) ? std::optional<double>(estimate.tolerance) : std::nullopt);
  json->Field("family", estimate.family);
  json->Field("worst_error_estimate",
              std::isfinite(estimate.WorstError()) ? std::optional<double>(estimate.WorstError()) : std::nullopt);
  json->Field("solves", estimate.solves);
  json->Field("seconds", estimate.seconds);
  const auto values = [&](const char* key, const std::vector<EstimatedValue>& list) {
    json->Key(key);
    json->BeginArray();
    for (const EstimatedValue& value : list) {
      json->BeginObject();
      json->Field("value", value.value);
      json->Field("symmetry", ToString(value.symmetry));
      WriteErrorJson(value.error, json);
      json->EndObject();
    }
    json->EndArray();
  };
  values("critical_loads", estimate.critical_loads);
  values("frequencies_varpi2", estimate.frequencies);
  json->Key("buckled_branch_ends");
  json->BeginArray();
  for (const BranchTipError& entry : tip_errors) {
    json->BeginObject();
    json->Field("branch", entry.branch);
    json->Field("branch_label", entry.label);
    json->Field("load", entry.load);
    json->Field("tip_error_estimate",
                entry.error.Certified() ? std::optional<double>(entry.error.relative_error) : std::nullopt);
    json->Field(entry.error.Certified() ? "error_method" : "error_reason",
                entry.error.Certified() ? entry.error.method : entry.error.reason);
    json->EndObject();
  }
  json->EndArray();
  json->Field("other_states", "discretization error not estimated (frequencies along branches, other branches)");
  json->EndObject();
}

void PrintSummary(const BifurcationDiagram& diagram, const BifurcationDiagramBuilder::Summary& summary,
                  const Scene& scene, const PlateModel& model, const EstimatedModes& estimate,
                  const std::vector<BranchTipError>& tip_errors, const std::string& directory, std::ostream& out) {
  out << Printf("%s\n", summary.BriefReport().c_str());
  const std::string name = scene.LoadName(), physical = scene.PhysicalLoadName();
  for (const SpecialPoint& point : diagram.special_points) {
    out << Printf("  %-13s on branch %d: %s = %.15g", ToString(point.type).c_str(), point.branch, name.c_str(),
                  point.parameter);
    if (scene.has_physical_plate) {
      out << Printf(" (%s = %.10g %s)", physical.c_str(), scene.PhysicalLoad(point.parameter),
                    scene.PhysicalLoadUnit().c_str());
    }
    out << Printf(", precision %.1e%s", point.precision, point.converged ? "" : " NOT CONVERGED");
    const RefinementError* error = CriticalLoadError(estimate, point);
    out << Printf(", %s",
                  error ? ("error estimate " + error->Describe()).c_str() : "discretization error not estimated");
    if (point.type == SpecialPointType::kPitchfork && std::isfinite(point.kappa)) {
      out << Printf(", kappa = %.10g (%s)", point.kappa, ToString(point.criticality).c_str());
    }
    out << "\n";
  }
  for (const UserPoint& point : diagram.user_points) {
    out << Printf("  user %-8d on branch %d: %s = %.15g", point.target_index, point.branch, name.c_str(),
                  point.parameter);
    if (scene.has_physical_plate) {
      out << Printf(" (%s = %.10g %s)", physical.c_str(), scene.PhysicalLoad(point.parameter),
                    scene.PhysicalLoadUnit().c_str());
    }
    if (point.converged) {
      out << Printf(", tip W/h = %.10g, %s\n", model.TipDeflection(point.state),
                    point.morse_index < 0 ? "stability unknown"
                    : point.IsStable()    ? "stable"
                                          : "unstable");
    } else {
      out << Printf(": NOT CONVERGED (%s)\n", point.message.c_str());
    }
  }
  for (const Branch& branch : diagram.branches) {
    const BranchPoint& last = branch.points.back();
    out << Printf("  branch %d %-10s %4zu points, ends at %s = %.10g with tip W/h = %.10g%s%s\n", branch.id,
                  branch.label.c_str(), branch.points.size(), name.c_str(), last.parameter,
                  model.TipDeflection(last.state), branch.mirrored ? " (mirror image, verified)" : "",
                  BranchTipErrorText(branch, tip_errors).c_str());
  }
  if (summary.status != BifurcationDiagramBuilder::Summary::Status::kCompleted) {
    out << Printf("  %s: %s\n", ToString(summary.status).c_str(), summary.message.c_str());
  }
  out << Printf("diagram written to %s\n", directory.c_str());
}

// Two spellings of one option both on the command line: which was meant is
// unknown, so neither is taken. One from the scene file: the command line
// wins, as for every option.
void RefuseTwoSpellings(const boost::program_options::variables_map& values, const OptionSources& sources,
                        const std::string& short_name, const std::string& long_name) {
  const auto given = [&values](const std::string& name) { return values.count(name) && !values[name].defaulted(); };
  if (!given(short_name) || !given(long_name) || sources.file_lines.count(long_name) > 0) return;
  throw UsageError(short_name, "--" + short_name + " and --" + long_name +
                                   ": two spellings of one option on the command line; give one");
}

// A signal during the discretization's choice or the direct eigensolve:
// they stop at their next poll, before anything is written.
int TraceInterruptedBeforeTheContinuation(std::ostream& err) {
  err << "platebif trace: interrupted by " << InterruptSignal::PendingName()
      << " during the direct eigensolve, before the continuation; nothing written\n";
  return kExitInterrupted;
}

// What the command line asks of a trace, parsed and checked.
struct TraceRequest {
  SceneSetup setup;
  std::string out_directory;
  bool force = false, plot = false, quiet = false, verbose = false, shapes = false;
  po::variables_map values;
  OptionSources sources;  // names the scene file line in a message about its value
  std::optional<double> tolerance;
};

po::options_description TraceCommandOptions() {
  po::options_description options;
  AddSceneOptions(&options);
  AddTraceOptions(&options);
  AddToleranceOption(&options);
  options.add_options()("out", po::value<std::string>(),
                        "output directory (same as output.dir); must not exist unless --force")(
      "force", po::bool_switch(), "replace an existing output directory")(
      "plot", po::bool_switch(), "then draw the pictures into DIR with gnuplot (as platebif plot DIR)")(
      "shapes", po::bool_switch(),
      "also write DIR/shapes/: W(xi, eta) of every special point's critical mode, user point and branch end "
      "(state and lowest vibration modes) as CSV, VTK and coefficients (docs/shapes.md)")("quiet", po::bool_switch(),
                                                                                          "no progress on stderr")(
      "verbose", po::bool_switch(),
      "progress of every continuation step on stderr (corrector iterations, residual, why a step was "
      "rejected), also when stderr is not a terminal");
  return options;
}

// Fills *request from the command line; false when --help was printed.
// Throws UsageError (request->sources names the scene file line).
bool ParseTraceRequest(int argc, char** argv, const CommandIo& io, TraceRequest* request) {
  const ParsedCommandLine parsed = ParseCommandLine(argc, argv, TraceCommandSpec(), TraceCommandOptions(), io.out);
  if (parsed.help_printed) return false;
  request->values = parsed.values;
  request->sources = parsed.sources;
  const po::variables_map& values = request->values;
  RefuseTwoSpellings(values, request->sources, "out", "output.dir");
  RefuseTwoSpellings(values, request->sources, "depth", "continuation.depth");
  request->setup = SceneSetupFromOptions(values);
  request->tolerance = ToleranceFromOptions(values, request->setup);
  request->out_directory = OptionOr<std::string>(values, "out", OptionOr<std::string>(values, "output.dir", ""));
  request->force = OptionOr<bool>(values, "force", false);
  request->plot = OptionOr<bool>(values, "plot", false);
  request->shapes = OptionOr<bool>(values, "shapes", false);
  request->quiet = OptionOr<bool>(values, "quiet", false);
  request->verbose = OptionOr<bool>(values, "verbose", false);
  if (request->out_directory.empty()) {
    throw UsageError("--out: missing; give the output directory (--out DIR or output.dir)");
  }
  if (request->quiet && request->verbose) throw UsageError("--quiet and --verbose: give at most one");
  return true;
}

// The discretization and the trivial branch's direct modes the trace starts from.
struct TraceStart {
  EstimatedModes estimate;
  std::optional<PlateModel> model;
  TrivialStateModes direct;
  double direct_seconds = 0.0;
  TraceSettings settings;
};

// The discretization from --tol, the default tolerance or the scene's own
// sizes (studies/estimated_modes.h), certified on what the trace reports
// of the trivial branch: its lowest kTraceEstimatedModes critical loads
// (the pitchforks it branches from) and frequencies at the scene's load.
// Returns an exit code, or -1 to go on with *start filled.
int PrepareTrace(TraceRequest* request, const CommandIo& io, TraceStart* start) {
  SceneSetup& setup = request->setup;
  SceneSetup estimated_setup = setup;
  estimated_setup.mode_count = std::min(setup.mode_count, kTraceEstimatedModes);
  const InterruptPoll interrupted = InterruptSignal::PendingPoll();
  start->estimate = EstimateModes(estimated_setup, request->tolerance, interrupted);
  if (InterruptSignal::Pending()) return TraceInterruptedBeforeTheContinuation(io.err);
  if (start->estimate.status == EstimatedModes::Status::kFailed) {
    io.err << "platebif trace: numerical failure: " << start->estimate.message << "\n";
    return kExitNumerical;
  }
  setup.ritz = start->estimate.ritz;
  const PlateModel& model = start->model.emplace(setup.scene.model, MakePlateBasis(setup.ritz, setup.scene.model));
  const auto direct_start = std::chrono::steady_clock::now();
  start->direct = ComputeTrivialStateModes(model, setup.scene.load, setup.mode_count, interrupted);
  start->direct_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - direct_start).count();
  InterruptSignal::SignalHereIfTesting("direct");
  if (InterruptSignal::Pending()) return TraceInterruptedBeforeTheContinuation(io.err);
  const TrivialStateModes& direct = start->direct;
  if (!direct.success) {
    // A discretization that contradicts itself (docs/model.md 3) gives no trustworthy branch either.
    io.err << "platebif trace: numerical failure, no diagram written: " << direct.message << "\n";
    return kExitNumerical;
  }
  const double first_critical =
      direct.success && !direct.critical_loads.empty() ? direct.critical_loads.front().load : std::nan("");
  try {
    // A basis of n functions has n frequencies: modes.count above n means all of them.
    start->settings = TraceSettingsFromOptions(request->values, setup.scene, std::min(setup.mode_count, model.Size()),
                                               first_critical);
  } catch (const UsageError& error) {
    io.err << "platebif trace: " << request->sources.Describe(error) << "\n";
    return kExitBadInput;
  }
  return -1;
}

// The branch CSVs' columns: the plate's observables and mode characters.
DiagramPresentation TracePresentation(const SceneSetup& setup, const TraceStart& start) {
  const PlateModel& model = *start.model;
  const TraceSettings& settings = start.settings;
  DiagramPresentation presentation = MakePlatePresentation(setup.scene, settings.frequency_count);
  presentation.extra_columns = PlateObservableColumns(
      model, start.direct.success && !start.direct.critical_loads.empty() ? start.direct.critical_loads.front().shape
                                                                          : Eigen::VectorXd());
  const std::vector<ExtraColumn> characters = PlateModeCharacterColumns(model, settings.frequency_count);
  presentation.extra_columns.insert(presentation.extra_columns.end(), characters.begin(), characters.end());
  presentation.diagram_observable = settings.observable;
  return presentation;
}

// Writes the diagram (and with --shapes its shapes) into the staging
// directory and commits it; false with *error on a failed write.
bool WriteTrace(const TraceRequest& request, const TraceStart& start, const PlateSystem& system,
                const InterruptSignal& interrupt, const std::vector<BranchTipError>& tip_errors,
                StagingDirectory* staging, BifurcationDiagram* diagram, BifurcationDiagramBuilder::Summary* summary,
                const CommandIo& io, std::string* error) {
  const PlateModel& model = *start.model;
  const TraceSettings& settings = start.settings;
  const DiagramWriter writer(system, TracePresentation(request.setup, start));
  const auto header = [&](JsonWriter* json) {
    WriteSceneHeader(request.setup, settings, model, start.direct, start.direct_seconds, json);
    WriteAccuracyJson(start.estimate, tip_errors, json);
  };
  if (!settings.at_lambda.empty()) {
    UserPointLocator::Options at_options;
    at_options.residual_tolerance = settings.builder.continuation.newton.residual_tolerance;
    at_options.eigenvalue_count = settings.frequency_count;
    diagram->user_points = UserPointLocator(system, at_options).Locate(*diagram, settings.at_lambda);
  }
  if (request.shapes) {
    const ShapeWriter shape_writer(request.setup.scene, request.setup.ritz, model.basis(), settings.shape_grid);
    if (!shape_writer.WriteAll(staging->path() + "/shapes", DiagramShapes(model, *diagram, settings.frequency_count),
                               error)) {
      io.err << "platebif trace: cannot write the shapes: " << *error << "\n";
      return false;
    }
  }
  InterruptSignal::SignalHereIfTesting("write");
  bool written = writer.Write(staging->path(), *diagram, *summary, header, error);
  if (written && interrupt.Requested() && summary->status != BifurcationDiagramBuilder::Summary::Status::kInterrupted) {
    // A signal after the last step (in the final analysis or the write, which
    // cannot stop): the diagram is whole, but the run ends as asked, and says so.
    summary->status = BifurcationDiagramBuilder::Summary::Status::kInterrupted;
    summary->message = std::string("interrupted by ") + interrupt.SignalName() + " while the diagram was written";
    written = WriteFileAtomically(staging->path() + "/" + DiagramFileNames().summary,
                                  writer.SummaryJson(*diagram, *summary, header), error);
  }
  if (!written || !staging->Commit(error)) {
    io.err << "platebif trace: cannot write the diagram: " << *error << "\n";
    return false;
  }
  return true;
}

// The exit code of a written diagram: interrupted, incomplete (said
// loudly) or complete, then the pictures with --plot.
int FinishTrace(const TraceRequest& request, const BifurcationDiagram& diagram,
                const BifurcationDiagramBuilder::Summary& summary, const InterruptSignal& interrupt,
                const std::string& target, const CommandIo& io) {
  if (summary.status == BifurcationDiagramBuilder::Summary::Status::kInterrupted) {
    io.err << "platebif trace: interrupted by " << interrupt.SignalName() << ": the " << diagram.branches.size()
           << " branch(es) traced until then are written to " << target << " (summary.json status \"interrupted\")\n";
    return kExitInterrupted;
  }
  if (summary.status == BifurcationDiagramBuilder::Summary::Status::kIncomplete) {
    // Valid data with a numerical reason for an early end: a result (exit 0), said loudly.
    io.err << "platebif trace: warning: some branches ended early (summary.json status \"incomplete\"): "
           << summary.message << "\n";
  }
  if (request.plot) {
    io.out << std::flush;
    const int plotted = RenderPictures(target, PlotOptions(), "platebif trace --plot", io);
    if (plotted != 0) return plotted;
  }
  return kExitSuccess;
}

}  // namespace

int RunTraceCommand(int argc, char** argv, const CommandIo& io) {
  TraceRequest request;
  try {
    if (!ParseTraceRequest(argc, argv, io, &request)) return 0;
  } catch (const UsageError& error) {
    io.err << "platebif trace: " << request.sources.Describe(error) << "\n";
    return kExitBadInput;
  }
  // Before the work, not after it: a run must not end without its pictures.
  if (request.plot && FindGnuplot().empty()) {
    io.err << "platebif trace: --plot: " << GnuplotMissingMessage() << ", or trace without --plot\n";
    return kExitFailure;
  }
  TraceStart start;
  if (const int exit_code = PrepareTrace(&request, io, &start); exit_code >= 0) return exit_code;
  TraceSettings& settings = start.settings;
  const PlateModel& model = *start.model;
  if (start.estimate.status == EstimatedModes::Status::kNotReached) {
    io.err << "platebif trace: warning: " << start.estimate.Describe() << "\n";
  }
  StagingDirectory staging(request.out_directory);
  std::string error;
  if (!staging.Open(request.force, &error)) {
    io.err << "platebif trace: " << error << "\n";
    return staging.refused() ? kExitBadInput : kExitFailure;
  }
  // From here on Ctrl-C (or SIGTERM) ends the continuation at its next step
  // and the diagram found so far is written, marked interrupted.
  const InterruptSignal interrupt;
  settings.builder.continuation.interrupt_requested = interrupt.Poll();
  const PlateSystem system(model);
  ProgressReporter progress(io.err, ProgressOptions(request.setup.scene, request.quiet, request.verbose, io));
  if (progress.Active()) {
    settings.builder.continuation.on_step = [&progress](const StepReport& step) { progress.OnStep(step); };
  }
  BifurcationDiagramBuilder builder(system, settings.builder);
  BifurcationDiagram diagram;
  BifurcationDiagramBuilder::Summary summary =
      builder.Build(Eigen::VectorXd::Zero(model.Size()), settings.lambda_start, &diagram);
  progress.Finish();
  if (!summary.IsUsable()) {
    io.err << "platebif trace: numerical failure, no diagram written: " << summary.message << "\n";
    return kExitNumerical;
  }
  // The buckled branch ends' tips with their error estimates (a few
  // post-buckled solves on the three smaller runs of the family).
  const std::vector<BranchTipError> tip_errors = EstimateBranchTips(request.setup, diagram);
  if (!WriteTrace(request, start, system, interrupt, tip_errors, &staging, &diagram, &summary, io, &error)) {
    return kExitFailure;
  }
  PrintSummary(diagram, summary, request.setup.scene, model, start.estimate, tip_errors, staging.target(), io.out);
  return FinishTrace(request, diagram, summary, interrupt, staging.target(), io);
}

}  // namespace platebif
