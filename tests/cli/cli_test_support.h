#ifndef PLATEBIF_TESTS_CLI_CLI_TEST_SUPPORT_H_
#define PLATEBIF_TESTS_CLI_CLI_TEST_SUPPORT_H_

// Running the real `platebif` executable (PLATEBIF_EXECUTABLE) as a user would,
// each test in its own scratch directory.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace platebif {
namespace testing_cli {

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The cells of one CSV line (our files quote nothing).
inline std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  return cells;
}

// The run ended with `exit_code` (2, a refusal; 130, an interrupt) and
// exactly `err` on stderr.
inline void ExpectExit(const RunResult& result, int exit_code, const std::string& err) {
  EXPECT_EQ(result.exit_code, exit_code) << result.err;
  EXPECT_EQ(result.err, err);
}

inline std::string ShippedScene(const std::string& name) {
  return std::string(PLATEBIF_SOURCE_DIR) + "/scenes/" + name;
}

// A fresh directory per test, removed afterwards.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    directory_ = std::filesystem::temp_directory_path() /
                 ("platebif_cli_" + std::to_string(getpid()) + "_" + test->test_suite_name() + "_" + test->name());
    std::filesystem::remove_all(directory_);
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  // `arguments` go to the shell as written (quote what needs it);
  // `environment` (NAME=value ..., quoted as needed) comes before the executable.
  RunResult Run(const std::string& arguments, const std::string& environment = "") const {
    const std::filesystem::path out = directory_ / "stdout", err = directory_ / "stderr";
    const std::string command = (environment.empty() ? "" : "env " + environment + " ") + "'" +
                                std::string(PLATEBIF_EXECUTABLE) + "' " + arguments + " >'" + out.string() + "' 2>'" +
                                err.string() + "' </dev/null";
    const int status = std::system(command.c_str());
    RunResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = ReadFile(out);
    result.err = ReadFile(err);
    return result;
  }

  std::string WriteFile(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = directory_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  std::string Path(const std::string& name) const { return (directory_ / name).string(); }

  // `platebif ARGUMENTS --out Path("out")` ends with `exit_code` and exactly
  // `err` on stderr (ExpectExit), and Path("out") is not written.
  void ExpectExitWritingNoOut(const std::string& arguments, int exit_code, const std::string& err,
                              const std::string& environment = "") const {
    ExpectExit(Run(arguments + " --out '" + Path("out") + "'", environment), exit_code, err);
    EXPECT_FALSE(std::filesystem::exists(Path("out"))) << "platebif " << arguments;
  }

  std::filesystem::path directory_;
};

}  // namespace testing_cli
}  // namespace platebif

#endif  // PLATEBIF_TESTS_CLI_CLI_TEST_SUPPORT_H_
