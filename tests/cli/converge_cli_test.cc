// `platebif converge` and `--tol` on modes and trace, run as a user would.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "io/json_reader.h"
#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

using testing_cli::CliTest;
using testing_cli::ReadFile;
using testing_cli::RunResult;

constexpr double kGreenhill = 7.8373474389434839;  // (9/4) j^2, j the first zero of J_{-1/3}

std::string Scene(const std::string& name) { return "--scene '" + testing_cli::ShippedScene(name) + "'"; }

double RelativeError(double actual, double expected) { return std::abs(actual - expected) / std::abs(expected); }

JsonValue Parse(const std::string& text) {
  JsonValue value;
  std::string error;
  EXPECT_TRUE(ParseJson(text, &value, &error)) << error << "\n" << text.substr(0, 400);
  return value;
}

// The number at a path of object keys, NaN if absent or null.
double NumberAt(const JsonValue& root, std::initializer_list<const char*> path) {
  const JsonValue* value = &root;
  for (const char* key : path) {
    value = value->Find(key);
    if (value == nullptr) return std::nan("");
  }
  return value->AsNumber(std::nan(""));
}

class ConvergeCli : public CliTest {
 protected:
  void ExpectUsageError(const std::string& arguments, const std::string& message) const {
    const RunResult result = Run(arguments);
    EXPECT_EQ(result.exit_code, 2) << "platebif " << arguments;
    EXPECT_EQ(result.err, message + "\n") << "platebif " << arguments;
    EXPECT_EQ(result.out, "");
  }
};

// The strip's p_c reaches 1e-12 relative against
// Greenhill with at most 16 functions and stays there; the table decreases.
TEST_F(ConvergeCli, StripConvergesToGreenhillWithAtMostSixteenFunctions) {
  const RunResult result =
      Run("converge " + Scene("paper_translation.ini") + " --plate.model strip --tol 1e-12 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const JsonValue json = Parse(result.out);
  const JsonValue* runs = json.Find("runs");
  ASSERT_NE(runs, nullptr);
  ASSERT_EQ(runs->Elements().size(), 11u);
  double previous = INFINITY;
  int first_within = 0;
  for (const JsonValue& run : runs->Elements()) {
    const int nx = static_cast<int>(NumberAt(run, {"discretization", "nx"}));
    const double critical = NumberAt(run, {"critical_load", "value"});
    EXPECT_LE(critical, previous * (1.0 + 1e-14)) << "nx = " << nx << ": Ritz values decrease";
    EXPECT_FALSE(run.Find("critical_load")->Find("increased")->AsBool(true)) << "nx = " << nx;
    previous = critical;
    if (RelativeError(critical, kGreenhill) <= 1e-12) {
      if (first_within == 0) first_within = nx;
    } else {
      EXPECT_EQ(first_within, 0) << "nx = " << nx << " left Greenhill's value after nx = " << first_within;
    }
    EXPECT_EQ(run.Find("post_buckling")->Find("status")->AsString(), "converged") << "nx = " << nx;
  }
  EXPECT_GT(first_within, 0);
  EXPECT_LE(first_within, 16);
  EXPECT_TRUE(json.Find("warnings")->Elements().empty());
  const JsonValue* tolerance = json.Find("tolerance");
  ASSERT_NE(tolerance, nullptr);
  EXPECT_TRUE(tolerance->Find("reached")->AsBool());
  EXPECT_LE(NumberAt(*tolerance, {"pick", "size"}), 16);
  EXPECT_LT(RelativeError(NumberAt(*tolerance, {"value"}), kGreenhill), 1e-12);
  EXPECT_NEAR(NumberAt(json, {"post_buckling", "load"}), 1.5 * kGreenhill, 1e-12);
}

// `converge --tol 1e-6` on the c = 1 plate picks a
// discretization whose p_c is within 1e-6 of a much finer run.
TEST_F(ConvergeCli, PlateToleranceOneInAMillionHoldsAgainstAMuchFinerRun) {
  const std::string plate = Scene("paper_translation.ini") + " --plate.b 1";
  const RunResult converge = Run("converge " + plate + " --ritz.ny 8 --tol 1e-6 --load-factor 0 --json");
  ASSERT_EQ(converge.exit_code, 0) << converge.err;
  const JsonValue json = Parse(converge.out);
  const JsonValue* tolerance = json.Find("tolerance");
  ASSERT_NE(tolerance, nullptr);
  ASSERT_TRUE(tolerance->Find("reached")->AsBool()) << converge.out.substr(0, 2000);
  const double picked = NumberAt(*tolerance, {"value"});
  const int nx = static_cast<int>(NumberAt(*tolerance, {"pick", "nx"}));
  EXPECT_EQ(tolerance->Find("pick")->Find("symmetry")->AsString(), "all") << "the scene's own subspace";
  EXPECT_LE(NumberAt(*tolerance, {"estimate"}), 1e-6);
  ASSERT_LE(nx, 32);

  const RunResult fine =
      Run("modes " + plate + " --ritz.nx 40 --ritz.ny 40 --ritz.symmetry symmetric --modes.count 1 --json");
  ASSERT_EQ(fine.exit_code, 0) << fine.err;
  const double finer = Parse(fine.out).Find("critical_loads")->Elements().front().Find("lambda")->AsNumber(0.0);
  EXPECT_LT(finer, picked) << "Ritz upper bounds";
  EXPECT_LE(RelativeError(picked, finer), 1e-6) << "picked " << tolerance->Find("pick")->Find("basis")->AsString()
                                                << " nx = " << nx << ": " << picked << ", legendre 40 x 40: " << finer;
}

TEST_F(ConvergeCli, TextTableMarksTheReferenceAndThePick) {
  const RunResult result = Run("converge " + Scene("internal_rotation.ini") + " --plate.model strip --tol 1e-10");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("legendre strip\n"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("<- reference"), std::string::npos);
  EXPECT_NE(result.out.find("<- --tol 1e-10"), std::string::npos);
  EXPECT_NE(result.out.find("gamma_c^2"), std::string::npos);
  EXPECT_EQ(result.out.find("warning:"), std::string::npos) << "no Ritz value may increase";
  EXPECT_NE(result.out.find("completed: 11 runs"), std::string::npos);
}

// The picture plots the error against the problem size n, each point labelled
// with its nx: every (nx, n) of convergence.dat with a finite error appears.
TEST_F(ConvergeCli, PlotWritesTheErrorAgainstSizePicture) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const RunResult result =
      Run("converge " + Scene("paper_translation.ini") + " --plate.model strip --plot '" + Path("pictures") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : {"convergence.dat", "convergence.gp", "convergence.png", "convergence.svg"}) {
    const std::filesystem::path file = std::filesystem::path(Path("pictures")) / name;
    EXPECT_TRUE(std::filesystem::exists(file) && std::filesystem::file_size(file) > 0) << name;
  }
  const std::string data = ReadFile(Path("pictures") + "/convergence.dat");
  EXPECT_NE(data.find("# legendre strip"), std::string::npos);
  const std::string svg = ReadFile(Path("pictures") + "/convergence.svg");
  EXPECT_NE(svg.find("problem size n"), std::string::npos);
  EXPECT_EQ(svg.find("time [s]"), std::string::npos) << "no wall time axis";
  // The point labels are the SVG's 9 pt texts (axis tics and titles are 12 pt).
  std::multiset<std::string> labels, expected;
  const std::regex label("font-size=\"9.00\"[^>]*>\\s*<text><tspan[^>]*>([^<]*)</tspan>");
  for (std::sregex_iterator it(svg.begin(), svg.end(), label), end; it != end; ++it) labels.insert((*it)[1]);
  std::stringstream rows(data);
  for (std::string line; std::getline(rows, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream cells(line);
    std::string nx, n, seconds, error, seconds_total, error_tip;
    cells >> nx >> n >> seconds >> error >> seconds_total >> error_tip;
    if (error != "?") expected.insert(nx);
    if (error_tip != "?") expected.insert(nx);  // the second panel: the tip at the post-buckled load
  }
  ASSERT_NE(svg.find("relative error of the tip W/h"), std::string::npos) << "the scene has a post-buckled load";
  EXPECT_GE(expected.size(), 3u);
  EXPECT_EQ(labels, expected) << "every point with an error, labelled with its nx";

  // The n axis spans the data, not the enclosing decades: the points (marker
  // centres) cover at least 3/4 of the plot's width (n_min / 1.25 to 1.25 n_max
  // on a log axis leaves 2 log 1.25 / log(n_max / n_min) of margin; the strip's
  // 4..24 gives 80 %, the decades 1..100 gave 39 %).
  double border_left = HUGE_VAL, border_right = -HUGE_VAL;
  const std::regex border("d='M([-0-9.]+),[-0-9.]+ L[-0-9.]+,[-0-9.]+ L([-0-9.]+),[-0-9.]+ L[-0-9.]+,[-0-9.]+ L");
  for (std::sregex_iterator it(svg.begin(), svg.end(), border), end; it != end; ++it) {
    border_left = std::min(border_left, std::stod((*it)[1]));
    border_right = std::max(border_right, std::stod((*it)[2]));
  }
  double left = HUGE_VAL, right = -HUGE_VAL;
  const std::regex point("<use xlink:href='#gpPt[0-9]+' transform='translate\\(([-0-9.]+),");
  const std::string plotted = svg.substr(svg.find("<g id=\"gnuplot_plot_"));
  for (std::sregex_iterator it(plotted.begin(), plotted.end(), point), end; it != end; ++it) {
    const double x = std::stod((*it)[1]);
    if (x < border_left || x > border_right) continue;  // the key's sample
    left = std::min(left, x);
    right = std::max(right, x);
  }
  ASSERT_LT(border_left, border_right) << "the plot's border was not found";
  EXPECT_GE((right - left) / (border_right - border_left), 0.75) << "the points fill the n axis";
}

TEST_F(ConvergeCli, RejectsBadInput) {
  const std::string scene = Scene("paper_translation.ini");
  ExpectUsageError("converge " + scene + " --tol 0", "platebif converge: --tol 0: must satisfy 1e-13 <= tol <= 0.1");
  ExpectUsageError("converge " + scene + " --load-factor 0.5",
                   "platebif converge: --load-factor 0.5: must be 0 (no post-buckled state) or 1 < F <= 1e+06");
  ExpectUsageError("converge " + scene + " --ritz.basis paper --ritz.nx 1",
                   "platebif converge: ritz.basis = paper: has one function, nothing to converge; use ritz.basis = "
                   "legendre");
  ExpectUsageError("modes " + scene + " --ritz.basis paper --ritz.nx 1 --tol 1e-6",
                   "platebif modes: --tol 1e-06: ritz.basis = paper has one function; --tol needs ritz.basis = "
                   "legendre");
  ExpectUsageError("trace " + scene + " --tol 2 --out '" + Path("x") + "'",
                   "platebif trace: --tol 2: must satisfy 1e-13 <= tol <= 0.1");
}

TEST_F(ConvergeCli, ModesToleranceCertifiesEveryValueOfTheStrip) {
  const RunResult result = Run("modes " + Scene("paper_translation.ini") + " --plate.model strip --tol 1e-12 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const JsonValue json = Parse(result.out);
  EXPECT_EQ(json.Find("accuracy")->Find("status")->AsString(), "reached") << result.out;
  EXPECT_LE(NumberAt(json, {"accuracy", "worst_error_estimate"}), 1e-12);
  EXPECT_EQ(NumberAt(json, {"discretization", "ny"}), 1);
  EXPECT_EQ(json.Find("discretization")->Find("model")->AsString(), "strip");
  // Greenhill's closed form (docs/model.md 7) within the certified estimate.
  const JsonValue& first = json.Find("critical_loads")->Elements().front();
  const double critical = first.Find("lambda")->AsNumber(0.0);
  EXPECT_LE(RelativeError(critical, kGreenhill), 2.0 * first.Find("error_estimate")->AsNumber(0.0) + 1e-15);
  for (const char* list : {"critical_loads", "frequencies"}) {
    for (const JsonValue& value : json.Find(list)->Elements()) {
      EXPECT_LE(value.Find("error_estimate")->AsNumber(1.0), 1e-12) << list;
    }
  }
}

TEST_F(ConvergeCli, TraceToleranceIsRecordedInTheSummary) {
  const RunResult result = Run("trace " + Scene("internal_rotation.ini") +
                               " --plate.model strip --tol 1e-10 --quiet --out '" + Path("diagram") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("error estimate "), std::string::npos) << result.out;
  const JsonValue summary = Parse(ReadFile(Path("diagram") + "/summary.json"));
  const JsonValue* accuracy = summary.Find("accuracy");
  ASSERT_NE(accuracy, nullptr);
  EXPECT_EQ(accuracy->Find("status")->AsString(), "reached");
  const JsonValue& critical = accuracy->Find("critical_loads")->Elements().front();
  EXPECT_LE(critical.Find("error_estimate")->AsNumber(1.0), 1e-10);
  // The located gamma_c^2 of the r = -2 strip against the strip's converged
  // value (legendre strip at nx = 40, where it has reached rounding).
  const double located = summary.Find("special_points")->Elements().front().Find("lambda")->AsNumber(0.0);
  EXPECT_LT(RelativeError(located, 4.18866219566106), 1e-10);
}

}  // namespace
}  // namespace platebif
