// `platebif locus` end to end.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "io/json_reader.h"
#include "tests/cli/cli_test_support.h"
#include "tests/cli/svg_geometry.h"

namespace platebif {
namespace {

using testing_cli::CliTest;
using testing_cli::ReadFile;

class LocusCli : public CliTest {};

TEST_F(LocusCli, OneModeRotationLocusWritesCsvAndThreshold) {
  const auto result =
      Run("locus --scene.kind rotation --motion.r -2 --ritz.basis paper --vary r --from -5 --to 0 --out '" +
          Path("out") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::filesystem::path out = Path("out");
  const std::string csv = ReadFile(out / "locus.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "r,lambda,sigma,physical,kappa,parity,one_mode,rank,iterations,arclength");
  // Every row with a finite load: lambda equals the one-mode column (docs/model.md 4) to 1e-10.
  std::stringstream rows(csv);
  std::string line;
  std::getline(rows, line);
  int checked = 0;
  while (std::getline(rows, line)) {
    std::stringstream cells(line);
    std::string r, lambda, sigma, physical, kappa, parity, one_mode;
    std::getline(cells, r, ',');
    std::getline(cells, lambda, ',');
    std::getline(cells, sigma, ',');
    std::getline(cells, physical, ',');
    std::getline(cells, kappa, ',');
    std::getline(cells, parity, ',');
    std::getline(cells, one_mode, ',');
    if (lambda == "nan" || std::stod(r) > -0.15) continue;
    ++checked;
    EXPECT_NEAR(std::stod(lambda), std::stod(one_mode), 1e-10 * std::stod(one_mode)) << line;
    EXPECT_EQ(parity, "symmetric");
  }
  EXPECT_GE(checked, 20);
  const std::string summary = ReadFile(out / "summary.json");
  EXPECT_NE(summary.find("\"type\": \"threshold\""), std::string::npos);
  EXPECT_NE(summary.find("\"one_mode\": -0.1111111111111111"), std::string::npos);
  EXPECT_NE(summary.find("\"asymptotic_law\""), std::string::npos);
  EXPECT_NE(result.out.find("threshold         at r = -0.11111111111"), std::string::npos) << result.out;
}

// The documented example: an 8-function basis's threshold, where 1/lambda_c
// vanishes a little faster than linearly (docs/commands/locus.md), so the
// event's arclength bracket reaches double precision's resolution before r is
// bracketed to the default 1e-12. The locus is complete (exit 0, status
// completed), the event says it is rounding-limited with its true width, and
// its bracket holds r* from the independent direct problem G0 v = mu G1 v
// (summary.json threshold.ritz).
TEST_F(LocusCli, ARoundingLimitedThresholdIsLocatedToItsBracketAndTheLocusIsComplete) {
  const auto result = Run("locus --scene.kind rotation --motion.r -2 --ritz.nx 8 --vary r --from -5 --to 0 --out '" +
                          Path("out") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  JsonValue summary;
  std::string error;
  ASSERT_TRUE(ParseJson(ReadFile(std::filesystem::path(Path("out")) / "summary.json"), &summary, &error)) << error;
  EXPECT_EQ(summary.Find("summary")->Find("status")->AsString(), "completed");
  const JsonValue& event = summary.Find("events")->Elements().at(0);
  EXPECT_EQ(event.Find("type")->AsString(), "threshold");
  EXPECT_EQ(event.Find("status")->AsString(), "rounding_limited") << event.Find("message")->AsString();
  const double low = event.Find("bracket")->Elements().at(0).AsNumber(HUGE_VAL);
  const double high = event.Find("bracket")->Elements().at(1).AsNumber(-HUGE_VAL);
  const double direct = summary.Find("threshold")->Find("ritz")->AsNumber(HUGE_VAL);
  EXPECT_LE(low, direct);
  EXPECT_GE(high, direct);
  EXPECT_GT(event.Find("precision")->AsNumber(0.0), 1e-12) << "above the default tolerance, as the status says";
  EXPECT_NE(result.out.find(") at the rounding limit"), std::string::npos) << result.out;
  EXPECT_EQ(result.err.find("ended early"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("is located to the rounding limit"), std::string::npos) << result.err;
}

TEST_F(LocusCli, PlotDrawsTheLocusFromItsCsvOnly) {
  ASSERT_EQ(
      Run("locus --scene.kind rotation --motion.r -2 --ritz.nx 8 --vary r --from -5 --to 0 --out '" + Path("out") + "'")
          .exit_code,
      0);
  const auto plot = Run("plot '" + Path("out") + "'");
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  const std::filesystem::path out = Path("out");
  EXPECT_GT(std::filesystem::file_size(out / "locus.png"), 1000u);
  EXPECT_GT(std::filesystem::file_size(out / "locus.svg"), 1000u);
  const std::string script = ReadFile(out / "plot.gp");
  EXPECT_NE(script.find("'locus.csv'"), std::string::npos);
  EXPECT_EQ(script.find("branch_"), std::string::npos) << "a locus script reads only locus.csv";
  EXPECT_NE(script.find("threshold, r = "), std::string::npos) << "the located threshold is marked";
  // Towards the softening threshold gamma^2_c diverges (docs/model.md 6): far more than a decade, a log axis.
  EXPECT_NE(script.find("set logscale y"), std::string::npos);
  EXPECT_NE(script.find("critical γ² (log scale)"), std::string::npos) << "gamma^2 as the other pictures write it";
  // The threshold's caption is a key entry outside the plot (the curve runs
  // up the plot's right edge towards it), and no text covers a curve.
  const std::string svg = ReadFile(out / "locus.svg");
  const testing_svg::SvgBox area = testing_svg::PlotArea(svg);
  bool in_key = false;
  for (const testing_svg::SvgText& text : testing_svg::Texts(svg)) {
    if (text.text.rfind("threshold, r = ", 0) != 0) continue;
    in_key = text.box.y1 < area.y0;
  }
  EXPECT_TRUE(in_key) << "the threshold is named in the key above the plot";
  testing_svg::ExpectNoTextOnCurves(out / "locus.svg");
}

// The load axis is chosen from the data: critical loads within a decade
// (p_c of the plate against c, all between 7 and 8 here, read from locus.csv)
// get a linear axis, so they are not flattened by a log scale; the names are
// the pictures' symbols, and the title names the basis.
TEST_F(LocusCli, PlotChoosesItsLoadAxisFromTheData) {
  ASSERT_EQ(Run("locus --scene.kind translation --ritz.nx 6 --vary c --from 0.5 --to 1 --out '" + Path("out") + "'")
                .exit_code,
            0);
  const std::filesystem::path out = Path("out");
  std::stringstream rows(ReadFile(out / "locus.csv"));
  std::string line;
  std::getline(rows, line);
  double low = HUGE_VAL, high = 0.0;
  while (std::getline(rows, line)) {
    std::stringstream cells(line);
    std::string c, lambda;
    std::getline(cells, c, ',');
    std::getline(cells, lambda, ',');
    if (lambda == "nan") continue;
    low = std::min(low, std::stod(lambda));
    high = std::max(high, std::stod(lambda));
  }
  ASSERT_GT(low, 0.0);
  ASSERT_LT(high, 10.0 * low) << "the loads span less than a decade";
  ASSERT_EQ(Run("plot '" + Path("out") + "' --format svg").exit_code, 0);
  const std::string script = ReadFile(out / "plot.gp");
  EXPECT_EQ(script.find("logscale"), std::string::npos);
  const std::string svg = ReadFile(out / "locus.svg");
  EXPECT_EQ(svg.find("log scale"), std::string::npos);
  EXPECT_NE(svg.find("critical p"), std::string::npos);
  EXPECT_NE(svg.find("basis 6 × "), std::string::npos) << "the title names the discretization";
}

TEST_F(LocusCli, VaryingRInTranslationIsAUsageError) {
  const auto result = Run("locus --scene.kind translation --vary r --from -1 --to 0 --out '" + Path("out") + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err,
            "platebif locus: --vary = r: the hub radius enters only a rotation scene (scene.kind = rotation)\n");
}

TEST_F(LocusCli, EmptyRangeIsAUsageError) {
  const auto result = Run("locus --scene.kind translation --vary nu --from 0.3 --to 0.1 --out '" + Path("out") + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "platebif locus: --to = 0.1: the range is empty; --to must exceed --from = 0.3\n");
  EXPECT_FALSE(std::filesystem::exists(Path("out")));
}

}  // namespace
}  // namespace platebif
