// Runs the real `platebif` executable (PLATEBIF_EXECUTABLE) as a user would.

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/json_reader.h"
#include "problems/plate_basis.h"
#include "settings/option_table.h"
#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

using testing_cli::CliTest;
using testing_cli::ReadFile;
using testing_cli::RunResult;

std::string Scene(const std::string& name) { return testing_cli::ShippedScene(name); }

// The raw JSON tokens that follow every "key": in `json`, in order.
std::vector<std::string> ValuesOf(const std::string& json, const std::string& key) {
  std::vector<std::string> values;
  const std::string needle = "\"" + key + "\": ";
  for (std::size_t at = json.find(needle); at != std::string::npos; at = json.find(needle, at + 1)) {
    const std::size_t begin = at + needle.size();
    const std::size_t end = json.find_first_of(",\n}", begin);
    values.push_back(json.substr(begin, end - begin));
  }
  return values;
}

double NumberOf(const std::string& token) {
  char* end = nullptr;
  const double value = std::strtod(token.c_str(), &end);
  EXPECT_TRUE(end != token.c_str() && *end == '\0') << "expected a JSON number, got '" << token << "'";
  return value;
}

double RelativeError(double actual, double expected) { return std::abs(actual - expected) / std::abs(expected); }

// Each test gets its own scratch directory for output and scene files.
class ModesCli : public CliTest {
 protected:
  std::string WriteScene(const std::string& name, const std::string& text) const { return WriteFile(name, text); }

  // Runs `arguments`, expecting exit code 2 and exactly `message` on stderr.
  void ExpectUsageError(const std::string& arguments, const std::string& message) const {
    const RunResult result = Run(arguments);
    EXPECT_EQ(result.exit_code, 2) << "platebif " << arguments << ": expected exit code 2, got " << result.exit_code;
    EXPECT_EQ(result.err, message + "\n") << "platebif " << arguments;
    EXPECT_EQ(result.out, "") << "platebif " << arguments << ": expected nothing on stdout";
  }
};

// Numbers are printed with 17 significant digits, so parsing them back is
// exact; what remains is the model's own rounding (see plate_model_test.cc).
constexpr double kOneModeTolerance = 1e-12;

TEST_F(ModesCli, PaperBasisTranslationGivesTheOneModeResults) {
  const RunResult result = Run("modes --scene.kind translation --ritz.basis paper --motion.p 2 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // One assumed function has nothing to refine: its values are not certified
  // (the plate's are not the one-mode model's), so their own fields are null
  // and the one-mode numbers are under uncertified_value (docs/outputs.md).
  EXPECT_EQ(ValuesOf(result.out, "lambda"), std::vector<std::string>{"null"}) << result.out;
  EXPECT_EQ(ValuesOf(result.out, "varpi2"), std::vector<std::string>{"null"}) << result.out;
  EXPECT_EQ(ValuesOf(result.out, "varpi"), std::vector<std::string>{"null"}) << result.out;
  const std::vector<std::string> uncertified = ValuesOf(result.out, "uncertified_value");
  ASSERT_EQ(uncertified.size(), 2u) << "expected one frequency and one critical load from one function:\n"
                                    << result.out;
  EXPECT_LT(RelativeError(NumberOf(uncertified[1]), 8.0), kOneModeTolerance)
      << "expected p_c = 8, got " << uncertified[1];
  const double expected = 162.0 / 13.0 - 81.0 / 52.0 * 2.0;
  EXPECT_LT(RelativeError(NumberOf(uncertified[0]), expected), kOneModeTolerance)
      << "expected varpi^2 = 162/13 - (81/52) 2, got " << uncertified[0];
  EXPECT_EQ(ValuesOf(result.out, "hz"), std::vector<std::string>{"null"}) << "expected no Hz without a physical plate";
  EXPECT_EQ(ValuesOf(result.out, "unstable"), std::vector<std::string>{"false"});
  EXPECT_EQ(ValuesOf(result.out, "symmetry"), (std::vector<std::string>{"\"all\"", "\"symmetric\"", "\"symmetric\""}))
      << "expected the discretization's subspace, then each mode's symmetry";
  EXPECT_EQ(ValuesOf(result.out, "one_mode_critical_load"), std::vector<std::string>{"8"});
  EXPECT_EQ(ValuesOf(result.out, "size"), std::vector<std::string>{"1"});
  // "physical" appears in the scene (false) and in the critical load (null).
  EXPECT_EQ(ValuesOf(result.out, "physical"), (std::vector<std::string>{"false", "null"}));
}

TEST_F(ModesCli, PhysicalTranslationSceneReportsHzAndAcceleration) {
  const RunResult result = Run("modes --scene '" + Scene("paper_translation.ini") + "' --plate.model strip --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // The aluminium panel: D / (rho h a^3) = 62500/1053 m/s^2 per unit of p.
  const double unit = 62500.0 / 1053.0;
  EXPECT_LT(RelativeError(NumberOf(ValuesOf(result.out, "load")[0]), 200.0 / unit), 1e-14)
      << "expected p = A / (62500/1053) = 3.3696 (conversion rounding only)";
  const std::vector<std::string> lambda = ValuesOf(result.out, "lambda");
  ASSERT_EQ(lambda.size(), 5u) << result.out;
  // The strip, converged to rounding by the default tolerance: Greenhill's
  // closed form (docs/model.md 7), p_c = (9/4) j^2 with j the first zero of J_{-1/3}.
  EXPECT_LT(RelativeError(NumberOf(lambda[0]), 7.837347438943), 1e-12) << "expected Greenhill's p_c, got " << lambda[0];
  const std::vector<std::string> physical = ValuesOf(result.out, "physical");
  ASSERT_EQ(physical.size(), 6u) << "expected the scene's flag and one per critical load";
  EXPECT_LT(RelativeError(NumberOf(physical[1]), NumberOf(lambda[0]) * unit), 1e-14)
      << "expected A_c = p_c * 62500/1053, got " << physical[1];
  const double varpi = NumberOf(ValuesOf(result.out, "varpi")[0]);
  const double hz = NumberOf(ValuesOf(result.out, "hz")[0]);
  EXPECT_LT(RelativeError(hz, varpi * std::sqrt(unit) / (2.0 * M_PI)), 1e-14)
      << "expected f = varpi sqrt(D / (rho h a^4)) / (2 pi), got " << hz;
  EXPECT_EQ(ValuesOf(result.out, "kind")[0], "\"translation\"");
  EXPECT_EQ(ValuesOf(result.out, "physical_load_unit")[0], "\"m/s^2\"");
}

TEST_F(ModesCli, PastCriticalLoadFrequencyIsUnstableNeverNaN) {
  // The command line wins over the file's A = 200: A = 600 m/s^2 is p = 10.1 > p_c = 7.84.
  const RunResult json =
      Run("modes --scene '" + Scene("paper_translation.ini") + "' --plate.model strip --motion.A 600 --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_LT(RelativeError(NumberOf(ValuesOf(json.out, "physical_load")[0]), 600.0), 1e-14);
  EXPECT_LT(NumberOf(ValuesOf(json.out, "varpi2")[0]), 0.0) << "expected varpi_1^2 < 0 past p_c";
  EXPECT_EQ(ValuesOf(json.out, "varpi")[0], "null");
  EXPECT_EQ(ValuesOf(json.out, "hz")[0], "null");
  EXPECT_EQ(ValuesOf(json.out, "unstable")[0], "true");
  EXPECT_EQ(ValuesOf(json.out, "unstable")[1], "false");
  EXPECT_EQ(json.out.find("nan"), std::string::npos) << "expected no NaN in:\n" << json.out;
  EXPECT_EQ(json.out.find("inf"), std::string::npos) << "expected no inf in:\n" << json.out;

  const RunResult text =
      Run("modes --scene '" + Scene("paper_translation.ini") + "' --plate.model strip --motion.A 600");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("symmetric  unstable\n"), std::string::npos) << text.out;
  EXPECT_EQ(text.out.find("nan"), std::string::npos) << "expected no NaN in:\n" << text.out;
}

TEST_F(ModesCli, TextOutputOfTheTranslationScene) {
  const RunResult result = Run("modes --scene '" + Scene("paper_translation.ini") + "' --plate.model strip");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // Greenhill's p_c = 7.837347438943... (docs/model.md 7), certified to rounding.
  for (const std::string expected :
       {"scene: translation\n", "motion: p = 3.3696 (A = 200 m/s^2)\n",
        "model: strip: cylindrical bending, W independent of eta (the wide-plate limit)\n", "ritz: legendre ",
        "natural frequencies of the trivial state at p = 3.3696",
        "  mode               varpi^2                 varpi          f [Hz]  rel.error  symmetry\n",
        "critical loads of the trivial branch ((K_b + lambda G) v = 0):\n",
        "  mode                     p             A [m/s^2]  rel.error  symmetry\n",
        "        7.837347438943        465.1796912953    1.0e-14  ",
        "  symmetric  (one-mode estimate, docs/model.md 4: p = 8)\n"}) {
    EXPECT_NE(result.out.find(expected), std::string::npos) << "expected '" << expected << "' in:\n" << result.out;
  }
}

TEST_F(ModesCli, RestSceneSaysItHasNoCriticalLoads) {
  const std::string arguments = "modes --scene '" + Scene("square_plate_rest.ini") + "' --ritz.nx 6 --ritz.ny 6";
  const RunResult text = Run(arguments);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("critical loads of the trivial branch ((K_b + lambda G) v = 0): none: a rest scene "
                          "carries no load\n"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("antisymmetric"), std::string::npos) << "expected an antisymmetric mode:\n" << text.out;
  const RunResult json = Run(arguments + " --json");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_NE(json.out.find("\"critical_loads\": [],"), std::string::npos) << json.out;
  EXPECT_EQ(ValuesOf(json.out, "varpi2").size(), 5u) << "expected modes.count = 5 frequencies";
  EXPECT_EQ(ValuesOf(json.out, "load_name")[0], "null");
}

TEST_F(ModesCli, ExternalRotationSaysItStiffens) {
  const RunResult result = Run("modes --scene '" + Scene("external_rotation.ini") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find(": none: no positive gamma2 destabilizes the trivial state; the rotation stiffens "
                            "every mode (r = 0.5 >= 0: G is positive definite, docs/model.md 6)\n"),
            std::string::npos)
      << result.out;
}

TEST_F(ModesCli, SmallInternalHubNeverClaimsStiffening) {
  // r = -0.005: the model has a critical speed (gamma_c^2 = 80805.02, the
  // ODE reference, tests/problems/strip_ode_reference.h); the 12-function
  // strip has none of its own (its threshold is r* = -0.0057), and must say
  // that this is the basis's, not the model's.
  const RunResult result = Run("modes --scene.kind rotation --plate.model strip --motion.r -0.005 --ritz.nx 12");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out.find("stiffens"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find(": none found in this basis (legendre 12x1 all (n = 12)), which does not resolve the "
                            "root boundary layer of width ~|r|; the model has a critical speed for every r < 0 "
                            "(r = -0.005, gamma2 ~ 2 / r^2, docs/model.md 6): use --tol, or ritz.nx >= 57 "
                            "(4 / sqrt(|r|))\n"),
            std::string::npos)
      << result.out;
  // r = -1e-5 needs nx ~ 4 / sqrt(|r|) = 1265: beyond the largest basis, said so.
  const RunResult beyond = Run("modes --scene.kind rotation --plate.model strip --motion.r -0.00001 --ritz.nx 200");
  ASSERT_EQ(beyond.exit_code, 0) << beyond.err;
  EXPECT_EQ(beyond.out.find("stiffens"), std::string::npos) << beyond.out;
  EXPECT_NE(beyond.out.find("(r = -1e-05, gamma2 ~ 2 / r^2, docs/model.md 6): resolving it needs ritz.nx of about "
                            "4 / sqrt(|r|) = 1265, beyond the largest 200\n"),
            std::string::npos)
      << beyond.out;
}

TEST_F(ModesCli, AnUncertifiedValueCarriesNoDigitsInItsOwnFields) {
  // The four-function strip has no three smaller runs to estimate from: its
  // values are not certified. The text prints "not certified" in their place;
  // the JSON must not carry their digits either: its value fields are null,
  // the discretization's number only under uncertified_value. That number is a
  // Rayleigh-Ritz upper bound of the exact one (Greenhill's p_c = 7.8373474,
  // docs/model.md 7; the clamped-free beam's varpi_1^2 = 1.8751041^4 =
  // 12.362363, Blevins table 8-1), within 1e-3 at four functions.
  const double greenhill = 7.8373474389434839, beam = std::pow(1.875104068711961, 4);
  const RunResult text = Run("modes --scene.kind translation --plate.model strip --ritz.nx 4");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("  critical load 1: not certified: "), std::string::npos) << text.out;
  const RunResult result = Run("modes --scene.kind translation --plate.model strip --ritz.nx 4 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  JsonValue json;
  std::string error;
  ASSERT_TRUE(ParseJson(result.out, &json, &error)) << error;
  const JsonValue& critical = json.Find("critical_loads")->Elements().at(0);
  const JsonValue& frequency = json.Find("frequencies")->Elements().at(0);
  for (const JsonValue* entry : {&critical, &frequency}) {
    EXPECT_FALSE(entry->Find("certified")->AsBool(true));
    EXPECT_TRUE(entry->Find("error_estimate")->IsNull());
  }
  for (const char* field : {"lambda", "physical"}) EXPECT_TRUE(critical.Find(field)->IsNull()) << field;
  for (const char* field : {"varpi2", "varpi", "hz"}) EXPECT_TRUE(frequency.Find(field)->IsNull()) << field;
  const double load = critical.Find("uncertified_value")->AsNumber(std::nan(""));
  EXPECT_GE(load, greenhill * (1.0 - 1e-14));
  EXPECT_LT(RelativeError(load, greenhill), 1e-3);
  const double varpi2 = frequency.Find("uncertified_value")->AsNumber(std::nan(""));
  EXPECT_GE(varpi2, beam * (1.0 - 1e-14));
  EXPECT_LT(RelativeError(varpi2, beam), 1e-3);
  // A certified value is the other way round: its number in its own field.
  const RunResult certified = Run("modes --scene.kind translation --plate.model strip --json");
  ASSERT_EQ(certified.exit_code, 0) << certified.err;
  ASSERT_TRUE(ParseJson(certified.out, &json, &error)) << error;
  const JsonValue& first = json.Find("critical_loads")->Elements().at(0);
  ASSERT_TRUE(first.Find("certified")->AsBool(false));
  EXPECT_TRUE(first.Find("uncertified_value")->IsNull());
  EXPECT_LE(RelativeError(first.Find("lambda")->AsNumber(0.0), greenhill),
            2.0 * first.Find("error_estimate")->AsNumber(0.0));
}

TEST_F(ModesCli, TheRootLayerAdviceOffersTolOnlyWhereItHelps) {
  // r = -1e-5 on the strip at a tolerance: its root layer series ends at
  // the largest size, 200, below the 4 / sqrt(|r|) = 1265 functions the layer
  // needs (studies/root_layer_series.h), and the 196-function run has no
  // critical speed of its own (r*(nx) ~ -0.92 / nx^2 = -2.4e-5 < r): the
  // advice says why, and a tighter --tol would not help. With the strip's
  // explicit 12 functions at r = -0.001 the tolerance route (the series, 127
  // functions) does resolve it: --tol is offered.
  const RunResult clipped = Run("modes --scene.kind rotation --plate.model strip --motion.r -1e-5 --tol 1e-4");
  ASSERT_EQ(clipped.exit_code, 0) << clipped.err;
  EXPECT_NE(clipped.out.find("(r = -1e-05, gamma2 ~ 2 / r^2, docs/model.md 6): resolving it needs ritz.nx of about "
                             "4 / sqrt(|r|) = 1265, beyond the largest 200\n"),
            std::string::npos)
      << clipped.out;
  EXPECT_EQ(clipped.out.find("use --tol"), std::string::npos) << clipped.out;
  const RunResult strip = Run("modes --scene.kind rotation --plate.model strip --motion.r -0.001 --ritz.nx 12");
  ASSERT_EQ(strip.exit_code, 0) << strip.err;
  EXPECT_NE(strip.out.find("docs/model.md 6): use --tol, or ritz.nx >= 127 (4 / sqrt(|r|))\n"), std::string::npos)
      << strip.out;
}

TEST_F(ModesCli, SmallInternalHubFindsTheCriticalSpeed) {
  // The ODE reference (50 digits, tests/problems/strip_ode_reference.h):
  // gamma_c^2 = 80805.019992543808 at r = -0.005. --tol 1e-10 must hold it
  // to 1e-10; without --tol or ritz.nx the command applies the root layer's
  // default tolerance (1e-10, studies/root_layer_series.h); 1e-8 is the
  // acceptance bound.
  const double reference = 80805.019992543808242896;
  for (const std::string& extra : {std::string(" --tol 1e-10"), std::string("")}) {
    const RunResult result = Run("modes --scene.kind rotation --motion.r -0.005 --plate.model strip --json" + extra);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const std::vector<std::string> lambda = ValuesOf(result.out, "lambda");
    ASSERT_FALSE(lambda.empty()) << "expected a critical speed" << extra << ":\n" << result.out;
    EXPECT_NEAR(NumberOf(lambda[0]) / reference, 1.0, extra.empty() ? 1e-8 : 1e-10) << extra << "\n" << result.err;
  }
}

TEST_F(ModesCli, SmallInternalHubPlateFindsTheCriticalSpeed) {
  // r = -0.01, c = 1, nu = 0.3: the enriched basis refined to 64 x 64 in the
  // symmetric subspace gives gamma_c^2 = 20391.7325869 (its last change's
  // geometric tail taken off, within 5e-10; tests/studies/plate_root_layer_test.cc).
  // The default answer (studies/plate_root_layer.h) within 1e-8 of it, its
  // estimate at least half its error; the unresolved further critical loads
  // not certified, so the default tolerance is said not to be reached.
  const RunResult result = Run("modes --scene.kind rotation --motion.r -0.01 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<std::string> lambda = ValuesOf(result.out, "lambda");
  const std::vector<std::string> estimate = ValuesOf(result.out, "error_estimate");
  ASSERT_FALSE(lambda.empty()) << result.out;
  const double reference = 20391.7325869;
  const double error = std::abs(NumberOf(lambda[0]) / reference - 1.0);
  EXPECT_LE(error, 1e-8) << result.out;
  // error_estimate lists the frequencies' first (modes.count = 5), then the critical loads'.
  ASSERT_GE(estimate.size(), 6u) << result.out;
  EXPECT_LE(error - 5e-10, 2.0 * NumberOf(estimate[5])) << result.out;
  EXPECT_NE(result.err.find("NOT reached"), std::string::npos) << result.err;
  // r = -0.001: found, below the strip's 2004005.004 (docs/model.md 3), and
  // no advice that does not apply.
  const RunResult small = Run("modes --scene.kind rotation --motion.r -0.001");
  ASSERT_EQ(small.exit_code, 0) << small.err;
  EXPECT_EQ(small.out.find("none found"), std::string::npos) << small.out;
  EXPECT_EQ(small.out.find("use --tol"), std::string::npos) << small.out;
  EXPECT_NE(small.out.find("     1            2003874.28                     -    1.1e-08  symmetric\n"),
            std::string::npos)
      << small.out;
}

TEST_F(ModesCli, InternalRotationListsCriticalSpinRates) {
  const RunResult result = Run("modes --scene '" + Scene("internal_rotation.ini") + "' --modes.count 2 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<std::string> lambda = ValuesOf(result.out, "lambda");
  ASSERT_EQ(lambda.size(), 2u) << "expected modes.count = 2 critical loads:\n" << result.out;
  // Ritz values lie below the one-mode upper bound 72/17 (docs/model.md 4).
  EXPECT_LT(NumberOf(lambda[0]), 72.0 / 17.0) << "expected gamma_c^2 below the one-mode 72/17";
  EXPECT_EQ(ValuesOf(result.out, "physical_load_name")[0], "\"Omega\"");
  EXPECT_EQ(ValuesOf(result.out, "R")[0], "-2");
}

TEST_F(ModesCli, SceneFileMayHoldOtherCommandsSections) {
  const std::string scene = WriteScene("shared.ini",
                                       "[scene]\nkind = translation\n[motion]\np = 1\n"
                                       "[continuation]\nds = 0.1\n[output]\nformat = csv\n");
  const RunResult result = Run("modes --scene '" + scene + "' --json");
  EXPECT_EQ(result.exit_code, 0) << result.err;
}

TEST_F(ModesCli, HelpListsOptionsWithDefaultsAndUnits) {
  const RunResult result = Run("modes --help");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  for (const std::string expected : {"usage: platebif modes --scene FILE", "--plate.nu arg (=0.3)", "[kg/m^3]",
                                     "--motion.Omega", "--ritz.basis arg (=legendre)", "--modes.count arg (=5)"}) {
    EXPECT_NE(result.out.find(expected), std::string::npos) << "expected '" << expected << "' in:\n" << result.out;
  }
  const RunResult top = Run("--help");
  EXPECT_EQ(top.exit_code, 0);
  EXPECT_NE(top.out.find("  modes "), std::string::npos) << "expected the command list:\n" << top.out;
}

TEST_F(ModesCli, MissingOrUnknownCommandIsAUsageError) {
  const RunResult none = Run("");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("usage: platebif <command> [options]"), std::string::npos) << none.err;
  const RunResult unknown = Run("frobnicate");
  EXPECT_EQ(unknown.exit_code, 2);
  // The command list grows (trace, ...); pin the part that names the culprit.
  EXPECT_EQ(unknown.err.rfind("platebif: unknown command 'frobnicate'; commands are: modes", 0), 0u) << unknown.err;
}

TEST_F(ModesCli, OutOfRangeValuesAreUsageErrors) {
  const std::string panel = "modes --scene '" + Scene("paper_translation.ini") + "'";
  // The rules and help texts as the option table makes them (settings/option_table.h).
  const auto rule = [](const char* name) { return FindOption(SceneOptionTable(), name).rule; };
  const auto help = [](const char* name) { return FindOption(SceneOptionTable(), name).help; };
  ExpectUsageError("modes --plate.nu 0.7", "platebif modes: plate.nu = 0.7: " + rule("plate.nu"));
  ExpectUsageError("modes --plate.nu -1", "platebif modes: plate.nu = -1: " + rule("plate.nu"));
  ExpectUsageError(panel + " --plate.a -1", "platebif modes: plate.a = -1: must be finite and > 0");
  ExpectUsageError(panel + " --plate.E 0", "platebif modes: plate.E = 0: must be finite and > 0");
  // NaN and infinities are refused as they are read (tests/cli/scene_file_errors_test.cc).
  ExpectUsageError(panel + " --plate.rho nan",
                   "platebif modes: plate.rho = nan: not a finite number (" + help("plate.rho") + ")");
  ExpectUsageError("modes --ritz.nx 0", "platebif modes: ritz.nx = 0: " + kRitzSizeRule.Rule("nx"));
  ExpectUsageError("modes --ritz.ny 0", "platebif modes: ritz.ny = 0: " + kRitzSizeRule.Rule("ny"));
  ExpectUsageError("modes --scene '" + Scene("internal_rotation.ini") + "' --motion.R inf",
                   "platebif modes: motion.R = inf: not a finite number (" + help("motion.R") + ")");
  ExpectUsageError("modes --scene.kind rotation --motion.gamma2 -1",
                   "platebif modes: motion.gamma2 = -1: " + rule("motion.gamma2"));
}

TEST_F(ModesCli, UnknownOptionsAreUsageErrors) {
  ExpectUsageError("modes --plate.nuu 0.3",
                   "platebif modes: unrecognised option '--plate.nuu'; did you mean '--plate.nu'?");
  // No prefix guessing: a truncated name is not silently completed.
  ExpectUsageError("modes --plate.n 0.3", "platebif modes: unrecognised option '--plate.n'");
  const std::string scene = WriteScene("typo.ini", "[plate]\nnu = 0.3\nnuu = 0.3\n");
  ExpectUsageError("modes --scene '" + scene + "'", "platebif modes: scene file " + scene +
                                                        ", line 3: unrecognised option 'plate.nuu'; did you "
                                                        "mean 'plate.nu'?");
  const std::string stray = WriteScene("stray.ini", "[plate]\nc = 1\n[solver]\ntolerance = 1\n");
  ExpectUsageError("modes --scene '" + stray + "'",
                   "platebif modes: scene file " + stray + ", line 4: unrecognised option 'solver.tolerance'");
  ExpectUsageError("modes extra", "platebif modes: unexpected argument 'extra'; options are --section.key value");
}

TEST_F(ModesCli, MalformedValuesAreUsageErrors) {
  const std::string nu_help = FindOption(SceneOptionTable(), "plate.nu").help;
  ExpectUsageError("modes --plate.nu abc", "platebif modes: plate.nu = abc: not a number (" + nu_help + ")");
  ExpectUsageError("modes --ritz.nx 1.5", "platebif modes: ritz.nx = 1.5: not an integer (" +
                                              FindOption(SceneOptionTable(), "ritz.nx").help + ")");
  const std::string scene = WriteScene("malformed.ini", "[plate]\nnu = 0.3x\n");
  ExpectUsageError("modes --scene '" + scene + "'",
                   "platebif modes: scene file " + scene + ", line 2: plate.nu = 0.3x: not a number (" + nu_help + ")");
}

TEST_F(ModesCli, MissingSceneFileIsAUsageError) {
  const std::string missing = (directory_ / "no_such_scene.ini").string();
  ExpectUsageError("modes --scene '" + missing + "'", "platebif modes: scene file " + missing + ": no such file");
}

TEST_F(ModesCli, ConflictingFormsAreUsageErrors) {
  ExpectUsageError("modes --scene '" + Scene("paper_translation.ini") + "' --plate.c 0.5",
                   "platebif modes: plate.c = 0.5: conflicts with plate.b = 0.5; give the dimensionless form or "
                   "the physical one, not both");
  ExpectUsageError("modes --scene '" + Scene("paper_translation.ini") + "' --motion.p 1",
                   "platebif modes: motion.p = 1: conflicts with motion.A = 200; give the dimensionless form or "
                   "the physical one, not both");
  ExpectUsageError("modes --scene '" + Scene("internal_rotation.ini") + "' --motion.A 1",
                   "platebif modes: motion.A = 1: not an option of a rotation scene (scene.kind = rotation takes "
                   "motion.r or motion.R, and motion.gamma2 or motion.Omega)");
}

}  // namespace
}  // namespace platebif
