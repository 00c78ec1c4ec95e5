#include "settings/option_table.h"

#include <stdexcept>
#include <string>

#include "continuation/eigenvalue_locus.h"
#include "io/report_format.h"
#include "problems/plate_model.h"
#include "settings/scene_file.h"
#include "settings/trace_settings.h"

namespace platebif {
namespace {

std::string Text(double value) { return FormatShortest(value); }
std::string Text(int value) { return std::to_string(value); }
std::string Text(bool value) { return value ? "true" : "false"; }

constexpr const char* kPlateCaption = "Plate (physical: all of a, b, h, E, rho; or dimensionless: c; nu in both)";
constexpr const char* kMotionCaption =
    "Motion (translation: A or p; rotation: R or r, and Omega or gamma2; rest: none)";
constexpr const char* kPositiveRule = "must be finite and > 0";

OptionSpec Positive(const char* name, const char* help) {
  return {name, OptionType::kReal, "", help, kPositiveRule, OptionCheck::kPositive, 0.0, 0.0, "", kPlateCaption};
}

OptionSpec FiniteMotion(const char* name, const char* help) {
  return {name, OptionType::kReal, "", help, "must be finite", OptionCheck::kFinite, 0.0, 0.0, "", kMotionCaption};
}

OptionTable MakeSceneOptionTable() {
  const SceneSetup defaults;
  const RitzSettings& ritz = defaults.ritz;
  const double nu = defaults.scene.model.poisson_ratio;
  OptionTable table = {
      {"scene.kind", OptionType::kWord, ToString(defaults.scene.kind),
       "steady overall motion of the hub (docs/model.md 1): rest | translation | rotation", "", OptionCheck::kNone, 0.0,
       0.0, "", "Scene"},
      Positive("plate.a", "length a [m], clamped root to free tip; finite, > 0"),
      Positive("plate.b", "width b [m]; finite, > 0; not with plate.c"),
      Positive("plate.h", "thickness h [m]; finite, > 0"),
      Positive("plate.E", "Young's modulus E [Pa]; finite, > 0"),
      Positive("plate.rho", "density rho [kg/m^3]; finite, > 0"),
      {"plate.nu", OptionType::kReal, Text(nu), "Poisson's ratio nu [-]; -1 < nu < 0.5", "must satisfy -1 < nu < 0.5",
       OptionCheck::kOpenRange, kMinPoissonRatio, kMaxPoissonRatio, "", kPlateCaption},
      {"plate.model", OptionType::kWord, ToString(defaults.plate_model),
       "what the deflection depends on (docs/model.md 3): plate (W(xi, eta), the plate of aspect ratio c) | "
       "strip (W(xi) alone: cylindrical bending, the wide-plate limit; c and nu drop out); ritz.basis = paper "
       "implies strip",
       "", OptionCheck::kNone, 0.0, 0.0, "", kPlateCaption},
      Positive("plate.c",
               "aspect ratio c = b / a [-]; finite, > 0; default 1 (plate.b / plate.a for a physical plate)"),
      FiniteMotion("motion.A",
                   "hub acceleration A [m/s^2] along +x, root to tip (translation; needs a physical plate); finite"),
      FiniteMotion("motion.p", "dimensionless acceleration p = rho h A a^3 / D [-] (translation); finite; default 0"),
      FiniteMotion("motion.R",
                   "signed hub radius R [m] (rotation; needs a physical plate): > 0 external, < 0 internal "
                   "cantilever; finite"),
      FiniteMotion("motion.r", "hub radius ratio r = R / a [-] (rotation); finite; default 0"),
      FiniteMotion("motion.Omega", "spin rate Omega [rad/s] (rotation; needs a physical plate); finite"),
      {"motion.gamma2", OptionType::kReal, "",
       "dimensionless spin gamma^2 = rho h Omega^2 a^4 / D [-] (rotation); finite, >= 0; default 0",
       "must be finite and >= 0 (gamma^2 = rho h Omega^2 a^4 / D)", OptionCheck::kNonNegative, 0.0, 0.0, "",
       kMotionCaption},
      {"ritz.basis", OptionType::kWord, ToString(ritz.basis),
       "xi family: legendre (clamped-free integrated Legendre polynomials) | paper (the single "
       "assumed mode xi^4 - 4 xi^3 + 6 xi^2 of docs/model.md 4) | graded (splines graded towards the "
       "clamped-free corners, docs/graded_basis.md) | enriched (legendre plus the Williams corner "
       "functions of the clamped-free corners, nx, ny <= 14; the fast route to p_c, docs/graded_basis.md)",
       "", OptionCheck::kNone, 0.0, 0.0, "", "Ritz discretization"},
      // ritz.nx, ritz.ny, ritz.degree, ritz.grading: RitzSettings::IsValid
      // states their rules in option names (problems/plate_basis.h).
      {"ritz.nx", OptionType::kInteger, "",
       "functions along xi (root to tip), 1 to 200 (must be 1 for paper); default: chosen from --tol", "",
       OptionCheck::kNone, 0.0, 0.0, "", "Ritz discretization"},
      {"ritz.ny", OptionType::kInteger, "",
       "functions along eta before the symmetry selection, 2 to 200 for a plate (1 for the strip); "
       "default: chosen from --tol (ritz.nx when only ritz.nx is given)",
       "", OptionCheck::kNone, 0.0, 0.0, "", "Ritz discretization"},
      {"ritz.symmetry", OptionType::kWord, ToString(ritz.symmetry),
       "eta-parity subspace: all | symmetric | antisymmetric (needs ritz.ny >= 2)", "", OptionCheck::kNone, 0.0, 0.0,
       "", "Ritz discretization"},
      {"ritz.degree", OptionType::kInteger, Text(ritz.degree),
       "graded basis: spline degree, 2 to 20; 0 is the default (8)", "", OptionCheck::kNone, 0.0, 0.0, "",
       "Ritz discretization"},
      {"ritz.grading", OptionType::kReal, Text(ritz.grading),
       "graded basis: length ratio of neighbouring spans towards the corners, 0 < ratio < 1; 0 is the "
       "default (0.6)",
       "", OptionCheck::kNone, 0.0, 0.0, "", "Ritz discretization"},
      {"modes.count", OptionType::kInteger, Text(defaults.mode_count),
       "how many natural frequencies and critical loads to report; >= 1 (at most the basis size)",
       "must be an integer >= 1", OptionCheck::kAtLeast, 1.0, 0.0, "", "Modes"},
  };
  return table;
}

OptionSpec Continuation(const char* name, OptionType type, const std::string& default_text, const char* help,
                        const char* rule, const char* field) {
  return {name, type, default_text, help, rule, OptionCheck::kNone, 0.0, 0.0, field, ""};
}

OptionTable MakeTraceOptionTable() {
  const TraceSettings defaults;
  const BifurcationDiagramBuilder::Options& builder = defaults.builder;
  const PseudoArclength::Options& steps = builder.continuation;
  const KinsolNewton::Options& newton = steps.newton;
  constexpr OptionType kReal = OptionType::kReal, kInteger = OptionType::kInteger, kFlag = OptionType::kFlag,
                       kWord = OptionType::kWord;
  return {
      Continuation("continuation.parameter", kWord, "",
                   "load to continue in: p | A [m/s^2] (translation), gamma2 | Omega [rad/s] (rotation); "
                   "default p or gamma2",
                   "", ""),
      Continuation("continuation.from", kReal, Text(defaults.from),
                   "start of the load range, in continuation.parameter's units", "", ""),
      Continuation("continuation.to", kReal, "",
                   "end of the load range, in continuation.parameter's units; default: twice the first critical "
                   "load of the trivial branch (direct eigen solve), or lambda = 100 if it has none",
                   "", ""),
      Continuation("continuation.tol", kReal, Text(builder.location.tolerance),
                   "relative location tolerance of special points in lambda, 1e-14 <= tol <= 1e-2",
                   "must satisfy 1e-14 <= tol <= 1e-2", "location.tolerance"),
      Continuation("continuation.ds", kReal, "",
                   "first arclength step in (W/h, lambda); default (lambda_to - lambda_from) / 50",
                   "must be >= continuation.ds_min", "continuation.ds_initial"),
      Continuation("continuation.ds_min", kReal, Text(steps.ds_min),
                   "smallest step; a corrector failing at it ends the branch", kPositiveRule, "continuation.ds_min"),
      Continuation("continuation.ds_max", kReal, "", "largest step; default (lambda_to - lambda_from) / 20",
                   "must be finite and >= continuation.ds_min", "continuation.ds_max"),
      Continuation("continuation.max_points", kInteger, Text(steps.max_points),
                   "accepted points per branch and direction, >= 2", "must be >= 2", "continuation.max_points"),
      Continuation("continuation.max_steps", kInteger, "",
                   "steps tried (accepted and rejected) per branch and direction, >= continuation.max_points: "
                   "a hard bound on the work of one branch; default 20 x continuation.max_points",
                   "must be >= continuation.max_points", "continuation.max_steps"),
      Continuation("continuation.residual_tol", kReal, Text(newton.residual_tolerance),
                   "corrector convergence: max-norm of the residual dPiBar/dq, > 0", kPositiveRule,
                   "continuation.newton.residual_tolerance"),
      Continuation("continuation.max_iterations", kInteger, Text(newton.max_iterations),
                   "corrector Newton iterations per step, >= 1", "must be >= 1", "continuation.newton.max_iterations"),
      Continuation("continuation.line_search", kFlag, Text(newton.line_search),
                   "globalize the corrector with KINSOL's line search (true | false)", "", ""),
      Continuation("continuation.depth", kInteger, Text(builder.max_depth),
                   "pitchfork generations to switch onto: 0 trivial branch only, 1 its pitchforks, 2 also secondary "
                   "ones",
                   "must be >= 0", "max_depth"),
      Continuation("depth", kInteger, "", "same as continuation.depth (the command line's short form)", "must be >= 0",
                   ""),
      Continuation("continuation.mirror", kFlag, Text(builder.mirror_symmetric_halves),
                   "produce the second half of a symmetric pitchfork as the verified mirror image (true | false)", "",
                   ""),
      Continuation("continuation.switch_amplitude", kReal, Text(builder.switch_amplitude),
                   "size of the first step onto a bifurcating branch (unit null vector), 0 < value <= 1",
                   "must be > 0 and <= 1 (|eps| = 1 deflects the plate by about its thickness)", "switch_amplitude"),
      Continuation("continuation.at", kWord, "",
                   "loads at which the state of every branch that crosses them is solved exactly (AUTO's UZ "
                   "points), in continuation.parameter's units, comma separated: 'v1, v2, ...'; default none",
                   "", ""),
      Continuation("output.dir", kWord, "", "directory for the diagram files (also --out)", "", ""),
      Continuation("output.grid", kWord, "",
                   "shape files' grid 'NX, NY' (points along xi and eta, 2..1001); default 41 along xi and "
                   "1 + 40 c (5..161) along eta",
                   "", ""),
      Continuation("output.observable", kWord, defaults.observable,
                   "the diagram's ordinate (every branch CSV has them all): tip (W at the middle of the free edge), "
                   "corner (W at the free corner: every branch, either parity), max_abs_w, l2_norm, mode_amplitude "
                   "(of the first critical mode)",
                   "", ""),
  };
}

OptionTable MakeLocusOptionTable() {
  const EigenvalueLocus::Options defaults;
  return {
      {"locus.mode", OptionType::kInteger, Text(defaults.mode), "which positive critical load k to follow, >= 1",
       "must be >= 1", OptionCheck::kNone, 0.0, 0.0, "mode", ""},
      {"locus.tol", OptionType::kReal, Text(defaults.tolerance),
       "relative location tolerance of locus events in the varied parameter", "must satisfy 1e-14 <= tol <= 1e-2",
       OptionCheck::kNone, 0.0, 0.0, "tolerance", ""},
      {"locus.ds_max", OptionType::kReal, "", "largest arclength step; default (to - from) / 100", "",
       OptionCheck::kNone, 0.0, 0.0, "", ""},
  };
}

}  // namespace

const OptionTable& SceneOptionTable() {
  static const OptionTable table = MakeSceneOptionTable();
  return table;
}

const OptionTable& TraceOptionTable() {
  static const OptionTable table = MakeTraceOptionTable();
  return table;
}

const OptionTable& LocusOptionTable() {
  static const OptionTable table = MakeLocusOptionTable();
  return table;
}

const OptionSpec& FindOption(const OptionTable& table, const std::string& name) {
  for (const OptionSpec& spec : table) {
    if (spec.name == name) return spec;
  }
  throw std::logic_error("option table: no option " + name);
}

const OptionSpec* FindOptionOfField(const OptionTable& table, const std::string& field) {
  for (const OptionSpec& spec : table) {
    if (!spec.field.empty() && spec.field == field) return &spec;
  }
  return nullptr;
}

std::string RuleMessage(const OptionSpec& spec, const std::string& value_text) {
  return spec.name + " = " + (value_text.empty() ? "''" : value_text) + ": " + spec.rule;
}

}  // namespace platebif
