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
#include <sstream>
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
#include "studies/diagram_state_errors.h"
#include "studies/discretization_choice.h"
#include "studies/estimated_modes.h"
#include "studies/polished_branch_states.h"
#include "studies/trace_discretization.h"

namespace platebif {
namespace {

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

std::string BranchErrorText(const Branch& branch, const DiagramStateErrors& state_errors) {
  const BranchStateErrors* errors = state_errors.ForBranch(branch.id);
  if (errors != nullptr) return ", error estimates " + errors->Describe();
  return branch.depth == 0 ? "" : ", discretization error not estimated (a branch of depth 2 or more)";
}

// The branch files' error columns (docs/outputs.md): the relative error
// estimates of a buckled state's tip and of its worst reported varpi^2;
// nan where not estimated or not certified.
std::vector<ExtraColumn> StateErrorColumns(const PlateModel& model, const DiagramStateErrors& state_errors) {
  const auto lookup = [&model, &state_errors](const Eigen::VectorXd& state, double parameter) {
    return state_errors.ForState(parameter, std::abs(model.TipDeflection(state)));
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {{"tip_error",
           [lookup, nan](const Eigen::VectorXd& state, double parameter) {
             const StateErrorEstimate* estimate = lookup(state, parameter);
             return estimate && estimate->tip.Certified() ? estimate->tip.relative_error : nan;
           }},
          {"varpi2_error", [lookup, nan](const Eigen::VectorXd& state, double parameter) {
             const StateErrorEstimate* estimate = lookup(state, parameter);
             if (estimate == nullptr || estimate->varpi2.empty()) return nan;
             double worst = 0.0;
             for (const RefinementError& error : estimate->varpi2) {
               if (!error.Certified()) return nan;
               worst = std::max(worst, error.relative_error);
             }
             return worst;
           }}};
}

void WriteErrorFields(const char* key, const RefinementError& error, JsonWriter* json) {
  json->Field(key, error.Certified() ? std::optional<double>(error.relative_error) : std::nullopt);
  json->Field(error.Certified() ? "error_method" : "error_reason", error.Certified() ? error.method : error.reason);
}

// One state's estimates: its load, its tip's and each varpi^2's.
void WriteStateErrorFields(const StateErrorEstimate& state, JsonWriter* json) {
  json->Field("load", state.load);
  WriteErrorFields("tip_error_estimate", state.tip, json);
  json->Key("varpi2");
  json->BeginArray();
  for (const RefinementError& error : state.varpi2) {
    json->BeginObject();
    json->Field("value", Certain(error.value, error));
    json->Field("uncertified_value", Uncertain(error.value, error));
    WriteErrorFields("error_estimate", error, json);
    json->EndObject();
  }
  json->EndArray();
}

void WriteBranchErrorsJson(const BranchStateErrors& errors, JsonWriter* json) {
  json->BeginObject();
  json->Field("branch", errors.branch);
  json->Field("branch_label", errors.label);
  json->Field("critical_load", errors.critical_load);
  json->Field("points", static_cast<int>(errors.points.size()));
  json->Field("certified_points", errors.CertifiedPoints());
  const auto finite = [](double value) { return std::isfinite(value) ? std::optional<double>(value) : std::nullopt; };
  json->Field("worst_tip_error_estimate", finite(errors.WorstTipError()));
  json->Field("worst_varpi2_error_estimate", finite(errors.WorstVarpi2Error()));
  json->Key("end");
  json->BeginObject();
  WriteStateErrorFields(errors.points.back(), json);
  json->EndObject();
  json->EndObject();
}

// docs/accuracy.md "Along the branches": "explicit" for the scene's own
// ritz sizes (estimates reported, no tolerance asked); "not_reached" when a
// certified estimate of a written state exceeds the tolerance the
// discretization was chosen for, or a branch has no certified state;
// "reached" when every written state is certified within it;
// "reached_where_certified" when the certified ones are and some are not
// (the states nearest a pitchfork, whose relative errors the smaller runs
// cannot give).
std::string StatesStatus(const EstimatedModes& estimate, const DiagramStateErrors& state_errors) {
  if (!std::isfinite(estimate.tolerance)) return "explicit";
  for (const BranchStateErrors& errors : state_errors.branches) {
    if (errors.CertifiedPoints() == 0) return "not_reached";
  }
  if (state_errors.WorstError() > estimate.tolerance) return "not_reached";
  return state_errors.AllCertified() ? "reached" : "reached_where_certified";
}

// What falls short of the tolerance, in one line.
std::string StatesShortfall(const EstimatedModes& estimate, const DiagramStateErrors& state_errors) {
  for (const BranchStateErrors& errors : state_errors.branches) {
    const double worst = std::max(std::isnan(errors.WorstTipError()) ? 0.0 : errors.WorstTipError(),
                                  std::isnan(errors.WorstVarpi2Error()) ? 0.0 : errors.WorstVarpi2Error());
    if (worst > estimate.tolerance || errors.CertifiedPoints() == 0) {
      return "the states of branch " + errors.label + ": " + errors.Describe() + ", not within the tolerance " +
             FormatScientific(estimate.tolerance, 1) +
             " the discretization was chosen for (on the trivial branch at the scene's load); give larger "
             "ritz.nx and ritz.ny for a finer run";
    }
  }
  return "";
}

// summary.json "accuracy": the discretization's error estimates of the
// trivial branch's critical loads and frequencies at the scene's load
// (docs/accuracy.md); the buckled branches' states carry none.
void WriteAccuracyJson(const EstimatedModes& estimate, const DiagramStateErrors& state_errors,
                       const std::vector<UserPoint>& user_points, JsonWriter* json) {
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
      json->Field("value", Certain(value.value, value.error));
      json->Field("uncertified_value", Uncertain(value.value, value.error));
      json->Field("symmetry", ToString(value.symmetry));
      WriteErrorJson(value.error, json);
      json->EndObject();
    }
    json->EndArray();
  };
  values("critical_loads", estimate.critical_loads);
  values("frequencies_varpi2", estimate.frequencies);
  json->Key("trivial_branch");
  const auto trivial = std::find_if(state_errors.branches.begin(), state_errors.branches.end(),
                                    [](const BranchStateErrors& errors) { return errors.trivial; });
  if (trivial != state_errors.branches.end()) {
    WriteBranchErrorsJson(*trivial, json);
  } else {
    json->Null();
  }
  json->Key("buckled_branches");
  json->BeginArray();
  for (const BranchStateErrors& errors : state_errors.branches) {
    if (!errors.trivial) WriteBranchErrorsJson(errors, json);
  }
  json->EndArray();
  json->Key("user_points");
  json->BeginArray();
  for (const auto& [index, user] : state_errors.user_points) {
    json->BeginObject();
    json->Field("branch", user_points[index].branch);
    json->Field("at", user_points[index].target_index);
    WriteStateErrorFields(user, json);
    json->EndObject();
  }
  json->EndArray();
  json->Field("states_status", StatesStatus(estimate, state_errors));
  json->Field("other_states",
              "discretization error not estimated: branches of depth 2 and more with their user points, the special "
              "points (a special point's critical load carries its own estimate)");
  json->EndObject();
}

// docs/accuracy.md: "= value" with the digits its estimate (and the
// location's precision) supports, or "not certified" in the value's place
// (the branch files keep the located digits; summary.json puts a special
// point's under uncertified_value, DiagramPresentation::special_point_estimate).
std::string EstimatedText(double value, const RefinementError* error, double precision) {
  if (error == nullptr || !error->Certified()) return "not certified";
  RefinementError bound = *error;
  bound.relative_error = std::max(error->relative_error, precision);
  return "= " + FormatEstimated(value, bound);
}

void PrintSummary(const BifurcationDiagram& diagram, const BifurcationDiagramBuilder::Summary& summary,
                  const Scene& scene, const PlateModel& model, const EstimatedModes& estimate,
                  const DiagramStateErrors& state_errors, const std::string& directory, std::ostream& out) {
  out << Printf("%s\n", summary.BriefReport().c_str());
  const std::string name = scene.LoadName(), physical = scene.PhysicalLoadName();
  for (const SpecialPoint& point : diagram.special_points) {
    const RefinementError* error = CriticalLoadError(estimate, point);
    out << Printf("  %-13s on branch %d: %s %s", ToString(point.type).c_str(), point.branch, name.c_str(),
                  EstimatedText(point.parameter, error, point.precision).c_str());
    if (scene.has_physical_plate && error != nullptr && error->Certified()) {
      out << Printf(" (%s = %s %s)", physical.c_str(),
                    EstimatedText(scene.PhysicalLoad(point.parameter), error, point.precision).substr(2).c_str(),
                    scene.PhysicalLoadUnit().c_str());
    }
    out << Printf(", precision %.1e%s", point.precision, point.converged ? "" : " NOT CONVERGED");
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
      // docs/accuracy.md "Along the branches": the tip to the digits its estimate supports.
      const StateErrorEstimate* user_error =
          state_errors.ForUserPoint(static_cast<int>(&point - &diagram.user_points[0]));
      out << Printf(
          ", tip W/h %s, %s, %s\n",
          EstimatedText(model.TipDeflection(point.state), user_error ? &user_error->tip : nullptr, 0.0).c_str(),
          point.morse_index < 0 ? "stability unknown"
          : point.IsStable()    ? "stable"
                                : "unstable",
          user_error ? ("error estimates " + user_error->Describe()).c_str() : "discretization error not estimated");
    } else {
      out << Printf(": NOT CONVERGED (%s)\n", point.message.c_str());
    }
  }
  for (const Branch& branch : diagram.branches) {
    const BranchPoint& last = branch.points.back();
    const BranchStateErrors* errors = state_errors.ForBranch(branch.id);
    const RefinementError* tip_error = errors != nullptr ? &errors->points.back().tip : nullptr;
    out << Printf("  branch %d %-10s %4zu points, ends at %s = %.10g with tip W/h %s%s%s\n", branch.id,
                  branch.label.c_str(), branch.points.size(), name.c_str(), last.parameter,
                  EstimatedText(model.TipDeflection(last.state), tip_error, 0.0).c_str(),
                  branch.mirrored ? " (mirror image, verified)" : "", BranchErrorText(branch, state_errors).c_str());
  }
  if (summary.status != BifurcationDiagramBuilder::Summary::Status::kCompleted) {
    // The status once: an interrupted diagram's message already begins with it.
    const std::string status = ToString(summary.status) + ": ";
    const bool named = summary.message.compare(0, status.size(), status) == 0;
    out << "  " << (named ? "" : status) << summary.message << "\n";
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

// A branch keeps every accepted point: its state and tangent (2n + 1
// doubles), its eigenvalues, and, while written, its CSV row (about 25
// characters a number). A max_points whose branch would not fit the memory
// budget is refused before the work instead of growing until the system
// kills the process.
void CheckBranchMemory(const TraceSettings& settings, int n) {
  const int k = settings.frequency_count;
  const double per_point = 8.0 * (2.0 * n + k + 24) + 25.0 * (20 + 5 * k);
  const double budget = DiscretizationMemoryBudget();
  const int max_points = settings.builder.continuation.max_points;
  if (max_points * per_point <= budget) return;
  throw UsageError(
      "continuation.max_points",
      Printf("continuation.max_points = %d: a branch of that many points of n = %d unknowns would need "
             "about %.2g GB (%.0f bytes a point), beyond the memory budget of %.2g GB; give at most %.0f",
             max_points, n, max_points * per_point / 1e9, per_point, budget / 1e9, std::floor(budget / per_point)));
}

// A signal during the discretization's choice or the direct eigensolve:
// they stop at their next poll, before anything is written.
// `phase`: what was under way ("during the direct eigensolve").
int TraceInterruptedBeforeTheContinuation(std::ostream& err, const char* phase) {
  err << "platebif trace: interrupted by " << InterruptSignal::PendingName() << " " << phase
      << ", before the continuation; nothing written\n";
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
  // Before the discretization's choice and the direct eigen solve, not after them.
  CheckTraceOptionsBeforeTheWork(values, request->setup.scene, request->setup.mode_count);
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
// sizes (studies/trace_discretization.h); every written value is estimated
// after the trace and checked against the same tolerance
// (studies/diagram_state_errors.h).
// Returns an exit code, or -1 to go on with *start filled.
int PrepareTrace(TraceRequest* request, const CommandIo& io, TraceStart* start) {
  SceneSetup& setup = request->setup;
  const InterruptPoll interrupted = InterruptSignal::PendingPoll();
  start->estimate = ChooseTraceDiscretization(setup, request->tolerance, interrupted);
  if (InterruptSignal::Pending()) {
    return TraceInterruptedBeforeTheContinuation(io.err, "while the discretization was chosen");
  }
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
  if (InterruptSignal::Pending()) return TraceInterruptedBeforeTheContinuation(io.err, "during the direct eigensolve");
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
    CheckBranchMemory(start->settings, model.Size());
  } catch (const UsageError& error) {
    io.err << "platebif trace: " << request->sources.Describe(error) << "\n";
    return kExitBadInput;
  }
  return -1;
}

// The mode characters of a diagram written after a signal: NaN, not
// computed. Each row's costs a Hessian, a factorization and a subspace
// iteration (14-20 s for the rows of a branch at n = 784), and a character
// certifies nothing: the run stops soon, as asked, and summary.json says so.
std::vector<ExtraColumn> NotComputed(std::vector<ExtraColumn> columns) {
  for (ExtraColumn& column : columns) {
    column.value = [](const Eigen::VectorXd&, double) { return std::numeric_limits<double>::quiet_NaN(); };
  }
  return columns;
}

// The branch CSVs' columns: the plate's observables, mode characters (NaN
// with skip_characters) and the states' error estimates.
DiagramPresentation TracePresentation(const SceneSetup& setup, const TraceStart& start,
                                      const DiagramStateErrors& state_errors, bool skip_characters) {
  const PlateModel& model = *start.model;
  const TraceSettings& settings = start.settings;
  DiagramPresentation presentation = MakePlatePresentation(setup.scene, settings.frequency_count);
  presentation.extra_columns = PlateObservableColumns(
      model, start.direct.success && !start.direct.critical_loads.empty() ? start.direct.critical_loads.front().shape
                                                                          : Eigen::VectorXd());
  // Each row's K_T assembly polls (seam "characters"); the write stops at its next row.
  std::vector<ExtraColumn> characters =
      PlateModeCharacterColumns(model, settings.frequency_count, InterruptSignal::PendingPollIn("characters"));
  if (skip_characters) characters = NotComputed(std::move(characters));
  presentation.extra_columns.insert(presentation.extra_columns.end(), characters.begin(), characters.end());
  const std::vector<ExtraColumn> error_columns = StateErrorColumns(model, state_errors);
  presentation.extra_columns.insert(presentation.extra_columns.end(), error_columns.begin(), error_columns.end());
  presentation.diagram_observable = settings.observable;
  // summary.json: a pitchfork of the trivial branch carries its critical
  // load's estimate, and no digits in its own fields when that is not certified.
  const EstimatedModes* estimate = &start.estimate;
  presentation.special_point_estimate = [estimate](const SpecialPoint& point) {
    SpecialPointEstimate result;
    const RefinementError* error = CriticalLoadError(*estimate, point);
    if (error == nullptr) {
      result.note = "discretization error not estimated (not one of the trivial branch's estimated critical loads)";
    } else if (error->Certified()) {
      result.kind = SpecialPointEstimate::Kind::kCertified;
      result.relative_error = error->relative_error;
      result.note = error->method;
    } else {
      result.kind = SpecialPointEstimate::Kind::kNotCertified;
      result.note = error->reason;
    }
    return result;
  };
  return presentation;
}

// What a published trace still has to tell.
struct TracePublished {
  bool whole = true;                         // no branch cut short by a signal
  bool interrupted_before_pictures = false;  // a signal came before the pictures
  int plotted = kExitSuccess;                // the exit code of --plot's pictures
  std::string pictures_report;               // their lines for stdout
};

// Writes the diagram (with --shapes its shapes, with --plot its pictures)
// into the staging directory and commits it. A signal before the write (in
// the continuation or the analysis after it) is told in summary.json; one
// during the write stops it at the next row and nothing is published: the
// output is complete or absent, and an old result stays (a row's mode
// characters cost a subspace iteration: a long branch at n = 784 writes for
// seconds). The pictures are drawn into the staging directory, before the
// one rename that publishes the result: the directory appears with its
// pictures, and a signal while gnuplot runs is told in its summary.json
// (docs/outputs.md). Returns an exit code, or -1 when published.
int WriteTrace(const TraceRequest& request, const TraceStart& start, const PlateSystem& system,
               const InterruptSignal& interrupt, const DiagramStateErrors& state_errors, StagingDirectory* staging,
               BifurcationDiagram* diagram, BifurcationDiagramBuilder::Summary* summary, const CommandIo& io,
               TracePublished* published) {
  const PlateModel& model = *start.model;
  const TraceSettings& settings = start.settings;
  std::string error;
  const DiagramWriter writer(system, TracePresentation(request.setup, start, state_errors, interrupt.Requested()));
  const auto header = [&](JsonWriter* json) {
    WriteSceneHeader(request.setup, settings, model, start.direct, start.direct_seconds, json);
    WriteAccuracyJson(start.estimate, state_errors, diagram->user_points, json);
  };
  if (request.shapes) {
    const ShapeWriter shape_writer(request.setup.scene, request.setup.ritz, model.basis(), settings.shape_grid);
    // Each state's K_T assembly polls (seam "shapes"): a signal there writes
    // nothing. One before (a partial diagram, written marked interrupted) lets
    // them run whole.
    const bool interrupted_before_shapes = interrupt.Requested();
    const std::vector<ShapeRecord> shapes =
        DiagramShapes(model, *diagram, settings.frequency_count,
                      interrupted_before_shapes ? InterruptPoll() : InterruptSignal::PendingPollIn("shapes"));
    if (!interrupted_before_shapes && interrupt.Requested()) {
      io.err << "platebif trace: interrupted by " << interrupt.SignalName()
             << " while the shapes were solved; nothing written (" << staging->target() << " is as it was)\n";
      return kExitInterrupted;
    }
    if (!shape_writer.WriteAll(staging->path() + "/shapes", shapes, &error)) {
      io.err << "platebif trace: cannot write the shapes: " << error << "\n";
      return kExitFailure;
    }
  }
  const bool interrupted_before_write = interrupt.Requested();
  // After a signal the rows' mode characters are NaN (TracePresentation).
  const std::string characters_skipped = "; the mode characters (parity_k, across_k, along_k) are not computed (NaN)";
  if (interrupted_before_write && summary->status == BifurcationDiagramBuilder::Summary::Status::kInterrupted) {
    summary->message += characters_skipped;
  }
  InterruptSignal::SignalHereIfTesting("write");
  const InterruptPoll write_interrupted =
      interrupted_before_write ? InterruptPoll() : InterruptPoll([] { return InterruptSignal::Pending(); });
  bool written = writer.Write(staging->path(), *diagram, *summary, header, &error, write_interrupted);
  if (!written && StopRequested(write_interrupted)) {
    io.err << "platebif trace: interrupted by " << interrupt.SignalName()
           << " while the diagram was written; nothing written (" << staging->target() << " is as it was)\n";
    return kExitInterrupted;
  }
  published->interrupted_before_pictures = interrupt.Requested();
  if (written && request.plot && !published->interrupted_before_pictures) {
    std::ostringstream pictures_report;
    const CommandIo plot_io{pictures_report, io.err, io.err_is_terminal, io.err_columns};
    published->plotted =
        RenderPictures(staging->path(), PlotOptions(), "platebif trace --plot", plot_io, staging->target());
    published->pictures_report = pictures_report.str();
  }
  published->whole = summary->status != BifurcationDiagramBuilder::Summary::Status::kInterrupted;
  if (written && interrupt.Requested() && published->whole) {
    // A signal after the last step (in the final analysis, or while gnuplot
    // ran: it is stopped): the diagram is whole, but the run ends as asked,
    // and says so.
    summary->status = BifurcationDiagramBuilder::Summary::Status::kInterrupted;
    summary->message = std::string("interrupted by ") + interrupt.SignalName() +
                       (published->interrupted_before_pictures
                            ? " after the continuation, before the diagram was written" + characters_skipped
                            : " while the pictures were drawn: the diagram is whole, its pictures are not all drawn "
                              "(platebif plot DIR draws them)");
    written = WriteFileAtomically(staging->path() + "/" + DiagramFileNames().summary,
                                  writer.SummaryJson(*diagram, *summary, header), &error);
  }
  if (!written || !staging->Commit(&error)) {
    io.err << "platebif trace: cannot write the diagram: " << error << "\n";
    return kExitFailure;
  }
  return -1;
}

// The exit code of a published diagram: interrupted, incomplete (said
// loudly) or complete, else that of its pictures.
int FinishTrace(const BifurcationDiagram& diagram, const BifurcationDiagramBuilder::Summary& summary,
                const InterruptSignal& interrupt, const std::string& target, const TracePublished& published,
                const CommandIo& io) {
  if (summary.status == BifurcationDiagramBuilder::Summary::Status::kInterrupted) {
    const std::string what =
        !published.whole
            ? "the " + std::to_string(diagram.branches.size()) + " branch(es) traced until then are written to "
        : published.interrupted_before_pictures ? "the whole diagram is written to "
                                                : "the whole diagram is written, without its pictures, to ";
    io.err << "platebif trace: interrupted by " << interrupt.SignalName() << ": " << what << target
           << " (summary.json status \"interrupted\")\n";
    return kExitInterrupted;
  }
  if (summary.status == BifurcationDiagramBuilder::Summary::Status::kIncomplete) {
    // Valid data with a numerical reason for an early end: a result (exit 0), said loudly.
    io.err << "platebif trace: warning: some branches ended early (summary.json status \"incomplete\"): "
           << summary.message << "\n";
  }
  return published.plotted;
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
  // The output directory too: an existing one without --force, or one
  // platebif did not write, is refused before the discretization's choice.
  // Every return below removes the staging directory unless it is committed.
  StagingDirectory staging(request.out_directory);
  std::string error;
  if (!staging.Open(request.force, &error)) {
    io.err << "platebif trace: " << error << "\n";
    return staging.refused() ? kExitBadInput : kExitFailure;
  }
  TraceStart start;
  if (const int exit_code = PrepareTrace(&request, io, &start); exit_code >= 0) return exit_code;
  TraceSettings& settings = start.settings;
  const PlateModel& model = *start.model;
  if (start.estimate.status == EstimatedModes::Status::kNotReached) {
    io.err << "platebif trace: warning: " << start.estimate.Describe() << "\n";
  }
  // From here on Ctrl-C (or SIGTERM) ends the continuation at its next step
  // and the diagram found so far is written, marked interrupted.
  const InterruptSignal interrupt;
  // The step poll is the stability analyses' too (inside each point's eigensolves).
  settings.builder.continuation.interrupt_requested = InterruptSignal::PendingPollIn("step");
  // Inside a corrector's iterations too: one Newton step of a large basis takes seconds.
  settings.builder.continuation.newton.interrupt_requested = InterruptSignal::PendingPollIn("newton");
  // And inside each Jacobian's assembly (seconds per Newton step at n = 784).
  const PlateSystem system(model, InterruptSignal::PendingPollIn("assembly"));
  ProgressReporter progress(io.err, ProgressOptions(request.setup.scene, request.quiet, request.verbose, io));
  if (progress.Active()) {
    settings.builder.continuation.on_step = [&progress](const StepReport& step) { progress.OnStep(step); };
  }
  BifurcationDiagramBuilder builder(system, settings.builder);
  BifurcationDiagram diagram;
  BifurcationDiagramBuilder::Summary summary =
      builder.Build(Eigen::VectorXd::Zero(model.Size()), settings.lambda_start, &diagram);
  progress.Finish();
  InterruptSignal::SignalHereIfTesting("analysis");
  if (!summary.IsUsable() && interrupt.Requested()) {
    // Stopped before the diagram had a branch (inside the start's Newton iterations).
    io.err << "platebif trace: interrupted by " << interrupt.SignalName() << " at the start; nothing written\n";
    return kExitInterrupted;
  }
  if (!summary.IsUsable()) {
    io.err << "platebif trace: numerical failure, no diagram written: " << summary.message << "\n";
    return kExitNumerical;
  }
  // The states' tips and frequencies with their error estimates: each
  // branch walked by the family of its discretization
  // (studies/diagram_state_errors.h). They poll the signal: after one, the
  // states not reached are not certified ("interrupted") and the run ends soon.
  // The branches' buckled states polished to rounding first: the corrector's
  // residual leaves those near a pitchfork visibly off the discretization's own
  // (studies/polished_branch_states.h). Interrupted, the states are still the
  // corrector's converged ones, and the estimates below see the same signal.
  PolishBranchStates(model, &diagram, interrupt.Poll());
  // The user points first: they are written states, estimated with their branches.
  if (!start.settings.at_lambda.empty()) {
    UserPointLocator::Options at_options;
    at_options.residual_tolerance = start.settings.builder.continuation.newton.residual_tolerance;
    at_options.eigenvalue_count = start.settings.frequency_count;
    diagram.user_points = UserPointLocator(system, at_options).Locate(diagram, start.settings.at_lambda);
  }
  const DiagramStateErrors state_errors =
      EstimateDiagramStates(request.setup, model, diagram, interrupt.Poll(), start.estimate.tolerance);
  if (!interrupt.Requested() && StatesStatus(start.estimate, state_errors) == "not_reached") {
    io.err << "platebif trace: warning: " << StatesShortfall(start.estimate, state_errors) << "\n";
  }
  TracePublished published;
  if (const int exit_code =
          WriteTrace(request, start, system, interrupt, state_errors, &staging, &diagram, &summary, io, &published);
      exit_code >= 0) {
    return exit_code;
  }
  PrintSummary(diagram, summary, request.setup.scene, model, start.estimate, state_errors, staging.target(), io.out);
  io.out << published.pictures_report;
  return FinishTrace(diagram, summary, interrupt, staging.target(), published, io);
}

}  // namespace platebif
