// The option reference of docs/ against the option table that generates
// --help (settings/option_table.h): every option of the table has its row in
// the page that documents it, and that row states the table's default and
// its allowed values in the table's own words (the rule objects' Range(), so
// that neither the docs nor --help restate a rule in other words).

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "settings/option_table.h"

namespace platebif {
namespace {

std::string ReadDoc(const std::string& relative) {
  std::ifstream in(std::string(PLATEBIF_SOURCE_DIR) + "/" + relative);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The table rows of a Markdown page by option name: a row whose first cell
// starts with `name` or `--name`, its cells after the first joined as written.
std::map<std::string, std::string> OptionRows(const std::string& page) {
  std::map<std::string, std::string> rows;
  std::stringstream lines(page);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::size_t open = 3 + (line.compare(3, 2, "--") == 0 ? 2 : 0);
    const std::size_t close = line.find('`', open);
    if (close == std::string::npos) continue;
    rows[line.substr(open, close - open)] = line.substr(line.find('|', close));
  }
  return rows;
}

// A cell holding `text` as the whole cell ("| >= 2 |") or as a code span
// ("`1e-08`"), so that ">= 2" does not match inside ">= 20".
bool HasCell(const std::string& row, const std::string& text) {
  return row.find("| " + text + " |") != std::string::npos || row.find("`" + text + "`") != std::string::npos;
}

void ExpectDocumented(const OptionTable& table, const std::string& page, const std::vector<std::string>& skipped) {
  const std::map<std::string, std::string> rows = OptionRows(ReadDoc(page));
  for (const OptionSpec& spec : table) {
    if (std::find(skipped.begin(), skipped.end(), spec.name) != skipped.end()) continue;
    const auto row = rows.find(spec.name);
    if (row == rows.end()) {
      ADD_FAILURE() << page << " has no row for " << spec.name;
      continue;
    }
    if (!spec.range.empty()) {
      EXPECT_TRUE(HasCell(row->second, spec.range))
          << page << ", " << spec.name << ": allowed '" << spec.range << "' (--help) not in " << row->second;
    }
    if (!spec.default_text.empty()) {
      EXPECT_TRUE(HasCell(row->second, spec.default_text))
          << page << ", " << spec.name << ": default '" << spec.default_text << "' (--help) not in " << row->second;
    }
  }
}

TEST(OptionDocs, TheSceneOptionsOfDocsScenesAreTheTablesOnes) {
  ExpectDocumented(SceneOptionTable(), "docs/scenes.md", {});
}

// `depth` is continuation.depth's command-line short form, on the same row.
TEST(OptionDocs, TheTraceOptionsOfItsPageAreTheTablesOnes) {
  ExpectDocumented(TraceOptionTable(), "docs/commands/trace.md", {"depth"});
}

TEST(OptionDocs, TheLocusOptionsOfItsPageAreTheTablesOnes) {
  ExpectDocumented(LocusOptionTable(), "docs/commands/locus.md", {});
}

// The matcher itself: a row is found by its option's name, and a range that
// is only a prefix of the cell's text does not count.
TEST(OptionDocs, RowsAreMatchedByWholeCells) {
  const std::map<std::string, std::string> rows =
      OptionRows("| option | default |\n|---|---|\n| `--a.b` | `1e-08` | >= 20 | text |\n");
  ASSERT_EQ(rows.count("a.b"), 1u);
  EXPECT_TRUE(HasCell(rows.at("a.b"), "1e-08"));
  EXPECT_TRUE(HasCell(rows.at("a.b"), ">= 20"));
  EXPECT_FALSE(HasCell(rows.at("a.b"), ">= 2"));
}

}  // namespace
}  // namespace platebif
