// platebif sweep (cli/sweep_command.h, docs/sweeps.md): the grid run
// in-process on a thread pool, its tidy table, failing cases as rows,
// resume after SIGINT, refusal of a different sweep, and the emitted GNU
// parallel and Slurm routes.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_test_support.h"

extern char** environ;

namespace platebif {
namespace {

using testing_cli::CliTest;
using testing_cli::ReadFile;
using testing_cli::RunResult;

// Greenhill's critical load of the strip under its own weight, p_c =
// 7.837347438943 (the first zero of J_{-1/3}(2/3 sqrt(p)); docs/model.md 4).
// In cylindrical bending c and nu drop out (docs/model.md 3), so every nu gives it.
constexpr double kGreenhillCriticalLoad = 7.837347438943;
// The default accuracy target of every command (settings/accuracy_target.h).
constexpr double kDefaultTolerance = 1e-8;

// A fixed, small plate discretization: fast, and with an error estimate of
// its own (the three smaller runs of the refinement exist).
const char kSmallPlate[] = "--ritz.nx 16 --ritz.ny 10";

std::vector<nlohmann::json> ReadJsonLines(const std::string& path) {
  std::vector<nlohmann::json> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) rows.push_back(nlohmann::json::parse(line));
  return rows;
}

class SweepCliTest : public CliTest {
 protected:
  std::string StripScene() const {
    return WriteFile("strip.ini", "[scene]\nkind = translation\n[plate]\nmodel = strip\n");
  }
  std::string PlateScene() const { return WriteFile("plate.ini", "[scene]\nkind = translation\n[motion]\np = 2\n"); }
  std::size_t RecordCount(const std::string& directory) const {
    std::size_t count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(directory + "/cases")) {
      if (entry.path().extension() == ".json") ++count;
    }
    return count;
  }
};

TEST_F(SweepCliTest, StripCriticalLoadIsGreenhillsForEveryNu) {
  const RunResult result =
      Run("sweep --scene '" + StripScene() + "' --vary plate.nu=0,0.2,0.45 --out '" + Path("nu") + "' --jobs 2");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<nlohmann::json> rows = ReadJsonLines(Path("nu/sweep.jsonl"));
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<double> nu = {0.0, 0.2, 0.45};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k]["case"], k);
    EXPECT_EQ(rows[k]["plate.nu"].get<double>(), nu[k]);
    EXPECT_EQ(rows[k]["status"], "ok");
    EXPECT_EQ(rows[k]["exit_code"], 0);
    EXPECT_NEAR(rows[k]["critical_loads.1.lambda"].get<double>(), kGreenhillCriticalLoad,
                kDefaultTolerance * kGreenhillCriticalLoad)
        << "nu = " << nu[k];
    EXPECT_EQ(rows[k]["critical_loads.1.certified"], true);
    EXPECT_LE(rows[k]["critical_loads.1.error_estimate"].get<double>(), kDefaultTolerance);
  }
  // The CSV holds the same rows under the same column names.
  std::ifstream csv(Path("nu/sweep.csv"));
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  const std::vector<std::string> columns = testing_cli::SplitCsvLine(header);
  ASSERT_GE(columns.size(), 6u);
  EXPECT_EQ(std::vector<std::string>(columns.begin(), columns.begin() + 5),
            (std::vector<std::string>{"case", "plate.nu", "status", "exit_code", "message"}));
  EXPECT_EQ(first.substr(0, 9), "0,0,ok,0,");
}

// With nu = 0 the free edges' moment condition w_yy + nu w_xx = 0 holds for a
// deflection W(xi) alone, so the strip's buckling mode is an exact mode of
// the plate of any aspect ratio (docs/model.md 3): the plate's first critical
// load is Greenhill's for every c. The 16 x 10 Legendre basis holds W(xi) with
// 16 functions along xi, where the strip is converged to its 1e-12 estimate.
TEST_F(SweepCliTest, PlateWithoutPoissonCouplingBucklesAtGreenhillsLoadForEveryAspectRatio) {
  const RunResult result = Run("sweep --scene '" + PlateScene() + "' --vary plate.c=log:0.25:4:5 --out '" + Path("c") +
                               "' --quiet -- --plate.nu 0 " + kSmallPlate);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<nlohmann::json> rows = ReadJsonLines(Path("c/sweep.jsonl"));
  ASSERT_EQ(rows.size(), 5u);
  const std::vector<double> c = {0.25, 0.5, 1.0, 2.0, 4.0};  // log:0.25:4:5, a factor 2 per step
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_NEAR(rows[k]["plate.c"].get<double>(), c[k], 1e-15 * c[k]);
    const double estimate = rows[k]["critical_loads.1.error_estimate"].get<double>();
    // The estimate plus the reference's last digit (5e-13).
    EXPECT_NEAR(rows[k]["critical_loads.1.lambda"].get<double>(), kGreenhillCriticalLoad,
                estimate * kGreenhillCriticalLoad + 5e-13)
        << "c = " << c[k];
  }
}

TEST_F(SweepCliTest, PlateRowsEqualModesRunAloneToTheirErrorEstimates) {
  const std::string scene = PlateScene();
  const RunResult result = Run("sweep --scene '" + scene + "' --vary plate.c=0.5,1,2 --out '" + Path("c") +
                               "' --jobs 2 --quiet -- " + kSmallPlate);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");  // --quiet
  const std::vector<nlohmann::json> rows = ReadJsonLines(Path("c/sweep.jsonl"));
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string> c = {"0.5", "1", "2"};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    // The independent value: the same case as its own process.
    const RunResult alone = Run("modes --scene '" + scene + "' --plate.c " + c[k] + " " + kSmallPlate + " --json");
    ASSERT_EQ(alone.exit_code, 0) << alone.err;
    const nlohmann::json modes = nlohmann::json::parse(alone.out);
    for (const char* list : {"critical_loads", "frequencies"}) {
      const nlohmann::json& first = modes[list][0];
      const double value = first[std::string(list) == "frequencies" ? "varpi2" : "lambda"].get<double>();
      const double estimate = first["error_estimate"].get<double>();
      const std::string column = std::string(list) + ".1." + (std::string(list) == "frequencies" ? "varpi2" : "lambda");
      EXPECT_NEAR(rows[k][column].get<double>(), value, estimate * std::abs(value)) << column << ", c = " << c[k];
      EXPECT_EQ(rows[k][std::string(list) + ".1.error_estimate"].get<double>(), estimate) << column;
    }
  }
}

TEST_F(SweepCliTest, FailingCaseIsARowAndTheSweepGoesOn) {
  // The graded strip basis with grading 0.1: 12 functions solve, 40 lose the
  // mass matrix's definiteness in floating point (exit 3, docs/exit_codes.md).
  const RunResult result = Run("sweep --scene '" + PlateScene() + "' --vary ritz.nx=12,40 --out '" + Path("f") +
                               "' --quiet -- --plate.model strip --ritz.basis graded --ritz.grading 0.1 --ritz.ny 1");
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_NE(result.err.find("2 cases, 1 ok, 1 failed"), std::string::npos) << result.err;
  const std::vector<nlohmann::json> rows = ReadJsonLines(Path("f/sweep.jsonl"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0]["status"], "ok");
  // Greenhill's load to the 12-function basis's own accuracy (explicit sizes: 1e-8 relative at 12 x 1).
  // No three smaller runs estimate it: not certified, so its number is only
  // under uncertified_value, lambda is empty (docs/sweeps.md).
  EXPECT_EQ(rows[0]["critical_loads.1.certified"], false);
  EXPECT_TRUE(rows[0]["critical_loads.1.lambda"].is_null());
  EXPECT_NEAR(rows[0]["critical_loads.1.uncertified_value"].get<double>(), kGreenhillCriticalLoad,
              1e-8 * kGreenhillCriticalLoad);
  EXPECT_EQ(rows[1]["status"], "failed");
  EXPECT_EQ(rows[1]["exit_code"], 3);
  EXPECT_NE(rows[1]["message"].get<std::string>().find("platebif modes: numerical failure"), std::string::npos);
  EXPECT_TRUE(rows[1]["critical_loads.1.lambda"].is_null());
}

TEST_F(SweepCliTest, BadKeyOrValueIsAUsageErrorBeforeAnyCaseRuns) {
  const RunResult key = Run("sweep --scene '" + PlateScene() + "' --vary plate.cc=1,2 --out '" + Path("k") + "'");
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_EQ(key.err,
            "platebif sweep: case 0 (plate.cc = 1): unrecognised option '--plate.cc'; did you mean '--plate.c'?\n");
  EXPECT_FALSE(std::filesystem::exists(Path("k")));
  // The second case's value breaks plate.nu's rule: refused before the first runs.
  const RunResult value = Run("sweep --scene '" + PlateScene() + "' --vary plate.nu=0.3,0.7 --out '" + Path("v") + "'");
  EXPECT_EQ(value.exit_code, 2);
  EXPECT_NE(value.err.find("case 1 (plate.nu = 0.7): plate.nu = 0.7: must satisfy -1 < nu < 0.5"), std::string::npos)
      << value.err;
  EXPECT_FALSE(std::filesystem::exists(Path("v")));
  const RunResult spec = Run("sweep --scene '" + PlateScene() + "' --vary plate.c=1:2 --out '" + Path("s") + "'");
  EXPECT_EQ(spec.exit_code, 2);
  EXPECT_EQ(spec.err,
            "platebif sweep: --vary plate.c=1:2: a range is first:last:count (e.g. 0.25:4:16) or "
            "log:first:last:count\n");
}

TEST_F(SweepCliTest, DifferentSweepIntoTheSameDirectoryIsRefused) {
  const std::string scene = PlateScene(), out = Path("d");
  ASSERT_EQ(
      Run("sweep --scene '" + scene + "' --vary plate.c=0.5 --out '" + out + "' --quiet -- " + kSmallPlate).exit_code,
      0);
  const RunResult other = Run("sweep --scene '" + scene + "' --vary plate.c=1 --out '" + out + "' -- " + kSmallPlate);
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("holds a different sweep"), std::string::npos) << other.err;
  EXPECT_NE(ReadFile(out + "/sweep.json").find("\"0.5\""), std::string::npos);
  // --force replaces it (a sweep directory platebif wrote).
  const RunResult forced =
      Run("sweep --scene '" + scene + "' --vary plate.c=1 --out '" + out + "' --force --quiet -- " + kSmallPlate);
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(ReadJsonLines(out + "/sweep.jsonl").at(0)["plate.c"], 1);
  // A directory of other files is never replaced.
  std::filesystem::create_directories(Path("thesis"));
  WriteFile("thesis/chapter1.tex", "text");
  const RunResult foreign =
      Run("sweep --scene '" + scene + "' --vary plate.c=1 --out '" + Path("thesis") + "' --force -- " + kSmallPlate);
  EXPECT_EQ(foreign.exit_code, 2);
  EXPECT_EQ(ReadFile(Path("thesis/chapter1.tex")), "text");
}

TEST_F(SweepCliTest, ResumesAfterSigintRunningOnlyTheRest) {
  const std::string scene = PlateScene(), out = Path("r");
  // 24 cases on one thread: long enough to interrupt in the middle.
  const std::vector<std::string> arguments = {
      PLATEBIF_EXECUTABLE, "sweep", "--scene",   scene, "--vary", "plate.c=0.5:2:24", "--out", out, "--jobs", "1", "--",
      "--ritz.nx",         "16",    "--ritz.ny", "10"};
  std::vector<char*> argv;
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, Path("first.err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  // SIGINT once two cases have their record.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline &&
         !(std::filesystem::exists(out + "/cases") && RecordCount(out) >= 2)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(child, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << ReadFile(Path("first.err"));
  const std::size_t done = RecordCount(out);
  ASSERT_GE(done, 2u);
  ASSERT_LT(done, 24u) << "the sweep ended before the signal; nothing left to resume";
  // The table is written for what is done; the others are not run or interrupted.
  const std::vector<nlohmann::json> partial = ReadJsonLines(out + "/sweep.jsonl");
  ASSERT_EQ(partial.size(), 24u);
  std::size_t ok = 0;
  for (const nlohmann::json& row : partial) {
    const std::string row_status = row["status"];
    EXPECT_TRUE(row_status == "ok" || row_status == "not run" || row_status == "interrupted") << row_status;
    ok += row_status == "ok";
  }
  EXPECT_EQ(ok, done);
  const std::string first_record = ReadFile(out + "/cases/00.json");

  const RunResult rerun =
      Run("sweep --scene '" + scene + "' --vary plate.c=0.5:2:24 --out '" + out + "' --jobs 2 -- " + kSmallPlate);
  EXPECT_EQ(rerun.exit_code, 0) << rerun.err;
  EXPECT_NE(rerun.err.find("resuming: " + std::to_string(done) + " of 24 cases have their record; running the other " +
                           std::to_string(24 - done)),
            std::string::npos)
      << rerun.err;
  // One progress line per case run: only the rest.
  std::size_t lines = 0;
  for (std::size_t at = rerun.err.find("platebif sweep: case "); at != std::string::npos;
       at = rerun.err.find("platebif sweep: case ", at + 1)) {
    ++lines;
  }
  EXPECT_EQ(lines, 24 - done);
  EXPECT_EQ(ReadFile(out + "/cases/00.json"), first_record);  // finished cases stay as they were
  const std::vector<nlohmann::json> whole = ReadJsonLines(out + "/sweep.jsonl");
  ASSERT_EQ(whole.size(), 24u);
  for (const nlohmann::json& row : whole) EXPECT_EQ(row["status"], "ok") << row["case"];
}

TEST_F(SweepCliTest, GnuParallelRouteGivesTheSameTable) {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel, scripts/install_deps.sh)";
  }
  const std::string scene = PlateScene();
  const std::string grid = "--vary plate.c=0.5,1 --vary plate.nu=0,0.3,0.45 -- " + std::string(kSmallPlate);
  ASSERT_EQ(Run("sweep --scene '" + scene + "' --out '" + Path("inprocess") + "' --quiet " + grid).exit_code, 0);
  const RunResult emitted = Run("sweep --scene '" + scene + "' --emit '" + Path("emitted") + "' " + grid);
  ASSERT_EQ(emitted.exit_code, 0) << emitted.err;
  EXPECT_EQ(ReadFile(Path("emitted/cases.txt")).substr(0, 23), "0 plate.c=0.5 plate.nu=");
  const std::string script = Path("emitted/parallel.sh");
  const int status = std::system(("JOBS=2 sh '" + script + "' >'" + Path("parallel.out") + "' 2>&1").c_str());
  ASSERT_EQ(WEXITSTATUS(status), 0) << ReadFile(Path("parallel.out"));
  EXPECT_EQ(RecordCount(Path("emitted")), 6u);
  EXPECT_EQ(ReadFile(Path("emitted/sweep.csv")), ReadFile(Path("inprocess/sweep.csv")));
  EXPECT_EQ(ReadFile(Path("emitted/sweep.jsonl")), ReadFile(Path("inprocess/sweep.jsonl")));
  EXPECT_NE(ReadFile(Path("inprocess/sweep.csv")).find("critical_loads.1.error_estimate"), std::string::npos);
}

TEST_F(SweepCliTest, SlurmScriptIsValidBashWithItsArray) {
  const RunResult emitted = Run("sweep --scene '" + PlateScene() + "' --emit '" + Path("e") +
                                "' --quiet --vary plate.c=log:0.25:4:16 --vary plate.nu=0,0.15,0.3,0.45");
  ASSERT_EQ(emitted.exit_code, 0) << emitted.err;
  const std::string script = Path("e/slurm.sbatch");
  EXPECT_EQ(std::system(("bash -n '" + script + "'").c_str()), 0);
  const std::string text = ReadFile(script);
  EXPECT_NE(text.find("\n#SBATCH --array=0-63\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n#SBATCH --ntasks=1\n"), std::string::npos);
  EXPECT_NE(text.find("\n#SBATCH --output=" + std::filesystem::absolute(Path("e")).lexically_normal().string() +
                      "/logs/%A_%a.out\n"),
            std::string::npos);
  EXPECT_NE(text.find("sweep --quiet --out '"), std::string::npos);
  EXPECT_NE(text.find("--case \"$SLURM_ARRAY_TASK_ID\""), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_directory(Path("e/logs")));
  // One task as Slurm would run it: SLURM_ARRAY_TASK_ID=63 is the last case, c = 4, nu = 0.45.
  const RunResult task = Run("sweep --out '" + Path("e") + "' --case 63");
  EXPECT_EQ(task.exit_code, 0) << task.err;
  EXPECT_NE(ReadFile(Path("e/cases/63.json")).find("\"plate.nu\": \"0.45\""), std::string::npos);
  // The gather of one record out of 64: the rest are rows that did not run.
  const RunResult gather = Run("sweep --gather '" + Path("e") + "'");
  EXPECT_EQ(gather.exit_code, 3);
  EXPECT_NE(gather.err.find("64 cases, 1 ok, 0 failed, 63 without a record (not run)"), std::string::npos)
      << gather.err;
}

TEST_F(SweepCliTest, TraceSweepWritesEachCaseDirectoryAndItsPitchfork) {
  const RunResult result = Run("sweep --scene '" + StripScene() + "' --command trace --vary plate.nu=0,0.3 --out '" +
                               Path("t") + "' --quiet");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::vector<nlohmann::json> rows = ReadJsonLines(Path("t/sweep.jsonl"));
  ASSERT_EQ(rows.size(), 2u);
  for (const nlohmann::json& row : rows) {
    EXPECT_EQ(row["status.status"], "completed");
    EXPECT_EQ(row["special_points.1.type"], "pitchfork");
    EXPECT_NEAR(row["special_points.1.lambda"].get<double>(), kGreenhillCriticalLoad,
                kDefaultTolerance * kGreenhillCriticalLoad);
    EXPECT_LE(row["accuracy.critical_loads.1.error_estimate"].get<double>(), kDefaultTolerance);
  }
  // Each case's report stays in its own stream: nothing reaches the sweep's stdout.
  EXPECT_EQ(result.out, "");
  for (const nlohmann::json& row : rows) {
    // Where each branch ended (the last row of its CSV): the trivial branch at W = 0 exactly,
    // the buckled halves mirror images (w -> -w, docs/model.md 3), all at the default end of
    // the range, twice the first critical load (its direct and located values agree to 1e-12).
    EXPECT_EQ(row["branch_ends.1.label"], "primary");
    EXPECT_EQ(row["branch_ends.1.tip"].get<double>(), 0.0);
    EXPECT_EQ(row["branch_ends.2.label"], "bif1+");
    EXPECT_GT(row["branch_ends.2.tip"].get<double>(), 0.0);
    EXPECT_EQ(row["branch_ends.2.tip"].get<double>(), -row["branch_ends.3.tip"].get<double>());
    EXPECT_NEAR(row["branch_ends.2.lambda"].get<double>(), 2 * row["special_points.1.lambda"].get<double>(),
                1e-12 * row["branch_ends.2.lambda"].get<double>());
  }
  EXPECT_TRUE(std::filesystem::exists(Path("t/cases/0/summary.json")));
  EXPECT_TRUE(std::filesystem::exists(Path("t/cases/1/.platebif-output")));
}

}  // namespace
}  // namespace platebif
