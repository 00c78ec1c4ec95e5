#include "output/plot_script.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/usage_error.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;

DiagramFiles::BranchFile Branch(int id, const std::string& label, const std::string& file,
                                const std::vector<std::vector<double>>& rows) {
  DiagramFiles::BranchFile branch;
  branch.id = id;
  branch.label = label;
  branch.file = file;
  branch.columns = {"point", "lambda", "physical", "tip", "stable", "varpi_1", "varpi_2", "hz_1", "hz_2"};
  branch.rows = rows;
  return branch;
}

// A translation pitchfork at p = 8: the primary branch loses stability, two stable halves.
DiagramFiles Translation() {
  DiagramFiles files;
  files.directory = "runs/t";
  files.scene_kind = "translation";
  files.physical_plate = true;
  files.aspect_ratio = 0.5;
  files.poisson_ratio = 0.3;
  files.basis = "legendre";
  files.nx = 12;
  files.ny = 1;
  files.parameter = "p";
  files.physical_parameter = "A";
  files.physical_parameter_unit = "m/s^2";
  files.complete = true;
  files.frequency_count = 2;
  files.branches.push_back(Branch(
      0, "primary", "branch_0_primary.csv",
      {{0, 0, 0, 0, 1, 3.5, 22, 4.3, 27}, {1, 7, 415, 0, 1, 1.2, 21, 1.5, 26}, {2, 9, 534, 0, 0, -1.0, 20, -1.2, 25}}));
  files.branches.push_back(Branch(1, "bif1+", "branch_1_bif1+.csv",
                                  {{0, 8, 475, 0, 1, 0, 20.5, 0, 25.2}, {1, 9, 534, 0.3, 1, 1.0, 21, 1.2, 26}}));
  files.branches.push_back(Branch(2, "bif1-", "branch_2_bif1-.csv",
                                  {{0, 8, 475, 0, 1, 0, 20.5, 0, 25.2}, {1, 9, 534, -0.3, 1, 1.0, 21, 1.2, 26}}));
  files.branches[2].mirrored = true;
  files.branches[2].mirror_of = 1;
  DiagramFiles::SpecialPointEntry pitchfork;
  pitchfork.type = "pitchfork";
  pitchfork.branch = 0;
  pitchfork.lambda = 8;
  pitchfork.physical = 474.83;
  pitchfork.observable = 0;
  pitchfork.converged = true;
  files.special_points.push_back(pitchfork);
  return files;
}

std::string UsageErrorOf(const DiagramFiles& files, const PlotOptions& options) {
  try {
    MakePlotScript(files, options);
  } catch (const UsageError& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected a UsageError";
  return "";
}

// Every single-quoted token of the script that names a file (ends in .csv).
std::set<std::string> DataFilesNamed(const std::string& script) {
  std::set<std::string> names;
  const std::regex quoted("'([^']*\\.csv)'");
  for (std::sregex_iterator it(script.begin(), script.end(), quoted), end; it != end; ++it) {
    names.insert((*it)[1]);
  }
  return names;
}

int Count(const std::string& text, const std::string& needle) {
  int count = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++count;
  return count;
}

TEST(PlotScript, ReadsOnlyTheDiagramsBranchFiles) {
  const PlotScript script = MakePlotScript(Translation(), PlotOptions());
  EXPECT_EQ(DataFilesNamed(script.text),
            (std::set<std::string>{"branch_0_primary.csv", "branch_1_bif1+.csv", "branch_2_bif1-.csv"}));
  EXPECT_EQ(script.inputs,
            (std::vector<std::string>{"branch_0_primary.csv", "branch_1_bif1+.csv", "branch_2_bif1-.csv"}));
  EXPECT_EQ(script.text.find("summary.json"), std::string::npos) << "the script must not need summary.json";
  EXPECT_EQ(script.outputs,
            (std::vector<std::string>{"bifurcation.png", "bifurcation.svg", "frequencies.png", "frequencies.svg",
                                      "frequencies_squared.png", "frequencies_squared.svg"}));
}

TEST(PlotScript, SplitsEachBranchIntoStableAndUnstableRuns) {
  const std::string text = MakePlotScript(Translation(), PlotOptions()).text;
  // Bifurcation diagram: the primary branch has both runs, each half one stable run.
  const std::string bifurcation = text.substr(0, text.find("# ---- 2."));
  EXPECT_EQ(Count(bifurcation, "'branch_0_primary.csv' using (column('tip')):(on_stable_run(column('lambda')))"), 1);
  EXPECT_EQ(Count(bifurcation, "'branch_0_primary.csv' using (column('tip')):(on_unstable_run(column('lambda')))"), 1);
  EXPECT_EQ(Count(bifurcation, "'branch_1_bif1+.csv'"), 1);
  EXPECT_EQ(Count(bifurcation,
                  "on_unstable_run(column('lambda'))) with lines lw line_width lc rgb color_0 dt "
                  "unstable_dash notitle"),
            1)
      << "the unstable run is dashed and the branch is titled once:\n"
      << bifurcation;
  EXPECT_EQ(Count(bifurcation, "title 'primary' noenhanced"), 1);
  EXPECT_EQ(Count(bifurcation, "title 'bif1-' noenhanced"), 1);
  // The special point is a marker at (tip, load), named in the key with its type and both loads.
  EXPECT_NE(bifurcation.find("$special_point_1 << EOD\nx,y\n0,8\nEOD\n"), std::string::npos) << bifurcation;
  EXPECT_NE(bifurcation.find("$special_point_1 using 1:2 with points pt 7 ps 1.6 lw 1.5 lc rgb 'black' title "
                             "'pitchfork, p = 8 (A = 474.83 m/s²)' noenhanced"),
            std::string::npos)
      << bifurcation;
  EXPECT_EQ(bifurcation.find("set label"), std::string::npos) << "no text inside the plot";
}

TEST(PlotScript, FrequencyDiagramDrawsAMirrorImageOnceWithItsSource) {
  const std::string text = MakePlotScript(Translation(), PlotOptions()).text;
  const std::size_t begin = text.find("# ---- 2.");
  const std::string frequencies = text.substr(begin, text.find("# ---- 3.") - begin);
  EXPECT_EQ(Count(frequencies, "'branch_2_bif1-.csv'"), 0) << "a mirror image has its source's frequencies";
  // Without parity columns the modes are tracked by order (track t is varpi_t+1).
  // The key names each mode once, however many branches carry it.
  EXPECT_EQ(Count(frequencies, "title 'mode 1' noenhanced"), 1);
  EXPECT_EQ(Count(frequencies, "title 'mode 2' noenhanced"), 1);
  EXPECT_EQ(Count(frequencies, "track_value(track_0_0[int(column(0)) + 1], 'varpi_')"), 2)
      << "primary: stable and unstable runs";
  EXPECT_EQ(Count(frequencies, "track_value(track_1_0[int(column(0)) + 1], 'varpi_')"), 1) << "bif1+: stable";
  EXPECT_EQ(Count(frequencies, ", 'varpi_')"), 6) << "two frequencies are available, so both are drawn";
  EXPECT_EQ(Count(text, "array track_0_1[3] = [2,2,2]"), 1) << text;
  EXPECT_EQ(Count(frequencies, "set arrow from 8, graph 0 to 8, graph 1"), 1) << "the pitchfork's load is marked";
}

TEST(PlotScript, PhysicalLoadAxisUsesThePhysicalColumnAndUnit) {
  PlotOptions options;
  options.load = PlotLoad::kPhysical;
  options.formats = {PictureFormat::kSvg};
  const PlotScript script = MakePlotScript(Translation(), options);
  EXPECT_NE(script.text.find("set ylabel 'hub acceleration A [m/s²]' noenhanced"), std::string::npos);
  EXPECT_NE(script.text.find("on_stable_run(column('physical'))"), std::string::npos);
  EXPECT_NE(script.text.find("x,y\n0,474.8"), std::string::npos);
  EXPECT_NE(script.text.find("title 'pitchfork, A = 474.83 m/s² (p = 8)' noenhanced"), std::string::npos);
  EXPECT_EQ(script.outputs,
            (std::vector<std::string>{"bifurcation.svg", "frequencies.svg", "frequencies_squared.svg"}));
  EXPECT_NE(script.text.find("formats = 'svg'"), std::string::npos);
}

TEST(PlotScript, CampbellChartOfARotationSceneInHertzAndRpm) {
  DiagramFiles files = Translation();
  files.scene_kind = "rotation";
  files.parameter = "gamma2";
  files.physical_parameter = "Omega";
  files.physical_parameter_unit = "rad/s";
  PlotOptions options;
  options.campbell = true;
  const PlotScript script = MakePlotScript(files, options);
  EXPECT_EQ(script.outputs.size(), 8u);
  EXPECT_EQ(script.outputs.back(), "campbell.svg");
  const std::string campbell = script.text.substr(script.text.find("# ---- 4."));
  EXPECT_NE(campbell.find("using (rpm(column('physical'))):"
                          "(on_stable_run(track_value(track_0_0[int(column(0)) + 1], 'hz_')))"),
            std::string::npos);
  EXPECT_NE(campbell.find("1 * x / 60 with lines"), std::string::npos) << "the 1 x Omega excitation line";
  EXPECT_NE(campbell.find("set xlabel 'spin rate Ω [rpm]' noenhanced"), std::string::npos);
  EXPECT_NE(script.text.find("set ylabel 'γ² = ρhΩ²a⁴/D' noenhanced"), std::string::npos);
}

TEST(PlotScript, DimensionlessCampbellChartUsesGammaAndVarpi) {
  DiagramFiles files = Translation();
  files.scene_kind = "rotation";
  files.physical_plate = false;
  files.parameter = "gamma2";
  PlotOptions options;
  options.campbell = true;
  const std::string campbell = MakePlotScript(files, options).text;
  EXPECT_NE(campbell.find("using (sqrt(column('lambda'))):"
                          "(on_stable_run(track_value(track_0_0[int(column(0)) + 1], 'varpi_')))"),
            std::string::npos);
  EXPECT_NE(campbell.find("1 * x with lines"), std::string::npos) << "varpi = n gamma";
}

// Campbell crossings: the locator is asked for the primary and for the
// halves of the primary's pitchforks (bif2-: from the pitchfork at its first
// row, gamma^2 = 4), never for a branch from a pitchfork of a buckled branch
// (bif2-.3+), whose row has no number, only why. Each branch below has
// varpi_1 = 1.5 at gamma = 1 and 2, so varpi_1 - gamma changes sign between
// them (a crossing with n = 1 at gamma = 1.5; n = 2 meets none).
TEST(PlotScript, CampbellCrossingsNotReSolvedPrintNoNumber) {
  DiagramFiles files = Translation();
  files.scene_kind = "rotation";
  files.physical_plate = false;
  files.parameter = "gamma2";
  files.frequency_count = 1;
  files.special_points.clear();
  files.branches.clear();
  for (const std::string label : {"primary", "bif2-", "bif2-.3+"}) {
    const int id = static_cast<int>(files.branches.size());
    files.branches.push_back(Branch(id, label, "branch_" + std::to_string(id) + "_" + label + ".csv",
                                    {{0, 4, 0, 0, 1, 1.5, 9, 0, 0}, {1, 1, 0, 0, 1, 1.5, 9, 0, 0}}));
  }
  std::swap(files.branches[0].rows[0], files.branches[0].rows[1]);  // the primary from gamma^2 = 1
  std::vector<std::pair<std::string, double>> asked;                // branch, pitchfork load
  const CampbellLocator locate = [&](const CampbellCrossing& crossing, double* gamma) {
    asked.emplace_back(crossing.branch, crossing.pitchfork_load);
    *gamma = 1.5;  // the exact crossing of the lines above
    return true;
  };
  PlotOptions options;
  options.campbell = true;
  options.frequency_count = 1;
  const PlotScript script = MakePlotScript(files, options, locate);
  ASSERT_EQ(asked.size(), 2u);
  EXPECT_EQ(asked[0].first, "primary");
  EXPECT_TRUE(std::isnan(asked[0].second));
  EXPECT_EQ(asked[1].first, "bif2-");
  EXPECT_EQ(asked[1].second, 4.0) << "bif2-'s first row";
  std::string csv;
  for (const auto& table : script.tables) {
    if (table.first == "campbell_crossings.csv") csv = table.second;
  }
  EXPECT_EQ(csv,
            "branch,mode,n,gamma,gamma2,varpi,located\n"
            "primary,\"mode 1\",1,1.5,2.25,1.5,solved\n"
            "bif2-,\"mode 1\",1,1.5,2.25,1.5,solved\n"
            "bif2-.3+,\"mode 1\",1,,,,not located (a branch from a pitchfork of a buckled branch is not re-solved)\n");
}

// Two modes of opposite parity swap their order between two rows (the
// symmetric one falls from varpi_2 = 2.4 to varpi_1 = 1.6 while the
// antisymmetric one goes from 2.1 to 1.9) and both meet varpi = gamma and
// varpi = 2 gamma (gamma = 1 -> 2) in that bracket. The re-solve follows an ordered eigenvalue, which here is
// one mode at one end and the other at the other: neither crossing is handed
// to the locator, and neither row has a number.
TEST(PlotScript, CampbellCrossingsWhereModesSwapOrderAreNotLocated) {
  DiagramFiles files = Translation();
  files.scene_kind = "rotation";
  files.physical_plate = false;
  files.parameter = "gamma2";
  files.special_points.clear();
  files.branches.clear();
  DiagramFiles::BranchFile branch = Branch(0, "primary", "branch_0_primary.csv", {});
  branch.columns = {"point", "lambda", "physical", "tip", "stable", "varpi_1", "varpi_2", "parity_1", "parity_2"};
  branch.rows = {{0, 1, 0, 0, 1, 2.1, 2.4, -1, 1}, {1, 4, 0, 0, 1, 1.6, 1.9, 1, -1}};
  files.branches.push_back(branch);
  int asked = 0;
  const CampbellLocator locate = [&](const CampbellCrossing&, double*) { return ++asked, true; };
  PlotOptions options;
  options.campbell = true;
  const PlotScript script = MakePlotScript(files, options, locate);
  EXPECT_EQ(asked, 0);
  std::string csv;
  for (const auto& table : script.tables) {
    if (table.first == "campbell_crossings.csv") csv = table.second;
  }
  const std::string why =
      "not located (two modes swap their order inside its bracket: the re-solve would not follow this one)";
  std::string want = "branch,mode,n,gamma,gamma2,varpi,located\n";
  for (const char* row : {"\"mode 1 (anti)\",1", "\"mode 1 (anti)\",2", "\"mode 1 (sym)\",1", "\"mode 1 (sym)\",2"}) {
    want += std::string("primary,") + row + ",,,," + why + "\n";
  }
  EXPECT_EQ(csv, want);
}

TEST(PlotScript, OptionsThatDoNotFitTheDiagramAreUsageErrors) {
  DiagramFiles dimensionless = Translation();
  dimensionless.physical_plate = false;
  PlotOptions physical;
  physical.load = PlotLoad::kPhysical;
  EXPECT_EQ(UsageErrorOf(dimensionless, physical),
            "--load physical: the diagram in runs/t has no physical plate (scene.physical_plate = false); use "
            "--load dimensionless, or trace a scene with plate.a, b, h, E and rho");
  PlotOptions campbell;
  campbell.campbell = true;
  EXPECT_EQ(UsageErrorOf(Translation(), campbell),
            "--campbell: the diagram in runs/t is a translation scene; a Campbell chart needs a rotation scene");
  PlotOptions seven;
  seven.frequency_count = 7;
  EXPECT_EQ(UsageErrorOf(Translation(), seven),
            "--frequencies 7: the branch files in runs/t hold varpi_1..varpi_2; give 1 to 2 (trace with "
            "--modes.count 7 for more)");
}

TEST(PlotScript, InvalidOptionsNameTheFieldAndTheRule) {
  std::string error;
  PlotOptions options;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  options.width = 10;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "PlotOptions::width = 10. Violated: 200 <= width <= 10000");
  options = PlotOptions();
  options.formats = {PictureFormat::kPng, PictureFormat::kPng};
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "PlotOptions::formats lists png twice. Violated: each once");
  options.formats.clear();
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "PlotOptions::formats is empty. Violated: at least one format");
  EXPECT_THROW(MakePlotScript(Translation(), options), std::invalid_argument);
}

TEST(PlotScript, LoadAndFormatNamesRoundTrip) {
  for (const PlotLoad load : {PlotLoad::kDimensionless, PlotLoad::kPhysical}) {
    PlotLoad parsed;
    ASSERT_TRUE(FromString(ToString(load), &parsed));
    EXPECT_EQ(parsed, load);
  }
  for (const PictureFormat format :
       {PictureFormat::kPng, PictureFormat::kSvg, PictureFormat::kPdf, PictureFormat::kTex}) {
    PictureFormat parsed;
    ASSERT_TRUE(FromString(ToString(format), &parsed));
    EXPECT_EQ(parsed, format);
  }
  PlotLoad load;
  EXPECT_FALSE(FromString("Physical", &load));
  PictureFormat format;
  EXPECT_FALSE(FromString("eps", &format));
  EXPECT_FALSE(FromString("PDF", &format));
}

TEST(PlotScript, LabelsFromTheFilesCannotBreakTheScript) {
  DiagramFiles files = Translation();
  files.branches[1].label = "it's_{odd}";
  const std::string text = MakePlotScript(files, PlotOptions()).text;
  EXPECT_NE(text.find("title 'it''s_{odd}' noenhanced"), std::string::npos)
      << "a quote is doubled inside a gnuplot single-quoted string and markup is switched off";
}

// The gnuplot injection forms: each, pasted unescaped into a '#' comment line
// or between single quotes of a script, creates the file named by MARK
// (checked by PayloadsAreLiveInANaiveScript, so the assertions below can fail).
std::vector<std::string> Payloads(const std::string& mark) {
  return {
      "a\nsystem(\"touch " + mark + "\")\n#",                            // a newline-terminated command
      "a' . system('touch " + mark + "') . 'b",                          // leaving the quotes
      "a\n`touch " + mark + "`\n#",                                      // a backquote substitution
      "a\nset print \"| touch " + mark + "\"\nprint 1\nunset print\n#",  // set print to a pipe
      "a\nload \"< touch " + mark + "\"\n#",                             // load from a pipe
      "a\r\nsystem(\"touch " + mark + "\")\n#",                          // CR LF
      "a\\\nb\nsystem(\"touch " + mark + "\")\n#",                       // a backslash continuing the line
  };
}

bool GnuplotAvailable() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

int RunGnuplotIn(const fs::path& directory, const std::string& script) {
  std::ofstream(directory / "plot.gp") << script;
  const std::string command = "cd '" + directory.string() + "' && gnuplot plot.gp >/dev/null 2>&1 </dev/null";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class PlotScriptInjection : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot is not installed";
    directory_ = fs::temp_directory_path() / ("platebif_plot_injection_" + std::to_string(getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(directory_);
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string Mark(const std::string& name) const { return (directory_ / ("executed_" + name)).string(); }
  fs::path directory_;
};

// The control: each payload does run a command when pasted unescaped into a
// comment line (as the script's header once held the scene caption and the
// branch labels) or between single quotes, so the test below would catch a regression.
TEST_F(PlotScriptInjection, PayloadsAreLiveInANaiveScript) {
  const std::vector<std::string> payloads = Payloads("MARK");
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    const std::string mark = Mark("naive_" + std::to_string(i));
    std::string payload = payloads[i];
    payload.replace(payload.find("MARK"), 4, mark);
    RunGnuplotIn(directory_, "# branch 1 " + payload + "\n");
    RunGnuplotIn(directory_, "set label '" + payload + "' at 0, 0\n");
    EXPECT_TRUE(fs::exists(mark)) << "payload " << i << " did not execute even naively: " << payload;
  }
}

// Every payload in every string of the files that reaches the script (branch
// labels, point types, scene kind, basis, parameter names, unit): gnuplot runs
// the whole script (exit 0, every picture written) and executes none of them.
TEST_F(PlotScriptInjection, NoStringFromTheFilesExecutes) {
  DiagramFiles files = Translation();
  files.directory = directory_.string();
  const std::vector<std::string> payloads = Payloads("MARK");
  std::vector<std::string> marks;
  const auto inject = [&](const std::string& where, std::size_t i) {
    const std::string mark = Mark(where + "_" + std::to_string(i));
    marks.push_back(mark);
    std::string payload = payloads[i];
    return payload.replace(payload.find("MARK"), 4, mark);
  };
  for (std::size_t i = 0; i < payloads.size(); ++i) {
    DiagramFiles::BranchFile branch = files.branches[1];
    branch.id = 10 + static_cast<int>(i);
    branch.label = inject("label", i);
    branch.mirrored = false;
    files.branches.push_back(branch);
    DiagramFiles::SpecialPointEntry point = files.special_points[0];
    point.type = inject("type", i);
    point.lambda = 8.5;
    files.special_points.push_back(point);
  }
  files.scene_kind = inject("kind", 0);
  files.basis = inject("basis", 3);
  files.physical_parameter = inject("parameter", 6);
  files.physical_parameter_unit = inject("unit", 4);
  PlotOptions options;
  options.load = PlotLoad::kPhysical;
  options.formats = {PictureFormat::kSvg};
  const PlotScript script = MakePlotScript(files, options);
  const std::string csv =
      "point,lambda,physical,tip,stable,varpi_1,varpi_2,hz_1,hz_2\n0,8,475,0,1,0,20.5,0,25.2\n"
      "1,9,534,0.3,1,1,21,1.2,26\n";
  for (const std::string& input : script.inputs) std::ofstream(directory_ / input) << csv;
  EXPECT_EQ(RunGnuplotIn(directory_, script.text), 0) << "gnuplot stopped early: the script is not valid";
  for (const std::string& output : script.outputs) EXPECT_TRUE(fs::exists(directory_ / output)) << output;
  for (const std::string& mark : marks) EXPECT_FALSE(fs::exists(mark)) << "executed: " << mark;
}

TEST_F(PlotScriptInjection, PipeAsBranchFileIsRefused) {
  DiagramFiles files = Translation();
  files.branches[0].file = "< touch " + Mark("pipe");
  const std::string error = UsageErrorOf(files, PlotOptions());
  EXPECT_NE(error.find("is not a branch file name (branch_ID_LABEL.csv)"), std::string::npos) << error;
}

TEST(GnuplotString, ReplacesLineEndsBackquotesAndBackslashesAndDoublesQuotes) {
  EXPECT_EQ(GnuplotString("a\nb\rc\td`e\\f'g\x7f"), "'a?b?c?d?e?f''g?'");
  EXPECT_EQ(GnuplotCommentText("x\ny\\"), "x?y?");
  EXPECT_EQ(GnuplotString("ϖ₁ = 1.5"), "'ϖ₁ = 1.5'") << "UTF-8 text is kept";
}

}  // namespace
}  // namespace platebif
