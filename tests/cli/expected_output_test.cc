// The shipped scenes' CSV and JSON outputs against committed expected files
// (tests/cli/expected/), compared by value, not by bytes.
//
// The expected files were written by the executable, by exactly the command
// lines of kModesCases and kTraceCases below (with --out DIR for trace and
// stdout for modes --json), and rewritten only where the layout changed on
// purpose, each time checked value by value against the files they replace
// (the last time for the special points' discretization estimates: a
// pitchfork whose critical load is not certified has lambda and physical null,
// its located load under uncertified_value, and error_estimate with
// error_method or error_reason; every other value the same).
// Everything must match:
//   - strings exactly;
//   - numbers to 1e-9 relative: every value is deterministic for a given
//     build, and 1e-9 leaves room for a different order of floating-point
//     operations (the values are located to 1e-12 and the corrector stops at
//     residual 1e-10, so a change of the numerics larger than 1e-9 is real);
//     a CSV column is compared relative to its largest magnitude, so a value
//     that is zero up to rounding (the trivial branch's tip) is held to the
//     column's scale, not to its own;
//   - quantities that are rounding-level by construction (a residual, the
//     width of a location bracket, the crossing eigenvalue at the located
//     point) to the absolute level 1e-10, the scenes' residual_tol, below
//     which they carry no information;
//   - error estimates to their noise level 1e-12 absolute, and frequency
//     columns as signed squares (the eigenvalues they come from), see below;
//   - wall-clock times are skipped.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/json_writer.h"
#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

using testing_cli::CliTest;
using testing_cli::ReadFile;
using testing_cli::ShippedScene;
using testing_cli::SplitCsvLine;

constexpr double kRelativeTolerance = 1e-9;
constexpr double kRoundingLevel = 1e-10;
// b.platebif prints 8 significant digits (%.7E): a value that moves by 1e-9
// may round to the neighbouring last digit.
constexpr double kAutoTableTolerance = 2e-7;

bool IsWallClock(const std::string& key) {
  return key == "timings" || key == "seconds" || key.rfind("seconds_", 0) == 0 ||
         (key.size() > 2 && key.compare(key.size() - 2, 2, "_s") == 0);
}

bool IsRoundingLevel(const std::string& key) {
  return key == "residual" || key == "precision" || key == "crossing_eigenvalue" || key == "mirror_max_residual";
}

// An error estimate is a relative error obtained from differences of nearly
// equal values of successive refinements, so its own absolute uncertainty is
// the estimator's noise level (1e-12 relative for the plate families,
// studies/refinement_error.h), not a fraction of the estimate: the same run
// built for SSE2 instead of AVX-512 moves a 1.5e-10 estimate by 9e-15.
constexpr double kEstimateNoise = 1e-12;
bool IsErrorEstimate(const std::string& key) { return key == "error_estimate" || key == "worst_error_estimate"; }

// Frequencies are square roots of the pencil's eigenvalues mu = varpi^2,
// whose rounding is relative to the largest |mu| of the column; next to a
// branch point (mu = 0) the square root magnifies an absolute 1e-12 in mu to
// 1e-6 in varpi and may flip its sign. They are compared as signed squares.
bool IsFrequencyColumn(const std::string& column) {
  return column.rfind("varpi_", 0) == 0 || column.rfind("hz_", 0) == 0;
}
double SignedSquare(double value) { return value * std::abs(value); }

bool NumbersAgree(double actual, double expected, double scale, bool rounding_level) {
  if (std::isnan(actual) || std::isnan(expected)) return std::isnan(actual) && std::isnan(expected);
  if (rounding_level) return std::abs(actual - expected) <= kRoundingLevel;
  return std::abs(actual - expected) <= kRelativeTolerance * scale;
}

using Json = nlohmann::ordered_json;

// Every difference between `actual` and `expected` at `path`, one per line.
void CompareJson(const Json& actual, const Json& expected, const std::string& path, const std::string& key,
                 std::string* differences) {
  if (actual.is_number() && expected.is_number()) {
    const double a = actual.get<double>(), e = expected.get<double>();
    const bool agree = IsErrorEstimate(key)
                           ? std::abs(a - e) <= kEstimateNoise
                           : NumbersAgree(a, e, std::max(std::abs(a), std::abs(e)), IsRoundingLevel(key));
    if (!agree) {
      *differences += path + ": " + actual.dump() + " against " + expected.dump() + "\n";
    }
    return;
  }
  if (actual.is_string() && expected.is_string()) {
    if (actual.get<std::string>() != expected.get<std::string>()) {
      *differences += path + ": " + actual.dump() + " against " + expected.dump() + "\n";
    }
    return;
  }
  if (actual.type() != expected.type()) {
    *differences += path + ": " + actual.dump() + " against " + expected.dump() + "\n";
    return;
  }
  if (actual.is_array()) {
    if (actual.size() != expected.size()) {
      *differences +=
          path + ": " + std::to_string(actual.size()) + " elements against " + std::to_string(expected.size()) + "\n";
      return;
    }
    for (size_t i = 0; i < actual.size(); ++i) {
      CompareJson(actual[i], expected[i], path + "[" + std::to_string(i) + "]", key, differences);
    }
    return;
  }
  if (actual.is_object()) {
    std::vector<std::string> seen;
    for (const auto& [actual_key, value] : actual.items()) {
      if (IsWallClock(actual_key)) continue;
      seen.push_back(actual_key);
      if (!expected.contains(actual_key)) {
        *differences += path + "." + actual_key + ": not in the expected file\n";
        continue;
      }
      CompareJson(value, expected.at(actual_key), path + "." + actual_key, actual_key, differences);
    }
    for (const auto& [expected_key, value] : expected.items()) {
      if (!IsWallClock(expected_key) && std::find(seen.begin(), seen.end(), expected_key) == seen.end()) {
        *differences += path + "." + expected_key + ": missing\n";
      }
    }
    return;
  }
  if (actual != expected) *differences += path + ": " + actual.dump() + " against " + expected.dump() + "\n";
}

void ExpectJsonMatches(const std::string& actual_text, const std::filesystem::path& expected_file) {
  SCOPED_TRACE(expected_file.string());
  const Json actual = Json::parse(actual_text);
  const Json expected = Json::parse(ReadFile(expected_file));
  ASSERT_TRUE(actual.is_object());
  EXPECT_EQ(actual.value("schema", std::string()), kJsonSchema);
  std::string differences;
  CompareJson(actual, expected, "", "", &differences);
  EXPECT_EQ(differences, "");
}

std::vector<std::vector<std::string>> ReadTable(const std::string& text, bool csv) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (csv) {
      rows.push_back(SplitCsvLine(line));
      continue;
    }
    std::stringstream words(line);
    std::vector<std::string> cells;
    for (std::string word; words >> word;) cells.push_back(word);
    rows.push_back(cells);
  }
  return rows;
}

bool ParseNumber(const std::string& cell, double* value) {
  char* end = nullptr;
  *value = std::strtod(cell.c_str(), &end);
  return !cell.empty() && end == cell.c_str() + cell.size();
}

// A table (CSV with a header row, or b.platebif whose header rows start with
// 0) compared cell by cell; numbers relative to their column's largest
// magnitude in the expected file.
void ExpectTableMatches(const std::filesystem::path& actual_file, const std::filesystem::path& expected_file,
                        bool csv) {
  SCOPED_TRACE(expected_file.string());
  auto actual = ReadTable(ReadFile(actual_file), csv);
  const auto expected = ReadTable(ReadFile(expected_file), csv);
  ASSERT_EQ(actual.size(), expected.size());
  ASSERT_FALSE(expected.empty());
  const std::vector<std::string>& header = expected.front();
  std::vector<double> scale(header.size(), 0.0);
  for (const auto& row : expected) {
    for (size_t j = 0; j < row.size() && j < scale.size(); ++j) {
      double value = 0.0;
      if (ParseNumber(row[j], &value) && std::isfinite(value)) scale[j] = std::max(scale[j], std::abs(value));
    }
  }
  std::string differences;
  for (size_t i = 0; i < actual.size(); ++i) {
    ASSERT_EQ(actual[i].size(), expected[i].size()) << "row " << i;
    for (size_t j = 0; j < actual[i].size(); ++j) {
      const std::string& a = actual[i][j];
      const std::string& e = expected[i][j];
      const std::string column = j < header.size() ? header[j] : "";
      double a_value = 0.0, e_value = 0.0;
      bool agree;
      if (ParseNumber(a, &a_value) && ParseNumber(e, &e_value)) {
        if (csv && IsFrequencyColumn(column)) {
          agree = NumbersAgree(SignedSquare(a_value), SignedSquare(e_value), scale[j] * scale[j], false);
        } else {
          agree = csv ? NumbersAgree(a_value, e_value, scale[j], IsRoundingLevel(column))
                      : std::abs(a_value - e_value) <= kAutoTableTolerance * std::max(scale[j], 1e-300);
        }
      } else {
        agree = a == e;
      }
      if (!agree) differences += "row " + std::to_string(i) + " " + column + ": " + a + " against " + e + "\n";
    }
  }
  EXPECT_EQ(differences, "");
}

struct Case {
  const char* scene;
  const char* arguments;  // after --scene FILE
};

// modes on paper_translation chooses its own discretization (the accuracy
// block); the others use a small explicit basis so the test stays fast.
constexpr Case kModesCases[] = {
    {"paper_translation", ""},
    {"internal_rotation", " --ritz.nx 8 --ritz.ny 4"},
    {"external_rotation", " --ritz.nx 8 --ritz.ny 4"},
    {"square_plate_rest", " --ritz.nx 8 --ritz.ny 4"},
};
constexpr Case kTraceCases[] = {
    {"paper_translation", " --ritz.nx 8 --ritz.ny 4"},
    {"internal_rotation", " --ritz.nx 8 --ritz.ny 4"},
    {"external_rotation", " --ritz.nx 8 --ritz.ny 4"},
};

std::filesystem::path Expected(const std::string& name) {
  return std::filesystem::path(PLATEBIF_SOURCE_DIR) / "tests" / "cli" / "expected" / name;
}

using ExpectedOutputCli = CliTest;

TEST_F(ExpectedOutputCli, ModesJsonOfShippedScenesMatchesExpectedFiles) {
  for (const Case& c : kModesCases) {
    const auto result = Run("modes --scene '" + ShippedScene(std::string(c.scene) + ".ini") + "' --json" + c.arguments);
    ASSERT_EQ(result.exit_code, 0) << c.scene << result.err;
    ExpectJsonMatches(result.out, Expected(std::string(c.scene) + "_modes.json"));
  }
}

TEST_F(ExpectedOutputCli, TraceFilesOfShippedScenesMatchExpectedFiles) {
  for (const Case& c : kTraceCases) {
    const std::filesystem::path out = Path(c.scene);
    const auto result = Run("trace --scene '" + ShippedScene(std::string(c.scene) + ".ini") + "' --out '" +
                            out.string() + "'" + c.arguments);
    ASSERT_EQ(result.exit_code, 0) << c.scene << result.err;
    const std::filesystem::path expected = Expected(std::string(c.scene) + "_trace");
    ExpectJsonMatches(ReadFile(out / "summary.json"), expected / "summary.json");
    ExpectTableMatches(out / "b.platebif", expected / "b.platebif", false);
    size_t branches = 0;
    for (const auto& entry : std::filesystem::directory_iterator(expected)) {
      if (entry.path().extension() != ".csv") continue;
      ++branches;
      ExpectTableMatches(out / entry.path().filename(), entry.path(), true);
    }
    size_t written = 0;
    for (const auto& entry : std::filesystem::directory_iterator(out)) written += entry.path().extension() == ".csv";
    EXPECT_EQ(written, branches) << c.scene;
    EXPECT_GT(branches, 0u);
  }
}

}  // namespace
}  // namespace platebif
