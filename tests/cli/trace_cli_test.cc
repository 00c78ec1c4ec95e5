// `platebif trace` end to end: the real executable, its files and its errors.

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

using testing_cli::CliTest;
using testing_cli::ReadFile;
using testing_cli::ShippedScene;
using testing_cli::SplitCsvLine;

// The first number after "key": in a JSON text (the writer prints round-trip digits).
double FirstNumber(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\": ");
  EXPECT_NE(at, std::string::npos) << "no key " << key;
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

class TraceCli : public CliTest {
 protected:
  // A dimensionless strip scene (plate.model = strip): translation, 12 functions.
  std::string StripScene() const {
    return WriteFile("strip.ini",
                     "[scene]\nkind = translation\n[plate]\nmodel = strip\nc = 0.5\nnu = 0.3\n[motion]\np = 0\n"
                     "[ritz]\nnx = 12\n[continuation]\nto = 16\n");
  }
};

TEST_F(TraceCli, WritesDocumentedFilesWithGreenhillPitchfork) {
  const auto result = Run("trace --scene '" + StripScene() + "' --out '" + Path("out") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err << result.out;
  const std::filesystem::path out = Path("out");
  const std::string summary = ReadFile(out / "summary.json");
  // Greenhill's heavy column (docs/model.md 7); 12 functions reach 6e-14, location 1e-12.
  const double lambda = FirstNumber(summary.substr(summary.find("\"special_points\"")), "lambda");
  EXPECT_NEAR(lambda, 7.837347438943, 1e-12 * 7.837347438943);
  for (const char* key : {"\"special_points\"", "\"branches\"", "\"timings\"", "\"scene\"", "\"discretization\"",
                          "\"type\": \"pitchfork\"", "\"kappa\"", "\"physical\"", "\"file\""}) {
    EXPECT_NE(summary.find(key), std::string::npos) << "summary.json lacks " << key;
  }
  const std::string trivial = ReadFile(out / "branch_0_primary.csv");
  const std::string header = trivial.substr(0, trivial.find('\n'));
  const std::vector<std::string> columns = SplitCsvLine(header);
  for (const char* column : {"point", "arclength", "lambda", "physical", "tip", "tip_m", "norm", "morse_index",
                             "stable", "varpi_1", "varpi_5", "hz_1", "hz_5", "iterations", "ds"}) {
    EXPECT_NE(std::find(columns.begin(), columns.end(), column), columns.end()) << "no column " << column;
  }
  // The last row of the trivial branch sits on p = 16 with Morse index 1.
  std::stringstream rows(trivial);
  std::string line, last;
  while (std::getline(rows, line))
    if (!line.empty()) last = line;
  const std::vector<std::string> cells = SplitCsvLine(last);
  ASSERT_EQ(cells.size(), columns.size());
  EXPECT_DOUBLE_EQ(std::stod(cells[2]), 16.0);
  EXPECT_EQ(cells[7], "1");
  EXPECT_EQ(cells[3], "nan") << "a dimensionless scene has no physical load";
  EXPECT_TRUE(std::filesystem::exists(out / "branch_1_bif1+.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "branch_2_bif1-.csv"));
  const std::string table = ReadFile(out / "b.platebif");
  EXPECT_EQ(table.rfind("    0          PT  TY      LAB", 0), 0u) << "AUTO header first";
  EXPECT_NE(table.find("\n    1 "), std::string::npos);
  // No staging directory is left behind.
  for (const auto& entry : std::filesystem::directory_iterator(directory_)) {
    EXPECT_EQ(entry.path().filename().string().find(".out.partial"), std::string::npos);
  }
}

TEST_F(TraceCli, PhysicalParameterCarriesBothUnits) {
  // The shipped paper scene is physical: A [m/s^2] = p D / (rho h a^3); as
  // a strip it buckles at Greenhill's p_c (docs/model.md 7).
  const auto result =
      Run("trace --scene '" + ShippedScene("paper_translation.ini") +
          "' --plate.model strip --continuation.parameter A --continuation.to 900 --out '" + Path("out") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string summary = ReadFile(std::filesystem::path(Path("out")) / "summary.json");
  const std::string special = summary.substr(summary.find("\"special_points\""));
  const double lambda = FirstNumber(special, "lambda"), physical = FirstNumber(special, "physical");
  // D = E h^3 / (12 (1 - nu^2)), A = p D / (rho h a^3) for the scene's aluminium panel.
  const double rigidity = 7.0e10 * 0.005 * 0.005 * 0.005 / (12.0 * (1.0 - 0.09));
  EXPECT_NEAR(physical, lambda * rigidity / (2700.0 * 0.005), 1e-12 * physical);
  EXPECT_NEAR(lambda, 7.837347438943, 1e-10 * 7.837347438943);
}

TEST_F(TraceCli, ExistingOutputDirectoryIsRefusedWithoutForce) {
  // A directory of someone's own files: refused with and without --force,
  // before the work (the test seam signals at its first poll,
  // cli/interrupt_signal.h: a refusal after it would end with exit 130).
  const std::string before_the_work = "PLATEBIF_TEST_SIGNAL_IN=poll";
  std::filesystem::create_directories(Path("mine"));
  WriteFile("mine/keep.txt", "mine");
  for (const char* force : {"", " --force"}) {
    const auto refused =
        Run("trace --scene '" + StripScene() + "' --out '" + Path("mine") + "'" + force, before_the_work);
    EXPECT_EQ(refused.exit_code, 2);
    EXPECT_NE(refused.err.find("is a directory platebif did not write"), std::string::npos) << refused.err;
    EXPECT_EQ(ReadFile(std::filesystem::path(Path("mine")) / "keep.txt"), "mine") << "nothing damaged";
  }
  // platebif's own result: refused without --force, replaced with it.
  ASSERT_EQ(Run("trace --scene '" + StripScene() + "' --out '" + Path("out") + "'").exit_code, 0);
  const auto refused = Run("trace --scene '" + StripScene() + "' --out '" + Path("out") + "'", before_the_work);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("exists; pass --force to replace it"), std::string::npos) << refused.err;
  const auto forced = Run("trace --scene '" + StripScene() + "' --out '" + Path("out") + "' --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(Path("out")) / "summary.json"));
}

TEST_F(TraceCli, EmptyLoadRangeIsAUsageError) {
  const auto result =
      Run("trace --scene '" + StripScene() + "' --continuation.from 5 --continuation.to 5 --out '" + Path("out") + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err,
            "platebif trace: continuation.to = 5: the load range is empty; continuation.to must exceed "
            "continuation.from = 5\n");
  EXPECT_FALSE(std::filesystem::exists(Path("out")));
}

TEST_F(TraceCli, RestSceneHasNoLoadToContinue) {
  const auto result = Run("trace --scene '" + ShippedScene("square_plate_rest.ini") + "' --out '" + Path("out") + "'");
  EXPECT_EQ(result.exit_code, 2);
  // The value came from the file, so the message names its line (docs/scenes.md, "Bad input").
  EXPECT_EQ(result.err, "platebif trace: scene file " + ShippedScene("square_plate_rest.ini") +
                            ", line 12: scene.kind = rest: has no load to continue in; use translation or rotation\n");
}

TEST_F(TraceCli, UnreachableResidualToleranceEndsIncompleteWithReason) {
  // The trivial branch is exact (residual 0), the buckled ones cannot reach 1e-30.
  const auto result =
      Run("trace --scene '" + StripScene() + "' --continuation.residual_tol 1e-30 --out '" + Path("out") + "'");
  // Valid data with branches that ended early for a numerical reason is a result (exit 0),
  // said on stderr and in summary.json.
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_NE(result.err.find("platebif trace: warning: some branches ended early (summary.json status \"incomplete\")"),
            std::string::npos)
      << result.err;
  const std::string summary = ReadFile(std::filesystem::path(Path("out")) / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"incomplete\""), std::string::npos);
  EXPECT_NE(summary.find("not started"), std::string::npos) << summary.substr(0, 2000);
}

TEST_F(TraceCli, DepthZeroTracesOnlyTheTrivialBranch) {
  // --depth bounds the recursion of branch switching: 0 = no switching.
  const auto result = Run("trace --scene '" + StripScene() + "' --depth 0 --out '" + Path("out") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(Path("out")) / "branch_0_primary.csv"));
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(Path("out")) / "branch_1_bif1+.csv"));
  const auto negative = Run("trace --scene '" + StripScene() + "' --depth -1 --out '" + Path("out2") + "'");
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_EQ(negative.err, "platebif trace: --depth = -1: must be >= 0\n");
}

TEST_F(TraceCli, HelpListsContinuationOptionsWithDefaults) {
  const auto result = Run("trace --help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* option : {"--continuation.parameter", "--continuation.from", "--continuation.to",
                             "--continuation.tol", "--continuation.ds_max", "--out", "--force", "--plate.nu"}) {
    EXPECT_NE(result.out.find(option), std::string::npos) << "help lacks " << option;
  }
  EXPECT_NE(result.out.find("(=1e-12)"), std::string::npos) << "the location tolerance default is shown";
}

}  // namespace
}  // namespace platebif
