// --help is generated from the option table (settings/option_table.h): the
// defaults and ranges it states are the ones the reader applies and the
// validation enforces. Each test reads a text from the table and checks it
// against what the code does with the option left out or set out of range.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <boost/program_options.hpp>

#include "continuation/eigenvalue_locus.h"
#include "io/report_format.h"
#include "io/usage_error.h"
#include "io/value_rule.h"
#include "problems/plate_basis.h"
#include "settings/option_table.h"
#include "settings/scene_file.h"
#include "settings/scene_options.h"
#include "settings/trace_options.h"
#include "settings/trace_settings.h"

namespace platebif {
namespace {

namespace po = boost::program_options;

po::variables_map Parse(const std::vector<std::string>& arguments) {
  po::options_description description;
  AddSceneOptions(&description);
  AddTraceOptions(&description);
  po::variables_map values;
  po::store(po::command_line_parser(arguments).options(description).run(), values);
  po::notify(values);
  return values;
}

// The translation strip at rest load: its first critical load is Greenhill's
// p_c = 7.8373474389 (docs/model.md 7); any positive value serves here.
constexpr double kFirstCriticalLoad = 7.8373474389434839;

TraceSettings Trace(const std::vector<std::string>& arguments) {
  const po::variables_map values = Parse(arguments);
  const SceneSetup setup = SceneSetupFromOptions(values);
  return TraceSettingsFromOptions(values, setup.scene, 1, kFirstCriticalLoad);
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Left out, continuation.to is 2 p_c, and ds, ds_max and max_steps are the
// fractions of the range and the multiple of max_points the help states.
TEST(OptionHelp, TheDerivedDefaultsAreTheOnesTheReaderApplies) {
  const TraceSettings settings = Trace({"--scene.kind", "translation"});
  const double range = settings.lambda_to - settings.lambda_from;
  EXPECT_DOUBLE_EQ(settings.lambda_to, 2.0 * kFirstCriticalLoad);
  const PseudoArclength::Options& steps = settings.builder.continuation;
  const auto ratio_in_help = [](const char* name, const char* before) {
    const std::string& help = FindOption(TraceOptionTable(), name).help;
    const std::size_t at = help.find(before);
    EXPECT_NE(at, std::string::npos) << help;
    return at == std::string::npos ? std::nan("") : std::stod(help.substr(at + std::string(before).size()));
  };
  EXPECT_DOUBLE_EQ(range / steps.ds_initial, ratio_in_help("continuation.ds", "(lambda_to - lambda_from) / "));
  EXPECT_DOUBLE_EQ(range / steps.ds_max, ratio_in_help("continuation.ds_max", "(lambda_to - lambda_from) / "));
  EXPECT_DOUBLE_EQ(static_cast<double>(steps.max_steps) / steps.max_points,
                   ratio_in_help("continuation.max_steps", "default "));
  EXPECT_DOUBLE_EQ(settings.lambda_to / kFirstCriticalLoad, ratio_in_help("continuation.to", "default: "));
}

// A value just outside the range the help states is refused with the rule
// the table holds, and one just inside is taken.
TEST(OptionHelp, TheStatedRangeIsTheEnforcedOne) {
  const OptionSpec& nu = FindOption(SceneOptionTable(), "plate.nu");
  EXPECT_TRUE(Contains(nu.help, CheckRange(nu))) << nu.help;
  EXPECT_THROW(SceneSetupFromOptions(Parse({"--plate.nu", "0.5"})), UsageError);
  EXPECT_NO_THROW(SceneSetupFromOptions(Parse({"--plate.nu", "0.4999"})));
  const OptionSpec& tolerance = FindOption(TraceOptionTable(), "continuation.tol");
  EXPECT_TRUE(Contains(tolerance.help, "1e-14 <= tol <= 0.01")) << tolerance.help;
  EXPECT_NO_THROW(Trace({"--scene.kind", "translation", "--continuation.tol", "0.01"}));
  try {
    Trace({"--scene.kind", "translation", "--continuation.tol", "0.011"});
    ADD_FAILURE() << "continuation.tol = 0.011 accepted";
  } catch (const UsageError& error) {
    EXPECT_EQ(std::string(error.what()), "continuation.tol = 0.011: " + tolerance.rule);
  }
}

// The rules a struct's IsValid owns: the table's message rule and the range
// in --help are that rule object's words, and the rule's own boundary value
// is taken while the nearest value past it is refused with that message.
TEST(OptionHelp, TheRulesOfTheStructsAreTheRuleObjects) {
  using Steps = PseudoArclength::Options;
  using Builder = BifurcationDiagramBuilder::Options;
  struct Row {
    const char* name;
    ValueRule rule;
    const char* lower_option;
    double inside, outside;  // the boundary (or a value inside) and the nearest value past it
  };
  const double most_amplitude = Builder::kSwitchAmplitudeRule.upper;
  const std::vector<Row> rows = {
      {"continuation.max_points", Steps::kMaxPointsRule, "", Steps::kMaxPointsRule.lower,
       Steps::kMaxPointsRule.lower - 1},
      {"continuation.max_iterations", KinsolNewton::Options::kMaxIterationsRule, "",
       KinsolNewton::Options::kMaxIterationsRule.lower, KinsolNewton::Options::kMaxIterationsRule.lower - 1},
      {"continuation.depth", Builder::kMaxDepthRule, "", Builder::kMaxDepthRule.lower,
       Builder::kMaxDepthRule.lower - 1},
      {"continuation.residual_tol", KinsolNewton::Options::kToleranceRule, "", 1e-300,
       KinsolNewton::Options::kToleranceRule.lower},
      {"continuation.ds_min", Steps::kDsMinRule, "", 1e-300, Steps::kDsMinRule.lower},
      {"continuation.switch_amplitude", Builder::kSwitchAmplitudeRule, "", most_amplitude,
       std::nextafter(most_amplitude, 2.0 * most_amplitude)},
  };
  for (const Row& row : rows) {
    const OptionSpec& spec = FindOption(TraceOptionTable(), row.name);
    EXPECT_EQ(spec.rule.rfind(row.rule.Rule("value", row.lower_option), 0), 0u) << row.name << ": " << spec.rule;
    EXPECT_TRUE(Contains(spec.help, "; " + row.rule.Range("value", row.lower_option))) << row.name << ": " << spec.help;
    const std::string inside = FormatShortest(row.inside), outside = FormatShortest(row.outside);
    EXPECT_NO_THROW(Trace({"--scene.kind", "translation", std::string("--") + row.name, inside})) << row.name;
    try {
      Trace({"--scene.kind", "translation", std::string("--") + row.name, outside});
      ADD_FAILURE() << row.name << " = " << outside << " accepted";
    } catch (const UsageError& error) {
      EXPECT_EQ(std::string(error.what()), std::string(row.name) + " = " + outside + ": " + spec.rule);
    }
  }
  // Rules between two options name the other option.
  EXPECT_EQ(FindOption(TraceOptionTable(), "continuation.max_steps").rule,
            Steps::kMaxStepsRule.Rule("value", "continuation.max_points"));
  EXPECT_EQ(FindOption(TraceOptionTable(), "continuation.ds_max").rule,
            Steps::kDsMaxRule.Rule("value", "continuation.ds_min"));
  // ds between ds_min and ds_max: ds = ds_max is taken, a ds above it refused with the rule naming both.
  const OptionSpec& ds = FindOption(TraceOptionTable(), "continuation.ds");
  EXPECT_EQ(ds.rule, Steps::kDsInitialRule.Rule("value", "continuation.ds_min", "continuation.ds_max"));
  EXPECT_TRUE(Contains(ds.help, "; continuation.ds_min <= value <= continuation.ds_max")) << ds.help;
  EXPECT_NO_THROW(Trace({"--scene.kind", "translation", "--continuation.ds_max", "0.5", "--continuation.ds", "0.5"}));
  try {
    Trace({"--scene.kind", "translation", "--continuation.ds_max", "0.5", "--continuation.ds", "0.6"});
    ADD_FAILURE() << "continuation.ds = 0.6 > ds_max = 0.5 accepted";
  } catch (const UsageError& error) {
    EXPECT_EQ(std::string(error.what()), "continuation.ds = 0.6: " + ds.rule);
  }
  EXPECT_EQ(FindOption(LocusOptionTable(), "locus.mode").rule, EigenvalueLocus::Options::kModeRule.Rule("value"));
  const OptionSpec& degree = FindOption(SceneOptionTable(), "ritz.degree");
  EXPECT_TRUE(Contains(degree.help, kGradedDegreeRule.Range("degree"))) << degree.help;
  const OptionSpec& grading = FindOption(SceneOptionTable(), "ritz.grading");
  EXPECT_TRUE(Contains(grading.help, kGradedGradingRule.Range("grading"))) << grading.help;
  // The eta-size rules of a plate, the strip and the paper basis, as their rule objects state them.
  const OptionSpec& ny = FindOption(SceneOptionTable(), "ritz.ny");
  EXPECT_TRUE(Contains(ny.help, kPlateEtaSizeRule.Statement("ritz.ny"))) << ny.help;
  EXPECT_TRUE(Contains(ny.help, kStripEtaSizeRule.Statement("ritz.ny"))) << ny.help;
  const OptionSpec& nx = FindOption(SceneOptionTable(), "ritz.nx");
  EXPECT_TRUE(Contains(nx.help, kPaperSizeRule.Statement("ritz.nx"))) << nx.help;
  try {
    SceneSetupFromOptions(Parse({"--plate.model", "plate", "--ritz.ny", "1"}));
    ADD_FAILURE() << "a plate with ritz.ny = 1 accepted";
  } catch (const UsageError& error) {
    EXPECT_TRUE(Contains(error.what(), "needs " + kPlateEtaSizeRule.Statement("ritz.ny"))) << error.what();
  }
  EXPECT_NO_THROW(SceneSetupFromOptions(Parse({"--plate.model", "plate", "--ritz.nx", "4", "--ritz.ny", "2"})));
}

// Every checked option states its range in its help, and every registered
// default is the struct's (the table reads it from a default-constructed one).
TEST(OptionHelp, EveryCheckedOptionStatesItsRange) {
  for (const OptionTable* table : {&SceneOptionTable(), &TraceOptionTable(), &LocusOptionTable()}) {
    for (const OptionSpec& spec : *table) {
      if (spec.check != OptionCheck::kNone) {
        EXPECT_TRUE(Contains(spec.help, "; " + CheckRange(spec))) << spec.name << ": " << spec.help;
        EXPECT_EQ(spec.rule, CheckRule(spec)) << spec.name;
      }
      if (!spec.range.empty()) {
        EXPECT_TRUE(Contains(spec.help, spec.range)) << spec.name;
      }
    }
  }
  EXPECT_EQ(FindOption(SceneOptionTable(), "plate.nu").default_text, "0.3");
}

}  // namespace
}  // namespace platebif
