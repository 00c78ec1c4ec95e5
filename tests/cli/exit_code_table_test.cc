// The exit-code table of docs/exit_codes.md against the behaviour: the test
// reads the table's rows, runs one case per row and checks the code (and that
// a failing command printed nothing on stdout). A row without a case here, or
// a case whose row is gone, fails the test, and so does a row whose code is
// not one of cli/exit_codes.h.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cli/exit_codes.h"
#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;
using testing_cli::CliTest;
using testing_cli::ReadFile;
using testing_cli::RunResult;

// The codes in the first column of the table under "## Exit codes".
std::set<int> DocumentedCodes() {
  std::stringstream text(ReadFile(std::string(PLATEBIF_SOURCE_DIR) + "/docs/exit_codes.md"));
  const std::regex row(R"(^\| (\d+) \|)");
  std::set<int> codes;
  bool in_section = false;
  for (std::string line; std::getline(text, line);) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Exit codes";
    std::smatch match;
    if (in_section && std::regex_search(line, match, row)) codes.insert(std::stoi(match[1]));
  }
  return codes;
}

using ExitCodeTable = CliTest;

TEST_F(ExitCodeTable, EveryRowOfTheDocumentedTableHoldsForOneCase) {
  const std::string strip = "--scene.kind translation --plate.model strip --ritz.nx 6 ";
  // One case per documented code: the environment and the arguments.
  const std::map<int, std::pair<std::string, std::string>> cases = {
      {kExitSuccess, {"", "modes " + strip}},
      // The output cannot be written (the system's reason: /proc takes no directories).
      {kExitFailure, {"", "trace " + strip + "--continuation.to 9 --out /proc/platebif_exit_code_table/out"}},
      {kExitBadInput, {"", "modes " + strip + "--plate.nu 0.7"}},
      // No discretization of so narrow a plate stays definite in double precision.
      {kExitNumerical, {"", "modes --scene.kind rest --plate.c 2e-4"}},
      {kExitInterrupted, {"PLATEBIF_TEST_SIGNAL_IN=poll", "modes " + strip}},
  };
  const std::set<int> documented = DocumentedCodes();
  ASSERT_EQ(documented.size(), 5u) << "the table's rows: 0, 1, 2, 3, 130";
  for (const int code : documented) {
    const auto found = cases.find(code);
    ASSERT_NE(found, cases.end()) << "documented exit code " << code << " has no case here";
    const RunResult result = Run(found->second.second, found->second.first);
    EXPECT_EQ(result.exit_code, code) << found->second.second << "\n" << result.err;
    if (code == kExitSuccess) {
      EXPECT_NE(result.out, "");
    } else {
      EXPECT_EQ(result.out, "") << "exit " << code << " prints no result";
      EXPECT_NE(result.err, "") << "exit " << code << " says why";
    }
  }
  for (const auto& [code, unused] : cases)
    EXPECT_EQ(documented.count(code), 1u) << "exit code " << code << " undocumented";
  EXPECT_FALSE(fs::exists("/proc/platebif_exit_code_table"));
}

}  // namespace
}  // namespace platebif
