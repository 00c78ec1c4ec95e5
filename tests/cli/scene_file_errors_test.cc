// The malformed-input table: one test per row, each
// pinning the exact message on stderr and exit code 2 of the real executable.
// The expected strings are the documented messages (docs/scenes.md, "Bad input";
// cli/option_parsing.h, io/ini_text.h, io/text_file.h); positions (line,
// column) are counted by hand in the scene text each test writes.

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "problems/plate_basis.h"
#include "settings/option_table.h"
#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

using testing_cli::CliTest;
using testing_cli::RunResult;

class SceneFileErrors : public CliTest {
 protected:
  // Writes `text` byte for byte (NULs included) as scene file `name`.
  std::string Scene(const std::string& name, const std::string& text) const {
    const std::string path = Path(name);
    std::ofstream(path, std::ios::binary).write(text.data(), static_cast<std::streamsize>(text.size()));
    return path;
  }

  // `platebif COMMAND --scene PATH EXTRA` exits 2 with exactly `message`
  // (after the "platebif COMMAND: " prefix) and nothing on stdout.
  void ExpectError(const std::string& command, const std::string& path, const std::string& message,
                   const std::string& extra = "") const {
    const std::string arguments = command + " --scene '" + path + "'" + extra;
    const RunResult result = Run(arguments);
    EXPECT_EQ(result.exit_code, 2) << "platebif " << arguments << ": expected exit code 2";
    EXPECT_EQ(result.err, "platebif " + command + ": " + message + "\n") << "platebif " << arguments;
    EXPECT_EQ(result.out, "") << "platebif " << arguments << ": expected nothing on stdout";
  }

  // Scene file `name` holding `text` makes `platebif modes` refuse it with
  // "scene file PATH" + after_path (ExpectError).
  void ExpectSceneError(const std::string& name, const std::string& text, const std::string& after_path) const {
    const std::string path = Scene(name, text);
    ExpectError("modes", path, "scene file " + path + after_path);
  }

  // The same for a command line without a scene file.
  void ExpectCommandLineError(const std::string& arguments, const std::string& message) const {
    const RunResult result = Run(arguments);
    EXPECT_EQ(result.exit_code, 2) << "platebif " << arguments << ": expected exit code 2";
    EXPECT_EQ(result.err, message + "\n") << "platebif " << arguments;
  }

  // `platebif trace` refuses the scene before it creates anything: neither
  // the output directory nor its hidden staging sibling (io/atomic_file.h)
  // appears in the scratch directory.
  void ExpectTraceErrorCreatesNothing(const std::string& path, const std::string& message) const {
    ExpectError("trace", path, message, " --out '" + Path("diagram") + "'");
    for (const auto& entry : std::filesystem::directory_iterator(directory_)) {
      EXPECT_EQ(entry.path().filename().string().find("diagram"), std::string::npos)
          << "platebif trace created " << entry.path();
    }
  }
};

// The option table's own help texts and rules (settings/option_table.h):
// what --help prints and the messages quote, generated from the same data.
const std::string kNuHelp = FindOption(SceneOptionTable(), "plate.nu").help;
const std::string kNxHelp = FindOption(SceneOptionTable(), "ritz.nx").help;
const std::string kNuRule = FindOption(SceneOptionTable(), "plate.nu").rule;
// The rule of a continuation option as the table states it (its struct's
// IsValid owns it, io/value_rule.h).
std::string TraceRule(const char* name) { return FindOption(TraceOptionTable(), name).rule; }

TEST_F(SceneFileErrors, DuplicateKeyNamesTheKeyAndBothLines) {
  ExpectSceneError("duplicate.ini", "[plate]\nnu = 0.3\nc = 1\nnu = 0.2\n",
                   ", line 4: plate.nu is given twice (first on line 2); give it once");
  // A second [plate] header does not make the key new.
  ExpectSceneError("again.ini", "[plate]\nnu = 0.3\n[ritz]\nnx = 4\n[plate]\nnu = 0.2\n",
                   ", line 6: plate.nu is given twice (first on line 2); give it once");
}

TEST_F(SceneFileErrors, DuplicateOptionOnTheCommandLineShowsBothValues) {
  ExpectCommandLineError("modes --plate.nu 0.3 --plate.nu 0.4",
                         "platebif modes: --plate.nu is given twice (0.3, then 0.4); give it once");
}

TEST_F(SceneFileErrors, KeyOutsideAnySectionSuggestsItsSection) {
  ExpectSceneError("no_section.ini", "nu = 0.3\n[plate]\nc = 1\n",
                   ", line 1: 'nu' is outside any section (a scene file needs [section] before "
                   "key = value); did you mean 'plate.nu'?");
}

TEST_F(SceneFileErrors, NonNumericTextSaysWhatIsAllowed) {
  ExpectSceneError("word.ini", "[plate]\nnu = abc\n", ", line 2: plate.nu = abc: not a number (" + kNuHelp + ")");
  ExpectSceneError("empty_value.ini", "[plate]\nnu =\n", ", line 2: plate.nu = '': not a number (" + kNuHelp + ")");
  ExpectCommandLineError("modes --plate.nu abc",
                         std::string("platebif modes: plate.nu = abc: not a number (") + kNuHelp + ")");
}

TEST_F(SceneFileErrors, NanIsNotAFiniteNumber) {
  ExpectSceneError("nan.ini", "[plate]\nc = 1\nnu = nan\n",
                   ", line 3: plate.nu = nan: not a finite number (" + kNuHelp + ")");
  // Boost's lexical_cast would take these; strtod would take "NaN(1)".
  ExpectCommandLineError("modes --plate.nu NaN",
                         std::string("platebif modes: plate.nu = NaN: not a finite number (") + kNuHelp + ")");
}

TEST_F(SceneFileErrors, InfinityIsNotAFiniteNumber) {
  ExpectSceneError("inf.ini", "[scene]\nkind = translation\n[motion]\np = inf\n",
                   ", line 4: motion.p = inf: not a finite number (dimensionless acceleration "
                   "p = rho h A a^3 / D [-] (translation); finite; default 0)");
  ExpectSceneError("infinity.ini", "[scene]\nkind = translation\n[motion]\np = Infinity\n",
                   ", line 4: motion.p = Infinity: not a finite number (dimensionless "
                   "acceleration p = rho h A a^3 / D [-] (translation); finite; default 0)");
}

TEST_F(SceneFileErrors, MinusInfinityIsNotAFiniteNumber) {
  ExpectSceneError("minus_inf.ini", "[scene]\nkind = rotation\n[motion]\nr = -inf\n",
                   ", line 4: motion.r = -inf: not a finite number (hub radius ratio r = R / a "
                   "[-] (rotation); finite; default 0)");
}

// Every option's own range, each value read from the file: the message names
// the file and the line of the value. The rules are the documented ones
// (docs/scenes.md, settings/scene_file.h, trace_settings.h).
TEST_F(SceneFileErrors, OutOfRangeValuesNameFileLineAndRule) {
  struct Row {
    std::string command, text, message;
  };
  const std::string rotation = "[scene]\nkind = rotation\n";
  const std::string translation = "[scene]\nkind = translation\n";
  const std::vector<Row> rows = {
      {"modes", "[plate]\na = 0\n", "line 2: plate.a = 0: must be finite and > 0"},
      {"modes", "[plate]\nb = -0.5\n", "line 2: plate.b = -0.5: must be finite and > 0"},
      {"modes", "[plate]\nh = 0\n", "line 2: plate.h = 0: must be finite and > 0"},
      {"modes", "[plate]\nE = -7e10\n", "line 2: plate.E = -7e+10: must be finite and > 0"},
      {"modes", "[plate]\nrho = 0\n", "line 2: plate.rho = 0: must be finite and > 0"},
      {"modes", "[plate]\nnu = 0.5\n", "line 2: plate.nu = 0.5: " + kNuRule},
      {"modes", "[plate]\nnu = -1\n", "line 2: plate.nu = -1: " + kNuRule},
      {"modes", "[plate]\nc = 0\n", "line 2: plate.c = 0: must satisfy 1e-04 < c < 1e+08"},
      {"modes", rotation + "[motion]\ngamma2 = -1\n",
       "line 4: motion.gamma2 = -1: " + FindOption(SceneOptionTable(), "motion.gamma2").rule},
      {"modes", "[ritz]\nnx = 0\n", "line 2: ritz.nx = 0: " + kRitzSizeRule.Rule("nx")},
      {"modes", "[ritz]\nnx = " + std::to_string(kMaxRitzFunctions + 1) + "\n",
       "line 2: ritz.nx = " + std::to_string(kMaxRitzFunctions + 1) + ": " + kRitzSizeRule.Rule("nx")},
      {"modes", "[ritz]\nny = 0\n", "line 2: ritz.ny = 0: " + kRitzSizeRule.Rule("ny")},
      {"modes", "[ritz]\nny = " + std::to_string(kMaxRitzFunctions + 1) + "\n",
       "line 2: ritz.ny = " + std::to_string(kMaxRitzFunctions + 1) + ": " + kRitzSizeRule.Rule("ny")},
      {"modes", "[ritz]\nbasis = graded\ndegree = 1\n", "line 3: ritz.degree = 1: " + kGradedDegreeRule.Rule("degree")},
      {"modes", "[ritz]\ngrading = 1\n", "line 2: ritz.grading = 1: " + kGradedGradingRule.Rule("grading")},
      {"modes", "[modes]\ncount = 0\n", "line 2: modes.count = 0: must be an integer >= 1"},
      {"trace", translation + "[continuation]\ntol = 0.1\n",
       "line 4: continuation.tol = 0.1: " + FindOption(TraceOptionTable(), "continuation.tol").rule},
      {"trace", translation + "[continuation]\nds_min = 0\n",
       "line 4: continuation.ds_min = 0: " + TraceRule("continuation.ds_min")},
      {"trace", translation + "[continuation]\nds_min = 0.01\nds_max = 0.001\n",
       "line 5: continuation.ds_max = 0.001: " + TraceRule("continuation.ds_max")},
      {"trace", translation + "[continuation]\nmax_points = 1\n",
       "line 4: continuation.max_points = 1: " + TraceRule("continuation.max_points")},
      {"trace", translation + "[continuation]\nresidual_tol = 0\n",
       "line 4: continuation.residual_tol = 0: " + TraceRule("continuation.residual_tol")},
      {"trace", translation + "[continuation]\nmax_iterations = 0\n",
       "line 4: continuation.max_iterations = 0: " + TraceRule("continuation.max_iterations")},
      {"trace", translation + "[continuation]\ndepth = -1\n",
       "line 4: continuation.depth = -1: " + TraceRule("continuation.depth")},
      {"trace", translation + "[continuation]\nswitch_amplitude = 0\n",
       "line 4: continuation.switch_amplitude = 0: " + TraceRule("continuation.switch_amplitude")},
      {"trace", rotation + "[continuation]\nfrom = -1\n",
       "line 4: continuation.from = -1: gamma2 = Omega^2 a^4 rho h / D must be >= 0"},
      {"trace", translation + "[continuation]\nfrom = 5\nto = 5\n",
       "line 5: continuation.to = 5: the load range is empty; continuation.to must exceed continuation.from = 5"},
  };
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string path = Scene("range_" + std::to_string(i) + ".ini", rows[i].text);
    const std::string message = "scene file " + path + ", " + rows[i].message;
    if (rows[i].command == "trace") {
      ExpectTraceErrorCreatesNothing(path, message);
    } else {
      ExpectError("modes", path, message);
    }
  }
  // The command line wins over the file, and its own value is not the file's.
  const std::string path = Scene("override.ini", "[plate]\nnu = 0.2\n");
  ExpectError("modes", path, "plate.nu = 0.7: " + kNuRule, " --plate.nu 0.7");
}

// An empty scene file is an error, not silently the defaults: a demanding user
// who names a file means its contents, and an empty one is a truncated write
// or the wrong path. Without --scene the defaults apply (docs/scenes.md).
TEST_F(SceneFileErrors, EmptyFileIsRefused) {
  ExpectSceneError("empty.ini", "",
                   ": is empty; give at least one [section] and key = value, or leave out "
                   "--scene for the documented defaults");
  ExpectSceneError("comments.ini", "# nothing yet\n[plate]\n\n",
                   ": holds no options, only comments or section headers; give at least "
                   "one [section] and key = value, or leave out --scene for the documented defaults");
}

TEST_F(SceneFileErrors, BinaryFileWithNulIsNotText) {
  const char with_nul[] = "[plate]\nnu = 0.3\0\n";
  ExpectSceneError("nul.ini", std::string(with_nul, sizeof(with_nul) - 1),
                   ": is not a text file (NUL byte on line 2, column 9, counted in characters)");
  ExpectSceneError("escape.ini", "[plate]\n\x1b[31mnu = 0.3\n",
                   ": is not a text file (control character 0x1b on line 2, column 1, counted in characters)");
}

TEST_F(SceneFileErrors, InvalidUtf8IsNotText) {
  // "café" in Latin-1: 0xe9 starts a 3-byte UTF-8 sequence that '\n' breaks.
  ExpectSceneError("latin1.ini", "[plate]\n# caf\xe9\nnu = 0.3\n",
                   ": is not UTF-8 text (byte 0xe9 on line 2, column 6, counted in characters)");
}

TEST_F(SceneFileErrors, Utf8CommentsByteOrderMarkAndCrlfAreFine) {
  const std::string path = Scene("windows.ini", "\xEF\xBB\xBF# \xCE\xBD = Poisson\r\n[plate]\r\nnu = 0.25\r\n");
  const RunResult result = Run("modes --json --scene '" + path + "'");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("\"nu\": 0.25"), std::string::npos) << result.out;
}

TEST_F(SceneFileErrors, DirectoryIsNotAFile) {
  const std::string path = Path("scenes.ini");
  std::filesystem::create_directory(path);
  ExpectError("modes", path, "scene file " + path + ": is a directory, not a file");
}

TEST_F(SceneFileErrors, UnreadableFileGivesTheSystemsReason) {
  const std::string path = Scene("secret.ini", "[plate]\nnu = 0.3\n");
  ASSERT_EQ(::chmod(path.c_str(), 0), 0);
  const std::string message = "platebif modes: scene file " + path + ": cannot be read (Permission denied)\n";
  const int probe = ::open(path.c_str(), O_RDONLY);
  if (probe < 0) {
    ExpectError("modes", path, "scene file " + path + ": cannot be read (Permission denied)");
    return;
  }
  ::close(probe);
  // Root (CAP_DAC_OVERRIDE) reads a mode-000 file, and CI runs as root: run
  // the command as user nobody instead, which the mode does keep out.
  if (::geteuid() != 0 || !std::filesystem::exists("/usr/bin/setpriv")) {
    GTEST_SKIP() << "privileged to read a mode-000 file, and cannot drop to user nobody (setpriv)";
  }
  const std::string err = Path("stderr_nobody");
  const std::string command = "/usr/bin/setpriv --reuid=65534 --regid=65534 --clear-groups '" +
                              std::string(PLATEBIF_EXECUTABLE) + "' modes --scene '" + path + "' >/dev/null 2>'" + err +
                              "' </dev/null";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << command;
  EXPECT_EQ(WEXITSTATUS(status), 2) << command;
  EXPECT_EQ(testing_cli::ReadFile(err), message) << command;
}

TEST_F(SceneFileErrors, ReadErrorGivesTheSystemsReason) {
  // Reading /proc/self/mem at offset 0 fails with EIO for every user, root
  // included: the address is never mapped (proc(5)).
  if (!std::filesystem::exists("/proc/self/mem")) GTEST_SKIP() << "no /proc on this system";
  ExpectError("modes", "/proc/self/mem", "scene file /proc/self/mem: cannot be read (Input/output error)");
}

TEST_F(SceneFileErrors, NonexistentFileSuggestsTheNearestName) {
  const std::string missing = Path("nothing_like_it.ini");
  ExpectError("modes", missing, "scene file " + missing + ": no such file");
  const std::string shipped = std::string(PLATEBIF_SOURCE_DIR) + "/scenes/paper_translaton.ini";
  ExpectError("modes", shipped,
              "scene file " + shipped + ": no such file; did you mean '" + PLATEBIF_SOURCE_DIR +
                  "/scenes/paper_translation.ini'?");
}

TEST_F(SceneFileErrors, DanglingSymbolicLinkNamesItsTarget) {
  const std::string link = Path("link.ini");
  std::filesystem::create_symlink("gone.ini", link);
  ExpectError("modes", link,
              "scene file " + link + ": is a dangling symbolic link (to 'gone.ini', which does not exist)");
}

TEST_F(SceneFileErrors, FifoWithoutWriterReadsAsEmptyInsteadOfHanging) {
  const std::string fifo = Path("pipe.ini");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  ExpectError("modes", fifo,
              "scene file " + fifo +
                  ": is empty; give at least one [section] and key = value, or leave out "
                  "--scene for the documented defaults");
}

TEST_F(SceneFileErrors, HugeFileIsRefusedUnread) {
  // 1 MiB of comment plus a line: one byte past kMaxSceneFileBytes.
  ExpectSceneError("huge.ini", "#" + std::string(1 << 20, 'x') + "\n",
                   ": is larger than 1048576 bytes; a scene file is a few lines of text");
}

TEST_F(SceneFileErrors, LineWithoutEqualsIsNeitherSectionNorKey) {
  ExpectSceneError("no_equals.ini", "[plate]\nnu 0.3\n",
                   ", line 2: 'nu 0.3' is neither a [section] header nor key = value");
  ExpectSceneError("open_header.ini", "[plate\nnu = 0.3\n",
                   ", line 1: '[plate' is neither a [section] header nor key = value");
  ExpectSceneError("keyless.ini", "[plate]\n= 0.3\n", ", line 2: '= 0.3' has no key before '='");
}

TEST_F(SceneFileErrors, TrailingGarbageAfterANumber) {
  ExpectSceneError("garbage.ini", "[plate]\nnu = 0.3abc\n",
                   ", line 2: plate.nu = 0.3abc: not a number (" + kNuHelp + ")");
}

TEST_F(SceneFileErrors, HugeExponentIsOutOfRange) {
  ExpectSceneError("big.ini", "[plate]\nnu = 1e999\n",
                   ", line 2: plate.nu = 1e999: too large or too small in magnitude for a double (" + kNuHelp + ")");
  // A nonzero value below the least subnormal is not silently zero.
  ExpectSceneError("tiny.ini", "[plate]\nnu = 1e-999\n",
                   ", line 2: plate.nu = 1e-999: too large or too small in magnitude for a double (" + kNuHelp + ")");
}

TEST_F(SceneFileErrors, IntegerOptionGivenAFraction) {
  ExpectSceneError("fraction.ini", "[ritz]\nnx = 12.5\n", ", line 2: ritz.nx = 12.5: not an integer (" + kNxHelp + ")");
  ExpectCommandLineError("modes --ritz.nx 1e3",
                         std::string("platebif modes: ritz.nx = 1e3: not an integer (") + kNxHelp + ")");
}

TEST_F(SceneFileErrors, IntegerOptionOutOfIntRange) {
  // 2^31 = 2147483648 is one past INT_MAX.
  const std::string path = Scene("wide.ini", "[ritz]\nnx = 2147483648\n");
  ExpectError(
      "modes", path,
      "scene file " + path + ", line 2: ritz.nx = 2147483648: too large in magnitude for an int (" + kNxHelp + ")");
}

TEST_F(SceneFileErrors, UnknownOptionSuggestsTheNearestOne) {
  ExpectSceneError("typo.ini", "[ritz]\nsymetry = all\n",
                   ", line 2: unrecognised option 'ritz.symetry'; did you mean 'ritz.symmetry'?");
  ExpectSceneError("moved.ini", "[ritz]\nnu = 0.3\n",
                   ", line 2: unrecognised option 'ritz.nu'; did you mean 'plate.nu'?");
  ExpectSceneError("cased.ini", "[Plate]\nnu = 0.3\n",
                   ", line 2: unrecognised option 'Plate.nu'; did you mean 'plate.nu'?");
  ExpectSceneError("far.ini", "[solver]\ntolerance = 1\n", ", line 2: unrecognised option 'solver.tolerance'");
  ExpectCommandLineError("modes --motion.omega 3",
                         "platebif modes: unrecognised option '--motion.omega'; did you mean '--motion.Omega'?");
  ExpectCommandLineError("modes --jsno", "platebif modes: unrecognised option '--jsno'; did you mean '--json'?");
}

TEST_F(SceneFileErrors, DescriptiveNameSuggestsTheOptionItMeans) {
  // A descriptive name: a misspelt plate.thickness is the option plate.h
  // (settings/scene_file.h SceneOptionAliases, docs/model.md 1 symbols).
  ExpectSceneError("thick.ini", "[plate]\nthiknes = 0.005\n",
                   ", line 2: unrecognised option 'plate.thiknes'; did you mean 'plate.h'?");
  ExpectSceneError("spelled.ini", "[plate]\ndensity = 2700\n",
                   ", line 2: unrecognised option 'plate.density'; did you mean 'plate.rho'?");
  ExpectCommandLineError("modes --plate.thickness 0.005",
                         "platebif modes: unrecognised option '--plate.thickness'; did you mean '--plate.h'?");
}

TEST_F(SceneFileErrors, UnknownNameOfAValueSuggestsTheNearestOne) {
  ExpectSceneError("kind.ini", "[scene]\nkind = translaton\n",
                   ", line 2: scene.kind = translaton: must be one of rest, translation, rotation; "
                   "did you mean 'translation'?");
}

// Exit code 2 and the file's name and line for every command that reads a
// scene; trace refuses it before creating its output directory.
TEST_F(SceneFileErrors, EveryCommandReportsTheFileAndExitsWith2) {
  const std::string path = Scene("bad.ini", "[scene]\nkind = translation\n[plate]\nnu = 0.7\n");
  const std::string message = "scene file " + path + ", line 4: plate.nu = 0.7: " + kNuRule;
  ExpectError("modes", path, message);
  ExpectTraceErrorCreatesNothing(path, message);
  ExpectError("converge", path, message);
  ExpectError("locus", path, message, " --vary c --from 0.5 --to 1 --out '" + Path("locus") + "'");
  EXPECT_FALSE(std::filesystem::exists(Path("locus")));
  const std::string unknown = Scene("unknown.ini", "[plate]\nnuu = 0.3\n");
  const std::string unknown_message =
      "scene file " + unknown + ", line 2: unrecognised option 'plate.nuu'; did you mean 'plate.nu'?";
  ExpectTraceErrorCreatesNothing(unknown, unknown_message);
  ExpectError("converge", unknown, unknown_message);
}

}  // namespace
}  // namespace platebif
