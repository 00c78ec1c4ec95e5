#include "cli/modes_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/json_writer.h"
#include "io/report_format.h"
#include "output/scene_json.h"
#include "studies/plate_root_layer.h"
#include "studies/root_layer_series.h"

namespace platebif {
namespace {

std::optional<double> Finite(double value) {
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

// The relative error of a derived quantity: varpi = sqrt(varpi^2) carries
// half the relative error of varpi^2.
RefinementError Scaled(RefinementError error, double factor) {
  if (error.Certified()) error.relative_error *= factor;
  return error;
}

std::string EstimateText(const RefinementError& error) {
  return error.Certified() ? Printf("%.1e", error.relative_error) : std::string("not certified");
}

// Reasons of the values that carry no certified estimate, once each.
void WriteUncertifiedReasons(const std::vector<EstimatedValue>& values, const char* what, std::ostream& out) {
  std::vector<std::string> reasons;
  for (size_t k = 0; k < values.size(); ++k) {
    if (values[k].error.Certified()) continue;
    const std::string line = Printf("  %s %zu: not certified: ", what, k + 1) + values[k].error.reason + "\n";
    reasons.push_back(line);
  }
  for (const std::string& reason : reasons) out << reason;
}

const RefinementError& ErrorOf(const std::vector<EstimatedValue>& values, size_t index) {
  static const RefinementError kNone = [] {
    RefinementError none;
    none.reason = "no estimate";
    return none;
  }();
  return index < values.size() ? values[index].error : kNone;
}

// One line per mode: "     1  1st bending  (nodal lines: 0 across, 0 along)"; nothing when not characterized.
void WriteCharacterTable(const std::string& what, const std::vector<ModeCharacter>& characters, std::ostream& out) {
  if (characters.empty()) return;
  out << "character of the " << what << " (nodal lines: sign changes along the free edge eta = 0 and the tip):\n";
  int index = 1;
  for (const ModeCharacter& character : characters) {
    out << Printf("  %4d  %-28s  %d across, %d along\n", index++, character.Name().c_str(), character.nodal_across,
                  character.nodal_along);
  }
}

void WriteCharacterJson(const std::vector<ModeCharacter>& characters, int k, JsonWriter* json) {
  if (k < 0 || k >= static_cast<int>(characters.size())) return;
  json->Key("character");
  json->BeginObject();
  json->Field("name", characters[k].Name());
  json->Field("nodal_across", characters[k].nodal_across);
  json->Field("nodal_along", characters[k].nodal_along);
  json->EndObject();
}

void WriteFrequencyTable(const ModesReport& report, std::ostream& out) {
  const Scene& scene = report.setup.scene;
  if (scene.kind == SceneKind::kRest) {
    out << "natural frequencies at rest (K_b phi = varpi^2 M phi):\n";
  } else {
    out << "natural frequencies of the trivial state at " << scene.LoadName() << " = " << Printf("%.10g", scene.load)
        << " (K_T phi = varpi^2 M phi, K_T = K_b + " << scene.LoadName() << " G):\n";
  }
  out << Printf("  %4s  %20s  %20s  %14s  %9s  %s\n", "mode", "varpi^2", "varpi", "f [Hz]", "rel.error", "symmetry");
  for (size_t index = 0; index < report.modes.frequencies.size(); ++index) {
    const NaturalFrequency& frequency = report.modes.frequencies[index];
    const RefinementError& error = ErrorOf(report.estimate.frequencies, index);
    const std::optional<double> varpi = frequency.Varpi();
    const std::optional<double> hz = varpi ? Finite(scene.FrequencyHz(*varpi)) : std::nullopt;
    const RefinementError root_error = Scaled(error, 0.5);
    out << Printf(
        "  %4zu  %20s  %20s  %14s  %9s  %s%s\n", index + 1, FormatEstimated(frequency.varpi_squared, error).c_str(),
        varpi ? FormatEstimated(*varpi, root_error).c_str() : "-", hz ? FormatEstimated(*hz, root_error).c_str() : "-",
        EstimateText(error).c_str(), ToString(frequency.symmetry).c_str(), frequency.Unstable() ? "  unstable" : "");
  }
  WriteUncertifiedReasons(report.estimate.frequencies, "frequency", out);
  if (static_cast<int>(report.modes.frequencies.size()) < report.setup.mode_count) {
    out << "  (modes.count = " << report.setup.mode_count << ", but the basis has only n = " << report.basis_size
        << " functions)\n";
  }
}

void WriteCriticalLoadTable(const ModesReport& report, std::ostream& out) {
  const Scene& scene = report.setup.scene;
  out << "critical loads of the trivial branch ((K_b + lambda G) v = 0)";
  const std::string note = CriticalLoadNote(report);
  if (!note.empty()) {
    out << ": " << note << "\n";
    return;
  }
  out << ":\n";
  const std::string physical_header = scene.PhysicalLoadName() + " [" + scene.PhysicalLoadUnit() + "]";
  out << Printf("  %4s  %20s  %20s  %9s  %s\n", "mode", scene.LoadName().c_str(), physical_header.c_str(), "rel.error",
                "symmetry");
  const std::optional<double> estimate = scene.OneModeCriticalLoad();
  for (size_t index = 0; index < report.modes.critical_loads.size(); ++index) {
    const CriticalLoad& critical = report.modes.critical_loads[index];
    const RefinementError& error = ErrorOf(report.estimate.critical_loads, index);
    std::string estimate_text;
    if (index == 0 && estimate) {
      estimate_text = Printf("  (one-mode estimate, docs/model.md 4: %s = %.10g)", scene.LoadName().c_str(), *estimate);
    }
    const std::optional<double> physical = Finite(scene.PhysicalLoad(critical.load));
    // The physical load is the dimensionless one times a constant of the plate:
    // it carries the same relative error (docs/model.md 3).
    out << Printf("  %4zu  %20s  %20s  %9s  %s%s\n", index + 1, FormatEstimated(critical.load, error).c_str(),
                  physical ? FormatEstimated(*physical, error).c_str() : "-", EstimateText(error).c_str(),
                  ToString(critical.symmetry).c_str(), estimate_text.c_str());
  }
  WriteUncertifiedReasons(report.estimate.critical_loads, "critical load", out);
}

void WriteEstimateJson(const EstimatedModes& estimate, JsonWriter* json) {
  json->Key("accuracy");
  json->BeginObject();
  json->Field("status", ToString(estimate.status));
  json->Field("tolerance",
              std::isfinite(estimate.tolerance) ? std::optional<double>(estimate.tolerance) : std::nullopt);
  const double worst = estimate.WorstError();
  json->Field("worst_error_estimate", std::isfinite(worst) ? std::optional<double>(worst) : std::nullopt);
  json->Field("family", estimate.family);
  json->Field("solves", estimate.solves);
  json->Field("seconds", estimate.seconds);
  json->EndObject();
}

void WriteFrequenciesJson(const ModesReport& report, JsonWriter* json) {
  json->Key("frequencies");
  json->BeginArray();
  int index = 1;
  for (const NaturalFrequency& frequency : report.modes.frequencies) {
    json->BeginObject();
    const int position = index++;
    const RefinementError& error = ErrorOf(report.estimate.frequencies, position - 1);
    // No digits without an estimate: the value fields are null and the
    // discretization's number is kept only under a name that says so.
    const std::optional<double> varpi = error.Certified() ? frequency.Varpi() : std::nullopt;
    json->Field("index", position);
    json->Field("varpi2", Certain(frequency.varpi_squared, error));
    json->Field("varpi", varpi);
    json->Field("hz", varpi ? Finite(report.setup.scene.FrequencyHz(*varpi)) : std::nullopt);
    json->Field("uncertified_value", Uncertain(frequency.varpi_squared, error));
    json->Field("symmetry", ToString(frequency.symmetry));
    json->Field("unstable", frequency.Unstable());
    WriteErrorJson(error, json);
    WriteCharacterJson(report.frequency_characters, position - 1, json);
    json->EndObject();
  }
  json->EndArray();
}

void WriteCriticalLoadsJson(const ModesReport& report, JsonWriter* json) {
  json->Key("critical_loads");
  json->BeginArray();
  int index = 1;
  for (const CriticalLoad& critical : report.modes.critical_loads) {
    json->BeginObject();
    const int position = index++;
    const RefinementError& error = ErrorOf(report.estimate.critical_loads, position - 1);
    json->Field("index", position);
    json->Field("lambda", Certain(critical.load, error));
    json->Field("physical", error.Certified() ? Finite(report.setup.scene.PhysicalLoad(critical.load)) : std::nullopt);
    json->Field("uncertified_value", Uncertain(critical.load, error));
    json->Field("symmetry", ToString(critical.symmetry));
    WriteErrorJson(error, json);
    WriteCharacterJson(report.critical_characters, position - 1, json);
    json->EndObject();
  }
  json->EndArray();
  const std::string note = CriticalLoadNote(report);
  json->Key("critical_loads_note");
  if (note.empty())
    json->Null();
  else
    json->String(note);
  json->Field("one_mode_critical_load", report.setup.scene.OneModeCriticalLoad());
}

}  // namespace

std::optional<double> Certain(double value, const RefinementError& error) {
  return error.Certified() ? Finite(value) : std::nullopt;
}

std::optional<double> Uncertain(double value, const RefinementError& error) {
  return error.Certified() ? std::nullopt : Finite(value);
}

void WriteErrorJson(const RefinementError& error, JsonWriter* json) {
  json->Field("error_estimate", error.Certified() ? std::optional<double>(error.relative_error) : std::nullopt);
  json->Field("certified", error.Certified());
  if (error.Certified()) {
    json->Field("error_method", error.method);
  } else {
    json->Field("error_reason", error.reason);
  }
}

std::string FormatEstimated(double value, const RefinementError& error, double error_scale) {
  if (!error.Certified()) return "not certified";
  if (!std::isfinite(value)) return "-";
  if (value == 0.0) return "0";
  const double relative = std::max(error.relative_error * error_scale, 1e-16);
  // Digits down to the place of the absolute error, plus one guard digit.
  const int digits = std::clamp(static_cast<int>(std::floor(-std::log10(relative))) + 2, 2, 13);
  return Printf("%.*g", digits, value);
}

std::string CriticalLoadNote(const ModesReport& report) {
  if (!report.modes.critical_loads.empty()) return "";
  const Scene& scene = report.setup.scene;
  if (scene.kind == SceneKind::kRest) return "none: a rest scene carries no load";
  if (scene.kind == SceneKind::kRotation) {
    const double r = scene.model.hub_radius_ratio;
    // Only r >= 0 is proven to stiffen (studies/root_layer_series.h); for
    // r < 0 the model has a critical speed and an empty list is the basis's.
    if (RotationStiffensEveryMode(r)) {
      return "none: no positive gamma2 destabilizes the trivial state; the rotation stiffens every mode (r = " +
             Printf("%.10g", r) + " >= 0: G is positive definite, docs/model.md 6)";
    }
    const int needed = RootLayerResolvingSize(r);
    const bool strip = report.setup.plate_model == PlateModelKind::kStrip;
    const bool explicit_sizes = report.estimate.status == EstimatedModes::Status::kExplicit;
    std::string remedy;
    if (!strip && !explicit_sizes && HasPlateRootLayer(report.setup)) {
      // The refinement already ran the plate's graded root-layer runs (studies/plate_root_layer.h).
      remedy = "not resolved at this radius: " + report.estimate.message;
    } else if (needed > kRootLayerLargestSize && strip) {
      remedy = "resolving it needs ritz.nx of about 4 / sqrt(|r|) = " + std::to_string(needed) +
               ", beyond the largest " + std::to_string(kRootLayerLargestSize);
    } else if (explicit_sizes && strip) {
      // --tol helps only where the strip's root layer series resolves the layer.
      const bool tolerance_helps = RootLayerSeriesFor(report.setup).has_value();
      remedy = std::string(tolerance_helps ? "use --tol, or " : "") + "ritz.nx >= " + std::to_string(needed) +
               " (4 / sqrt(|r|))";
    } else if (explicit_sizes) {
      remedy = "use --tol, or give no ritz sizes (the refinement then adds runs graded towards the root)";
    } else {
      remedy = "the refinement did not resolve it (" + report.estimate.Describe() + ")";
    }
    return "none found in this basis (" + report.setup.ritz.Describe() +
           "), which does not resolve the root boundary layer of width ~|r|; the model has a critical speed for "
           "every r < 0 (r = " +
           Printf("%.10g", r) + ", gamma2 ~ 2 / r^2, docs/model.md 6): " + remedy;
  }
  return "none: no positive " + scene.LoadName() + " destabilizes the trivial state in this basis";
}

void WriteModesText(const ModesReport& report, std::ostream& out) {
  out << report.setup.scene.Describe() << "model: " << DescribeModel(report.setup.plate_model) << "\n"
      << "ritz: " << report.setup.ritz.Describe() << "\n";
  if (report.estimate.status != EstimatedModes::Status::kFailed) {
    out << "accuracy: " << report.estimate.Describe() << "\n";
  }
  out << "\n";
  WriteFrequencyTable(report, out);
  WriteCharacterTable("vibration modes", report.frequency_characters, out);
  out << "\n";
  WriteCriticalLoadTable(report, out);
  WriteCharacterTable("buckling modes", report.critical_characters, out);
}

void WriteModesJson(const ModesReport& report, std::ostream& out) {
  JsonWriter json(&out);
  json.BeginObject();
  json.Field("schema", kJsonSchema);
  json.Field("command", "modes");
  WriteSceneJson(report.setup.scene, &json);
  WriteDiscretizationJson(report.setup.plate_model, report.setup.ritz, report.basis_size, &json);
  WriteEstimateJson(report.estimate, &json);
  WriteFrequenciesJson(report, &json);
  WriteCriticalLoadsJson(report, &json);
  json.EndObject();
}

}  // namespace platebif
