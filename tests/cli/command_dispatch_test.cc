// platebif commands run in-process (cli/command_dispatch.h): the sweep and
// the Python module call them this way, several at once on threads.

#include "cli/command_dispatch.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "io/json_reader.h"

namespace platebif {
namespace {

struct CommandOutput {
  int code = -1;
  std::string out;
  std::string err;
};

CommandOutput RunInProcess(const std::vector<std::string>& arguments) {
  std::ostringstream out, err;
  CommandOutput result;
  result.code = RunPlatebifCommand(arguments, CommandIo{out, err});
  result.out = out.str();
  result.err = err.str();
  return result;
}

double FirstValue(const std::string& json, const char* list, const char* field) {
  JsonValue document;
  std::string error;
  EXPECT_TRUE(ParseJson(json, &document, &error)) << error;
  const JsonValue* values = document.Find(list);
  if (values == nullptr || values->Elements().empty()) return NAN;
  const JsonValue* value = values->Elements().front().Find(field);
  return value == nullptr ? NAN : value->AsNumber(NAN);
}

// The clamped-free beam's first eigenvalue (beta_1 L)^4 with beta_1 L =
// 1.875104068711961 (the root of cos x cosh x = -1; Leissa's tables): the
// strip at rest, docs/model.md 4.
constexpr double kCantileverVarpi1Squared = 12.362363368677;
// Greenhill's critical load of the strip under its own weight, p_c = 7.837347438...
// (the first zero of J_{-1/3}(2/3 sqrt(p)); docs/model.md 4).
constexpr double kGreenhillCriticalLoad = 7.83734743894;

const std::vector<std::string> kStripModes = {"modes",         "--scene.kind", "translation",
                                              "--plate.model", "strip",        "--json"};

TEST(CommandDispatch, InProcessModesGivesTheCantileverFrequencyAndGreenhillsLoad) {
  const CommandOutput result = RunInProcess(kStripModes);
  ASSERT_EQ(result.code, 0) << result.err;
  // The default tolerance is 1e-8 relative on every value (settings/accuracy_target.h).
  EXPECT_NEAR(FirstValue(result.out, "frequencies", "varpi2"), kCantileverVarpi1Squared,
              1e-8 * kCantileverVarpi1Squared);
  EXPECT_NEAR(FirstValue(result.out, "critical_loads", "lambda"), kGreenhillCriticalLoad,
              1e-8 * kGreenhillCriticalLoad);
}

TEST(CommandDispatch, InProcessTraceReportsOnItsOwnStreamAndFindsGreenhillsPitchfork) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / ("dispatch_trace_" + std::to_string(getpid()));
  std::filesystem::remove_all(out);
  const CommandOutput result =
      RunInProcess({"trace", "--scene.kind", "translation", "--plate.model", "strip", "--continuation.from", "0",
                    "--continuation.to", "10", "--out", out.string(), "--quiet"});
  ASSERT_EQ(result.code, 0) << result.err;
  EXPECT_NE(result.out.find("diagram written to " + out.string()), std::string::npos) << result.out;
  // The pitchfork line prints the located load to 15 digits: Greenhill's value to 1e-8 (the default tolerance).
  const std::size_t at = result.out.find("pitchfork");
  ASSERT_NE(at, std::string::npos) << result.out;
  const std::size_t equals = result.out.find("p = ", at);
  ASSERT_NE(equals, std::string::npos) << result.out;
  EXPECT_NEAR(std::stod(result.out.substr(equals + 4)), kGreenhillCriticalLoad, 1e-8 * kGreenhillCriticalLoad);
  std::filesystem::remove_all(out);
}

TEST(CommandDispatch, BadInputIsItsMessageAndExitTwoNotAnException) {
  const CommandOutput result = RunInProcess({"modes", "--scene.kind", "translation", "--plate.c", "-1"});
  EXPECT_EQ(result.code, 2);
  EXPECT_EQ(result.err, "platebif modes: plate.c = -1: must satisfy 1e-04 < c < 1e+08\n");
  EXPECT_EQ(result.out, "");
  const CommandOutput unknown = RunInProcess({"mode"});
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.err.find("unknown command 'mode'"), std::string::npos) << unknown.err;
}

TEST(CommandDispatch, CommandsOnFourThreadsAtOnceAnswerAsRunAlone) {
  // Same arguments, same arithmetic: a command that shared state with
  // another running beside it would differ from its run alone.
  const std::vector<std::vector<std::string>> cases = {
      kStripModes,
      {"modes", "--scene.kind", "rotation", "--motion.r", "0.5", "--plate.model", "strip", "--json"},
      {"modes", "--scene.kind", "translation", "--plate.c", "2", "--ritz.nx", "8", "--ritz.ny", "8", "--json"},
      {"modes", "--scene.kind", "rotation", "--motion.r", "-2", "--plate.c", "0.5", "--ritz.nx", "8", "--ritz.ny", "6",
       "--json"},
  };
  std::vector<CommandOutput> alone;
  for (const auto& arguments : cases) alone.push_back(RunInProcess(arguments));
  std::vector<CommandOutput> together(cases.size());
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    threads.emplace_back([&, k] { together[k] = RunInProcess(cases[k]); });
  }
  for (std::thread& thread : threads) thread.join();
  for (std::size_t k = 0; k < cases.size(); ++k) {
    ASSERT_EQ(alone[k].code, 0) << alone[k].err;
    EXPECT_EQ(together[k].code, alone[k].code);
    // The accuracy block's "seconds" is a timing; everything else must be equal.
    auto without_timing = [](std::string text) {
      const std::size_t at = text.find("\"seconds\"");
      if (at != std::string::npos) text.erase(at, text.find('\n', at) - at);
      return text;
    };
    EXPECT_EQ(without_timing(together[k].out), without_timing(alone[k].out)) << "case " << k;
  }
}

}  // namespace
}  // namespace platebif
