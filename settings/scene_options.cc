#include "settings/scene_options.h"

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "io/edit_distance.h"
#include "io/report_format.h"
#include "io/usage_error.h"
#include "problems/plate_model.h"
#include "settings/option_registration.h"
#include "settings/option_table.h"
#include "settings/option_values.h"

namespace platebif {
namespace {

namespace po = boost::program_options;

// The five options that together make a physical plate.
std::vector<std::string> PhysicalPlateOptions() { return {"plate.a", "plate.b", "plate.h", "plate.E", "plate.rho"}; }

[[noreturn]] void Fail(const std::string& name, const std::string& value, const std::string& rule) {
  throw UsageError(name, name + " = " + (value.empty() ? "''" : value) + ": " + rule);
}

// "must be one of rest, translation, rotation", with the nearest name when
// `value` looks like a typo of one ("translaton", "Rotation").
std::string OneOf(const std::string& value, const std::vector<std::string>& names) {
  std::string rule = "must be one of ";
  for (std::size_t i = 0; i < names.size(); ++i) rule += (i > 0 ? ", " : "") + names[i];
  const std::vector<std::string> nearest = NearestCandidates(value, names, TypoThreshold(value));
  if (!nearest.empty()) rule += "; did you mean " + QuotedAlternatives(nearest) + "?";
  return rule;
}

SceneKind ParseSceneKind(const po::variables_map& values) {
  const std::string name = values["scene.kind"].as<std::string>();
  SceneKind kind = SceneKind::kRest;
  if (!FromString(name, &kind)) Fail("scene.kind", name, OneOf(name, {"rest", "translation", "rotation"}));
  return kind;
}

// The motion options a scene kind takes, and how to say so in a message.
std::vector<std::string> MotionOptionsOf(SceneKind kind) {
  switch (kind) {
    case SceneKind::kTranslation: return {"motion.p", "motion.A"};
    case SceneKind::kRotation: return {"motion.r", "motion.R", "motion.gamma2", "motion.Omega"};
    case SceneKind::kRest: return {};
  }
  return {};
}

std::string MotionOptionsSentence(SceneKind kind) {
  switch (kind) {
    case SceneKind::kTranslation: return "scene.kind = translation takes motion.p or motion.A";
    case SceneKind::kRotation:
      return "scene.kind = rotation takes motion.r or motion.R, and motion.gamma2 or motion.Omega";
    case SceneKind::kRest: return "scene.kind = rest takes no motion options";
  }
  return "";
}

void CheckMotionBelongsToKind(const po::variables_map& values, SceneKind kind) {
  const std::vector<std::string> allowed = MotionOptionsOf(kind);
  for (const char* name : {"motion.p", "motion.A", "motion.r", "motion.R", "motion.gamma2", "motion.Omega"}) {
    const std::optional<double> value = GivenOption<double>(values, name);
    bool belongs = false;
    for (const std::string& candidate : allowed) belongs = belongs || candidate == name;
    if (value && !belongs) {
      Fail(name, FormatOptionValue(*value),
           "not an option of a " + ToString(kind) + " scene (" + MotionOptionsSentence(kind) + ")");
    }
  }
}

void CheckNotBoth(const po::variables_map& values, const std::string& dimensionless, const std::string& physical) {
  const std::optional<double> first = GivenOption<double>(values, dimensionless);
  const std::optional<double> second = GivenOption<double>(values, physical);
  if (first && second) {
    Fail(dimensionless, FormatOptionValue(*first),
         "conflicts with " + physical + " = " + FormatOptionValue(*second) +
             "; give the dimensionless form or the physical one, not both");
  }
}

// True when a complete physical plate is given; throws if it is incomplete.
bool CheckPhysicalPlate(const po::variables_map& values) {
  std::optional<std::string> first_given, first_missing;
  for (const std::string& name : PhysicalPlateOptions()) {
    if (GivenOption<double>(values, name)) {
      if (!first_given) first_given = name;
    } else if (!first_missing) {
      first_missing = name;
    }
  }
  if (!first_given) return false;
  if (first_missing) {
    Fail(*first_given, FormatOptionValue(*GivenOption<double>(values, *first_given)),
         "a physical plate needs all of plate.a, plate.b, plate.h, plate.E and plate.rho; " + *first_missing +
             " is missing");
  }
  return true;
}

void CheckPhysicalMotionHasPlate(const po::variables_map& values, bool has_physical_plate) {
  if (has_physical_plate) return;
  const std::vector<std::pair<std::string, std::string>> physical_to_dimensionless = {
      {"motion.R", "motion.r"}, {"motion.A", "motion.p"}, {"motion.Omega", "motion.gamma2"}};
  for (const auto& [physical, dimensionless] : physical_to_dimensionless) {
    const std::optional<double> value = GivenOption<double>(values, physical);
    if (value) {
      Fail(physical, FormatOptionValue(*value),
           "a physical motion needs a physical plate (plate.a, plate.b, plate.h, plate.E, plate.rho); "
           "give " +
               dimensionless + " instead");
    }
  }
}

// c = b / a of a physical plate, named by the options the user gave (the
// range of plate.c, problems/plate_model.h).
void CheckAspectRatioOfPlate(const Scene& scene) {
  const double c = scene.model.aspect_ratio;
  if (c > kMinAspectRatio && c < kMaxAspectRatio) return;
  throw UsageError("plate.b",
                   "plate.a = " + FormatOptionValue(scene.length) + ", plate.b = " + FormatOptionValue(scene.width) +
                       ": gives c = b / a = " + FormatOptionValue(c) + "; the aspect ratio must satisfy " +
                       FormatShortest(kMinAspectRatio) + " < c < " + FormatShortest(kMaxAspectRatio) +
                       " (beyond, double precision cannot represent the plate's width terms, docs/model.md 3)");
}

// The dimensionless load, named by the option the user gave.
void CheckLoadRepresentable(const Scene& scene, const std::string& name, const std::string& value, bool physical,
                            const std::string& dimensionless_name) {
  const double load = scene.load;
  if (std::isfinite(load) && std::abs(load) <= kLargestLoad) return;
  // A physical load's p or gamma2 is a ratio of the plate's values too: name them.
  const std::string plate =
      " with plate.a = " + FormatOptionValue(scene.length) + ", plate.h = " + FormatOptionValue(scene.thickness) +
      ", plate.E = " + FormatOptionValue(scene.youngs_modulus) + ", plate.rho = " + FormatOptionValue(scene.density);
  Fail(name, value,
       (physical ? "gives " + dimensionless_name.substr(7) + " = " + FormatOptionValue(load) + plate + "; "
                 : std::string()) +
           "the dimensionless load must satisfy |" + dimensionless_name.substr(7) + "| <= 1e100 (beyond, K_T = K_b + " +
           dimensionless_name.substr(7) + " G is not representable in double precision)");
}

Scene BuildScene(const po::variables_map& values) {
  Scene scene;
  scene.kind = ParseSceneKind(values);
  CheckOptionValues(SceneOptionTable(), values);
  CheckMotionBelongsToKind(values, scene.kind);
  CheckNotBoth(values, "plate.c", "plate.b");
  CheckNotBoth(values, "motion.r", "motion.R");
  CheckNotBoth(values, "motion.p", "motion.A");
  CheckNotBoth(values, "motion.gamma2", "motion.Omega");
  scene.has_physical_plate = CheckPhysicalPlate(values);
  CheckPhysicalMotionHasPlate(values, scene.has_physical_plate);

  scene.model.kind = scene.kind;
  scene.model.poisson_ratio = values["plate.nu"].as<double>();
  if (scene.has_physical_plate) {
    scene.length = *GivenOption<double>(values, "plate.a");
    scene.width = *GivenOption<double>(values, "plate.b");
    scene.thickness = *GivenOption<double>(values, "plate.h");
    scene.youngs_modulus = *GivenOption<double>(values, "plate.E");
    scene.density = *GivenOption<double>(values, "plate.rho");
    scene.model.aspect_ratio = scene.width / scene.length;
    CheckAspectRatioOfPlate(scene);
    const double rigidity = scene.FlexuralRigidity();
    if (!(std::isfinite(rigidity) && rigidity > 0.0)) {
      throw UsageError("plate.h", "plate.E = " + FormatOptionValue(scene.youngs_modulus) +
                                      ", plate.h = " + FormatOptionValue(scene.thickness) +
                                      ": the flexural rigidity D = E h^3 / (12 (1 - nu^2)) = " +
                                      FormatOptionValue(rigidity) + " is not a positive double");
    }
  } else {
    scene.model.aspect_ratio = GivenOption<double>(values, "plate.c").value_or(scene.model.aspect_ratio);
  }

  if (scene.kind == SceneKind::kRotation) {
    if (const std::optional<double> radius = GivenOption<double>(values, "motion.R")) {
      scene.has_physical_hub = true;
      scene.hub_radius = *radius;
      scene.model.hub_radius_ratio = *radius / scene.length;
    } else {
      scene.model.hub_radius_ratio = GivenOption<double>(values, "motion.r").value_or(scene.model.hub_radius_ratio);
    }
    // The load functional is G[W] = G_0[W] + r G_1[W] (docs/model.md 3): r
    // beyond the load's bound overflows it as such a load would.
    const double r = scene.model.hub_radius_ratio;
    if (!(std::isfinite(r) && std::abs(r) <= kLargestLoad)) {
      const bool physical = scene.has_physical_hub;
      Fail(physical ? "motion.R" : "motion.r", FormatOptionValue(physical ? scene.hub_radius : r),
           (physical ? "gives r = R / a = " + FormatOptionValue(r) + "; " : std::string()) +
               "the hub radius ratio must satisfy |r| <= 1e100 (beyond, the load matrix G is not representable in "
               "double precision)");
    }
  }
  const std::string physical_name = scene.kind == SceneKind::kTranslation ? "motion.A" : "motion.Omega";
  const std::string dimensionless_name = scene.kind == SceneKind::kTranslation ? "motion.p" : "motion.gamma2";
  if (scene.kind != SceneKind::kRest) {
    const std::optional<double> physical = GivenOption<double>(values, physical_name);
    scene.load = physical ? scene.DimensionlessLoad(*physical)
                          : GivenOption<double>(values, dimensionless_name).value_or(scene.load);
    CheckLoadRepresentable(scene, physical ? physical_name : dimensionless_name,
                           physical ? FormatOptionValue(*physical) : FormatOptionValue(scene.load),
                           physical.has_value(), dimensionless_name);
    const double r = scene.model.hub_radius_ratio;
    if (scene.kind == SceneKind::kRotation && std::abs(scene.load) * (1.0 + std::abs(r)) > kLargestLoad) {
      const std::string load_name = physical ? physical_name : dimensionless_name;
      const std::string hub = scene.has_physical_hub ? "motion.R = " + FormatOptionValue(scene.hub_radius)
                                                     : "motion.r = " + FormatOptionValue(r);
      throw UsageError(load_name,
                       load_name + " = " + FormatOptionValue(physical ? *physical : scene.load) + ", " + hub +
                           ": gamma2 (1 + |r|) = " + FormatOptionValue(std::abs(scene.load) * (1.0 + std::abs(r))) +
                           " must be <= 1e100 (beyond, K_T = K_b + gamma2 G is not representable in "
                           "double precision)");
    }
  }
  // Reached only by extreme inputs (a ratio that overflows, say): the checks
  // above already cover every option on its own.
  std::string error;
  if (!scene.IsValid(&error)) throw UsageError("the scene is out of range: " + error);
  return scene;
}

// The paper's single assumed mode is a strip function (docs/model.md 4):
// ritz.basis = paper names the one-mode strip unless plate.model says otherwise.
PlateModelKind ParsePlateModel(const po::variables_map& values) {
  const bool paper = values["ritz.basis"].as<std::string>() == ToString(RitzBasisKind::kPaper);
  const std::string name =
      GivenOption<std::string>(values, "plate.model")
          .value_or(paper ? ToString(PlateModelKind::kStrip) : values["plate.model"].as<std::string>());
  if (name == "plate") return PlateModelKind::kPlate;
  if (name == "strip") return PlateModelKind::kStrip;
  Fail("plate.model", name, OneOf(name, {"plate", "strip"}));
  return PlateModelKind::kPlate;
}

// docs/model.md 3: the strip is W(xi) alone (one eta function), the plate
// needs at least the two lowest eta functions; ritz.ny = 1 never silently
// stands for the strip.
void CheckRitzMatchesModel(const po::variables_map& values, PlateModelKind model, const RitzSettings& ritz) {
  const std::optional<int> ny = GivenOption<int>(values, "ritz.ny");
  if (model == PlateModelKind::kStrip) {
    if (ny && !kStripEtaSizeRule.Holds(*ny)) {
      Fail("ritz.ny", std::to_string(*ny),
           "plate.model = strip has W independent of eta (" + kStripEtaSizeRule.Statement("ritz.ny") +
               "); leave ritz.ny out, or set plate.model = plate");
    }
    if (ritz.symmetry != ParitySubspace::kAll) {
      Fail("ritz.symmetry", ToString(ritz.symmetry), "plate.model = strip has no eta-parity: leave it at all");
    }
    return;
  }
  if (ritz.basis == RitzBasisKind::kPaper) {
    Fail("ritz.basis", "paper",
         "the paper's single assumed mode is W independent of eta: not with plate.model = plate");
  }
  // A size outside kRitzSizeRule is RitzSettings::IsValid's to refuse.
  if (ny && kRitzSizeRule.Holds(*ny) && !kPlateEtaSizeRule.Holds(*ny)) {
    Fail("ritz.ny", std::to_string(*ny),
         "plate.model = plate needs " + kPlateEtaSizeRule.Statement("ritz.ny") +
             " (the width's own functions); W independent of eta, the wide-plate limit, is plate.model = strip");
  }
}

// Before any allocation: a size beyond the budget is a usage error naming
// the options and the estimate (it would otherwise end in std::bad_alloc or
// swap for hours).
void CheckMemoryBudget(const RitzSettings& ritz) {
  const double estimate = DiscretizationMemoryEstimate(ritz), budget = DiscretizationMemoryBudget();
  if (estimate <= budget) return;
  char text[256];
  std::snprintf(text, sizeof(text),
                "ritz.nx = %d, ritz.ny = %d (%s): the direct solve would need about %.2g GB (18 n^2 doubles, "
                "docs/exit_codes.md), beyond the budget of %.2g GB; use fewer functions, or --tol",
                ritz.nx, ritz.ny, ToString(ritz.symmetry).c_str(), estimate / 1e9, budget / 1e9);
  throw UsageError("ritz.nx", text);
}

RitzSettings BuildRitzSettings(const po::variables_map& values, PlateModelKind model) {
  RitzSettings ritz;
  const std::string basis = values["ritz.basis"].as<std::string>();
  if (!FromString(basis, &ritz.basis))
    Fail("ritz.basis", basis, OneOf(basis, {"legendre", "paper", "graded", "enriched"}));
  ritz.degree = values["ritz.degree"].as<int>();
  ritz.grading = values["ritz.grading"].as<double>();
  const std::string symmetry = values["ritz.symmetry"].as<std::string>();
  if (!FromString(symmetry, &ritz.symmetry)) {
    Fail("ritz.symmetry", symmetry, OneOf(symmetry, {"all", "symmetric", "antisymmetric"}));
  }
  CheckRitzMatchesModel(values, model, ritz);
  // Placeholders until a tolerance chooses the sizes (SceneSetup::ritz_sizes_given).
  const int default_size = ritz.basis == RitzBasisKind::kPaper ? 1 : ritz.nx;
  ritz.nx = GivenOption<int>(values, "ritz.nx").value_or(default_size);
  ritz.ny = model == PlateModelKind::kStrip ? 1 : GivenOption<int>(values, "ritz.ny").value_or(ritz.nx);
  std::string error;
  // RitzSettings::IsValid names the option first ("ritz.nx = 0: ...").
  if (!ritz.IsValid(&error)) throw UsageError(error.substr(0, error.find(" = ")), error);
  return ritz;
}

}  // namespace

void AddSceneOptions(po::options_description* description) { AddOptionTable(SceneOptionTable(), description); }

SceneSetup SceneSetupFromOptions(const po::variables_map& values) {
  SceneSetup setup;
  setup.scene = BuildScene(values);
  setup.plate_model = ParsePlateModel(values);
  setup.ritz = BuildRitzSettings(values, setup.plate_model);
  setup.ritz_sizes_given = GivenOption<int>(values, "ritz.nx") || GivenOption<int>(values, "ritz.ny");
  setup.mode_count = values["modes.count"].as<int>();
  if (setup.mode_count > kMaxModeCount) {
    Fail("modes.count", std::to_string(setup.mode_count),
         "must be <= " + std::to_string(kMaxModeCount) + " (the commands report at most n, the basis size)");
  }
  CheckMemoryBudget(setup.ritz);
  return setup;
}

}  // namespace platebif
