// The grid of a sweep (settings/sweep_grid.h): --vary specs, crossed and
// zipped cases, and the messages of bad specs.

#include "settings/sweep_grid.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/number_text.h"
#include "io/usage_error.h"

namespace platebif {
namespace {

double Value(const std::string& text) {
  double value = NAN;
  EXPECT_EQ(ReadFiniteDouble(text, &value), NumberText::kNumber) << text;
  return value;
}

std::string ErrorOf(const std::string& spec) {
  try {
    ParseSweepAxis(spec);
  } catch (const UsageError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(SweepGrid, LinearRangeHoldsBothEndsAndEvenSteps) {
  const SweepAxis axis = ParseSweepAxis("plate.c=0.25:4:16");
  EXPECT_EQ(axis.key, "plate.c");
  ASSERT_EQ(axis.values.size(), 16u);
  // (4 - 0.25) / 15 = 0.25 exactly: the values are 0.25 k + 0.25, all exact in binary.
  for (int k = 0; k < 16; ++k) EXPECT_EQ(Value(axis.values[k]), 0.25 * (k + 1)) << k;
  EXPECT_EQ(axis.values.front(), "0.25");
  EXPECT_EQ(axis.values.back(), "4");
}

TEST(SweepGrid, LinearRangeValuesReadBackAsTheirShortestText) {
  const SweepAxis axis = ParseSweepAxis("plate.nu=0:0.45:4");
  ASSERT_EQ(axis.values.size(), 4u);
  // 0.45 k / 3: 0, 0.15, 0.3, 0.45 to rounding, each written so it reads back to the double computed.
  EXPECT_EQ(axis.values[0], "0");
  EXPECT_NEAR(Value(axis.values[1]), 0.15, 1e-16);
  EXPECT_NEAR(Value(axis.values[2]), 0.30, 1e-16);
  EXPECT_EQ(axis.values[3], "0.45");
}

TEST(SweepGrid, LogRangeIsGeometric) {
  const SweepAxis axis = ParseSweepAxis("plate.c=log:0.25:4:16");
  ASSERT_EQ(axis.values.size(), 16u);
  EXPECT_EQ(axis.values.front(), "0.25");
  EXPECT_EQ(axis.values.back(), "4");
  // 0.25 * 16^(k/15): ratio 16^(1/15) per step; k = 5 is 0.25 * 16^(1/3) = 0.25 * 2.519842099789746.
  EXPECT_NEAR(Value(axis.values[5]), 0.6299605249474366, 4e-16);
  for (int k = 1; k < 16; ++k) {
    EXPECT_NEAR(Value(axis.values[k]) / Value(axis.values[k - 1]), std::pow(16.0, 1.0 / 15.0), 1e-14) << k;
  }
}

TEST(SweepGrid, ListKeepsItsTextWordsToo) {
  const SweepAxis numbers = ParseSweepAxis("plate.nu=0, 0.3 ,0.45");
  EXPECT_EQ(numbers.values, (std::vector<std::string>{"0", "0.3", "0.45"}));
  const SweepAxis words = ParseSweepAxis("scene.kind=translation,rotation");
  EXPECT_EQ(words.values, (std::vector<std::string>{"translation", "rotation"}));
  EXPECT_EQ(ParseSweepAxis("ritz.nx=12").values, std::vector<std::string>{"12"});
}

TEST(SweepGrid, CrossedGridVariesTheFirstAxisSlowest) {
  const SweepGrid grid =
      MakeSweepGrid({ParseSweepAxis("plate.c=0.5,1"), ParseSweepAxis("plate.nu=0,0.3,0.45")}, /*zip=*/false);
  ASSERT_EQ(grid.CaseCount(), 6u);
  using Case = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(grid.Case(0), (Case{{"plate.c", "0.5"}, {"plate.nu", "0"}}));
  EXPECT_EQ(grid.Case(1), (Case{{"plate.c", "0.5"}, {"plate.nu", "0.3"}}));
  EXPECT_EQ(grid.Case(3), (Case{{"plate.c", "1"}, {"plate.nu", "0"}}));
  EXPECT_EQ(grid.Case(5), (Case{{"plate.c", "1"}, {"plate.nu", "0.45"}}));
  EXPECT_EQ(SweepCaseArguments(grid, 4), (std::vector<std::string>{"--plate.c", "1", "--plate.nu", "0.3"}));
  EXPECT_EQ(DescribeSweepCase(grid, 4), "plate.c = 1, plate.nu = 0.3");
}

TEST(SweepGrid, ZippedGridPairsTheValues) {
  const SweepGrid grid =
      MakeSweepGrid({ParseSweepAxis("plate.c=0.5:1.5:3"), ParseSweepAxis("plate.nu=0,0.3,0.45")}, /*zip=*/true);
  ASSERT_EQ(grid.CaseCount(), 3u);
  using Case = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(grid.Case(0), (Case{{"plate.c", "0.5"}, {"plate.nu", "0"}}));
  EXPECT_EQ(grid.Case(2), (Case{{"plate.c", "1.5"}, {"plate.nu", "0.45"}}));
}

TEST(SweepGrid, BadSpecsNameTheVaryAndWhatIsAllowed) {
  EXPECT_EQ(ErrorOf("plate.c"),
            "--vary plate.c: expected KEY=SPEC with KEY a section.key option (e.g. plate.c=0.25:4:16)");
  EXPECT_EQ(ErrorOf("=1,2"), "--vary =1,2: expected KEY=SPEC with KEY a section.key option (e.g. plate.c=0.25:4:16)");
  EXPECT_EQ(ErrorOf("plate.c=0.25:4"),
            "--vary plate.c=0.25:4: a range is first:last:count (e.g. 0.25:4:16) or log:first:last:count");
  EXPECT_EQ(ErrorOf("plate.c=0.25:4:1"),
            "--vary plate.c=0.25:4:1: count '1' must be an integer from 2 to 100000 (both ends are included); a "
            "range is first:last:count (e.g. 0.25:4:16) or log:first:last:count");
  EXPECT_EQ(ErrorOf("plate.c=0.25:4:2.5").rfind("--vary plate.c=0.25:4:2.5: count '2.5' must be an integer", 0), 0u);
  EXPECT_EQ(ErrorOf("plate.c=a:4:3"),
            "--vary plate.c=a:4:3: first 'a' is not a finite number; a range is first:last:count (e.g. 0.25:4:16) "
            "or log:first:last:count");
  EXPECT_EQ(ErrorOf("plate.c=0.25:inf:3").rfind("--vary plate.c=0.25:inf:3: last 'inf' is not a finite number", 0), 0u);
  EXPECT_EQ(ErrorOf("plate.c=log:0:4:16"),
            "--vary plate.c=log:0:4:16: a logarithmic range needs first > 0 and last > 0");
  EXPECT_EQ(ErrorOf("plate.c=1,,2").rfind("--vary plate.c=1,,2: an empty value in the list", 0), 0u);
}

TEST(SweepGrid, BadGridsAreRefused) {
  auto error_of = [](std::vector<SweepAxis> axes, bool zip) -> std::string {
    try {
      MakeSweepGrid(std::move(axes), zip);
    } catch (const UsageError& error) {
      return error.what();
    }
    return "(no error)";
  };
  EXPECT_EQ(error_of({ParseSweepAxis("plate.c=0.5,1"), ParseSweepAxis("plate.nu=0,0.3,0.45")}, true),
            "--zip: --vary plate.c has 2 values and --vary plate.nu has 3; zipped options need the same number of "
            "values (or leave out --zip for the full grid)");
  EXPECT_EQ(error_of({ParseSweepAxis("plate.c=0.5,1"), ParseSweepAxis("plate.c=2")}, false),
            "--vary plate.c is given twice; vary each option once");
  EXPECT_EQ(error_of({}, false), "--vary: missing; give at least one --vary KEY=SPEC (e.g. plate.c=0.25:4:16)");
  // 100000^2 cases: beyond kMaxSweepCases.
  EXPECT_NE(error_of({ParseSweepAxis("plate.c=1:2:100000"), ParseSweepAxis("plate.nu=0:0.4:100000")}, false)
                .find("more than the 1000000 a sweep holds"),
            std::string::npos);
}

}  // namespace
}  // namespace platebif
