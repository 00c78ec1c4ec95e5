#include "settings/trace_options.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "io/number_text.h"
#include "io/usage_error.h"
#include "problems/plate_model.h"
#include "problems/plate_observables.h"
#include "settings/option_registration.h"
#include "settings/option_table.h"
#include "settings/option_values.h"

namespace platebif {
namespace po = boost::program_options;

namespace {

bool IsPhysical(LoadParameter parameter) {
  return parameter == LoadParameter::kA || parameter == LoadParameter::kOmega;
}

// A load in continuation.parameter's units as the dimensionless lambda.
double ToLambda(const Scene& scene, LoadParameter parameter, double value) {
  return IsPhysical(parameter) ? scene.DimensionlessLoad(value) : value;
}

// continuation.at: finite numbers, comma separated, each inside the load range.
void ReadUserLoads(const po::variables_map& values, const std::function<double(double)>& to_lambda,
                   TraceSettings* settings) {
  const auto text = GivenOption<std::string>(values, "continuation.at");
  if (!text) return;
  std::string field;
  std::vector<std::string> fields;
  for (const char c : *text + ",") {
    if (c == ',') {
      const size_t first = field.find_first_not_of(" \t"), last = field.find_last_not_of(" \t");
      fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
      field.clear();
    } else {
      field += c;
    }
  }
  for (const std::string& entry : fields) {
    double value = 0.0;
    if (ReadFiniteDouble(entry, &value) != NumberText::kNumber) {
      throw UsageError("continuation.at",
                       "continuation.at = " + *text + ": '" + entry +
                           "' is not a finite number; give loads in continuation.parameter's units, e.g. 10, 12.5");
    }
    const double lambda = to_lambda(value);
    if (!(lambda >= settings->lambda_from && lambda <= settings->lambda_to)) {
      throw UsageError("continuation.at", "continuation.at = " + *text + ": " + entry + " is outside the load range [" +
                                              FormatOptionValue(settings->from) + ", " +
                                              FormatOptionValue(settings->to) +
                                              "] (continuation.from, continuation.to)");
    }
    if (std::find(settings->at.begin(), settings->at.end(), value) != settings->at.end()) {
      throw UsageError("continuation.at", "continuation.at = " + *text + ": " + entry + " is given twice");
    }
    settings->at.push_back(value);
    settings->at_lambda.push_back(lambda);
  }
}

// An end of the load range, named by the option the user set: its
// dimensionless load within kLargestLoad (problems/plate_model.h), as the
// scene's own load.
void CheckRangeEndRepresentable(const std::string& name, double value, double lambda, bool physical,
                                LoadParameter parameter) {
  if (std::isfinite(lambda) && std::abs(lambda) <= kLargestLoad) return;
  const bool translation = parameter == LoadParameter::kA || parameter == LoadParameter::kP;
  const std::string symbol = translation ? "p" : "gamma2";
  throw UsageError(name, name + " = " + FormatOptionValue(value) + ": " +
                             (physical ? "gives " + symbol + " = " + FormatOptionValue(lambda) + "; " : "") +
                             "the load range must satisfy |" + symbol + "| <= " + FormatOptionValue(kLargestLoad) +
                             " (beyond, K_T = K_b + lambda G is not "
                             "representable in double precision, docs/model.md 3)");
}

// The option's effective value in a message: as given or defaulted, else
// (a default derived from other options) the value the reader set.
std::string ValueText(const po::variables_map& values, const std::string& name, const std::string& effective) {
  const std::string given = OptionValueText(values, name);
  return given.empty() ? effective : given;
}

// continuation.* into the builder, each default from TraceOptionTable() (the
// registered one) or derived from the load range.
void ReadBuilderOptions(const po::variables_map& values, double range, int mode_count,
                        BifurcationDiagramBuilder::Options* builder) {
  PseudoArclength::Options& c = builder->continuation;
  c.ds_max = OptionOr<double>(values, "continuation.ds_max", range / kStepsPerRangeMax);
  // A given first step is checked against ds_min and ds_max (PseudoArclength::Options::kDsInitialRule);
  // the derived one is clipped to ds_max.
  const std::optional<double> ds = GivenOption<double>(values, "continuation.ds");
  c.ds_initial = ds ? *ds : std::min(range / kStepsPerRangeInitial, c.ds_max);
  c.ds_min = values["continuation.ds_min"].as<double>();
  c.max_points = values["continuation.max_points"].as<int>();
  c.max_steps =
      OptionOr<int>(values, "continuation.max_steps",
                    static_cast<int>(std::min<long long>(static_cast<long long>(kStepsPerPoint) * c.max_points,
                                                         std::numeric_limits<int>::max())));
  c.eigenvalue_count = mode_count;
  c.newton.residual_tolerance = values["continuation.residual_tol"].as<double>();
  c.newton.max_iterations = values["continuation.max_iterations"].as<int>();
  c.newton.line_search = values["continuation.line_search"].as<bool>();
  builder->location.tolerance = values["continuation.tol"].as<double>();
  builder->max_depth = values["continuation.depth"].as<int>();
  // --depth is the command line's: it wins over the scene's continuation.depth
  // (the command refuses the two spellings together on the command line).
  if (const auto depth = GivenOption<int>(values, "depth")) builder->max_depth = *depth;
  builder->mirror_symmetric_halves = values["continuation.mirror"].as<bool>();
  builder->switch_amplitude = values["continuation.switch_amplitude"].as<double>();
}

// The builder's own IsValid checks every rule; its failing field names the
// option (TraceOptionTable()'s `field`), so the message speaks of the option.
void CheckBuilderOptions(const po::variables_map& values, const BifurcationDiagramBuilder::Options& builder) {
  std::string error, field;
  if (builder.IsValid(&error, &field)) return;
  const OptionSpec* spec = FindOptionOfField(TraceOptionTable(), field);
  if (spec == nullptr) throw UsageError(error);
  const PseudoArclength::Options& c = builder.continuation;
  if (spec->name == "continuation.depth" && GivenOption<int>(values, "depth")) {
    throw UsageError("depth", "--depth = " + std::to_string(builder.max_depth) + ": " + spec->rule);
  }
  const bool initial = field == "continuation.ds_initial";
  const bool defaulted_step = (initial && !GivenOption<double>(values, "continuation.ds") &&
                               !GivenOption<double>(values, "continuation.ds_max")) ||
                              (field == "continuation.ds_max" && !GivenOption<double>(values, "continuation.ds_max"));
  if (defaulted_step && GivenOption<double>(values, "continuation.ds_min")) {
    // The step's default derives from the load range; the option the user set is ds_min.
    throw UsageError("continuation.ds_min",
                     "continuation.ds_min = " + OptionValueText(values, "continuation.ds_min") +
                         ": must be <= " + spec->name + " = " + FormatOptionValue(initial ? c.ds_initial : c.ds_max) +
                         " (its default, (to - from) / " +
                         FormatOptionValue(initial ? kStepsPerRangeInitial : kStepsPerRangeMax) + ")");
  }
  std::string effective;
  if (field == "continuation.ds_initial") effective = FormatOptionValue(c.ds_initial);
  if (field == "continuation.ds_max") effective = FormatOptionValue(c.ds_max);
  std::string rule_value;
  if (field == "continuation.max_steps") {
    effective = std::to_string(c.max_steps);
    rule_value = " = " + std::to_string(c.max_points);
  }
  throw UsageError(spec->name, RuleMessage(*spec, ValueText(values, spec->name, effective)) + rule_value);
}

// continuation.parameter: the scene's own load unless given; A and Omega need a physical plate.
void ReadLoadParameter(const po::variables_map& values, const Scene& scene, TraceSettings* settings) {
  if (scene.kind == SceneKind::kRest) {
    throw UsageError("scene.kind", "scene.kind = rest: has no load to continue in; use translation or rotation");
  }
  const bool translation = scene.kind == SceneKind::kTranslation;
  settings->parameter = translation ? LoadParameter::kP : LoadParameter::kGamma2;
  if (const auto name = GivenOption<std::string>(values, "continuation.parameter")) {
    if (!FromString(*name, &settings->parameter)) {
      throw UsageError("continuation.parameter",
                       "continuation.parameter = " + *name + ": must be one of p, A, gamma2, Omega");
    }
    const bool fits =
        translation ? (settings->parameter == LoadParameter::kP || settings->parameter == LoadParameter::kA)
                    : (settings->parameter == LoadParameter::kGamma2 || settings->parameter == LoadParameter::kOmega);
    if (!fits) {
      throw UsageError("continuation.parameter", "continuation.parameter = " + *name + ": a " + ToString(scene.kind) +
                                                     " scene continues in " +
                                                     (translation ? "p or A" : "gamma2 or Omega"));
    }
  }
  if (IsPhysical(settings->parameter) && !scene.has_physical_plate) {
    throw UsageError("continuation.parameter",
                     "continuation.parameter = " + ToString(settings->parameter) +
                         ": needs a physical plate (plate.a, plate.b, plate.h, plate.E, plate.rho)");
  }
}

// continuation.from: finite, >= 0 for gamma2 and Omega, representable as a load.
void ReadRangeStart(const po::variables_map& values, const Scene& scene, TraceSettings* settings) {
  settings->from = values["continuation.from"].as<double>();
  if (!std::isfinite(settings->from))
    throw UsageError("continuation.from",
                     "continuation.from = " + FormatOptionValue(settings->from) + ": must be finite");
  if (settings->parameter == LoadParameter::kOmega && settings->from < 0.0) {
    throw UsageError("continuation.from", "continuation.from = " + FormatOptionValue(settings->from) +
                                              ": Omega ranges must be >= 0 (the sense of spin does not matter)");
  }
  if (settings->parameter == LoadParameter::kGamma2 && settings->from < 0.0) {
    throw UsageError("continuation.from", "continuation.from = " + FormatOptionValue(settings->from) +
                                              ": gamma2 = Omega^2 a^4 rho h / D must be >= 0");
  }
  settings->lambda_from = ToLambda(scene, settings->parameter, settings->from);
  CheckRangeEndRepresentable("continuation.from", settings->from, settings->lambda_from,
                             IsPhysical(settings->parameter), settings->parameter);
}

// continuation.to: given (finite, representable), else from the first
// critical load; the range must not be empty.
void ReadRangeEnd(const po::variables_map& values, const Scene& scene, double first_critical_load,
                  TraceSettings* settings) {
  if (const auto to = GivenOption<double>(values, "continuation.to")) {
    settings->to = *to;
    if (!std::isfinite(settings->to))
      throw UsageError("continuation.to", "continuation.to = " + FormatOptionValue(settings->to) + ": must be finite");
    settings->lambda_to = ToLambda(scene, settings->parameter, settings->to);
    CheckRangeEndRepresentable("continuation.to", settings->to, settings->lambda_to, IsPhysical(settings->parameter),
                               settings->parameter);
  } else {
    settings->to_defaulted = true;
    settings->lambda_to = std::isfinite(first_critical_load) ? kRangeOverFirstCriticalLoad * first_critical_load
                                                             : kLambdaToWithoutCriticalLoad;
    settings->to = IsPhysical(settings->parameter) ? scene.PhysicalLoad(settings->lambda_to) : settings->lambda_to;
  }
  if (!(settings->lambda_to > settings->lambda_from)) {
    throw UsageError("continuation.to",
                     "continuation.to = " + FormatOptionValue(settings->to) +
                         ": the load range is empty; continuation.to must exceed continuation.from = " +
                         FormatOptionValue(settings->from));
  }
}

// output.observable and output.grid.
void ReadOutputOptions(const po::variables_map& values, const Scene& scene, TraceSettings* settings) {
  settings->shape_grid = DefaultShapeGrid(scene.model.aspect_ratio);
  settings->observable = values["output.observable"].as<std::string>();
  PlateObservable observable;
  if (!FromString(settings->observable, &observable)) {
    throw UsageError("output.observable", "output.observable = " + settings->observable +
                                              ": must be one of tip, corner, max_abs_w, l2_norm, mode_amplitude");
  }
  if (const auto grid = GivenOption<std::string>(values, "output.grid")) {
    std::string error;
    if (!ParseShapeGrid(*grid, &settings->shape_grid, &error)) throw UsageError("output.grid", error);
  }
}

// True for an option of the trace table marked as reading the range's end
// (OptionSpec::needs_range_end); false for every other name.
bool NeedsRangeEnd(const std::string& option) {
  for (const OptionSpec& spec : TraceOptionTable()) {
    if (spec.name == option) return spec.needs_range_end;
  }
  return false;
}

}  // namespace

void AddTraceOptions(po::options_description* description) { AddOptionTable(TraceOptionTable(), description); }

TraceSettings TraceSettingsFromOptions(const po::variables_map& values, const Scene& scene, int mode_count,
                                       double first_critical_load) {
  TraceSettings settings;
  ReadLoadParameter(values, scene, &settings);
  ReadRangeStart(values, scene, &settings);
  ReadRangeEnd(values, scene, first_critical_load, &settings);
  settings.lambda_start = std::min(std::max(scene.load, settings.lambda_from), settings.lambda_to);
  ReadUserLoads(
      values, [&](double value) { return ToLambda(scene, settings.parameter, value); }, &settings);
  ReadOutputOptions(values, scene, &settings);
  settings.frequency_count = mode_count;
  settings.builder.continuation.parameter_min = settings.lambda_from;
  settings.builder.continuation.parameter_max = settings.lambda_to;
  ReadBuilderOptions(values, settings.lambda_to - settings.lambda_from, mode_count, &settings.builder);
  CheckBuilderOptions(values, settings.builder);
  return settings;
}

void CheckTraceOptionsBeforeTheWork(const po::variables_map& values, const Scene& scene, int mode_count) {
  // Without continuation.to the range's end comes from the first critical
  // load (not known yet): checked with a provisional end, the rules of the
  // options the table marks as reading it (OptionSpec::needs_range_end: the
  // end itself, continuation.at inside the range, the step sizes derived from
  // it) wait for TraceSettingsFromOptions.
  const bool end_given = GivenOption<double>(values, "continuation.to").has_value();
  try {
    (void)TraceSettingsFromOptions(values, scene, mode_count, std::nan(""));
  } catch (const UsageError& error) {
    if (end_given || !NeedsRangeEnd(error.option())) throw;
  }
}

}  // namespace platebif
