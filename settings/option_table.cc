#include "settings/option_table.h"

#include <stdexcept>
#include <string>

#include "continuation/eigenvalue_locus.h"
#include "continuation/location_status.h"
#include "io/report_format.h"
#include "io/value_rule.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/shape_field.h"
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
constexpr const char* kRitzCaption = "Ritz discretization";

OptionSpec Positive(const char* name, const char* help) {
  return {name, OptionType::kReal, "", help, "", OptionCheck::kPositive, 0.0, 0.0, "", kPlateCaption};
}

OptionSpec FiniteMotion(const char* name, const char* help) {
  return {name, OptionType::kReal, "", help, "", OptionCheck::kFinite, 0.0, 0.0, "", kMotionCaption};
}

OptionSpec With(OptionSpec spec, const std::string& range, const std::string& default_note) {
  if (!range.empty()) spec.range = range;  // a Ruled spec keeps its rule's range
  spec.default_note = default_note;
  return spec;
}

// An option whose rule a struct's IsValid owns: its message rule and its
// allowed values in --help are that rule's own words (io/value_rule.h);
// `lower_option` (`upper_option`) names the option of a rule's lower (upper)
// field, `note` says why.
OptionSpec Ruled(OptionSpec spec, const ValueRule& rule, const std::string& lower_option = "",
                 const std::string& upper_option = "", const std::string& note = "") {
  spec.rule = rule.Rule("value", lower_option, upper_option) + note;
  spec.range = rule.Range("value", lower_option, upper_option);
  return spec;
}

// help; allowed values; derived default: the one place --help text gets its
// numbers, and the rule of a table-owned check made from the same data.
OptionTable Finished(OptionTable table) {
  for (OptionSpec& spec : table) {
    if (spec.check != OptionCheck::kNone) {
      spec.range = CheckRange(spec);
      spec.rule = CheckRule(spec);
    }
    if (!spec.range.empty()) spec.help += "; " + spec.range;
    if (!spec.default_note.empty()) spec.help += "; " + spec.default_note;
  }
  return table;
}

OptionTable MakeSceneOptionTable() {
  const SceneSetup defaults;
  const RitzSettings& ritz = defaults.ritz;
  OptionSpec nu = {"plate.nu",
                   OptionType::kReal,
                   Text(defaults.scene.model.poisson_ratio),
                   "Poisson's ratio nu [-]",
                   "",
                   OptionCheck::kOpenRange,
                   kMinPoissonRatio,
                   kMaxPoissonRatio,
                   "",
                   kPlateCaption};
  nu.symbol = "nu";
  OptionSpec aspect_ratio = {"plate.c",
                             OptionType::kReal,
                             "",
                             "aspect ratio c = b / a [-]",
                             "",
                             OptionCheck::kOpenRange,
                             kMinAspectRatio,
                             kMaxAspectRatio,
                             "",
                             kPlateCaption};
  aspect_ratio.symbol = "c";
  return Finished({
      {"scene.kind", OptionType::kWord, ToString(defaults.scene.kind),
       "steady overall motion of the hub (docs/model.md 1): rest | translation | rotation", "", OptionCheck::kNone, 0.0,
       0.0, "", "Scene"},
      Positive("plate.a", "length a [m], clamped root to free tip"),
      Positive("plate.b", "width b [m], not with plate.c"),
      Positive("plate.h", "thickness h [m]"),
      Positive("plate.E", "Young's modulus E [Pa]"),
      Positive("plate.rho", "density rho [kg/m^3]"),
      nu,
      {"plate.model", OptionType::kWord, ToString(defaults.plate_model),
       "what the deflection depends on (docs/model.md 3): plate (W(xi, eta), the plate of aspect ratio c) | "
       "strip (W(xi) alone: cylindrical bending, the wide-plate limit; c and nu drop out); ritz.basis = paper "
       "implies strip",
       "", OptionCheck::kNone, 0.0, 0.0, "", kPlateCaption},
      With(aspect_ratio, "",
           "default " + Text(defaults.scene.model.aspect_ratio) + " (plate.b / plate.a for a physical plate)"),
      FiniteMotion("motion.A",
                   "hub acceleration A [m/s^2] along +x, root to tip (translation; needs a physical plate)"),
      With(FiniteMotion("motion.p", "dimensionless acceleration p = rho h A a^3 / D [-] (translation)"), "",
           "default " + Text(defaults.scene.load)),
      FiniteMotion("motion.R",
                   "signed hub radius R [m] (rotation; needs a physical plate): > 0 external, < 0 internal "
                   "cantilever"),
      With(FiniteMotion("motion.r", "hub radius ratio r = R / a [-] (rotation)"), "",
           "default " + Text(defaults.scene.model.hub_radius_ratio)),
      FiniteMotion("motion.Omega", "spin rate Omega [rad/s] (rotation; needs a physical plate)"),
      With({"motion.gamma2", OptionType::kReal, "", "dimensionless spin gamma^2 = rho h Omega^2 a^4 / D [-] (rotation)",
            "", OptionCheck::kNonNegative, 0.0, 0.0, "", kMotionCaption},
           "", "default " + Text(defaults.scene.load)),
      {"ritz.basis", OptionType::kWord, ToString(ritz.basis),
       "xi family: legendre (clamped-free integrated Legendre polynomials) | paper (the single "
       "assumed mode xi^4 - 4 xi^3 + 6 xi^2 of docs/model.md 4) | graded (splines graded towards the "
       "clamped-free corners, docs/graded_basis.md) | enriched (legendre plus the Williams corner "
       "functions of the clamped-free corners, ritz.nx <= " +
           Text(kEnrichedMaxSize) + ", ritz.ny <= " + Text(kEnrichedMaxEtaSize) +
           "; the fast route to p_c, docs/graded_basis.md)",
       "", OptionCheck::kNone, 0.0, 0.0, "", kRitzCaption},
      // ritz.nx, ritz.ny, ritz.degree, ritz.grading: RitzSettings::IsValid
      // states their rules in option names (problems/plate_basis.h); the
      // ranges here are made from its constants.
      With({"ritz.nx", OptionType::kInteger, "", "functions along xi (root to tip)", "", OptionCheck::kNone, 0.0, 0.0,
            "", kRitzCaption},
           kRitzSizeRule.Range("ritz.nx") + "; ritz.basis = paper: " + kPaperSizeRule.Statement("ritz.nx"),
           "default: chosen from --tol"),
      With({"ritz.ny", OptionType::kInteger, "", "functions along eta before the symmetry selection", "",
            OptionCheck::kNone, 0.0, 0.0, "", kRitzCaption},
           kRitzSizeRule.Range("ritz.ny") + "; plate.model = plate: " + kPlateEtaSizeRule.Statement("ritz.ny") +
               ", strip: " + kStripEtaSizeRule.Statement("ritz.ny"),
           "default: chosen from --tol (ritz.nx when only ritz.nx is given)"),
      {"ritz.symmetry", OptionType::kWord, ToString(ritz.symmetry),
       "eta-parity subspace: all | symmetric | antisymmetric (needs " + kPlateEtaSizeRule.Statement("ritz.ny") + ")",
       "", OptionCheck::kNone, 0.0, 0.0, "", kRitzCaption},
      With({"ritz.degree", OptionType::kInteger, Text(ritz.degree), "graded basis: spline degree", "",
            OptionCheck::kNone, 0.0, 0.0, "", kRitzCaption},
           kGradedDegreeRule.Range("degree"), "0 means " + Text(kGradedDefaultDegree)),
      With({"ritz.grading", OptionType::kReal, Text(ritz.grading),
            "graded basis: length ratio of neighbouring spans towards the corners", "", OptionCheck::kNone, 0.0, 0.0,
            "", kRitzCaption},
           kGradedGradingRule.Range("grading"), "0 means " + Text(kGradedDefaultGrading)),
      {"modes.count", OptionType::kInteger, Text(defaults.mode_count),
       "how many natural frequencies and critical loads to report (at most the basis size)", "", OptionCheck::kAtLeast,
       1.0, 0.0, "", "Modes"},
  });
}

OptionSpec Continuation(const char* name, OptionType type, const std::string& default_text, const char* help,
                        const std::string& rule, const char* field) {
  return {name, type, default_text, help, rule, OptionCheck::kNone, 0.0, 0.0, field, ""};
}

// An option whose rules read the range's end (OptionSpec::needs_range_end).
OptionSpec NeedsRangeEnd(OptionSpec spec) {
  spec.needs_range_end = true;
  return spec;
}

OptionTable MakeTraceOptionTable() {
  const TraceSettings defaults;
  const BifurcationDiagramBuilder::Options& builder = defaults.builder;
  const PseudoArclength::Options& steps = builder.continuation;
  const KinsolNewton::Options& newton = steps.newton;
  using Steps = PseudoArclength::Options;
  using Builder = BifurcationDiagramBuilder::Options;
  constexpr OptionType kReal = OptionType::kReal, kInteger = OptionType::kInteger, kFlag = OptionType::kFlag,
                       kWord = OptionType::kWord;
  const std::string tolerance = LocationToleranceRange("tol");
  const std::string grid_points = Text(kMinGridPoints) + ".." + Text(kMaxGridPoints);
  return Finished({
      With(Continuation("continuation.parameter", kWord, "",
                        "load to continue in: p | A [m/s^2] (translation), gamma2 | Omega [rad/s] (rotation)", "", ""),
           "", "default p or gamma2"),
      Continuation("continuation.from", kReal, Text(defaults.from),
                   "start of the load range, in continuation.parameter's units", "", ""),
      NeedsRangeEnd(With(Continuation("continuation.to", kReal, "",
                                      "end of the load range, in continuation.parameter's units", "", ""),
                         "",
                         "default: " + Text(kRangeOverFirstCriticalLoad) +
                             " x the first critical load of the trivial branch (direct eigen solve), or lambda = " +
                             Text(kLambdaToWithoutCriticalLoad) + " if it has none")),
      With(Continuation("continuation.tol", kReal, Text(builder.location.tolerance),
                        "relative location tolerance of special points in lambda", "must satisfy " + tolerance,
                        "location.tolerance"),
           tolerance, ""),
      NeedsRangeEnd(With(
          Ruled(Continuation("continuation.ds", kReal, "", "first arclength step in (W/h, lambda)", "",
                             "continuation.ds_initial"),
                Steps::kDsInitialRule, "continuation.ds_min", "continuation.ds_max"),
          "", "default (lambda_to - lambda_from) / " + Text(kStepsPerRangeInitial) + ", at most continuation.ds_max")),
      NeedsRangeEnd(
          Ruled(Continuation("continuation.ds_min", kReal, Text(steps.ds_min),
                             "smallest step; a corrector failing at it ends the branch", "", "continuation.ds_min"),
                Steps::kDsMinRule)),
      NeedsRangeEnd(
          With(Ruled(Continuation("continuation.ds_max", kReal, "", "largest step", "", "continuation.ds_max"),
                     Steps::kDsMaxRule, "continuation.ds_min"),
               "", "default (lambda_to - lambda_from) / " + Text(kStepsPerRangeMax))),
      Ruled(Continuation("continuation.max_points", kInteger, Text(steps.max_points),
                         "accepted points per branch and direction", "", "continuation.max_points"),
            Steps::kMaxPointsRule),
      With(Ruled(Continuation("continuation.max_steps", kInteger, "",
                              "steps tried (accepted and rejected) per branch and direction: a hard bound on the work "
                              "of one branch",
                              "", "continuation.max_steps"),
                 Steps::kMaxStepsRule, "continuation.max_points"),
           "", "default " + Text(kStepsPerPoint) + " x continuation.max_points"),
      Ruled(Continuation("continuation.residual_tol", kReal, Text(newton.residual_tolerance),
                         "corrector convergence: max-norm of the residual dPiBar/dq", "",
                         "continuation.newton.residual_tolerance"),
            KinsolNewton::Options::kToleranceRule),
      Ruled(Continuation("continuation.max_iterations", kInteger, Text(newton.max_iterations),
                         "corrector Newton iterations per step", "", "continuation.newton.max_iterations"),
            KinsolNewton::Options::kMaxIterationsRule),
      Continuation("continuation.line_search", kFlag, Text(newton.line_search),
                   "globalize the corrector with KINSOL's line search (true | false)", "", ""),
      Ruled(Continuation("continuation.depth", kInteger, Text(builder.max_depth),
                         "pitchfork generations to switch onto: 0 trivial branch only, 1 its pitchforks, 2 also "
                         "secondary ones",
                         "", "max_depth"),
            Builder::kMaxDepthRule),
      Ruled(Continuation("depth", kInteger, "", "same as continuation.depth (the command line's short form)", "", ""),
            Builder::kMaxDepthRule),
      Continuation("continuation.mirror", kFlag, Text(builder.mirror_symmetric_halves),
                   "produce the second half of a symmetric pitchfork as the verified mirror image (true | false)", "",
                   ""),
      Ruled(Continuation("continuation.switch_amplitude", kReal, Text(builder.switch_amplitude),
                         "size of the first step onto a bifurcating branch (unit null vector)", "", "switch_amplitude"),
            Builder::kSwitchAmplitudeRule, "", "", " (|eps| = 1 deflects the plate by about its thickness)"),
      NeedsRangeEnd(
          With(Continuation("continuation.at", kWord, "",
                            "loads at which the state of every branch that crosses them is solved exactly (AUTO's UZ "
                            "points), in continuation.parameter's units, comma separated: 'v1, v2, ...'",
                            "", ""),
               "", "default none")),
      Continuation("output.dir", kWord, "", "directory for the diagram files (also --out)", "", ""),
      With(Continuation("output.grid", kWord, "", "shape files' grid 'NX, NY' (points along xi and eta)", "", ""),
           grid_points + " each",
           "default " + Text(kDefaultGridAlongXi) + " along xi and 1 + " + Text(kDefaultGridPerAspect) + " c (" +
               Text(kMinDefaultGridAlongEta) + ".." + Text(kMaxDefaultGridAlongEta) + ") along eta"),
      Continuation("output.observable", kWord, defaults.observable,
                   "the diagram's ordinate (every branch CSV has them all): tip (W at the middle of the free edge), "
                   "corner (W at the free corner: every branch, either parity), max_abs_w, l2_norm, mode_amplitude "
                   "(of the first critical mode)",
                   "", ""),
  });
}

OptionTable MakeLocusOptionTable() {
  const EigenvalueLocus::Options defaults;
  const std::string tolerance = LocationToleranceRange("tol");
  return Finished({
      Ruled({"locus.mode", OptionType::kInteger, Text(defaults.mode), "which positive critical load k to follow", "",
             OptionCheck::kNone, 0.0, 0.0, "mode", ""},
            EigenvalueLocus::Options::kModeRule),
      With({"locus.tol", OptionType::kReal, Text(defaults.tolerance),
            "relative location tolerance of locus events in the varied parameter", "must satisfy " + tolerance,
            OptionCheck::kNone, 0.0, 0.0, "tolerance", ""},
           tolerance, ""),
      With({"locus.ds_max", OptionType::kReal, "", "largest arclength step", "", OptionCheck::kNone, 0.0, 0.0, "", ""},
           "", "default (to - from) / " + Text(kLocusStepsPerRange)),
  });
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

ValueRule CheckValueRule(const OptionSpec& spec) {
  using Bound = ValueRule::Bound;
  switch (spec.check) {
    case OptionCheck::kNone: return {};
    case OptionCheck::kFinite: return {Bound::kNone, 0.0, Bound::kNone, 0.0, true};
    case OptionCheck::kPositive: return FiniteAbove(0.0);
    case OptionCheck::kNonNegative: return {Bound::kClosed, 0.0, Bound::kNone, 0.0, true};
    case OptionCheck::kOpenRange: return {Bound::kOpen, spec.lower, Bound::kOpen, spec.upper};
    case OptionCheck::kAtLeast: return AtLeast(spec.lower);
  }
  return {};
}

std::string CheckRange(const OptionSpec& spec) {
  return spec.check == OptionCheck::kNone ? "" : CheckValueRule(spec).Range(spec.symbol);
}

std::string CheckRule(const OptionSpec& spec) {
  if (spec.check == OptionCheck::kNone) return spec.rule;
  // An integer's rule says so: a fraction is refused by the parser first.
  if (spec.check == OptionCheck::kAtLeast) return "must be an integer " + CheckRange(spec);
  return CheckValueRule(spec).Rule(spec.symbol);
}

std::string RuleMessage(const OptionSpec& spec, const std::string& value_text) {
  return spec.name + " = " + (value_text.empty() ? "''" : value_text) + ": " + spec.rule;
}

}  // namespace platebif
