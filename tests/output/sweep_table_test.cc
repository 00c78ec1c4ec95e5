// The tidy table of a sweep (output/sweep_table.h): columns from the
// command's own JSON fields, arrays as numbered column groups, the CSV and
// JSON Lines spellings of absent values, booleans and quoted cells, and the
// case record read back as written.

#include "output/sweep_table.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/json_reader.h"

namespace platebif {
namespace {

JsonValue Parse(const std::string& text) {
  JsonValue value;
  std::string error;
  EXPECT_TRUE(ParseJson(text, &value, &error)) << error;
  return value;
}

std::vector<SweepCaseRecord> TwoModesCases() {
  SweepCaseRecord ok;
  ok.index = 0;
  ok.inputs = {{"plate.c", "0.5"}};
  ok.command = "modes";
  ok.exit_code = 0;
  ok.status = SweepCaseStatus::kOk;
  ok.message = "platebif modes: warning: one, two\nsecond \"line\"\n";
  ok.result = Parse(R"({"accuracy": {"status": "reached", "worst_error_estimate": 2e-9},
      "critical_loads": [{"index": 1, "lambda": 7.5, "physical": null, "symmetry": "symmetric",
                          "error_estimate": 1e-12, "certified": true},
                         {"index": 2, "lambda": 40.25, "physical": null, "symmetry": "antisymmetric",
                          "error_estimate": null, "certified": false}]})");
  SweepCaseRecord failed;
  failed.index = 1;
  failed.inputs = {{"plate.c", "1"}};
  failed.command = "modes";
  failed.exit_code = 3;
  failed.status = SweepCaseStatus::kFailed;
  failed.message = "platebif modes: numerical failure: no\n";
  return {ok, failed};
}

TEST(SweepTable, ColumnsAreTheCommandsFieldsWithArraysNumbered) {
  const SweepTable table = MakeSweepTable({"plate.c"}, TwoModesCases());
  // Fields absent from every case (discretization.*, frequencies) make no column.
  const std::vector<std::string> expected = {"case",
                                             "plate.c",
                                             "status",
                                             "exit_code",
                                             "message",
                                             "accuracy.status",
                                             "accuracy.worst_error_estimate",
                                             "critical_loads.1.lambda",
                                             "critical_loads.1.physical",
                                             "critical_loads.1.symmetry",
                                             "critical_loads.1.error_estimate",
                                             "critical_loads.1.certified",
                                             "critical_loads.2.lambda",
                                             "critical_loads.2.physical",
                                             "critical_loads.2.symmetry",
                                             "critical_loads.2.error_estimate",
                                             "critical_loads.2.certified"};
  EXPECT_EQ(table.columns, expected);
  ASSERT_EQ(table.rows.size(), 2u);
}

TEST(SweepTable, CsvSpellsAbsentValuesBooleansAndQuotedCells) {
  const std::string csv = SweepTableCsv(MakeSweepTable({"plate.c"}, TwoModesCases()));
  const std::string::size_type header_end = csv.find('\n');
  const std::string rows = csv.substr(header_end + 1);
  EXPECT_EQ(rows,
            "0,0.5,ok,0,\"platebif modes: warning: one, two; second \"\"line\"\"\",reached,2e-09,"
            "7.5,nan,symmetric,1e-12,1,40.25,nan,antisymmetric,nan,0\n"
            "1,1,failed,3,platebif modes: numerical failure: no,,nan,nan,nan,,nan,nan,nan,nan,,nan,nan\n");
}

TEST(SweepTable, JsonLinesKeepTypesAndNulls) {
  const std::string lines = SweepTableJsonLines(MakeSweepTable({"plate.c"}, TwoModesCases()));
  const std::string first = lines.substr(0, lines.find('\n'));
  const JsonValue row = Parse(first);
  EXPECT_EQ(row.Find("plate.c")->AsNumber(0), 0.5);
  EXPECT_EQ(row.Find("status")->AsString(), "ok");
  EXPECT_EQ(row.Find("message")->AsString(), "platebif modes: warning: one, two; second \"line\"");
  EXPECT_TRUE(row.Find("critical_loads.1.certified")->AsBool());
  EXPECT_TRUE(row.Find("critical_loads.2.error_estimate")->IsNull());
  EXPECT_EQ(row.Find("critical_loads.2.lambda")->AsNumber(0), 40.25);
}

TEST(SweepTable, RecordReadsBackAsWritten) {
  SweepCaseRecord record = TwoModesCases().front();
  record.arguments = {"modes", "--scene", "/s.ini", "--plate.c", "0.5", "--json"};
  record.seconds = 0.125;
  SweepCaseRecord back;
  std::string error;
  ASSERT_TRUE(ParseSweepCaseRecord(SweepCaseRecordText(record), &back, &error)) << error;
  EXPECT_EQ(back.index, record.index);
  EXPECT_EQ(back.inputs, record.inputs);
  EXPECT_EQ(back.arguments, record.arguments);
  EXPECT_EQ(back.exit_code, 0);
  EXPECT_EQ(back.status, SweepCaseStatus::kOk);
  EXPECT_EQ(back.message, record.message);
  EXPECT_EQ(back.seconds, 0.125);
  EXPECT_EQ(SweepTableCsv(MakeSweepTable({"plate.c"}, {back})), SweepTableCsv(MakeSweepTable({"plate.c"}, {record})));
  EXPECT_FALSE(ParseSweepCaseRecord(R"({"kind": "sweep"})", &back, &error));
  EXPECT_EQ(error, "not a sweep case record (kind sweep_case with case, inputs and status)");
}

}  // namespace
}  // namespace platebif
