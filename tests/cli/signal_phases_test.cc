// SIGINT and SIGTERM in every phase of every command: exit 130 and status
// "interrupted" (docs/exit_codes.md). A phase that cannot stop midway (a dense
// eigensolve, the final write) honours the signal right after it; the test
// seam PLATEBIF_TEST_SIGNAL_IN=<phase> (cli/interrupt_signal.h) makes the
// process send itself SIGTERM there, so each phase is hit deterministically.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;
using testing_cli::CliTest;
using testing_cli::ExpectExit;
using testing_cli::ReadFile;
using testing_cli::RunResult;

class SignalPhases : public CliTest {
 protected:
  // A trace stopped inside a continuation step: exit 130, summary.json of
  // Path("out") interrupted, not a convergence failure, and the message says so.
  void ExpectInterruptedInTheContinuation(const RunResult& result) const {
    EXPECT_EQ(result.exit_code, 130) << result.err;
    const std::string summary = ReadFile(fs::path(Path("out")) / "summary.json");
    EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
    EXPECT_EQ(summary.find("failed"), std::string::npos) << summary;
    EXPECT_EQ(summary.find("not converged"), std::string::npos) << summary;
    EXPECT_NE(result.err.find("platebif trace: interrupted by SIGTERM: the "), std::string::npos) << result.err;
  }
  // The rotation strip's locus in r signalled at `phase`: exit 130 and
  // summary.json of Path("out") interrupted.
  void ExpectLocusEndsInterrupted(const std::string& phase) const {
    const RunResult result = RunSignalledIn(
        phase,
        "locus --scene.kind rotation --motion.r -2 --ritz.nx 8 --vary r --from -5 --to 0 --out '" + Path("out") + "'");
    EXPECT_EQ(result.exit_code, 130) << result.err;
    const std::string summary = ReadFile(fs::path(Path("out")) / "summary.json");
    EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  }
  // The environment of a run signalled at `phase` (cli/interrupt_signal.h).
  static std::string SignalIn(const std::string& phase) { return "PLATEBIF_TEST_SIGNAL_IN=" + phase; }
  RunResult RunSignalledIn(const std::string& phase, const std::string& arguments) const {
    return Run(arguments, SignalIn(phase));
  }
  std::string Strip() const {
    return WriteFile("quick.ini",
                     "[scene]\nkind = translation\n[plate]\nc = 0.5\nnu = 0.3\n[ritz]\nnx = 8\n"
                     "[continuation]\nfrom = 0\nto = 12\n");
  }
};

TEST_F(SignalPhases, ModesDuringTheDirectEigensolve) {
  const RunResult result = RunSignalledIn("direct", "modes --scene '" + Strip() + "'");
  ExpectExit(result, 130, "platebif modes: interrupted by SIGTERM during the direct eigensolve; nothing printed\n");
  EXPECT_EQ(result.out, "");
}

TEST_F(SignalPhases, TraceDuringTheDirectEigensolveWritesNothing) {
  const RunResult result = RunSignalledIn("direct", "trace --scene '" + Strip() + "' --out '" + Path("out") + "'");
  EXPECT_EQ(result.exit_code, 130) << result.err;
  EXPECT_NE(result.err.find("interrupted by SIGTERM during the direct eigensolve"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(Path("out")));
}

// The write polls between files and rows: a signal in it publishes nothing,
// and an old result it was to replace stays as it was (complete or absent).
TEST_F(SignalPhases, TraceDuringTheFinalWriteWritesNothingAndKeepsTheOldResult) {
  const std::string out = Path("out");
  ASSERT_EQ(Run("trace --scene '" + Strip() + "' --out '" + out + "'").exit_code, 0);
  const std::string old_summary = ReadFile(fs::path(out) / "summary.json");
  const RunResult result = RunSignalledIn("write", "trace --scene '" + Strip() + "' --out '" + out + "' --force");
  ExpectExit(result, 130,
             "platebif trace: interrupted by SIGTERM while the diagram was written; nothing written (" + out +
                 " is as it was)\n");
  EXPECT_EQ(result.out, "");
  EXPECT_EQ(ReadFile(fs::path(out) / "summary.json"), old_summary);
  for (const fs::directory_entry& entry : fs::directory_iterator(directory_)) {
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
  }
}

// A signal after the continuation, before the write (the tip estimates, the
// user points): the diagram is whole and is written, marked interrupted.
TEST_F(SignalPhases, TraceAfterTheContinuationKeepsTheWholeDiagramMarkedInterrupted) {
  const RunResult result = RunSignalledIn("analysis", "trace --scene '" + Strip() + "' --out '" + Path("out") + "'");
  EXPECT_EQ(result.exit_code, 130) << result.err;
  const std::string summary = ReadFile(fs::path(Path("out")) / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("after the continuation, before the diagram was written"), std::string::npos);
  // The error estimates along the branches poll: after a signal none is
  // made, and each says why.
  EXPECT_NE(summary.find("\"error_reason\": \"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(result.out.find("error estimates not certified (interrupted)"), std::string::npos) << result.out;
  EXPECT_TRUE(fs::exists(fs::path(Path("out")) / "branch_0_primary.csv"));
  EXPECT_TRUE(fs::exists(fs::path(Path("out")) / "branch_1_bif1+.csv"));
}

// The seam "newton" signals at the first poll inside a Newton iteration of
// the continuation (KINSOL's callbacks; the trivial branch needs none, so it
// is the first step off it): the corrector stops there, and the run ends
// interrupted, not with a convergence failure.
TEST_F(SignalPhases, TraceStopsInsideANewtonIteration) {
  const RunResult result = RunSignalledIn("newton", "trace --scene '" + Strip() + "' --out '" + Path("out") + "'");
  ExpectInterruptedInTheContinuation(result);
}

TEST_F(SignalPhases, LocusStopsInsideANewtonIteration) { ExpectLocusEndsInterrupted("newton"); }

TEST_F(SignalPhases, LocusEndsInterrupted) { ExpectLocusEndsInterrupted("locus"); }

TEST_F(SignalPhases, ConvergeEndsInterruptedAndPrintsNothing) {
  const RunResult result = RunSignalledIn("converge", "converge --scene '" + Strip() + "' --load-factor 0");
  EXPECT_EQ(result.exit_code, 130) << result.err;
  EXPECT_NE(result.err.find("platebif converge: interrupted by SIGTERM"), std::string::npos) << result.err;
  EXPECT_EQ(result.out, "");
}

// The seam "poll" signals at the first poll of a long computation's loops
// (the refinement runs, their assembly and eigensolves, the study's runs):
// the computation stops there, not at the end of its phase.
TEST_F(SignalPhases, ModesStopsInsideTheRefinementRunsAndPrintsNothing) {
  const RunResult result =
      RunSignalledIn("poll", "modes --scene.kind translation --plate.c 0.5 --plate.model strip --tol 1e-12");
  ExpectExit(result, 130, "platebif modes: interrupted by SIGTERM during the direct eigensolve; nothing printed\n");
  EXPECT_EQ(result.out, "");
}

TEST_F(SignalPhases, ModesDuringTheShapesSolvePrintsNothing) {
  const RunResult result = RunSignalledIn("shapes", "modes --scene '" + Strip() + "'");
  ExpectExit(result, 130, "platebif modes: interrupted by SIGTERM during the direct eigensolve; nothing printed\n");
  EXPECT_EQ(result.out, "");
}

TEST_F(SignalPhases, TraceStopsInsideTheDiscretizationChoiceAndWritesNothing) {
  ExpectExitWritingNoOut("trace --scene.kind translation --plate.model strip --continuation.to 12", 130,
                         "platebif trace: interrupted by SIGTERM while the discretization was chosen, before the "
                         "continuation; nothing written\n",
                         SignalIn("poll"));
}

TEST_F(SignalPhases, LocusStopsInsideTheDiscretizationChoiceAndWritesNothing) {
  ExpectExitWritingNoOut(
      "locus --scene.kind rotation --motion.r -2 --plate.model strip --vary r --from -5 --to -1", 130,
      "platebif locus: interrupted by SIGTERM while the discretization was chosen; nothing written\n",
      SignalIn("poll"));
}

// The strip's study has 11 runs (nx = 4 .. 24, tests/studies/convergence_study_test.cc);
// a signal at the first poll keeps none of them.
TEST_F(SignalPhases, ConvergeStopsBeforeTheEndOfItsRunsAndPrintsNothing) {
  const RunResult result = RunSignalledIn("poll", "converge --scene.kind translation --plate.model strip");
  ExpectExit(result, 130, "platebif converge: interrupted by SIGTERM (interrupted after 0 runs); nothing written\n");
  EXPECT_EQ(result.out, "");
}

// The values of one column of a CSV text (empty if there is no such column).
std::vector<std::string> CsvColumn(const std::string& csv, const std::string& name) {
  std::istringstream lines(csv);
  std::string line, field;
  std::getline(lines, line);
  std::istringstream header(line);
  int index = -1;
  for (int column = 0; std::getline(header, field, ','); ++column) {
    if (field == name) index = column;
  }
  std::vector<std::string> values;
  while (index >= 0 && std::getline(lines, line)) {
    std::istringstream row(line);
    for (int column = 0; column <= index && std::getline(row, field, ','); ++column) {
    }
    values.push_back(field);
  }
  return values;
}

// The continuation's one step poll is its points' stability analyses' too.
// The seam "step:2" signals at its second call: the first is before the first
// step, the second inside that step's eigensolves: at n = 64 the subspace
// iteration (core/linalg/lowest_eigenpairs.h, polled per iteration), at n = 36
// the dense solve's Lanczos process (core/linalg/lanczos_largest_eigenvalues.h,
// polled per step; its pencil's first poll comes before the factorizations).
// That point is not kept: the primary branch is its start alone. Without the
// eigensolves' polls the second call is before the second step, after the
// first point was kept (two rows).
TEST_F(SignalPhases, TraceStopsInsideAPointsEigensolve) {
  for (const int nx : {8, 6}) {
    const std::string out = Path("out-" + std::to_string(nx));
    const RunResult result = RunSignalledIn(
        "step:2", "trace --scene '" + Strip() + "' --ritz.nx " + std::to_string(nx) + " --out '" + out + "'");
    EXPECT_EQ(result.exit_code, 130) << "nx = " << nx << ": " << result.err;
    const std::string summary = ReadFile(fs::path(out) / "summary.json");
    EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
    EXPECT_EQ(summary.find("failed"), std::string::npos) << summary;
    const std::vector<std::string> load = CsvColumn(ReadFile(fs::path(out) / "branch_0_primary.csv"), "lambda");
    EXPECT_EQ(load, std::vector<std::string>{"0"}) << "nx = " << nx << ": the start alone";
    EXPECT_NE(summary.find("interrupted in the stability analysis after lambda = 0"), std::string::npos) << summary;
  }
}

// The summary's status line after a signal names the status once.
TEST_F(SignalPhases, TraceInterruptedStatusLineNamesTheStatusOnce) {
  const RunResult result = RunSignalledIn("newton", "trace --scene '" + Strip() + "' --out '" + Path("out") + "'");
  ExpectInterruptedInTheContinuation(result);
  EXPECT_EQ(result.out.find("interrupted: interrupted"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("\n  interrupted: the diagram holds the branches and special points found until then; "),
            std::string::npos)
      << result.out;
}

// The seam "assembly" signals at the first poll inside a Jacobian's assembly
// (the quartic's rank update, PlateModel::Hessian; the trivial branch has
// none, so it is the first step off it): the assembly stops, the corrector
// refuses its NaN Jacobian and stops at its next poll, and the run ends
// interrupted, not with a convergence failure. Without the poll the seam never
// fires and the trace ends completed with exit 0.
TEST_F(SignalPhases, TraceStopsInsideAJacobiansAssembly) {
  const RunResult result = RunSignalledIn("assembly", "trace --scene '" + Strip() + "' --out '" + Path("out") + "'");
  ExpectInterruptedInTheContinuation(result);
}

// Every assembly of K_T away from the trivial state polls (PlateModel::Hessian;
// at W = 0 it is K_b + lambda G, no quartic, no poll): the commands pass their
// poll to each caller, and the seam of that poll signals at its first call.
// Without the poll the seam never fires and the run ends with exit 0.

// converge's post-buckled pass (PostBuckledSolver: its Newton iterations'
// Jacobians and the Morse index's K_T; seam "assembly").
TEST_F(SignalPhases, ConvergeStopsInsideAPostBuckledStatesAssemblyAndPrintsNothing) {
  const RunResult result = RunSignalledIn("assembly", "converge --scene '" + Strip() + "' --load-factor 1.5");
  EXPECT_EQ(result.exit_code, 130) << result.err;
  EXPECT_NE(result.err.find("platebif converge: interrupted by SIGTERM"), std::string::npos) << result.err;
  EXPECT_EQ(result.out, "");
}

// trace's rows' mode characters (seam "characters", the first buckled row's
// K_T): the write stops at its next row and publishes nothing.
TEST_F(SignalPhases, TraceStopsInsideARowsModeCharactersAndWritesNothing) {
  const std::string out = Path("out");
  const RunResult result = RunSignalledIn("characters", "trace --scene '" + Strip() + "' --out '" + out + "'");
  EXPECT_EQ(result.exit_code, 130) << result.err;
  EXPECT_EQ(result.err, "platebif trace: interrupted by SIGTERM while the diagram was written; nothing written (" +
                            out + " is as it was)\n");
  EXPECT_FALSE(fs::exists(out));
}

// trace --shapes: the vibration modes of the buckled states (seam "shapes").
TEST_F(SignalPhases, TraceStopsInsideAShapeStatesAssemblyAndWritesNothing) {
  const std::string out = Path("out");
  const RunResult result = RunSignalledIn("shapes", "trace --scene '" + Strip() + "' --shapes --out '" + out + "'");
  EXPECT_EQ(result.exit_code, 130) << result.err;
  EXPECT_EQ(result.err, "platebif trace: interrupted by SIGTERM while the shapes were solved; nothing written (" + out +
                            " is as it was)\n");
  EXPECT_FALSE(fs::exists(out));
}

// plot --campbell re-solves the crossings of the buckled branches
// (studies/campbell_crossing.h: their states' Newton iterations and K_T,
// seam "assembly"): a signal there changes nothing, not even plot.gp. The
// trivial branch's crossings solve at W = 0 and never poll, so the seam fires
// in the first buckled one (bif1+ crosses 1 x Omega at 163 rpm here).
TEST_F(SignalPhases, PlotCampbellStopsInsideABuckledStatesAssemblyAndChangesNothing) {
  const std::string out = Path("out");
  ASSERT_EQ(Run("trace --scene '" + testing_cli::ShippedScene("internal_rotation.ini") +
                "' --ritz.nx 6 --ritz.ny 6 --continuation.parameter Omega --continuation.to 20 --out '" + out + "'")
                .exit_code,
            0);
  const RunResult result = RunSignalledIn("assembly", "plot '" + out + "' --campbell --format svg");
  EXPECT_EQ(result.exit_code, 130) << result.err;
  EXPECT_EQ(
      result.err,
      "platebif plot: interrupted by SIGTERM while the Campbell crossings were located; no picture was changed\n");
  EXPECT_EQ(result.out, "");
  EXPECT_FALSE(fs::exists(fs::path(out) / "plot.gp"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "campbell_crossings.csv"));
}

// SIGTERM during the continuation at n = 784 (ritz 28 x 28, the size where a
// Hessian takes 0.3 s and a row's mode characters 0.23 s): the partial
// diagram is written without the characters (NaN, said in summary.json), the
// 4-23 s they took after the signal when every row's were computed, and the
// run ends interrupted. The check is on what was computed, not on a clock
// (a loaded or instrumented machine stretches any delay).
TEST_F(SignalPhases, TraceAtN784InterruptedInTheContinuationSkipsTheModeCharacters) {
  const std::string out = Path("out"), err = Path("stderr");
  const pid_t child = fork();
  if (child == 0) {
    freopen("/dev/null", "w", stdout);
    freopen(err.c_str(), "w", stderr);
    execl(PLATEBIF_EXECUTABLE, PLATEBIF_EXECUTABLE, "trace", "--scene.kind", "translation", "--plate.c", "1",
          "--ritz.nx", "28", "--ritz.ny", "28", "--verbose", "--out", out.c_str(), nullptr);
    _exit(127);
  }
  const auto accepted = [&err] {
    const std::string text = ReadFile(err);
    int count = 0;
    for (std::size_t at = text.find(" accepted:"); at != std::string::npos; at = text.find(" accepted:", at + 1)) {
      ++count;
    }
    return count;
  };
  int status = 0;
  for (int wait = 0; wait < 1200 && accepted() < 30 && waitpid(child, &status, WNOHANG) == 0; ++wait) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (accepted() < 30) {
    // Never leave the child running past the test (a slow build would keep a core busy for minutes).
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
    FAIL() << "expected 30 accepted steps within 60 s, got " << accepted() << ": " << ReadFile(err);
  }
  kill(child, SIGTERM);
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << ReadFile(err);
  const std::string summary = ReadFile(fs::path(out) / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("the mode characters (parity_k, across_k, along_k) are not computed (NaN)"), std::string::npos)
      << summary;
  const std::vector<std::string> parity = CsvColumn(ReadFile(fs::path(out) / "branch_0_primary.csv"), "parity_1");
  ASSERT_FALSE(parity.empty());
  for (const std::string& value : parity) EXPECT_EQ(value, "nan") << "a character was computed";
  for (const fs::directory_entry& entry : fs::directory_iterator(directory_)) {
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
  }
}

// Running: exists and is not a zombie waiting for a reaper.
bool Alive(pid_t pid) {
  const std::string stat = ReadFile("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t paren = stat.rfind(')');
  return paren != std::string::npos && paren + 2 < stat.size() && stat[paren + 2] != 'Z';
}

// A gnuplot that hangs: records its PID, then sleeps (the same process, exec).
std::string FakeGnuplot(const std::string& pid_file) {
  return "#!/bin/sh\necho $$ > '" + pid_file + "'\nexec sleep 60\n";
}

// FakeGnuplot as `gnuplot` in directory `bin` (made if missing).
void InstallFakeGnuplot(const std::string& bin, const std::string& pid_file) {
  fs::create_directories(bin);
  std::ofstream(fs::path(bin) / "gnuplot") << FakeGnuplot(pid_file);
  fs::permissions(fs::path(bin) / "gnuplot", fs::perms::owner_all);
}

// In a forked child before its exec: `bin` first on PATH, stdout and stderr
// into the files named.
void PrepareChild(const std::string& bin, const char* out, const char* err) {
  const std::string path = bin + ":" + std::getenv("PATH");
  setenv("PATH", path.c_str(), 1);
  freopen(out, "w", stdout);
  freopen(err, "w", stderr);
}

// Waits up to 20 s for the fake gnuplot to write pid_file; *gnuplot its PID
// (err, the command's stderr file, explains a gnuplot that never ran).
void WaitForGnuplot(const std::string& pid_file, const std::string& err, pid_t* gnuplot) {
  for (int wait = 0; wait < 400 && !fs::exists(pid_file); ++wait) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(fs::exists(pid_file)) << ReadFile(err);
  *gnuplot = static_cast<pid_t>(std::stol(ReadFile(pid_file)));
}

// `plot` with a gnuplot that hangs, sent `signal_number` once gnuplot runs.
// Returns platebif's wait status; *gnuplot gets the fake gnuplot's PID.
int PlotSignalledWhileGnuplotRuns(const std::string& directory, const std::string& bin, const std::string& pid_file,
                                  int signal_number, pid_t* gnuplot) {
  const pid_t child = fork();
  if (child == 0) {
    PrepareChild(bin, "/dev/null", "/dev/null");
    execl(PLATEBIF_EXECUTABLE, PLATEBIF_EXECUTABLE, "plot", directory.c_str(), "--format", "svg", nullptr);
    _exit(127);
  }
  for (int wait = 0; wait < 200 && !fs::exists(pid_file); ++wait) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  *gnuplot = static_cast<pid_t>(std::stol(ReadFile(pid_file)));
  kill(child, signal_number);
  int status = 0;
  waitpid(child, &status, 0);
  return status;
}

TEST_F(SignalPhases, PlotStopsGnuplotAndRemovesItsStaging) {
  ASSERT_EQ(Run("trace --scene '" + Strip() + "' --out '" + Path("out") + "'").exit_code, 0);
  const std::string bin = Path("bin"), pid_file = Path("gnuplot.pid");
  InstallFakeGnuplot(bin, pid_file);
  pid_t gnuplot = -1;
  const int status = PlotSignalledWhileGnuplotRuns(Path("out"), bin, pid_file, SIGTERM, &gnuplot);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(Alive(gnuplot)) << "gnuplot orphaned";
  for (const fs::directory_entry& entry : fs::directory_iterator(Path("out"))) {
    EXPECT_NE(entry.path().filename().string().rfind(".plot-staging-", 0), 0u) << entry.path();
  }
}

TEST_F(SignalPhases, PlotKilledTakesGnuplotAlongAndTheNextPlotRemovesTheStaging) {
  ASSERT_EQ(Run("trace --scene '" + Strip() + "' --out '" + Path("out") + "'").exit_code, 0);
  const std::string bin = Path("bin"), pid_file = Path("gnuplot.pid");
  InstallFakeGnuplot(bin, pid_file);
  pid_t gnuplot = -1;
  const int status = PlotSignalledWhileGnuplotRuns(Path("out"), bin, pid_file, SIGKILL, &gnuplot);
  EXPECT_TRUE(WIFSIGNALED(status));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_FALSE(Alive(gnuplot)) << "gnuplot outlived a killed platebif";
  int staging = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(Path("out"))) {
    staging += entry.path().filename().string().rfind(".plot-staging-", 0) == 0;
  }
  EXPECT_EQ(staging, 1) << "the killed plot's staging directory";
  const RunResult plot = Run("plot '" + Path("out") + "' --format svg");
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  for (const fs::directory_entry& entry : fs::directory_iterator(Path("out"))) {
    EXPECT_NE(entry.path().filename().string().rfind(".plot-staging-", 0), 0u) << entry.path();
  }
}

// trace --plot draws into its staging directory before the one rename that
// publishes the result: SIGINT or SIGTERM while gnuplot runs stops gnuplot
// and publishes the whole diagram marked interrupted, the phase named, no
// picture and no staging directory left.
TEST_F(SignalPhases, TracePlotStopsGnuplotAndMarksTheDiagramInterrupted) {
  const std::string bin = Path("bin");
  fs::create_directories(bin);
  for (const auto& [signal_number, name] : {std::pair<int, std::string>{SIGINT, "SIGINT"}, {SIGTERM, "SIGTERM"}}) {
    const std::string pid_file = Path("gnuplot-" + name + ".pid"), out = Path("out-" + name);
    InstallFakeGnuplot(bin, pid_file);
    const std::string err = Path("stderr"), scene = Strip();
    const pid_t child = fork();
    if (child == 0) {
      PrepareChild(bin, "/dev/null", err.c_str());
      execl(PLATEBIF_EXECUTABLE, PLATEBIF_EXECUTABLE, "trace", "--scene", scene.c_str(), "--out", out.c_str(), "--plot",
            nullptr);
      _exit(127);
    }
    pid_t gnuplot = -1;
    ASSERT_NO_FATAL_FAILURE(WaitForGnuplot(pid_file, err, &gnuplot));
    EXPECT_FALSE(fs::exists(out)) << "nothing is published before the pictures";
    kill(child, signal_number);
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << ReadFile(err);
    const std::string summary = ReadFile(fs::path(out) / "summary.json");
    EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
    EXPECT_NE(summary.find("interrupted by " + name + " while the pictures were drawn"), std::string::npos) << summary;
    EXPECT_TRUE(fs::exists(fs::path(out) / "branch_1_bif1+.csv"));
    EXPECT_FALSE(fs::exists(fs::path(out) / "bifurcation.png"));
    EXPECT_FALSE(fs::exists(fs::path(out) / "bifurcation.svg"));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_FALSE(Alive(gnuplot)) << "gnuplot orphaned";
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(directory_)) {
      const std::string file = entry.path().filename().string();
      EXPECT_EQ(file.find(".partial"), std::string::npos) << entry.path();
      EXPECT_NE(file.rfind(".plot-staging-", 0), 0u) << entry.path();
    }
  }
}

// converge --plot, sent SIGINT or SIGTERM while its (hanging) gnuplot runs:
// gnuplot is stopped, nothing is printed, the picture directory is not created.
TEST_F(SignalPhases, ConvergePicturesStopGnuplotAndPrintNothing) {
  const std::string bin = Path("bin");
  fs::create_directories(bin);
  for (const auto& [signal_number, name] : {std::pair<int, std::string>{SIGINT, "SIGINT"}, {SIGTERM, "SIGTERM"}}) {
    const std::string pid_file = Path("gnuplot-" + name + ".pid");
    InstallFakeGnuplot(bin, pid_file);
    const std::string out = Path("stdout"), err = Path("stderr"), pictures = Path("pictures");
    const pid_t child = fork();
    if (child == 0) {
      PrepareChild(bin, out.c_str(), err.c_str());
      execl(PLATEBIF_EXECUTABLE, PLATEBIF_EXECUTABLE, "converge", "--scene.kind", "translation", "--plate.model",
            "strip", "--plot", pictures.c_str(), nullptr);
      _exit(127);
    }
    pid_t gnuplot = -1;
    ASSERT_NO_FATAL_FAILURE(WaitForGnuplot(pid_file, err, &gnuplot));
    kill(child, signal_number);
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 130) << ReadFile(err);
    EXPECT_EQ(ReadFile(err), "platebif converge: interrupted by " + name +
                                 " while the pictures were drawn; stopped gnuplot; nothing written\n");
    EXPECT_EQ(ReadFile(out), "");
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    EXPECT_FALSE(Alive(gnuplot)) << "gnuplot orphaned";
    EXPECT_FALSE(fs::exists(pictures));
    for (const fs::directory_entry& entry : fs::directory_iterator(directory_)) {
      EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
    }
  }
}

}  // namespace
}  // namespace platebif
