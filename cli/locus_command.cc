#include "cli/locus_command.h"
#include "cli/command_io.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/exit_codes.h"
#include "cli/interrupt_signal.h"
#include "cli/option_parsing.h"
#include "continuation/eigenvalue_locus.h"
#include "continuation/locus_writer.h"
#include "core/linalg/generalized_eigen.h"
#include "io/atomic_file.h"
#include "io/json_writer.h"
#include "io/report_format.h"
#include "io/usage_error.h"
#include "output/scene_json.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/plate_pencil_family.h"
#include "problems/trivial_state_modes.h"
#include "settings/option_registration.h"
#include "settings/option_table.h"
#include "settings/option_values.h"
#include "settings/scene_options.h"
#include "studies/estimated_modes.h"
#include "studies/locus_study.h"
#include "studies/softening_threshold.h"

namespace platebif {
namespace {

namespace po = boost::program_options;

CommandLineSpec LocusCommandSpec() {
  CommandLineSpec spec;
  spec.usage = "platebif locus --scene FILE --out DIR --vary r|c|nu --from MU0 --to MU1 [--section.key value ...]";
  spec.summary =
      "Two-parameter continuation of the k-th pitchfork of the trivial branch: its critical load\n"
      "(p or gamma2) against r = R/a, c = b/a or nu, on the extended system (sigma K_b + G) v = 0,\n"
      "|v| = 1, sigma = 1/lambda. Locates mode interactions (double eigenvalues), the softening\n"
      "threshold (lambda_c -> infinity) and sign changes of Koiter's coefficient kappa.";
  spec.ignored_file_sections = {"continuation", "output"};
  return spec;
}

struct LocusSettings {
  LocusParameter vary = LocusParameter::kR;
  double from = 0.0, to = 0.0, start = 0.0;
  EigenvalueLocus::Options locus;  // LocusOptions (studies/locus_study.h): mode, tolerance, steps
  std::string out;
  bool force = false;
};

double CurrentValue(const Scene& scene, LocusParameter vary) {
  switch (vary) {
    case LocusParameter::kR: return scene.model.hub_radius_ratio;
    case LocusParameter::kC: return scene.model.aspect_ratio;
    case LocusParameter::kNu: return scene.model.poisson_ratio;
  }
  return 0.0;
}

LocusSettings ReadSettings(const po::variables_map& values, const Scene& scene) {
  LocusSettings settings;
  const std::string vary = OptionOr<std::string>(values, "vary", "");
  if (vary.empty()) throw UsageError("--vary: missing; give r, c or nu");
  if (!FromString(vary, &settings.vary)) throw UsageError("--vary = " + vary + ": must be one of r, c, nu");
  if (scene.kind == SceneKind::kRest) {
    throw UsageError("scene.kind = rest: has no critical load to follow; use translation or rotation");
  }
  if (settings.vary == LocusParameter::kR && scene.kind != SceneKind::kRotation) {
    throw UsageError("--vary = r: the hub radius enters only a rotation scene (scene.kind = rotation)");
  }
  const auto from = GivenOption<double>(values, "from"), to = GivenOption<double>(values, "to");
  if (!from || !to) throw UsageError(std::string(!from ? "--from" : "--to") + ": missing; give the range of " + vary);
  settings.from = *from;
  settings.to = *to;
  if (!std::isfinite(settings.from) || !std::isfinite(settings.to) || !(settings.to > settings.from)) {
    throw UsageError("--to = " + FormatOptionValue(settings.to) +
                     ": the range is empty; --to must exceed --from = " + FormatOptionValue(settings.from));
  }
  // The extended system (sigma K_b + G) v = 0 has entries that grow as |r|
  // (G, docs/model.md 3) and as c^-4 for a narrow plate (the eta
  // derivatives): beyond these ranges its rounding reaches the corrector's
  // residual tolerance and the locus stalls midway (measured with the default
  // basis: r = -1e5 and c = 0.012 stall, |r| <= 1e4 and 0.015 <= c <= 1e5 run).
  constexpr double kLargestLocusHubRatio = 1e4, kSmallestLocusAspect = 0.02, kLargestLocusAspect = 1e4;
  if (settings.vary == LocusParameter::kR && std::max(-settings.from, settings.to) > kLargestLocusHubRatio) {
    const bool low = -settings.from > kLargestLocusHubRatio;
    throw UsageError(std::string(low ? "--from = " : "--to = ") + FormatOptionValue(low ? settings.from : settings.to) +
                     ": the locus in r needs |r| <= 1e4 (beyond, the extended system's rounding, which grows as "
                     "|r|, reaches the corrector's tolerance)");
  }
  if (settings.vary == LocusParameter::kC &&
      !(settings.from >= kSmallestLocusAspect && settings.to <= kLargestLocusAspect)) {
    const bool low = !(settings.from >= kSmallestLocusAspect);
    throw UsageError(std::string(low ? "--from = " : "--to = ") + FormatOptionValue(low ? settings.from : settings.to) +
                     ": the locus in c = b/a needs 0.02 <= c <= 1e4 (beyond, the extended system's rounding, which "
                     "grows as c^-4 and c^4, reaches the corrector's tolerance)");
  }
  if (settings.vary == LocusParameter::kNu && !(settings.from > kMinPoissonRatio && settings.to < kMaxPoissonRatio)) {
    throw UsageError("--from/--to = " + FormatOptionValue(settings.from) + ".." + FormatOptionValue(settings.to) +
                     ": nu must stay in " + CheckRange(FindOption(SceneOptionTable(), "plate.nu")));
  }
  const double ds_max = OptionOr<double>(values, "locus.ds_max", (settings.to - settings.from) / kLocusStepsPerRange);
  // The step policy's own bound (studies/locus_study.h); it also keeps ds_max > 0.
  const double smallest = SmallestLocusStepMax(settings.from, settings.to);
  if (!(ds_max >= smallest)) {
    // The bound is derived, not set: its rounding's digits mean nothing (FormatForReport, as for every bound).
    throw UsageError("locus.ds_max", "locus.ds_max = " + FormatOptionValue(ds_max) + ": must be >= " +
                                         FormatForReport(smallest / std::abs(settings.to - settings.from), 6) +
                                         " |to - from| = " + FormatForReport(smallest, 6));
  }
  // A step as long as the range crosses it at once: a curve of two points, its events unlocated.
  const double longest = (settings.to - settings.from) / 10.0;
  if (ds_max > longest) {
    throw UsageError("locus.ds_max", "locus.ds_max = " + FormatOptionValue(ds_max) + ": must be <= 0.1 |to - from| = " +
                                         FormatForReport(longest, 6) + " (ten steps at least across the range)");
  }
  const int mode = values["locus.mode"].as<int>();
  if (mode > kMaxModeCount) {
    // As modes.count: a basis of that size is far beyond the memory budget.
    throw UsageError("locus.mode", "locus.mode = " + std::to_string(mode) + ": must be <= " +
                                       std::to_string(kMaxModeCount) + " (at most n, the basis size)");
  }
  settings.locus = LocusOptions(settings.from, settings.to, ds_max, mode, values["locus.tol"].as<double>());
  // EigenvalueLocus::Options::IsValid holds the rules; its field names the option.
  if (std::string invalid, field; !settings.locus.IsValid(&invalid, &field)) {
    const OptionSpec* spec = FindOptionOfField(LocusOptionTable(), field);
    if (spec == nullptr) {
      // Every option is checked above; reached only by a combination of extremes.
      throw UsageError("--from, --to, locus.ds_max, locus.tol: no valid locus step from these values (" + invalid +
                       ")");
    }
    throw UsageError(spec->name, RuleMessage(*spec, OptionValueText(values, spec->name)));
  }
  const double current = CurrentValue(scene, settings.vary);
  settings.start = (current >= settings.from && current <= settings.to) ? current : settings.from;
  settings.out = OptionOr<std::string>(values, "out", "");
  if (settings.out.empty()) throw UsageError("--out: missing; give the output directory");
  settings.force = OptionOr<bool>(values, "force", false);
  return settings;
}

int CountPositiveLoads(const PencilFamily& family, double mu) {
  Eigen::MatrixXd a, b;
  family.Evaluate(mu, &a, &b);
  const SymmetricEigenResult result = SolveBucklingEigenproblem(a, b, false);
  return result.success ? static_cast<int>((result.eigenvalues.array() > 0.0).count()) : 0;
}

po::options_description LocusCommandOptions() {
  po::options_description options;
  AddSceneOptions(&options);
  AddOptionTable(LocusOptionTable(), &options);
  options.add_options()("vary", po::value<std::string>(), "parameter to vary: r (rotation: R/a), c (b/a) or nu")(
      "from", po::value<double>(), "start of its range")("to", po::value<double>(), "end of its range (> from)")(
      "out", po::value<std::string>(), "output directory; must not exist unless --force")(
      "force", po::bool_switch(), "replace an existing output directory");
  return options;
}

// No ritz sizes: the discretization that certifies the followed critical
// load at the scene's own parameters to the default tolerance
// (studies/estimated_modes.h); the locus itself carries no estimate.
// Returns an exit code, or -1 to go on with setup->ritz chosen.
int ChooseLocusDiscretization(const LocusSettings& settings, const CommandIo& io, SceneSetup* setup) {
  if (setup->ritz_sizes_given || setup->ritz.basis == RitzBasisKind::kPaper) return -1;
  SceneSetup estimated_setup = *setup;
  estimated_setup.mode_count = settings.locus.mode;
  const EstimatedModes estimate =
      EstimateModesToTolerance(estimated_setup, kDefaultTolerance, InterruptSignal::PendingPoll());
  if (InterruptSignal::Pending()) {
    io.err << "platebif locus: interrupted by " << InterruptSignal::PendingName()
           << " while the discretization was chosen; nothing written\n";
    return kExitInterrupted;
  }
  if (estimate.status != EstimatedModes::Status::kFailed) setup->ritz = estimate.ritz;
  if (estimate.status == EstimatedModes::Status::kNotReached) {
    io.err << "platebif locus: warning: " << estimate.Describe() << " (at the scene's " << ToString(settings.vary)
           << "; not estimated along the locus)\n";
  }
  return -1;
}

// Start where the mode exists: the scene's value, else the ends, else the middle.
double LocusStart(const PlatePencilFamily& family, const LocusSettings& settings) {
  for (const double candidate : {settings.start, settings.from, settings.to, 0.5 * (settings.from + settings.to)}) {
    if (CountPositiveLoads(family, candidate) >= settings.locus.mode) return candidate;
  }
  return settings.start;
}

// The locus from `start`; a signal in a part of the trace that does not poll
// (event location) keeps what was traced and ends the run as asked.
EigenvalueLocus::Result TraceLocus(const PlatePencilFamily& family, const LocusSettings& settings, double start,
                                   const InterruptSignal& interrupt) {
  EigenvalueLocus::Options options = settings.locus;
  options.continuation.interrupt_requested = interrupt.Poll();
  options.continuation.newton.interrupt_requested = InterruptSignal::PendingPollIn("newton");
  options.kappa = [&family](const Eigen::VectorXd& v, double lambda, double mu) { return family.Kappa(v, lambda, mu); };
  EigenvalueLocus locus(family, options);
  InterruptSignal::SignalHereIfTesting("locus");
  EigenvalueLocus::Result result = locus.Trace(start);
  if (result.summary.IsUsable() && interrupt.Requested() &&
      result.summary.status != EigenvalueLocus::Summary::Status::kInterrupted) {
    result.summary.status = EigenvalueLocus::Summary::Status::kInterrupted;
    result.summary.message = std::string("interrupted by ") + interrupt.SignalName();
  }
  return result;
}

// The physical load, the mode's parity and the one-mode reference along the locus.
LocusPresentation MakeLocusPresentation(const Scene& scene, const LocusSettings& settings, const PlateModel& model) {
  LocusPresentation presentation;
  presentation.parameter_name = ToString(settings.vary);
  if (scene.has_physical_plate) {
    presentation.physical = [scene, vary = settings.vary](double lambda, double mu) {
      Scene at = scene;
      if (vary == LocusParameter::kNu) at.model.poisson_ratio = mu;
      return at.PhysicalLoad(lambda);
    };
  }
  presentation.parity = [&model](const Eigen::VectorXd& v) { return ToString(ClassifyEtaSymmetry(model.basis(), v)); };
  presentation.reference = [scene, vary = settings.vary](double mu) {
    Scene at = scene;
    if (vary == LocusParameter::kR) at.model.hub_radius_ratio = mu;
    const std::optional<double> estimate = at.OneModeCriticalLoad();
    return estimate ? *estimate : std::nan("");
  };
  return presentation;
}

// summary.json "threshold" of a rotation locus in r (docs/model.md 6): the
// one-mode threshold, the Ritz one and its convergence in nx, and the power
// law near it; returns the report's line about it.
std::string WriteThresholdJson(const PlatePencilFamily& family, const LocusSettings& settings, const PlateModel& model,
                               JsonWriter* json_writer) {
  JsonWriter& json = *json_writer;
  json.Key("threshold");
  json.BeginObject();
  json.Field("one_mode", -1.0 / 9.0);
  const double ritz = RitzSofteningThreshold(model);
  json.Field("ritz", ritz);
  json.Key("study");
  json.BeginArray();
  for (const int nx : {4, 8, 12, 16, 24, 32, 48}) {
    json.BeginObject();
    json.Field("nx", nx);
    json.Field("r_star", ClampedStripSofteningThreshold(nx));
    json.EndObject();
  }
  json.EndArray();
  const double converged = ConvergedSofteningThreshold(40);
  json.Field("converged", converged);
  const double uncertainty = std::abs(converged - ConvergedSofteningThreshold(30));
  json.Field("converged_uncertainty", uncertainty);
  json.Field("converged_note",
             "H^1 limit (pinned Legendre, 40 functions; uncertainty = difference to 30): the clamped Ritz "
             "thresholds increase towards it through a root boundary layer");
  // The window 3e-7 .. 1e-3 of the range: close enough for the simple zero of sigma to show.
  const PowerLawFit fit =
      FitCriticalLoadPowerLaw(family, ritz, -1.0, 1e-2 * (settings.to - settings.from), settings.locus.mode);
  json.Key("asymptotic_law");
  json.BeginObject();
  json.Field("form", "lambda_c = prefactor * (r* - r)^(-exponent)");
  json.Field("success", fit.success);
  json.Field("exponent", fit.exponent);
  json.Field("exponent_standard_error", fit.exponent_standard_error);
  json.Field("prefactor", fit.prefactor);
  json.Field("prefactor_relative_error", fit.prefactor_relative_error);
  json.Field("r_squared", fit.r_squared);
  json.Field("points", fit.points);
  json.Field("distance_min", fit.distance_min);
  json.Field("distance_max", fit.distance_max);
  json.EndObject();
  json.EndObject();
  char line[256];
  std::snprintf(line, sizeof(line),
                "softening threshold r* = %.12g in this basis (one-mode -1/9 = %.6g, converged H^1 limit %.2g +- "
                "%.1g); near it lambda_c = %.6g (r* - r)^-%.6f (+- %.1e, %d points)",
                ritz, -1.0 / 9.0, converged, uncertainty, fit.prefactor, fit.exponent, fit.exponent_standard_error,
                fit.points);
  return line;
}

std::string LocusSummaryJson(const SceneSetup& setup, const LocusSettings& settings, const PlateModel& model,
                             const PlatePencilFamily& family, double start, const EigenvalueLocus::Result& result,
                             const LocusPresentation& presentation, std::vector<std::string>* report) {
  const Scene& scene = setup.scene;
  std::ostringstream summary;
  JsonWriter json(&summary);
  json.BeginObject();
  json.Field("schema", kJsonSchema);
  json.Field("command", "locus");
  json.Field("vary", presentation.parameter_name);
  json.Field("from", settings.from);
  json.Field("to", settings.to);
  json.Field("start", start);
  json.Field("mode", settings.locus.mode);
  // The names of the load along the locus, as in the scene block.
  json.Field("load_name", scene.LoadName());
  json.Field("physical_load_name", scene.PhysicalLoadName());
  WriteSceneJson(scene, &json);
  WriteDiscretizationJson(setup.plate_model, setup.ritz, model.Size(), &json);
  WriteLocusEventsJson(result, presentation, &json);
  json.Field("file", "locus.csv");
  if (scene.kind == SceneKind::kRotation && settings.vary == LocusParameter::kR) {
    report->push_back(WriteThresholdJson(family, settings, model, &json));
  }
  json.EndObject();
  summary << "\n";
  return summary.str();
}

// The report on stdout and the exit code: interrupted, incomplete (said loudly) or complete.
int FinishLocus(const EigenvalueLocus::Result& result, const std::string& name, const std::vector<std::string>& report,
                const InterruptSignal& interrupt, const std::string& target, const CommandIo& io) {
  io.out << Printf("%s\n", result.summary.BriefReport().c_str());
  for (const LocusEvent& event : result.events) {
    const bool rounding_limited = event.status == LocationStatus::kRoundingLimited;
    io.out << Printf("  %-17s at %s = %.15g (precision %.1e)%s\n", ToString(event.type).c_str(), name.c_str(), event.mu,
                     event.precision,
                     event.converged ? "" : (rounding_limited ? " at the rounding limit" : " NOT CONVERGED"));
  }
  for (const std::string& line : report) io.out << Printf("  %s\n", line.c_str());
  io.out << Printf("locus written to %s\n", target.c_str());
  if (result.summary.status == EigenvalueLocus::Summary::Status::kInterrupted) {
    io.err << "platebif locus: interrupted by " << interrupt.SignalName() << ": the locus traced until then is in "
           << target << " (summary.json status \"interrupted\")\n";
    return kExitInterrupted;
  }
  for (const LocusEvent& event : result.events) {
    if (event.status != LocationStatus::kRoundingLimited) continue;
    io.err << "platebif locus: warning: the " << ToString(event.type) << " at " << name << " = "
           << Printf("%.15g", event.mu) << " is " << event.message
           << " (summary.json events[].status \"rounding_limited\")\n";
  }
  if (result.summary.status == EigenvalueLocus::Summary::Status::kIncomplete) {
    io.err << "platebif locus: warning: the locus ended early (summary.json status \"incomplete\"): "
           << result.summary.message << "\n";
  }
  return kExitSuccess;
}

}  // namespace

int RunLocusCommand(int argc, char** argv, const CommandIo& io) {
  SceneSetup setup;
  LocusSettings settings;
  OptionSources sources;  // names the scene file line in a message about its value
  try {
    const ParsedCommandLine parsed = ParseCommandLine(argc, argv, LocusCommandSpec(), LocusCommandOptions(), io.out);
    if (parsed.help_printed) return 0;
    sources = parsed.sources;
    setup = SceneSetupFromOptions(parsed.values);
    settings = ReadSettings(parsed.values, setup.scene);
  } catch (const UsageError& error) {
    io.err << "platebif locus: " << sources.Describe(error) << "\n";
    return kExitBadInput;
  }
  // The output directory is refused (or staged) before the discretization's
  // choice; every return below removes the staging directory unless committed.
  StagingDirectory staging(settings.out);
  std::string error;
  if (!staging.Open(settings.force, &error)) {
    io.err << "platebif locus: " << error << "\n";
    return staging.refused() ? kExitBadInput : kExitFailure;
  }
  if (const int exit_code = ChooseLocusDiscretization(settings, io, &setup); exit_code >= 0) return exit_code;
  const PlateModel model(setup.scene.model, MakePlateBasis(setup.ritz, setup.scene.model));
  if (settings.locus.mode > model.Size()) {
    io.err << "platebif locus: "
           << sources.Describe(UsageError("locus.mode", "locus.mode = " + std::to_string(settings.locus.mode) +
                                                            ": must be <= n = " + std::to_string(model.Size()) +
                                                            ", the size of the basis " + setup.ritz.Describe()))
           << "\n";
    return kExitBadInput;
  }
  const PlatePencilFamily family(model, settings.vary);
  const double start = LocusStart(family, settings);
  const InterruptSignal interrupt;
  const EigenvalueLocus::Result result = TraceLocus(family, settings, start, interrupt);
  if (!result.summary.IsUsable() && interrupt.Requested()) {
    // Stopped before the locus had a point (inside the start's Newton iterations).
    io.err << "platebif locus: interrupted by " << interrupt.SignalName() << " at the locus's start; nothing written\n";
    return kExitInterrupted;
  }
  if (!result.summary.IsUsable()) {
    io.err << "platebif locus: numerical failure, nothing written: " << result.summary.message << "\n";
    return kExitNumerical;
  }
  const LocusPresentation presentation = MakeLocusPresentation(setup.scene, settings, model);
  std::vector<std::string> report;
  const std::string summary = LocusSummaryJson(setup, settings, model, family, start, result, presentation, &report);
  if (!WriteFileAtomically(staging.path() + "/locus.csv", LocusCsv(result, presentation), &error) ||
      !WriteFileAtomically(staging.path() + "/summary.json", summary, &error) || !staging.Commit(&error)) {
    io.err << "platebif locus: cannot write: " << error << "\n";
    return kExitFailure;
  }
  return FinishLocus(result, presentation.parameter_name, report, interrupt, staging.target(), io);
}

}  // namespace platebif
