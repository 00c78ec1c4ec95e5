// Hostile input, as a careful user or an attacker would give it: files received
// from someone else, outputs that are not platebif's, nonsense sizes. Each case
// asserts what must not happen (a command run, a file lost) and the exit code
// and message the documentation promises (docs/exit_codes.md).

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "settings/option_table.h"
#include "tests/cli/cli_test_support.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;
using testing_cli::CliTest;
using testing_cli::ExpectExit;
using testing_cli::ReadFile;
using testing_cli::RunResult;

constexpr const char* kHeader = "point,lambda,physical,tip,stable,varpi_1,varpi_2,hz_1,hz_2\n";

// A JSON string literal's body: the payloads hold quotes and line ends.
std::string JsonEscaped(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      escaped += '\\';
      escaped += c;
    } else if (c == '\n') {
      escaped += "\\n";
    } else if (c == '\r') {
      escaped += "\\r";
    } else {
      escaped += c;
    }
  }
  return escaped;
}

class HostileInput : public CliTest {
 protected:
  // A trace directory as platebif writes it, with `field` (one of the
  // strings summary.json hands to the plot script) set to `value`.
  std::string Diagram(const std::string& name, const std::string& field, const std::string& value) const {
    const fs::path directory = fs::path(Path(name));
    fs::create_directories(directory);
    const auto pick = [&](const std::string& key, const std::string& normal) {
      return "\"" + (key == field ? JsonEscaped(value) : normal) + "\"";
    };
    std::ofstream(directory / "summary.json")
        << "{\"scene\": {\"kind\": " << pick("kind", "translation")
        << ", \"c\": 0.5, \"nu\": 0.3, \"physical_plate\": false},\n"
        << "\"discretization\": {\"basis\": " << pick("basis", "legendre") << ", \"nx\": 12, \"ny\": 1},\n"
        << "\"parameter\": " << pick("parameter", "p") << ", \"physical_parameter\": \"A\",\n"
        << "\"physical_parameter_unit\": " << pick("unit", "m/s^2") << ",\n"
        << "\"status\": {\"status\": \"completed\", \"complete\": true},\n"
        << "\"special_points\": [{\"type\": " << pick("type", "pitchfork")
        << ", \"branch\": 0, \"lambda\": 8, \"physical\": null, \"tip\": 0, \"converged\": true}],\n"
        << "\"branches\": [{\"id\": 0, \"label\": " << pick("label", "primary")
        << ", \"file\": " << pick("file", "branch_0_primary.csv") << ", \"mirrored\": false}]}\n";
    const std::string file = field == "file" ? value : "branch_0_primary.csv";
    std::ofstream(directory / file) << kHeader << "0,0,nan,0,1,3.5,22,nan,nan\n1,9,nan,0,0,-0.5,20,nan,nan\n";
    return directory.string();
  }
  std::string Mark() const { return Path("executed"); }
};

TEST_F(HostileInput, PlotRefusesEveryStringOutsideTheGrammarAndRunsNothing) {
  const std::string mark = Mark();
  const std::vector<std::string> payloads = {
      "a\nsystem(\"touch " + mark + "\")\n#",
      "a' . system('touch " + mark + "') . 'b",
      "a`touch " + mark + "`",
      "a\nset print \"| touch " + mark + "\"\nprint 1\n#",
      "a\nload \"< touch " + mark + "\"\n#",
      "a\r\nsystem(\"touch " + mark + "\")",
  };
  const std::vector<std::pair<std::string, std::string>> fields = {
      {"label", "branches[].label"},       {"kind", "scene.kind"},
      {"basis", "discretization.basis"},   {"parameter", "parameter"},
      {"unit", "physical_parameter_unit"}, {"type", "special_points[].type"}};
  int case_number = 0;
  for (const auto& [field, key] : fields) {
    for (const std::string& payload : payloads) {
      const std::string directory = Diagram("d" + std::to_string(++case_number), field, payload);
      const RunResult result = Run("plot '" + directory + "' --format svg");
      EXPECT_EQ(result.exit_code, 2) << field << ": " << result.err;
      EXPECT_NE(result.err.find("summary.json: " + key + " '"), std::string::npos) << result.err;
      EXPECT_EQ(result.err.find('\r'), std::string::npos) << "a control character reaches the terminal";
      EXPECT_FALSE(fs::exists(mark)) << "executed through " << field << ": " << payload;
      EXPECT_FALSE(fs::exists(fs::path(directory) / "plot.gp")) << "nothing written";
    }
  }
}

TEST_F(HostileInput, PlotRefusesAPipeOrAPathAsBranchFile) {
  for (const std::string& file : {"< touch " + Mark(), std::string("| touch x"), std::string("branch_0_x.csv;")}) {
    const std::string directory = Diagram("pipe" + std::to_string(file.size()), "file", file);
    const RunResult result = Run("plot '" + directory + "' --format svg");
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find("branches[].file '"), std::string::npos) << result.err;
  }
  EXPECT_FALSE(fs::exists(Mark()));
}

TEST_F(HostileInput, LocusPlotRefusesAHostileParameterName) {
  const fs::path directory = fs::path(Path("locus"));
  fs::create_directories(directory);
  std::ofstream(directory / "locus.csv") << "r,lambda_c\n0,1\n";
  std::ofstream(directory / "summary.json")
      << "{\"vary\": \"" << JsonEscaped("r'\nsystem(\"touch " + Mark() + "\")\n#") << "\", \"load\": \"p\"}\n";
  const RunResult result = Run("plot '" + directory.string() + "' --format svg");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("summary.json: vary 'r'\\x0asystem"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(Mark()));
}

class HostileOutput : public CliTest {
 protected:
  std::string Scene() const {
    return WriteFile("quick.ini",
                     "[scene]\nkind = translation\n[plate]\nc = 0.5\nnu = 0.3\n[ritz]\nnx = 8\n"
                     "[continuation]\nfrom = 0\nto = 12\n");
  }
};

TEST_F(HostileOutput, ForceNeverReplacesARegularFile) {
  const std::string file = WriteFile("thesis.tex", "my thesis");
  const RunResult result = Run("trace --scene '" + Scene() + "' --out '" + file + "' --force");
  ExpectExit(result, 2,
             "platebif trace: " + file +
                 " is a file, not an output directory of platebif; platebif replaces only an output "
                 "directory it wrote (one holding .platebif-output): give another output "
                 "directory, or move " +
                 file + " away yourself\n");
  EXPECT_EQ(ReadFile(file), "my thesis");
}

// trace and locus, refused before the work: the test seam signals at the
// discretization's first poll (cli/interrupt_signal.h), so a refusal after
// it would end with exit 130.
TEST_F(HostileOutput, ForceNeverReplacesAForeignDirectory) {
  fs::create_directories(Path("thesis"));
  const std::string chapter = WriteFile("thesis/chapter1.tex", "chapter one");
  for (const std::string& command :
       {"trace --scene '" + Scene() + "'",
        std::string("locus --scene.kind rotation --motion.r -2 --vary r --from -5 --to -1")}) {
    const RunResult result = Run(command + " --out '" + Path("thesis") + "' --force", "PLATEBIF_TEST_SIGNAL_IN=poll");
    EXPECT_EQ(result.exit_code, 2) << command << "\n" << result.err;
    EXPECT_NE(result.err.find(Path("thesis") + " is a directory platebif did not write"), std::string::npos)
        << result.err;
    EXPECT_EQ(ReadFile(chapter), "chapter one");
  }
}

TEST_F(HostileOutput, ForceReplacesPlatebifsOwnResult) {
  ASSERT_EQ(Run("trace --scene '" + Scene() + "' --out '" + Path("out") + "'").exit_code, 0);
  EXPECT_TRUE(fs::exists(fs::path(Path("out")) / ".platebif-output"));
  const RunResult again = Run("trace --scene '" + Scene() + "' --out '" + Path("out") + "' --force");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(directory_)) ++entries;
  EXPECT_EQ(entries, 4) << "quick.ini, out, stdout and stderr: no hidden copy left";
}

// modes --shapes DIR and converge --plot DIR write output directories too:
// never into a directory of someone's own files, never over a regular file,
// refused before the work (exit 2, nothing on stdout, nothing changed).
TEST_F(HostileOutput, ShapesAndConvergePicturesNeverWriteIntoAForeignDirectory) {
  fs::create_directories(Path("thesis"));
  const std::string chapter = WriteFile("thesis/index.json", "my own index");
  const std::string refusal = Path("thesis") + " is a directory platebif did not write (it has no .platebif-output)";
  const RunResult shapes =
      Run("modes --scene.kind rest --plate.model strip --ritz.nx 6 --shapes '" + Path("thesis") + "'");
  EXPECT_EQ(shapes.exit_code, 2) << shapes.err;
  EXPECT_EQ(shapes.err.rfind("platebif modes: --shapes " + Path("thesis") + ": " + refusal, 0), 0u) << shapes.err;
  EXPECT_EQ(shapes.out, "");
  const RunResult plot = Run("converge --scene.kind translation --plate.model strip --plot '" + Path("thesis") + "'");
  EXPECT_EQ(plot.exit_code, 2) << plot.err;
  EXPECT_EQ(plot.err.rfind("platebif converge: --plot " + Path("thesis") + ": " + refusal, 0), 0u) << plot.err;
  EXPECT_EQ(plot.out, "") << "refused before the study";
  EXPECT_EQ(ReadFile(chapter), "my own index");
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(Path("thesis"))) ++entries;
  EXPECT_EQ(entries, 1) << "nothing written into it";
}

TEST_F(HostileOutput, ShapesNeverReplaceARegularFileAndReplaceTheirOwnDirectory) {
  const std::string file = WriteFile("notes.txt", "my notes");
  const RunResult refused = Run("modes --scene.kind rest --plate.model strip --ritz.nx 6 --shapes '" + file + "'");
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_EQ(
      refused.err.rfind(
          "platebif modes: --shapes " + file + ": " + file + " is a file, not an output directory of platebif", 0),
      0u)
      << refused.err;
  EXPECT_EQ(refused.out, "");
  EXPECT_EQ(ReadFile(file), "my notes");
  const std::string shapes = "modes --scene.kind rest --plate.model strip --ritz.nx 6 --shapes '" + Path("own") + "'";
  ASSERT_EQ(Run(shapes).exit_code, 0);
  EXPECT_TRUE(fs::exists(fs::path(Path("own")) / ".platebif-output"));
  const RunResult again = Run(shapes);
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_TRUE(fs::exists(fs::path(Path("own")) / "index.json"));
  for (const auto& entry : fs::directory_iterator(directory_)) {
    EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
  }
}

// The options a message names ("--force", "--plot"): every "--word" in it.
std::vector<std::string> NamedOptions(const std::string& text) {
  std::vector<std::string> names;
  for (size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at + 2)) {
    size_t end = at + 2;
    while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '.' ||
                                 text[end] == '_' || text[end] == '-')) {
      ++end;
    }
    if (end > at + 2) names.push_back(text.substr(at, end - at));
  }
  return names;
}

// A refusal names only options of the command that gave it (its --help lists
// them all): modes --shapes and converge --plot replace their own directory
// without a --force, so theirs must not tell the user to pass one.
TEST_F(HostileOutput, EveryRefusalNamesOnlyOptionsOfItsCommand) {
  fs::create_directories(Path("thesis"));
  WriteFile("thesis/index.json", "my own index");
  const std::string file = WriteFile("notes.txt", "my notes");
  ASSERT_EQ(Run("locus --scene.kind rotation --motion.r -2 --plate.model strip --ritz.nx 4 --vary r --from -5 --to -1 "
                "--out '" +
                Path("locus") + "'")
                .exit_code,
            0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"modes", "modes --scene.kind rest --plate.model strip --ritz.nx 6 --shapes '" + Path("thesis") + "'"},
      {"modes", "modes --scene.kind rest --plate.model strip --ritz.nx 6 --shapes '" + file + "'"},
      {"converge", "converge --scene.kind translation --plate.model strip --plot '" + Path("thesis") + "'"},
      {"converge", "converge --scene.kind translation --plate.model strip --plot '" + file + "'"},
      {"trace", "trace --scene '" + Scene() + "' --out '" + Path("thesis") + "'"},
      {"trace", "trace --scene '" + Scene() + "' --out '" + file + "' --force"},
      {"locus", "locus --scene.kind rotation --vary r --from -5 --to -1 --out '" + Path("locus") + "'"},
      {"locus", "locus --scene.kind rotation --vary r --from -5 --to -1 --out '" + Path("thesis") + "' --force"},
  };
  for (const auto& [command, arguments] : cases) {
    const RunResult result = Run(arguments);
    EXPECT_EQ(result.exit_code, 2) << arguments << "\n" << result.err;
    const std::string help = Run(command + " --help").out;
    const std::vector<std::string> named = NamedOptions(result.err);
    for (const std::string& option : named) {
      EXPECT_NE(help.find(option), std::string::npos)
          << command << " has no option " << option << ", but its refusal names it:\n"
          << result.err;
    }
    if (command == "modes" || command == "converge") {
      EXPECT_EQ(result.err.find("--force"), std::string::npos) << result.err;
    }
  }
  EXPECT_EQ(ReadFile(file), "my notes");
}

TEST_F(HostileOutput, AnUnwritableOutputIsAnEnvironmentFailureNamingThePath) {
  const RunResult result = Run("trace --scene '" + Scene() + "' --out /proc/platebif_no_such/out");
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("/proc/platebif_no_such/out"), std::string::npos) << result.err;
}

// Sizes and extremes refused before the work: each in well under a second.
class HostileSizes : public CliTest {};

TEST_F(HostileSizes, AModeCountOfIntMaxIsRefusedAtOnce) {
  const RunResult result = Run("modes --modes.count 2147483647");
  ExpectExit(result, 2,
             "platebif modes: modes.count = 2147483647: must be <= 1000 (the commands report at most n, "
             "the basis size)\n");
}

TEST_F(HostileSizes, AModeCountAboveTheBasisSizeGivesNoColumnOfNaN) {
  const RunResult result = Run(
      "trace --scene.kind translation --plate.model strip --ritz.nx 6 --modes.count 40 --continuation.to 9 --out '" +
      Path("out") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string csv = ReadFile(fs::path(Path("out")) / "branch_0_primary.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find("varpi_6"), std::string::npos) << header;
  EXPECT_EQ(header.find("varpi_7"), std::string::npos) << "n = 6 functions have 6 frequencies: " << header;
}

TEST_F(HostileSizes, ADiscretizationBeyondTheMemoryBudgetIsRefusedBeforeAllocation) {
  // n = 200 * 200 = 40000: 18 n^2 doubles = 230 GB (docs/exit_codes.md).
  const RunResult result = Run("modes --ritz.nx 200 --ritz.ny 200");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("ritz.nx = 200, ritz.ny = 200 (all): the direct solve would need about 2.3e+02 GB"),
            std::string::npos)
      << result.err;
}

TEST_F(HostileSizes, ATinyLocusStepIsAUsageErrorNamingTheOption) {
  const RunResult result =
      Run("locus --scene.kind rotation --vary r --from -5 --to 0 --locus.ds_max 1e-300 --out '" + Path("out") + "'");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_EQ(result.err, "platebif locus: locus.ds_max = 1e-300: must be >= 4e-10 |to - from| = 2e-09\n");
  EXPECT_FALSE(fs::exists(Path("out")));
}

// The bounds are derived (4e-10 and 0.1 times |to - from|, whose rounding
// leaves 3.2000000000000003e-10 and 0.06999999999999999 in double): printed
// to the digits they mean, the value the user typed as typed.
TEST_F(HostileSizes, ALocusStepsBoundsArePrintedToTheDigitsTheyMean) {
  const std::string base = "locus --scene.kind rotation --motion.r -2 --vary r --from -1 ";
  const RunResult tiny = Run(base + "--to -0.2 --locus.ds_max 1e-20 --out '" + Path("out") + "'");
  EXPECT_EQ(tiny.exit_code, 2) << tiny.err;
  EXPECT_EQ(tiny.err, "platebif locus: locus.ds_max = 1e-20: must be >= 4e-10 |to - from| = 3.2e-10\n");
  const RunResult long_step = Run(base + "--to -0.3 --locus.ds_max 1 --out '" + Path("out") + "'");
  EXPECT_EQ(long_step.exit_code, 2) << long_step.err;
  EXPECT_EQ(long_step.err,
            "platebif locus: locus.ds_max = 1: must be <= 0.1 |to - from| = 0.07 (ten steps at least across the "
            "range)\n");
  EXPECT_FALSE(fs::exists(Path("out")));
}

TEST_F(HostileSizes, TwoSpellingsOfTheOutputAreAUsageError) {
  const RunResult result =
      Run("trace --scene.kind translation --out '" + Path("a") + "' --output.dir '" + Path("b") + "'");
  ExpectExit(result, 2,
             "platebif trace: --out and --output.dir: two spellings of one option on the command line; "
             "give one\n");
}

TEST_F(HostileSizes, TheCommandLinesDepthWinsOverTheScenes) {
  const std::string scene = WriteFile("deep.ini",
                                      "[scene]\nkind = translation\n[plate]\nc = 0.5\n[ritz]\nnx = 6\n"
                                      "[continuation]\nto = 9\ndepth = 2\n");
  const RunResult result = Run("trace --scene '" + scene + "' --depth 0 --out '" + Path("out") + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string summary = ReadFile(fs::path(Path("out")) / "summary.json");
  EXPECT_NE(summary.find("\"depth\": 0"), std::string::npos) << "--depth 0, not the scene's 2";
}

TEST_F(HostileSizes, InvisibleCharactersAreNamedAndLongKeysCut) {
  const std::string nbsp = WriteFile("nbsp.ini", "[plate]\nnu = 0.3\xC2\xA0\n");
  const RunResult named = Run("modes --scene '" + nbsp + "'");
  EXPECT_EQ(named.exit_code, 2);
  EXPECT_NE(named.err.find("<U+00A0 no-break space>"), std::string::npos) << named.err;
  EXPECT_EQ(named.err.find("\xC2\xA0"), std::string::npos) << "the invisible character itself is not printed";
  const std::string long_key = WriteFile("long.ini", "[plate]\n" + std::string(500000, 'k') + " = 1\n");
  const RunResult cut = Run("modes --scene '" + long_key + "'");
  EXPECT_EQ(cut.exit_code, 2);
  EXPECT_LT(cut.err.size(), 1000u) << "a 500 kB key is not echoed whole";
  EXPECT_NE(cut.err.find(" bytes)"), std::string::npos) << cut.err.substr(0, 300);
}

TEST_F(HostileSizes, OverflowingInputsAreNamedInTheUsersTerms) {
  const RunResult load = Run("modes --scene.kind translation --motion.p 1e308");
  EXPECT_EQ(load.exit_code, 2);
  EXPECT_EQ(load.err,
            "platebif modes: motion.p = 1e+308: the dimensionless load must satisfy |p| <= 1e100 (beyond, "
            "K_T = K_b + p G is not representable in double precision)\n");
  const RunResult thin =
      Run("modes --scene.kind translation --plate.a 1 --plate.b 0.5 --plate.h 1e-200 --plate.E 7e10 "
          "--plate.rho 2700 --motion.A 10");
  EXPECT_EQ(thin.exit_code, 2);
  EXPECT_EQ(thin.err,
            "platebif modes: plate.E = 7e+10, plate.h = 1e-200: the flexural rigidity D = E h^3 / "
            "(12 (1 - nu^2)) = 0 is not a positive double\n");
}

// Invisible characters, named with their place: the line and the column of a
// scene file, the argument and the column of the command line, each column
// counted in characters (a multi-byte character is one column, as an editor
// shows it). Exit 2, nothing on stdout.
class HostileText : public CliTest {
 protected:
  void ExpectRefused(const RunResult& result, const std::string& message) const {
    ExpectExit(result, 2, message);
    EXPECT_EQ(result.out, "");
  }
  // Scene file `name` holding `text` makes `platebif modes` refuse it with
  // "platebif modes: scene file PATH" + after_path (ExpectRefused).
  void ExpectSceneRefused(const std::string& name, const std::string& text, const std::string& after_path) const {
    const std::string scene = WriteFile(name, text);
    ExpectRefused(Run("modes --scene '" + scene + "'"), "platebif modes: scene file " + scene + after_path);
  }
};

// plate.c's help as the option table makes it (settings/option_table.h).
const std::string kAspectRule = ": not a number (" + FindOption(SceneOptionTable(), "plate.c").help + ")\n";

TEST_F(HostileText, ANoBreakSpaceAfterASceneValueIsNamedWithItsLineAndColumn) {
  ExpectSceneRefused("nbsp.ini", "[scene]\nkind = rest\n[plate]\nc = 0.5\xC2\xA0\n",
                     ", line 4, column 8 (counted in characters): plate.c = 0.5<U+00A0 no-break space>" + kAspectRule);
}

TEST_F(HostileText, AByteOrderMarkInTheMiddleIsNamedButTheOneStartingTheFileIsNot) {
  ExpectSceneRefused(
      "bom.ini", "\xEF\xBB\xBF[scene]\nkind = rest\n[plate]\nc =\xEF\xBB\xBF 0.5\n",
      ", line 4, column 4 (counted in characters): plate.c = <U+FEFF byte order mark> 0.5" + kAspectRule);
}

TEST_F(HostileText, AZeroWidthSpaceInAKeyIsNamedWithItsColumnInCharacters) {
  ExpectSceneRefused("zwsp.ini", "[plate]\nc\xE2\x80\x8B = 0.5\n",
                     ", line 2, column 2 (counted in characters): unrecognised option 'plate.c<U+200B zero width "
                     "space>'\n");
}

TEST_F(HostileText, AnEmSpaceStartingAKeyIsNamed) {
  ExpectSceneRefused("emsp.ini", "[plate]\n\xE2\x80\x83nu = 0.3\n",
                     ", line 2, column 1 (counted in characters): unrecognised option 'plate.<U+2003 em space>nu'\n");
}

TEST_F(HostileText, AnInvisibleCharacterAfterASectionHeaderIsNamedWithItsColumn) {
  ExpectSceneRefused("header.ini", "[plate]\xE2\x80\x8B\nc = 0.5\n",
                     ", line 1, column 8 (counted in characters): '[plate]<U+200B zero width space>' is neither a "
                     "[section] header nor key = value\n");
}

TEST_F(HostileText, ACommandLineValueWithANoBreakSpaceNamesItsArgumentAndColumn) {
  ExpectRefused(Run("modes --plate.c '0.5\xC2\xA0'"),
                std::string("platebif modes: command line, argument 3, column 4 (counted in characters): plate.c = "
                            "0.5<U+00A0 no-break space>") +
                    kAspectRule);
}

TEST_F(HostileText, ACommandLineOptionNameWithAZeroWidthSpaceNamesItsColumn) {
  ExpectRefused(Run("modes '--plate.c\xE2\x80\x8B' 0.5"),
                "platebif modes: command line, argument 2, column 10 (counted in characters): unrecognised option "
                "'--plate.c<U+200B zero width space>'\n");
}

TEST_F(HostileText, ACommandLineColumnCountsAMultiByteCharacterOnce) {
  // "é" is two bytes, one character: the thin space after "ré" is column 3.
  ExpectRefused(Run("modes --scene.kind 'r\xC3\xA9\xE2\x80\x89st'"),
                "platebif modes: command line, argument 3, column 3 (counted in characters): scene.kind = "
                "ré<U+2009 thin space>st: must be one of rest, translation, rotation\n");
}

TEST_F(HostileText, ABidirectionalOverrideIsNamed) {
  ExpectRefused(Run("modes --scene.kind 're\xE2\x80\xAEst'"),
                "platebif modes: command line, argument 3, column 3 (counted in characters): scene.kind = "
                "re<U+202E bidirectional control>st: must be one of rest, translation, rotation\n");
}

// Extremes refused before the work, naming the option the user gave.
TEST_F(HostileSizes, AGradingWhoseLayersUnderflowIsAUsageError) {
  const RunResult result = Run("modes --ritz.basis graded --ritz.grading 1e-300 --ritz.nx 10 --ritz.ny 10");
  ExpectExit(result, 2,
             "platebif modes: ritz.grading = 1e-300: the graded layers' widths grading^k underflow or merge in "
             "double precision at ritz.nx = 10, ritz.ny = 10; use a grading closer to 1 (0 gives the default 0.6) "
             "or fewer functions\n");
  EXPECT_EQ(result.out, "");
}

TEST_F(HostileSizes, AHubRadiusBeyondDoublePrecisionIsNamed) {
  const RunResult ratio = Run("modes --scene.kind rotation --plate.model strip --motion.r -1e300");
  ExpectExit(ratio, 2,
             "platebif modes: motion.r = -1e+300: the hub radius ratio must satisfy |r| <= 1e100 (beyond, the load "
             "matrix G is not representable in double precision)\n");
  const RunResult product = Run("modes --scene.kind rotation --plate.model strip --motion.r 1e90 --motion.gamma2 1e20");
  ExpectExit(product, 2,
             "platebif modes: motion.gamma2 = 1e+20, motion.r = 1e+90: gamma2 (1 + |r|) = 1e+110 must be <= 1e100 "
             "(beyond, K_T = K_b + gamma2 G is not representable in double precision)\n");
  ExpectExitWritingNoOut("locus --scene.kind rotation --motion.r -2 --plate.model strip --vary r --from -1e300 --to -1",
                         2,
                         "platebif locus: --from = -1e+300: the locus in r needs |r| <= 1e4 (beyond, the extended "
                         "system's rounding, which grows as |r|, reaches the corrector's tolerance)\n");
}

// The first step onto a bifurcating branch x_c + eps v + eps^2 w (unit v):
// |eps| above 1, a deflection beyond the plate's thickness, is refused before
// the work; up to it the first point never lies beyond the load range (eps is
// halved until it does not), so the branch it starts is the one a small eps
// starts: at the range's end p = 12 both solve F(x, 12) = 0 on the same
// branch, whatever the path, to the corrector's tolerance (1e-10 in the
// residual; 1e-8 in W/h is that with the strip's Jacobian's condition).
TEST_F(HostileSizes, ASwitchAmplitudeBeyondTheThicknessIsRefused) {
  for (const std::string amplitude : {"1e300", "100", "1.5"}) {
    const RunResult result =
        Run("trace --scene.kind translation --plate.model strip --ritz.nx 6 --continuation.to 12 "
            "--continuation.switch_amplitude " +
            amplitude + " --out '" + Path("out") + "'");
    EXPECT_EQ(result.exit_code, 2) << amplitude << "\n" << result.err;
    EXPECT_NE(result.err.find(": " + FindOption(TraceOptionTable(), "continuation.switch_amplitude").rule + "\n"),
              std::string::npos)
        << result.err;
    EXPECT_EQ(result.err.rfind("platebif trace: continuation.switch_amplitude = ", 0), 0u) << result.err;
    EXPECT_FALSE(fs::exists(Path("out")));
  }
}

// The last row of a branch CSV: {lambda, tip}; every lambda of it into *lambdas.
std::pair<double, double> LastLoadAndTip(const std::string& csv, std::vector<double>* lambdas) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = testing_cli::SplitCsvLine(line);
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const size_t lambda = column("lambda"), tip = column("tip");
  std::pair<double, double> last{std::nan(""), std::nan("")};
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = testing_cli::SplitCsvLine(line);
    if (cells.size() != header.size()) continue;
    last = {std::stod(cells[lambda]), std::stod(cells[tip])};
    lambdas->push_back(last.first);
  }
  return last;
}

TEST_F(HostileSizes, TheLargestSwitchAmplitudeStartsInsideTheLoadRange) {
  const std::string scene = "trace --scene.kind translation --plate.model strip --ritz.nx 6 --continuation.to 12 ";
  ASSERT_EQ(Run(scene + "--out '" + Path("small") + "'").exit_code, 0);
  const RunResult large = Run(scene + "--continuation.switch_amplitude 1 --out '" + Path("large") + "'");
  ASSERT_EQ(large.exit_code, 0) << large.err;
  EXPECT_NE(ReadFile(fs::path(Path("large")) / "summary.json").find("\"status\": \"completed\""), std::string::npos);
  std::vector<double> small_loads, large_loads;
  const auto small = LastLoadAndTip(ReadFile(fs::path(Path("small")) / "branch_1_bif1+.csv"), &small_loads);
  const auto end = LastLoadAndTip(ReadFile(fs::path(Path("large")) / "branch_1_bif1+.csv"), &large_loads);
  ASSERT_GE(large_loads.size(), 2u);
  for (const double lambda : large_loads) {
    EXPECT_GE(lambda, 0.0);
    EXPECT_LE(lambda, 12.0) << "a point beyond the load range";
  }
  EXPECT_EQ(end.first, 12.0);
  EXPECT_NEAR(end.second, small.second, 1e-8);
}

// A branch's points beyond the memory budget: refused before the continuation.
// n = 6, 5 frequencies: 8 (2 n + k + 24) + 25 (20 + 5 k) = 1453 bytes a point
// (cli/trace_command.cc), 3.1e3 GB for 2^31 - 1 points.
TEST_F(HostileSizes, AMaxPointsBeyondTheMemoryBudgetIsRefused) {
  const RunResult result =
      Run("trace --scene.kind translation --plate.model strip --ritz.nx 6 --continuation.to 12 "
          "--continuation.max_points 2147483647 --out '" +
          Path("out") + "'");
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_EQ(result.err.rfind("platebif trace: continuation.max_points = 2147483647: a branch of that many points of "
                             "n = 6 unknowns would need about 3.1e+03 GB (1453 bytes a point), beyond the memory "
                             "budget of ",
                             0),
            0u)
      << result.err;
  EXPECT_FALSE(fs::exists(Path("out")));
}

// The locus's parameters at their representable limits: refused before the
// work, naming the option, the value and the range (docs/commands/locus.md),
// never an exit 0 with a locus that stalled midway. The measured edges: with
// the default basis r = -1e5 and c = 0.012 stall; r = -1e4 and c = 0.015 run.
TEST_F(HostileSizes, LocusRangesBeyondDoublePrecisionAreRefusedBeforeTheWork) {
  struct Case {
    std::string arguments, message;
  };
  const std::vector<Case> cases = {
      {"--scene.kind translation --vary c --from 1e-300 --to 1",
       "--from = 1e-300: the locus in c = b/a needs 0.02 <= c <= 1e4"},
      {"--scene.kind translation --vary c --from 1e-4 --to 1", "--from = 1e-04: the locus in c = b/a needs"},
      {"--scene.kind translation --vary c --from 0.01 --to 1e300", "--from = 0.01: the locus in c = b/a needs"},
      {"--scene.kind translation --vary c --from 0.5 --to 1e300", "--to = 1e+300: the locus in c = b/a needs"},
      {"--scene.kind rotation --motion.r -2 --vary r --from -1e10 --to -1", "--from = -1e+10: the locus in r needs"},
      {"--scene.kind rotation --motion.r -2 --vary r --from -5 --to 1e5", "--to = 1e+05: the locus in r needs"},
      {"--scene.kind translation --vary c --from 0.1 --to 1 --locus.ds_max 1e300",
       "locus.ds_max = 1e+300: must be <= 0.1 |to - from| = 0.09 (ten steps at least across the range)"},
  };
  for (const Case& c : cases) {
    const RunResult result = Run("locus " + c.arguments + " --out '" + Path("out") + "'");
    EXPECT_EQ(result.exit_code, 2) << c.arguments << "\n" << result.err;
    EXPECT_EQ(result.err.rfind("platebif locus: " + c.message, 0), 0u) << c.arguments << "\n" << result.err;
    EXPECT_EQ(result.out, "");
    EXPECT_FALSE(fs::exists(Path("out")));
  }
}

// The edges themselves run to the end of their range (status completed).
TEST_F(HostileSizes, LocusAtTheEdgesOfItsRangesRunsToTheEnd) {
  for (const std::string& arguments : {std::string("--scene.kind translation --ritz.nx 6 --vary c --from 0.02 --to 1"),
                                       std::string("--scene.kind translation --ritz.nx 6 --vary c --from 1 --to 1e4"),
                                       std::string("--scene.kind rotation --motion.r -2 --ritz.nx 6 --vary r --from "
                                                   "-1e4 --to -1")}) {
    const RunResult result = Run("locus " + arguments + " --out '" + Path("out") + "' --force");
    ASSERT_EQ(result.exit_code, 0) << arguments << "\n" << result.err;
    const std::string summary = ReadFile(fs::path(Path("out")) / "summary.json");
    EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos) << arguments << "\n" << result.err;
  }
}

TEST_F(HostileSizes, ALocusModeAboveTheBasisSizeIsAUsageError) {
  const std::string base =
      "locus --scene.kind rotation --motion.r -2 --plate.model strip --ritz.nx 8 --vary r --from -5 --to -1 --out '" +
      Path("out") + "' --locus.mode ";
  const RunResult above_n = Run(base + "9");
  ExpectExit(above_n, 2,
             "platebif locus: locus.mode = 9: must be <= n = 8, the size of the basis legendre 8x1 all (n = 8)\n");
  const RunResult huge = Run(base + "2147483647");
  ExpectExit(huge, 2, "platebif locus: locus.mode = 2147483647: must be <= 1000 (at most n, the basis size)\n");
  EXPECT_FALSE(fs::exists(Path("out")));
}

TEST_F(HostileSizes, ASmallestStepAboveTheDefaultLargestNamesTheOptionGiven) {
  // The default ds_max is (to - from) / 20 = 9 / 20 = 0.45.
  ExpectExitWritingNoOut(
      "trace --scene.kind translation --plate.model strip --ritz.nx 6 --continuation.to 9 --continuation.ds_min 1", 2,
      "platebif trace: continuation.ds_min = 1: must be <= continuation.ds_max = 0.45 (its default, (to - from) / "
      "20)\n");
}

// A continuation option that does not depend on the range's default end
// (the first critical load) is refused before the discretization's choice:
// the test seam signals at the choice's first poll (cli/interrupt_signal.h),
// so a refusal after it would end interrupted (exit 130).
TEST_F(HostileSizes, AContinuationOptionIsRefusedBeforeTheDiscretizationsChoice) {
  const std::string trace = "trace --scene.kind translation --out '" + Path("out") + "' ";
  const RunResult points = Run(trace + "--continuation.max_points 1", "PLATEBIF_TEST_SIGNAL_IN=poll");
  EXPECT_EQ(points.exit_code, 2) << "(130: refused only after the work began)\n" << points.err;
  EXPECT_EQ(points.err, "platebif trace: continuation.max_points = 1: must be >= 2\n");
  EXPECT_FALSE(fs::exists(Path("out")));
}

TEST_F(HostileSizes, AShapeGridOfSevenDigitsIsOutOfRangeNotMalformed) {
  ExpectExitWritingNoOut(
      "trace --scene.kind translation --plate.model strip --ritz.nx 6 --continuation.to 9 --shapes --output.grid "
      "1000000,1000000",
      2, "platebif trace: output.grid = 1000000,1000000: NX and NY must be integers with 2 <= NX, NY <= 1001\n");
}

// Extreme values of the scene's and the continuation's options, each given
// on the command line or in a scene file (SCENE below is replaced by the file,
// whose text is `scene`): refused before the work (such a value ran for 20 s)
// and before anything is written, with exit 2 and a message naming the option,
// the value and the allowed range. "Before the work" is checked without a
// clock: the test seam PLATEBIF_TEST_SIGNAL_IN (cli/interrupt_signal.h) raises
// SIGTERM at the first poll of the work (the discretization's choice, or the
// convergence study's start), so a refusal that came after any of it would
// end interrupted (exit 130), not with exit 2. The ranges come from
// problems/plate_model.h (kMinAspectRatio, kMaxAspectRatio, kLargestLoad) and
// cli/converge_command.cc (the load factor's).
TEST_F(HostileSizes, ExtremeValuesAreRefusedAtOnceNamingTheOptionAndTheRange) {
  struct Case {
    std::string arguments, scene, message;
  };
  const std::string aspect = ": must satisfy 1e-04 < c < 1e+08\n";
  // A physical plate: the paper's panel with one value changed.
  const auto physical = [](const std::string& a, const std::string& b, const std::string& E) {
    return "--plate.a " + a + " --plate.b " + b + " --plate.h 0.005 --plate.E " + E + " --plate.rho 2700 ";
  };
  const std::string plate = physical("1", "0.5", "7e10");
  const std::string width =
      "the aspect ratio must satisfy 1e-04 < c < 1e+08 (beyond, double precision cannot "
      "represent the plate's width terms, docs/model.md 3)\n";
  const std::string range =
      "the load range must satisfy |p| <= 1e+100 (beyond, K_T = K_b + lambda G is not "
      "representable in double precision, docs/model.md 3)\n";
  const std::string out = " --out '" + Path("out") + "'";
  const std::vector<Case> cases = {
      {"modes --scene.kind translation --plate.c 1e-308", "", "platebif modes: plate.c = 1e-308" + aspect},
      {"modes --scene.kind translation --plate.c 1e308", "", "platebif modes: plate.c = 1e+308" + aspect},
      {"modes --scene.kind translation --plate.c 4.9e-324", "", "platebif modes: plate.c = 5e-324" + aspect},
      {"modes --scene.kind translation --plate.c -0", "", "platebif modes: plate.c = -0" + aspect},
      {"modes --scene.kind translation --plate.c -1e308", "", "platebif modes: plate.c = -1e+308" + aspect},
      {"modes --scene SCENE", "[scene]\nkind = rest\n[plate]\nc = 1e308\n",
       "platebif modes: scene file SCENE, line 4: plate.c = 1e+308" + aspect},
      {"trace --scene.kind translation --plate.c 1e308" + out, "", "platebif trace: plate.c = 1e+308" + aspect},
      {"converge --scene.kind translation --plate.c 1e-308", "", "platebif converge: plate.c = 1e-308" + aspect},
      {"locus --scene.kind translation --plate.c 1e-308 --vary nu --from 0 --to 0.3" + out, "",
       "platebif locus: plate.c = 1e-308" + aspect},
      {"modes --scene.kind translation " + physical("1", "1e-308", "7e10"), "",
       "platebif modes: plate.a = 1, plate.b = 1e-308: gives c = b / a = 1e-308; " + width},
      {"modes --scene.kind translation " + physical("4.9e-324", "0.5", "7e10"), "",
       "platebif modes: plate.a = 5e-324, plate.b = 0.5: gives c = b / a = inf; " + width},
      {"modes --scene.kind translation " + physical("1e308", "0.5", "7e10"), "",
       "platebif modes: plate.a = 1e+308, plate.b = 0.5: gives c = b / a = 5e-309; " + width},
      {"modes --scene.kind translation " + physical("1", "0.5", "1e-308") + "--motion.A 200", "",
       "platebif modes: motion.A = 200: gives p = inf with plate.a = 1, plate.h = 0.005, plate.E = 1e-308, "
       "plate.rho = 2700; the dimensionless load must satisfy |p| <= 1e100 (beyond, K_T = K_b + p G is not "
       "representable in double precision)\n"},
      {"trace --scene.kind translation --continuation.to 1e308" + out, "",
       "platebif trace: continuation.to = 1e+308: " + range},
      {"trace --scene.kind translation --continuation.from -1e308 --continuation.to 1" + out, "",
       "platebif trace: continuation.from = -1e+308: " + range},
      {"trace --scene SCENE" + out, "[scene]\nkind = translation\n[continuation]\nto = 1e308\n",
       "platebif trace: scene file SCENE, line 4: continuation.to = 1e+308: " + range},
      {"trace --scene.kind translation " + plate + "--continuation.parameter A --continuation.to 1e308" + out, "",
       "platebif trace: continuation.to = 1e+308: gives p = 1.6848e+306; " + range},
      {"trace --scene.kind rotation --continuation.to 1e308" + out, "",
       "platebif trace: continuation.to = 1e+308: the load range must satisfy |gamma2| <= 1e+100 (beyond, K_T = "
       "K_b + lambda G is not representable in double precision, docs/model.md 3)\n"},
      {"converge --scene.kind translation --load-factor 1e308", "",
       "platebif converge: --load-factor 1e+308: must be 0 (no post-buckled state) or 1 < F <= 1e+06\n"},
  };
  const std::string scene = Path("extreme.ini");
  const auto with_scene = [&scene](std::string text) {
    for (size_t at = text.find("SCENE"); at != std::string::npos; at = text.find("SCENE", at + scene.size())) {
      text.replace(at, 5, scene);
    }
    return text;
  };
  for (const Case& c : cases) {
    if (!c.scene.empty()) std::ofstream(scene) << c.scene;
    const bool converge = c.arguments.rfind("converge ", 0) == 0;
    const RunResult result =
        Run(with_scene(c.arguments), std::string("PLATEBIF_TEST_SIGNAL_IN=") + (converge ? "converge" : "poll"));
    EXPECT_EQ(result.exit_code, 2) << c.arguments << "\n(130: refused only after the work began)\n" << result.err;
    EXPECT_EQ(result.err, with_scene(c.message)) << c.arguments;
    EXPECT_EQ(result.out, "") << c.arguments;
    EXPECT_FALSE(fs::exists(Path("out"))) << c.arguments;
  }
}

// A plate just above the narrow limit whose basis keeps its definiteness but
// loses the lowest eigenvalue (16 x 16 enriched at c = 0.002: varpi_1^2 =
// 13.7 against the strip's bounds [11.2498, 12.3624], docs/model.md 7): trace
// and modes refuse it as an internal consistency failure naming plate.c and
// the basis, never a diagram or a frequency with exit 0.
TEST_F(HostileSizes, APlateNearTheNarrowLimitOutsideTheStripBoundsIsRefusedByTraceAndModes) {
  const std::string basis = "--plate.c 2e-3 --ritz.basis enriched --ritz.nx 16 --ritz.ny 16";
  for (const std::string& command : {"trace --scene.kind translation " + basis + " --out '" + Path("out") + "'",
                                     "modes --scene.kind rest " + basis}) {
    const RunResult result = Run(command);
    EXPECT_EQ(result.exit_code, 3) << command << "\n" << result.err;
    EXPECT_NE(result.err.find("internal consistency failure: varpi_1^2"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("(plate.c = 0.002, ritz.basis enriched, ritz.nx = 16, ritz.ny = 16)"), std::string::npos)
        << result.err;
    EXPECT_EQ(result.out, "") << command;
    EXPECT_FALSE(fs::exists(Path("out"))) << command;
  }
}

// A plate so narrow that no discretization stays definite in double
// precision (c = 2e-4): refused as a numerical failure with the reason, never
// reported as an unstable plate at rest.
TEST_F(HostileSizes, ANarrowPlateAtRestIsRefusedWithTheReasonNeverUnstable) {
  const RunResult result = Run("modes --scene.kind rest --plate.c 2e-4");
  EXPECT_EQ(result.exit_code, 3) << result.err;
  EXPECT_EQ(result.err.rfind("platebif modes: numerical failure: no run of the refinement families succeeded; the "
                             "first, ",
                             0),
            0u)
      << result.err;
  EXPECT_NE(result.err.find("internal consistency failure"), std::string::npos) << result.err;
  EXPECT_EQ(result.out, "");
}

// The false instability of the graded 36 x 60 degree-14 basis (scaled
// condition bounds small, but varpi_1^2 = -7.1e5 for a plate at rest): exit 3
// with the reason, never exit 0 with an unstable plate.
// Refused as an internal consistency failure (exit 3, nothing on stdout) where
// the build's arithmetic loses the mass matrix's definiteness, or, accepted,
// never unstable: the lowest frequency is the converged plate's varpi_1 =
// 3.4710023 (tests/problems/plate_reference_values.h) to 1e-6.
TEST_F(HostileSizes, AFalseInstabilityAtRestIsRefusedOrRight) {
  const RunResult result =
      Run("modes --ritz.basis graded --ritz.degree 14 --ritz.grading 0.7 --ritz.nx 36 "
          "--ritz.ny 60 --ritz.symmetry symmetric --modes.count 1 --json");
  if (result.exit_code == 3) {
    EXPECT_EQ(result.err.rfind("platebif modes: numerical failure: internal consistency failure: varpi_1^2 = ", 0), 0u)
        << result.err;
    EXPECT_EQ(result.out, "");
    return;
  }
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string key = "\"varpi\": ";
  const size_t at = result.out.find(key);
  ASSERT_NE(at, std::string::npos) << result.out;
  const double varpi = std::strtod(result.out.c_str() + at + key.size(), nullptr);
  EXPECT_NEAR(varpi, 3.4710023, 1e-6 * 3.4710023) << result.out;
}

}  // namespace
}  // namespace platebif
