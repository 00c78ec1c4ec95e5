// `platebif plot` (and `platebif trace --plot`) end to end: the real
// executable on a real trace, drawing with the real gnuplot.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "tests/cli/cli_test_support.h"
#include "tests/cli/svg_geometry.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;
using testing_cli::CliTest;
using testing_cli::ReadFile;
using testing_cli::RunResult;
using testing_cli::ShippedScene;
using testing_svg::ContrastOnWhite;
using testing_svg::CurveSegments;
using testing_svg::ExpectNoTextOnCurves;
using testing_svg::KeyEntries;
using testing_svg::PlotArea;
using testing_svg::SvgBox;
using testing_svg::SvgSegment;
using testing_svg::SvgText;
using testing_svg::Texts;

std::vector<std::string> Matches(const std::string& text, const std::string& pattern) {
  std::vector<std::string> found;
  const std::regex expression(pattern);
  for (std::sregex_iterator it(text.begin(), text.end(), expression), end; it != end; ++it) found.push_back((*it)[1]);
  return found;
}

// The stable column of a branch CSV, one entry per point.
std::vector<int> StableColumn(const fs::path& csv) {
  std::istringstream in(ReadFile(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream cells(line);
  for (std::string cell; std::getline(cells, cell, ',');) header.push_back(cell);
  std::size_t column = 0;
  while (column < header.size() && header[column] != "stable") ++column;
  EXPECT_LT(column, header.size()) << csv << " has no stable column";
  std::vector<int> stable;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= column && std::getline(row, cell, ','); ++i) {
    }
    stable.push_back(std::stoi(cell));
  }
  return stable;
}

// Rows gnuplot draws in a run: a row and the one after each row of the run
// (the script's rule, see output/plot_script.cc), i.e. the points of the
// run's segments.
int RunRows(const std::vector<int>& stable, int want) {
  int rows = 0;
  for (std::size_t i = 0; i < stable.size(); ++i) {
    if (stable[i] == want || (i > 0 && stable[i - 1] == want)) ++rows;
  }
  return rows;
}

// One plot element of a gnuplot SVG: <g id="gnuplot_plot_N"><title>T</title>
// with the data path(s) drawn in a colour.
struct SvgCurve {
  std::string title;
  std::string stroke;  // "rgb(  0, 114, 178)"
  bool dashed = false;
  int vertices = 0;  // M and L commands: the key sample (2, if titled) and the data points
};

std::vector<SvgCurve> Curves(const std::string& svg) {
  std::vector<SvgCurve> curves;
  const std::string marker = "<g id=\"gnuplot_plot_";
  for (std::size_t at = svg.find(marker); at != std::string::npos;) {
    const std::size_t next = svg.find(marker, at + 1);
    const std::string group = svg.substr(at, next == std::string::npos ? std::string::npos : next - at);
    at = next;
    const std::vector<std::string> titles = Matches(group, "<title>([^<]*)</title>");
    const std::regex path("<path stroke='(rgb\\([^']*\\))'([^>]*?)d='([^']*)'");
    for (std::sregex_iterator it(group.begin(), group.end(), path), end; it != end; ++it) {
      SvgCurve curve;
      curve.title = titles.empty() ? "" : titles.front();
      curve.stroke = (*it)[1];
      curve.dashed = std::string((*it)[2]).find("stroke-dasharray") != std::string::npos;
      const std::string d = (*it)[3];
      for (const char c : d) curve.vertices += (c == 'M' || c == 'L') ? 1 : 0;
      curves.push_back(curve);
    }
  }
  return curves;
}

class PlotCli : public CliTest {
 protected:
  // Traces a shipped scene into DIR = Path(name) and checks that it worked.
  // By default on enriched 12 x 12 (a second per trace; the default
  // discretization, enriched 24 x 24, takes 15 s of CPU and draws the same
  // pictures); extra = "" traces at the default.
  static constexpr const char* kPictureBasis = "--ritz.basis enriched --ritz.nx 12 --ritz.ny 12";
  std::string Trace(const std::string& scene, const std::string& name, const std::string& extra = kPictureBasis) {
    const RunResult result =
        Run("trace --scene '" + ShippedScene(scene) + "' --out '" + Path(name) + "' --quiet " + extra);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return Path(name);
  }

  static void ExpectPicture(const fs::path& path) {
    ASSERT_TRUE(fs::is_regular_file(path)) << "expected the picture " << path;
    EXPECT_GT(fs::file_size(path), 1000u) << path << " is (nearly) empty";
    const std::string bytes = ReadFile(path);
    if (path.extension() == ".png") {
      EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path << " is not a PNG file";
    } else {
      EXPECT_EQ(bytes.rfind("<?xml", 0), 0u) << path << " does not start as XML";
      EXPECT_NE(bytes.find("</svg>"), std::string::npos) << path << " is not a complete SVG file";
    }
  }
};

TEST_F(PlotCli, RealTraceGivesNonEmptyPngAndSvgPictures) {
  const std::string dir = Trace("paper_translation.ini", "paper");
  const RunResult result = Run("plot '" + dir + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "") << "gnuplot must not warn on a normal diagram";
  EXPECT_EQ(result.out, "pictures written to " + dir +
                            ": bifurcation.png bifurcation.svg frequencies.png frequencies.svg frequencies_squared.png "
                            "frequencies_squared.svg\n"
                            "  restyle: edit " +
                            dir + "/plot.gp, then run `gnuplot plot.gp` in " + dir + "\n");
  for (const char* picture : {"bifurcation.png", "bifurcation.svg", "frequencies.png", "frequencies.svg",
                              "frequencies_squared.png", "frequencies_squared.svg"}) {
    ExpectPicture(fs::path(dir) / picture);
  }
  EXPECT_FALSE(fs::exists(fs::path(dir) / "campbell.png")) << "no Campbell chart without --campbell";
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename() == ".platebif-output") continue;  // the output directory's marker
    EXPECT_NE(entry.path().filename().string()[0], '.') << "a staging file was left behind: " << entry.path();
  }
}

// "One path per branch": the SVG has exactly one curve titled with each
// branch's label, in a colour of its own, drawing that branch's points (its
// first stability run); each further curve in that colour is the branch's
// other run, dashed if unstable. So no branch is missing, doubled or empty.
TEST_F(PlotCli, SvgHasOnePathPerBranchDrawingItsPoints) {
  const std::string dir = Trace("paper_translation.ini", "paper");
  ASSERT_EQ(Run("plot '" + dir + "' --format svg").exit_code, 0);
  EXPECT_FALSE(fs::exists(fs::path(dir) / "bifurcation.png")) << "--format svg draws no PNG";
  const std::string summary = ReadFile(fs::path(dir) / "summary.json");
  const std::vector<std::string> labels = Matches(summary, "\"label\": \"([^\"]*)\"");
  const std::vector<std::string> files = Matches(summary, "\"file\": \"([^\"]*)\"");
  ASSERT_EQ(labels, (std::vector<std::string>{"primary", "bif1+", "bif1-"}));
  ASSERT_EQ(files.size(), labels.size());

  const std::vector<SvgCurve> curves = Curves(ReadFile(fs::path(dir) / "bifurcation.svg"));
  std::map<std::string, std::string> color_of;  // label -> stroke
  for (std::size_t b = 0; b < labels.size(); ++b) {
    const std::vector<int> stable = StableColumn(fs::path(dir) / files[b]);
    const bool starts_stable = RunRows(stable, 1) > 0;
    int titled = 0;
    for (const SvgCurve& curve : curves) {
      if (curve.title != labels[b]) continue;
      ++titled;
      color_of[labels[b]] = curve.stroke;
      EXPECT_EQ(curve.vertices, 2 + RunRows(stable, starts_stable ? 1 : 0))
          << labels[b] << ": expected the key sample and every point of its first run";
      EXPECT_EQ(curve.dashed, !starts_stable) << labels[b] << ": a stable run is solid";
    }
    EXPECT_EQ(titled, 1) << "expected one curve titled " << labels[b];
  }
  std::set<std::string> colors;
  for (const auto& entry : color_of) colors.insert(entry.second);
  EXPECT_EQ(colors.size(), labels.size()) << "every branch in a colour of its own";

  // The primary branch loses stability at the pitchfork: its unstable run is
  // the one untitled curve, dashed, in the primary's colour.
  const std::vector<int> primary = StableColumn(fs::path(dir) / files[0]);
  int untitled = 0;
  for (const SvgCurve& curve : curves) {
    if (curve.title.rfind("gnuplot_plot_", 0) != 0) continue;
    ++untitled;
    EXPECT_EQ(curve.stroke, color_of["primary"]);
    EXPECT_TRUE(curve.dashed) << "the unstable run is dashed";
    EXPECT_EQ(curve.vertices, RunRows(primary, 0)) << "expected every point of the unstable run";
  }
  EXPECT_EQ(untitled, 1);
  EXPECT_GT(RunRows(primary, 0), 2) << "the trace should reach past the pitchfork";
}

TEST_F(PlotCli, ScriptReadsOnlyFilesOfTheDirectoryAndRunsOnItsOwn) {
  const std::string dir = Trace("paper_translation.ini", "paper");
  ASSERT_EQ(Run("plot '" + dir + "'").exit_code, 0);
  const std::string script = ReadFile(fs::path(dir) / "plot.gp");
  std::set<std::string> named;
  for (const std::string& name : Matches(script, "'([^']*\\.(csv|json|dat|txt|gp|png|svg))'")) named.insert(name);
  const std::set<std::string> branch_files = {"branch_0_primary.csv", "branch_1_bif1+.csv", "branch_2_bif1-.csv"};
  EXPECT_EQ(named, branch_files) << "the script names exactly the branch files";
  for (const std::string& name : named) {
    EXPECT_EQ(name.find('/'), std::string::npos) << name << " is not a plain name in the directory";
    EXPECT_TRUE(fs::is_regular_file(fs::path(dir) / name)) << "the script refers to " << name << ", which is missing";
  }
  // Nothing else is needed: plot.gp and the branch files alone redraw every picture.
  const fs::path alone = directory_ / "alone";
  fs::create_directories(alone);
  fs::copy_file(fs::path(dir) / "plot.gp", alone / "plot.gp");
  for (const std::string& name : branch_files) fs::copy_file(fs::path(dir) / name, alone / name);
  // As a user runs it, in a UTF-8 locale (under LANG=C gnuplot warns about the degree sign).
  const std::string command =
      "cd '" + alone.string() + "' && LC_ALL=C.UTF-8 gnuplot plot.gp 2>'" + (directory_ / "gp.err").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << ReadFile(directory_ / "gp.err");
  EXPECT_EQ(ReadFile(directory_ / "gp.err"), "");
  for (const char* picture : {"bifurcation.png", "bifurcation.svg", "frequencies.png", "frequencies.svg",
                              "frequencies_squared.png", "frequencies_squared.svg"}) {
    ExpectPicture(alone / picture);
  }
}

TEST_F(PlotCli, MissingGnuplotNamesTheFix) {
  const std::string dir = Trace("paper_translation.ini", "paper");
  fs::create_directories(directory_ / "empty_path");
  const RunResult result = Run("plot '" + dir + "'", "PATH='" + Path("empty_path") + "'");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err,
            "platebif plot: gnuplot not found on PATH; install it with `sudo apt-get install gnuplot-nox` "
            "(or scripts/install_deps.sh); then run platebif plot " +
                dir + " again (the script " + dir + "/plot.gp is written)\n");
  EXPECT_TRUE(fs::is_regular_file(fs::path(dir) / "plot.gp")) << "the script is there to run elsewhere";
  EXPECT_FALSE(fs::exists(fs::path(dir) / "bifurcation.png"));
}

TEST_F(PlotCli, TracePlotWithoutGnuplotIsRefusedBeforeTracing) {
  fs::create_directories(directory_ / "empty_path");
  const RunResult result =
      Run("trace --scene '" + ShippedScene("paper_translation.ini") + "' --out '" + Path("paper") + "' --plot",
          "PATH='" + Path("empty_path") + "'");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err,
            "platebif trace: --plot: gnuplot not found on PATH; install it with `sudo apt-get install "
            "gnuplot-nox` (or scripts/install_deps.sh), or trace without --plot\n");
  EXPECT_EQ(result.out, "");
  EXPECT_FALSE(fs::exists(Path("paper"))) << "nothing is traced or written";
}

TEST_F(PlotCli, TracePlotDrawsAfterTracing) {
  const RunResult result = Run("trace --scene '" + ShippedScene("paper_translation.ini") + "' --out '" + Path("paper") +
                               "' --plot " + kPictureBasis);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("diagram written to " + Path("paper") + "\npictures written to " + Path("paper") +
                            ": bifurcation.png bifurcation.svg frequencies.png frequencies.svg frequencies_squared.png "
                            "frequencies_squared.svg\n"),
            std::string::npos)
      << result.out;
  ExpectPicture(fs::path(Path("paper")) / "bifurcation.png");
  ExpectPicture(fs::path(Path("paper")) / "frequencies.svg");
}

TEST_F(PlotCli, RotationSceneGetsACampbellChartInHertzAndRpm) {
  const std::string dir = Trace("internal_rotation.ini", "rotation");
  const RunResult result = Run("plot '" + dir + "' --campbell --load physical");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  for (const char* picture : {"bifurcation.png", "bifurcation.svg", "frequencies.png", "frequencies.svg",
                              "frequencies_squared.png", "frequencies_squared.svg", "campbell.png", "campbell.svg"}) {
    ExpectPicture(fs::path(dir) / picture);
  }
  const std::string campbell = ReadFile(fs::path(dir) / "campbell.svg");
  EXPECT_NE(campbell.find("spin rate Ω [rpm]"), std::string::npos);
  EXPECT_NE(campbell.find("f [Hz]"), std::string::npos);
  EXPECT_NE(campbell.find("<title>excitation n × Ω (n = 1, 2)</title>"), std::string::npos);
  EXPECT_NE(ReadFile(fs::path(dir) / "bifurcation.svg").find("spin rate Ω [rad/s]"), std::string::npos)
      << "--load physical puts Omega on the load axis";
}

// A branch CSV as numbers by column name.
std::map<std::string, std::vector<double>> CsvColumns(const fs::path& csv) {
  std::istringstream in(ReadFile(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream cells(line);
  for (std::string cell; std::getline(cells, cell, ',');) header.push_back(cell);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i < header.size() && std::getline(row, cell, ','); ++i) {
      columns[header[i]].push_back(std::stod(cell));
    }
  }
  return columns;
}

// The y coordinates of the data vertices of the SVG curve titled `title`
// (after the key sample "M x y L x y").
std::vector<double> CurveYs(const std::string& svg, const std::string& title) {
  const std::size_t at = svg.find("<title>" + title + "</title>");
  if (at == std::string::npos) return {};
  const std::size_t end = svg.find("<g id=\"gnuplot_plot_", at);
  const std::string group = svg.substr(at, end == std::string::npos ? std::string::npos : end - at);
  const std::vector<std::string> paths = Matches(group, "<path stroke='rgb\\([^']*\\)'[^>]*?d='([^']*)'");
  if (paths.empty()) return {};
  std::vector<double> ys;
  const std::regex vertex("[ML]([-0-9.]+),([-0-9.]+)");
  for (std::sregex_iterator it(paths.front().begin(), paths.front().end(), vertex), stop; it != stop; ++it) {
    ys.push_back(std::stod((*it)[2]));
  }
  if (ys.size() >= 2) ys.erase(ys.begin(), ys.begin() + 2);
  return ys;
}

// All vertices "x,y" of the SVG curve titled `title` and of every later untitled
// curve of the same plot element group, key sample removed: [0] the first run.
std::vector<std::vector<std::pair<double, double>>> RunVertices(const std::string& svg, const std::string& title) {
  std::vector<std::vector<std::pair<double, double>>> runs;
  const std::size_t at = svg.find("<title>" + title + "</title>");
  if (at == std::string::npos) return runs;
  // This curve's group and the next one (the other run, untitled).
  std::size_t end = svg.find("<g id=\"gnuplot_plot_", at);
  if (end != std::string::npos) end = svg.find("<g id=\"gnuplot_plot_", end + 1);
  const std::string groups = svg.substr(at, end == std::string::npos ? std::string::npos : end - at);
  const std::regex vertex("[ML]([-0-9.]+),([-0-9.]+)");
  for (const std::string& d : Matches(groups, "<path stroke='rgb\\([^']*\\)'[^>]*?d='([^']*)'")) {
    std::vector<std::pair<double, double>> run;
    for (std::sregex_iterator it(d.begin(), d.end(), vertex), stop; it != stop; ++it) {
      run.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
    }
    runs.push_back(run);
  }
  if (!runs.empty() && runs.front().size() >= 2) runs.front().erase(runs.front().begin(), runs.front().begin() + 2);
  return runs;
}

// The special point is a row of its branch file (type 1: branch point, as TY
// in b.platebif), so the stable run ends exactly there: the strip model
// buckles at Greenhill's heavy-column load p_c = 7.837347438943 (closed form,
// docs/model.md 7; 12 functions reach 6e-14, the location 1e-12), and varpi_1 is zero there (the definition of a
// pitchfork: mu_1 = 0; the located load is within 1e-10 of p_c, so |mu_1| < 1e-8 with slope dmu_1/dp ~ 1.6, and
// |varpi_1| < 1e-4). In the bifurcation SVG the solid run's last vertex and the dashed run's first are that row (the
// primary's load axis is vertical: y maps linearly on the load, fitted from its first and last rows), half a pixel from
// p_c, while the next sample point is more than 2 pixels further.
TEST_F(PlotCli, StyleSwitchesExactlyAtTheSpecialPointRow) {
  const std::string scene = WriteFile("strip.ini",
                                      "[scene]\nkind = translation\n[plate]\nmodel = strip\nc = 0.5\nnu = 0.3\n"
                                      "[motion]\np = 0\n[ritz]\nnx = 12\n[continuation]\nto = 16\n");
  const std::string dir = Path("strip");
  ASSERT_EQ(Run("trace --scene '" + scene + "' --out '" + dir + "' --quiet").exit_code, 0);
  ASSERT_EQ(Run("plot '" + dir + "' --format svg").exit_code, 0);
  auto csv = CsvColumns(fs::path(dir) / "branch_0_primary.csv");
  ASSERT_EQ(csv.count("type"), 1u) << "the branch CSV has a type column";
  const std::vector<double>& type = csv["type"];
  const std::vector<double>& lambda = csv["lambda"];
  int special = -1;
  for (std::size_t i = 0; i < type.size(); ++i) {
    if (type[i] == 1.0) {
      EXPECT_EQ(special, -1) << "one branch point on the primary";
      special = static_cast<int>(i);
    }
  }
  ASSERT_GT(special, 0);
  ASSERT_LT(special + 1, static_cast<int>(lambda.size()));
  constexpr double kCritical = 7.837347438943;
  EXPECT_NEAR(lambda[special], kCritical, 1e-9);
  EXPECT_LT(std::abs(csv["varpi_1"][special]), 1e-4);
  EXPECT_EQ(csv["stable"][special - 1], 1.0);
  EXPECT_EQ(csv["stable"][special], 0.0) << "the row carries the stability of the run it starts";
  EXPECT_EQ(type.front(), 9.0) << "first point: an end (EP)";
  EXPECT_EQ(type.back(), 9.0) << "last point: an end (EP)";

  const auto runs = RunVertices(ReadFile(fs::path(dir) / "bifurcation.svg"), "primary");
  ASSERT_EQ(runs.size(), 2u) << "a solid and a dashed run";
  ASSERT_EQ(runs[0].size(), static_cast<std::size_t>(special + 1)) << "the solid run ends at the special row";
  const double y0 = runs[0].front().second, y1 = runs[1].back().second;
  const auto y_of = [&](double load) {
    return y0 + (y1 - y0) * (load - lambda.front()) / (lambda.back() - lambda.front());
  };
  EXPECT_NEAR(runs[0].back().second, y_of(kCritical), 0.5);
  EXPECT_NEAR(runs[1].front().second, y_of(kCritical), 0.5) << "the dashed run starts at the special point";
  EXPECT_GT(std::abs(y_of(lambda[special + 1]) - y_of(kCritical)), 2.0) << "the test tells the rows apart";
}

// --format pdf,tex: a PDF per chart, and LaTeX's pair (text in CHART.tex, the
// lines in CHART.eps) with the axis title typeset by LaTeX.
TEST_F(PlotCli, PdfAndLatexFormatsWriteTheirFiles) {
  const std::string dir = Trace("paper_translation.ini", "paper");
  const RunResult result = Run("plot '" + dir + "' --format pdf,tex");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "");
  EXPECT_NE(
      result.out.find(": bifurcation.pdf bifurcation.tex bifurcation.eps frequencies.pdf frequencies.tex "
                      "frequencies.eps frequencies_squared.pdf frequencies_squared.tex frequencies_squared.eps\n"),
      std::string::npos)
      << result.out;
  for (const char* chart : {"bifurcation", "frequencies"}) {
    const fs::path base = fs::path(dir) / chart;
    EXPECT_EQ(ReadFile(base.string() + ".pdf").rfind("%PDF-", 0), 0u) << chart << ".pdf is not a PDF";
    EXPECT_EQ(ReadFile(base.string() + ".eps").rfind("%!PS-Adobe", 0), 0u) << chart << ".eps is not EPS";
    const std::string tex = ReadFile(base.string() + ".tex");
    EXPECT_NE(tex.find("]{" + std::string(chart) + "}}"), std::string::npos) << "the graphic beside the .tex";
  }
  EXPECT_NE(ReadFile(fs::path(dir) / "bifurcation.tex").find("p = ρhAa³/D"), std::string::npos);
  EXPECT_FALSE(fs::exists(fs::path(dir) / "bifurcation.png"));
}

// A CSV with a header row as text cells by column name (quoted cells may hold commas).
std::vector<std::map<std::string, std::string>> CsvRecords(const fs::path& csv) {
  std::istringstream in(ReadFile(csv));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = testing_cli::SplitCsvLine(line);
  std::vector<std::map<std::string, std::string>> records;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    std::map<std::string, std::string> record;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) record[header[i]] = cells[i];
    records.push_back(record);
  }
  return records;
}

// With --load physical the frequencies are in Hz (both axes physical), the
// pitchfork's caption is a key entry (never a box over the curves), and the
// squared chart is drawn.
TEST_F(PlotCli, PhysicalLoadGivesFrequenciesInHertzAndCaptionsInTheKey) {
  const std::string dir = Trace("internal_rotation.ini", "rotation");
  ASSERT_EQ(Run("plot '" + dir + "' --load physical --format svg").exit_code, 0);
  const std::string svg = ReadFile(fs::path(dir) / "frequencies.svg");
  EXPECT_NE(svg.find("natural frequency f [Hz]"), std::string::npos);
  EXPECT_NE(svg.find("spin rate Ω [rad/s]"), std::string::npos);
  EXPECT_NE(svg.find("<title>pitchfork, Ω = "), std::string::npos) << "the special load's caption is in the key";
  const std::string script = ReadFile(fs::path(dir) / "plot.gp");
  const std::size_t begin = script.find("# ---- 2."), end = script.find("# ---- 3.");
  ASSERT_NE(end, std::string::npos);
  const std::string frequencies = script.substr(begin, end - begin);
  EXPECT_NE(frequencies.find("'hz_')"), std::string::npos);
  EXPECT_EQ(frequencies.find("'varpi_')"), std::string::npos) << "no dimensionless frequency on a physical axis";
  EXPECT_EQ(frequencies.find("boxed"), std::string::npos) << "no opaque box can cover a curve";
  EXPECT_NE(ReadFile(fs::path(dir) / "frequencies_squared.svg").find("f·|f| [Hz²]"), std::string::npos);
}

// Campbell chart: every listed crossing lies on its excitation line
// f = n Omega / (2 pi) (closed form, to the 10 digits written), between two
// computed points where f_1 - n Omega / (2 pi) changes sign on the primary
// (the data behind it); the lines are labelled; the range holds the lines up
// to the largest speed and mode 1, so modes wholly above it leave the key.
TEST_F(PlotCli, CampbellCrossingsAreLocatedListedAndLabelled) {
  // At the default discretization: the buckled crossings' re-solve at n = 580.
  const std::string dir = Trace("internal_rotation.ini", "rotation", "");
  ASSERT_EQ(Run("plot '" + dir + "' --campbell --load physical --format svg").exit_code, 0);
  const auto crossings = CsvRecords(fs::path(dir) / "campbell_crossings.csv");
  ASSERT_FALSE(crossings.empty());
  auto csv = CsvColumns(fs::path(dir) / "branch_0_primary.csv");
  const std::vector<double>& omega = csv["physical"];
  int primary_first_mode = 0;
  for (const auto& crossing : crossings) {
    const int n = std::stoi(crossing.at("n"));
    const double rad_s = std::stod(crossing.at("omega_rad_s")), f = std::stod(crossing.at("f_hz"));
    EXPECT_NEAR(f, n * rad_s / (2.0 * M_PI), 1e-9 * f);
    EXPECT_NEAR(std::stod(crossing.at("omega_rpm")), rad_s * 30.0 / M_PI, 1e-9 * rad_s * 30.0 / M_PI);
    if (crossing.at("branch") != "primary" || crossing.at("mode") != "1st bending (sym)") continue;
    ++primary_first_mode;
    bool bracketed = false;
    for (std::size_t row = 0; row + 1 < omega.size(); ++row) {
      const double g0 = csv["hz_1"][row] - n * omega[row] / (2.0 * M_PI);
      const double g1 = csv["hz_1"][row + 1] - n * omega[row + 1] / (2.0 * M_PI);
      if (omega[row] <= rad_s && rad_s <= omega[row + 1] && g0 * g1 <= 0.0) bracketed = true;
    }
    EXPECT_TRUE(bracketed) << "n = " << n << " at " << rad_s << " rad/s";
  }
  EXPECT_EQ(primary_first_mode, 2) << "f_1 falls from 4.2 Hz to 0 and meets both lines";
  const std::string svg = ReadFile(fs::path(dir) / "campbell.svg");
  EXPECT_NE(svg.find("1 × Ω/2π"), std::string::npos);
  EXPECT_NE(svg.find("2 × Ω/2π"), std::string::npos);
  EXPECT_NE(svg.find("<title>resonance (campbell_crossings.csv)</title>"), std::string::npos);
  ExpectNoTextOnCurves(fs::path(dir) / "campbell.svg");  // the line labels and f_k sit beside the curves
  double omega_max = 0.0, f1_max = 0.0, f2_min = HUGE_VAL;
  for (std::size_t row = 0; row < omega.size(); ++row) {
    omega_max = std::max(omega_max, omega[row]);
    f1_max = std::max(f1_max, csv["hz_1"][row]);
    f2_min = std::min(f2_min, csv["hz_2"][row]);
  }
  ASSERT_GT(f2_min, 1.1 * std::max(f1_max, 2.0 * omega_max / (2.0 * M_PI))) << "the scene's 2nd mode is above";
  EXPECT_EQ(svg.find("<title>1st torsion (anti)</title>"), std::string::npos);
  EXPECT_NE(svg.find("<title>1st bending (sym)</title>"), std::string::npos);
}

// A depth-2 diagram (the square plate, 8 x 4, to p = 60: five special
// points, four of them on buckled branches within a few units of p and W/h
// of each other). Each special point is a marker of its own at its point (a
// row of its branch file, so on a vertex of a drawn curve, to the SVG's 0.01
// px rounding) and is named in the key with its type and load; no text of
// any picture covers a curve (text boxes bounded generously, see Texts).
TEST_F(PlotCli, SpecialPointsAreDistinctMarkersNamedInTheKeyAndNoTextCoversACurve) {
  const std::string dir = Path("depth2");
  ASSERT_EQ(Run("trace --scene '" + ShippedScene("paper_translation.ini") +
                "' --plate.b 1.0 --ritz.nx 8 --ritz.ny 4 --depth 2 --continuation.to 60 --quiet --out '" + dir + "'")
                .exit_code,
            0);
  ASSERT_EQ(Run("plot '" + dir + "' --format svg").exit_code, 0);
  const std::string summary = ReadFile(fs::path(dir) / "summary.json");
  const std::vector<std::string> types = Matches(summary, "\"type\": \"([a-z_]+)\"");
  ASSERT_GE(types.size(), 4u) << "the depth-2 diagram has secondary special points";
  const std::string svg = ReadFile(fs::path(dir) / "bifurcation.svg");
  const SvgBox area = PlotArea(svg);
  const std::vector<SvgSegment> segments = CurveSegments(svg);
  std::set<std::string> markers;
  int named = 0;
  const std::regex use("<use xlink:href='#(gpPt[0-9]+)' transform='translate\\(([-0-9.]+),([-0-9.]+)\\)");
  for (const std::string& entry : KeyEntries(svg)) {
    if (entry.find(", p = ") == std::string::npos) continue;  // a branch or the stability key
    ++named;
    const std::size_t at = svg.find("<title>" + entry + "</title>");
    const std::string group = svg.substr(at, svg.find("<g id=\"gnuplot_plot_", at) - at);
    int inside = 0;
    for (std::sregex_iterator it(group.begin(), group.end(), use), end; it != end; ++it) {
      const double x = std::stod((*it)[2]), y = std::stod((*it)[3]);
      if (!area.Contains(x, y)) continue;  // the key's sample
      ++inside;
      markers.insert((*it)[1]);
      bool on_curve = false;
      for (const SvgSegment& segment : segments) {
        for (const auto& vertex : {segment.first, segment.second}) {
          if (std::hypot(vertex.first - x, vertex.second - y) < 0.02) on_curve = true;
        }
      }
      EXPECT_TRUE(on_curve) << entry << ": the marker at (" << x << ", " << y << ") is not on a vertex of a curve";
    }
    EXPECT_EQ(inside, 1) << entry << ": one marker at the point";
    bool in_key = false;
    for (const SvgText& text : Texts(svg))
      in_key = in_key || (text.text == entry && !area.Contains(text.box.x0, text.box.y1));
    EXPECT_TRUE(in_key) << entry << ": its caption is in the key, outside the plot";
  }
  EXPECT_EQ(named, static_cast<int>(types.size())) << "every special point of summary.json is named in the key";
  EXPECT_EQ(markers.size(), types.size()) << "each special point a marker of its own";
  for (const char* picture : {"bifurcation.svg", "frequencies.svg", "frequencies_squared.svg"}) {
    ExpectNoTextOnCurves(fs::path(dir) / picture);
  }
  // The frequency key: each mode character once, however many branches carry it.
  // Here 10 branches carry five modes each (the depth-2 branches' modes of
  // mixed symmetry are characters of their own): the key has the 2 styles,
  // the special loads and one entry per character, not one per curve, so
  // fewer than half as many entries as drawn curves (gnuplot's unnamed plots).
  const std::string frequencies = ReadFile(fs::path(dir) / "frequencies.svg");
  const std::vector<std::string> entries = KeyEntries(frequencies);
  EXPECT_EQ(std::set<std::string>(entries.begin(), entries.end()).size(), entries.size()) << "no entry twice";
  const size_t curves = Matches(frequencies, "<title>(gnuplot_plot_[0-9]+)</title>").size();
  EXPECT_LT(2 * entries.size(), curves) << entries.size() << " key entries for " << curves << " curves";
}

// The paper's translation scene: the frequency key is the two styles, the
// pitchfork and the three modes' characters (6 entries, not one per branch
// and mode), and every colour drawn has a contrast of at least 3:1 on white
// (WCAG 2.1 SC 1.4.11, non-text contrast), in every picture.
TEST_F(PlotCli, FrequencyKeyIsCompactAndEveryColourIsVisibleOnWhite) {
  const std::string dir = Trace("paper_translation.ini", "paper");
  ASSERT_EQ(Run("plot '" + dir + "' --format svg").exit_code, 0);
  const std::string frequencies = ReadFile(fs::path(dir) / "frequencies.svg");
  const std::vector<std::string> entries = KeyEntries(frequencies);
  ASSERT_EQ(entries.size(), 6u) << ::testing::PrintToString(entries);
  EXPECT_EQ(entries[0], "stable");
  EXPECT_EQ(entries[1], "unstable");
  EXPECT_EQ(entries[2].rfind("pitchfork, p = ", 0), 0u);
  EXPECT_EQ(std::vector<std::string>(entries.begin() + 3, entries.end()),
            (std::vector<std::string>{"1st bending (sym)", "1st torsion (anti)", "2nd bending (sym)"}));
  // The squared chart is ranged to mu_1 = varpi_1 |varpi_1| (the line the
  // critical load is read from): the higher modes (varpi_2^2 >= 190 here,
  // against mu_1 <= 18) are wholly above it and leave its key.
  const std::vector<std::string> squared = KeyEntries(ReadFile(fs::path(dir) / "frequencies_squared.svg"));
  ASSERT_EQ(squared.size(), 4u) << ::testing::PrintToString(squared);
  EXPECT_EQ(squared[3], "1st bending (sym)");
  // Every load of the trace is >= 0 (from p = 0): the load axis starts at 0,
  // no tick label left of the plot is negative.
  const std::string bifurcation = ReadFile(fs::path(dir) / "bifurcation.svg");
  const SvgBox area = PlotArea(bifurcation);
  int ticks = 0;
  for (const SvgText& text : Texts(bifurcation)) {
    if (text.box.x1 >= area.x0 || text.text.find_first_of("0123456789") == std::string::npos) continue;
    ++ticks;
    EXPECT_EQ(text.text.find('-'), std::string::npos) << "load tick " << text.text;
  }
  EXPECT_GE(ticks, 3);
  for (const char* picture : {"bifurcation.svg", "frequencies.svg", "frequencies_squared.svg"}) {
    const std::string svg = ReadFile(fs::path(dir) / picture);
    // The colours of the plot groups (curves, markers, lines), not the grid's light grey.
    const std::size_t first = svg.find("<g id=\"gnuplot_plot_");
    ASSERT_NE(first, std::string::npos) << picture;
    const std::string plotted = svg.substr(first);
    int colours = 0;
    for (const std::string& rgb : Matches(plotted, "(?:stroke|color)='(rgb\\([^']*\\))'")) {
      ++colours;
      EXPECT_GE(ContrastOnWhite(rgb), 3.0) << picture << ": " << rgb;
    }
    EXPECT_GT(colours, 3) << picture;
    ExpectNoTextOnCurves(fs::path(dir) / picture);
  }
}

// A crossing is re-solved, not read off the grid: with the paper's one-mode
// basis (docs/model.md 4) varpi_1^2 = 162/13 + (9/52)(1 + 9 r) gamma^2 meets
// varpi = 2 gamma at gamma^2 = (162/13) / (4 - (9/52)(1 + 9 r)); Omega =
// gamma sqrt(D / (rho h a^4)). The locator's tolerance is 1e-10 relative in
// gamma and the one-mode eigenvalue is exact to rounding, so 1e-9 holds; the
// linear interpolation of the grid (steps of 0.66 in gamma^2) is off by ~1e-2.
TEST_F(PlotCli, CampbellCrossingIsResolvedToTheOneModeClosedForm) {
  const std::string dir = Trace("external_rotation.ini", "paper_rotation", "--ritz.basis paper");
  ASSERT_EQ(Run("plot '" + dir + "' --campbell --format svg").exit_code, 0);
  const auto crossings = CsvRecords(fs::path(dir) / "campbell_crossings.csv");
  ASSERT_EQ(crossings.size(), 1u) << "n = 1 meets varpi_1 only at gamma^2 = 259, beyond the traced range";
  const double r = 0.5, a = 1.0, h = 0.005, E = 7.0e10, rho = 2700.0, nu = 0.3;  // scenes/external_rotation.ini
  const double D = E * h * h * h / (12.0 * (1.0 - nu * nu));
  const double gamma2 = (162.0 / 13.0) / (4.0 - (9.0 / 52.0) * (1.0 + 9.0 * r));
  const double omega = std::sqrt(gamma2 * D / (rho * h * a * a * a * a));
  EXPECT_EQ(crossings[0].at("n"), "2");
  EXPECT_EQ(crossings[0].at("located"), "solved");
  EXPECT_NEAR(std::stod(crossings[0].at("gamma2")), gamma2, 2e-9 * gamma2);
  EXPECT_NEAR(std::stod(crossings[0].at("omega_rad_s")), omega, 1e-9 * omega);
  EXPECT_NEAR(std::stod(crossings[0].at("f_hz")), omega / M_PI, 1e-9 * omega / M_PI);
}

// Inside a ring (r = -2) the one-mode plate buckles at gamma_c^2 = 72/17; its
// trivial varpi_1 meets n gamma at (162/13) / (n^2 - (9/52)(1 + 9 r)) (n = 1:
// 3.1610, n = 2: 1.7950), and on the buckled state varpi^2 = -2 (162/13 + (9/52)
// (1 + 9 r) gamma^2) (K_T = -2 k of a one-mode quartic energy) meets gamma at
// -(324/13) / (1 + (18/52)(1 + 9 r)) = 5.1024. All three are re-solved
// (tolerances as above: 1e-10 located, the buckled state to a residual of 1e-12).
TEST_F(PlotCli, CampbellCrossingsOfTheBuckledBranchAreResolvedToo) {
  const std::string dir = Trace("internal_rotation.ini", "paper_ring", "--ritz.basis paper");
  ASSERT_EQ(Run("plot '" + dir + "' --campbell --format svg").exit_code, 0);
  const auto crossings = CsvRecords(fs::path(dir) / "campbell_crossings.csv");
  const double r = -2.0, k = 1.0 + 9.0 * r;
  const std::vector<std::tuple<std::string, std::string, double>> want = {
      {"primary", "1", (162.0 / 13.0) / (1.0 - (9.0 / 52.0) * k)},
      {"primary", "2", (162.0 / 13.0) / (4.0 - (9.0 / 52.0) * k)},
      {"bif1+", "1", -(324.0 / 13.0) / (1.0 + (18.0 / 52.0) * k)}};
  ASSERT_EQ(crossings.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(crossings[i].at("branch"), std::get<0>(want[i]));
    EXPECT_EQ(crossings[i].at("n"), std::get<1>(want[i]));
    EXPECT_EQ(crossings[i].at("located"), "solved");
    const double gamma2 = std::get<2>(want[i]);
    EXPECT_NEAR(std::stod(crossings[i].at("gamma2")), gamma2, 2e-9 * gamma2) << crossings[i].at("branch");
  }
}

// External rotation (R > 0) stays unbuckled (W = 0 on every row): no empty
// range warning from gnuplot, and no "(negative: ...)" where no frequency is
// negative (checked on the CSV).
TEST_F(PlotCli, UnbuckledDiagramDrawsWithoutWarningsOrNegativeNotes) {
  const std::string dir = Trace("external_rotation.ini", "external");
  const RunResult result = Run("plot '" + dir + "' --campbell --format svg");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "") << "gnuplot must not warn";
  auto csv = CsvColumns(fs::path(dir) / "branch_0_primary.csv");
  for (const double tip : csv["tip"]) ASSERT_EQ(tip, 0.0);
  for (int i = 1; i <= 3; ++i) {
    for (const double varpi : csv["varpi_" + std::to_string(i)]) ASSERT_GE(varpi, 0.0);
  }
  for (const char* chart : {"bifurcation.svg", "frequencies.svg", "frequencies_squared.svg", "campbell.svg"}) {
    EXPECT_EQ(ReadFile(fs::path(dir) / chart).find("negative"), std::string::npos) << chart;
    // Every row is stable (checked on the CSV): the key names no unstable style.
    const std::vector<std::string> entries = KeyEntries(ReadFile(fs::path(dir) / chart));
    EXPECT_EQ(std::count(entries.begin(), entries.end(), "unstable"), 0) << chart;
    EXPECT_EQ(std::count(entries.begin(), entries.end(), "stable"), 1) << chart;
  }
  for (const double stable : csv["stable"]) ASSERT_EQ(stable, 1.0);
  // The lone vertical line of the unbuckled state is explained in the title.
  EXPECT_NE(ReadFile(fs::path(dir) / "bifurcation.svg").find("; no special point in the traced range"),
            std::string::npos);
}

// The frequency diagram follows modes through a crossing of opposite
// parities. The c = 2 plate spinning on an external hub (8 x 4 Legendre
// basis) has its 2nd bending (symmetric) rise through the antisymmetric mode
// above it near gamma^2 = 14: in the CSV, varpi_4 and varpi_5 swap parities
// there (the engine's per-point classification, problems/shape_field.h). Each
// curve of the SVG, mapped back to varpi, must pass through values of one
// parity only, the one of its key label; the labels are the characters at
// rest (the c = 2 plate's lowest five: 1st bending, 1st torsion, chordwise
// bending (0, 2), 2nd bending, 2nd torsion, read from the CSV's first row).
TEST_F(PlotCli, FrequencyCurvesKeepTheirModeThroughACrossingOfOppositeParities) {
  const std::string dir =
      Trace("external_rotation.ini", "crossing", "--plate.b 2.0 --ritz.nx 8 --ritz.ny 4 --modes.count 5");
  auto csv = CsvColumns(fs::path(dir) / "branch_0_primary.csv");
  const int rows = static_cast<int>(csv["lambda"].size());
  ASSERT_GT(rows, 10);
  ASSERT_EQ(csv["parity_4"].front(), 1.0);
  ASSERT_EQ(csv["parity_5"].front(), -1.0);
  ASSERT_EQ(csv["parity_4"].back(), -1.0) << "the trace must hold the crossing of varpi_4 and varpi_5";
  ASSERT_EQ(csv["parity_5"].back(), 1.0);

  const RunResult result = Run("plot '" + dir + "' --frequencies 5 --format svg");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string svg = ReadFile(fs::path(dir) / "frequencies.svg");
  const std::vector<std::pair<std::string, int>> expected = {{"1st bending (sym)", 1},
                                                             {"1st torsion (anti)", -1},
                                                             {"symmetric (0, 2) (sym)", 1},
                                                             {"2nd bending (sym)", 1},
                                                             {"2nd torsion (anti)", -1}};
  // Nodal lines (across, along) of varpi_1..5 at rest, as the names say.
  const std::vector<std::pair<double, double>> counts = {{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}};
  for (int k = 1; k <= 5; ++k) {
    const std::string index = std::to_string(k);
    EXPECT_EQ(csv["across_" + index].front(), counts[k - 1].first) << "varpi_" << k;
    EXPECT_EQ(csv["along_" + index].front(), counts[k - 1].second) << "varpi_" << k;
    EXPECT_EQ(csv["parity_" + index].front(), expected[k - 1].second) << "varpi_" << k;
  }
  std::vector<std::string> titles;
  for (const SvgCurve& curve : Curves(svg)) {
    if (curve.title.find(" (sym)") != std::string::npos || curve.title.find(" (anti)") != std::string::npos)
      titles.push_back(curve.title);
  }
  std::vector<std::string> want;
  for (const auto& entry : expected) want.push_back(entry.first);
  EXPECT_EQ(titles, want);

  // SVG y = a + b varpi, fitted at rest (row 0, where each curve starts at
  // its own varpi_k by definition) between the lowest and the highest curve,
  // so that every value is interpolated, never extrapolated, from the fit.
  const std::vector<double> bending = CurveYs(svg, want[0]), highest = CurveYs(svg, want[4]);
  ASSERT_EQ(static_cast<int>(bending.size()), rows) << "one vertex per point (the branch is stable)";
  ASSERT_FALSE(highest.empty());
  const double b = (highest.front() - bending.front()) / (csv["varpi_5"].front() - csv["varpi_1"].front());
  const double a = bending.front() - b * csv["varpi_1"].front();
  // gnuplot maps to integer terminal units of 0.01 px (the SVG's 2 decimals),
  // each off by up to one unit (measured: 0.01005 px at worst on this chart);
  // the point's own and the fit's (interpolated: a convex combination of its
  // two ends) give 0.02 px, 0.0015 in varpi, against modes 0.7 or more apart.
  const double resolution = 0.02 / std::abs(b);
  for (std::size_t t = 0; t < expected.size(); ++t) {
    const std::vector<double> ys = CurveYs(svg, want[t]);
    ASSERT_EQ(static_cast<int>(ys.size()), rows) << want[t];
    std::set<int> columns;
    int decided = 0;
    for (int row = 0; row < rows; ++row) {
      const double varpi = (ys[row] - a) / b;
      int nearest = 0;
      for (int k = 1; k <= 5; ++k) {
        if (std::abs(csv["varpi_" + std::to_string(k)][row] - varpi) <
            std::abs(csv["varpi_" + std::to_string(nearest + 1)][row] - varpi)) {
          nearest = k - 1;
        }
      }
      const std::string index = std::to_string(nearest + 1);
      ASSERT_LT(std::abs(csv["varpi_" + index][row] - varpi), resolution) << want[t] << ", row " << row;
      bool ambiguous = false;  // another mode within the resolution: the drawing cannot tell them apart
      for (int k = 1; k <= 5; ++k) {
        if (k != nearest + 1 && std::abs(csv["varpi_" + std::to_string(k)][row] - varpi) < resolution) ambiguous = true;
      }
      if (ambiguous) continue;
      ++decided;
      columns.insert(nearest + 1);
      EXPECT_EQ(csv["parity_" + index][row], expected[t].second)
          << want[t] << " passes varpi_" << index << " at row " << row << " (lambda = " << csv["lambda"][row] << ")";
    }
    EXPECT_GE(decided, rows - 2) << want[t];
    if (t == 3 || t == 4) {
      EXPECT_EQ(columns, (std::set<int>{4, 5}))
          << want[t] << " is varpi_4 on one side of the crossing, varpi_5 on the other";
    }
  }
}

// The data polylines drawn in one colour (stroke "rgb(  0,   0,   0)" for
// "#000000"), each subpath of its paths (split at M) inside the plot area:
// the key's samples lie outside it.
struct SvgPolyline {
  bool dashed = false;
  std::vector<std::pair<double, double>> vertices;
};

std::vector<SvgPolyline> PolylinesOf(const std::string& svg, int red, int green, int blue) {
  const SvgBox area = PlotArea(svg);
  std::vector<SvgPolyline> lines;
  const std::regex path("<path stroke='rgb\\(\\s*(\\d+),\\s*(\\d+),\\s*(\\d+)\\)'([^>]*?)d='([^']*)'");
  const std::regex command("([ML])([-0-9.]+),([-0-9.]+)");
  for (std::sregex_iterator it(svg.begin(), svg.end(), path), end; it != end; ++it) {
    if (std::stoi((*it)[1]) != red || std::stoi((*it)[2]) != green || std::stoi((*it)[3]) != blue) continue;
    const bool dashed = std::string((*it)[4]).find("stroke-dasharray") != std::string::npos;
    const std::string d = (*it)[5];
    for (std::sregex_iterator c(d.begin(), d.end(), command), stop; c != stop; ++c) {
      const double x = std::stod((*c)[2]), y = std::stod((*c)[3]);
      if ((*c)[1] == "M") lines.push_back({dashed, {}});
      lines.back().vertices.emplace_back(x, y);
    }
  }
  lines.erase(std::remove_if(lines.begin(), lines.end(),
                             [&](const SvgPolyline& line) {
                               return !area.Contains(line.vertices.front().first, line.vertices.front().second, 0.5);
                             }),
              lines.end());
  return lines;
}

// The chart's linear map from SVG px, fitted on the primary's solid CSV
// polyline of rows 0..c-1 (the leftmost with c vertices: the primary starts at
// the range's start, a buckled branch at its pitchfork) whose first and last
// vertices are the rows (x[0], y[0]) and (x[c-1], y[c-1]); dx() and dy() are
// 0.04 px in chart units (0.01 px rounding of each vertex and of the fit's two
// ends, extrapolated by at most 1.5 times their span).
struct CsvLineFit {
  const SvgPolyline* line = nullptr;
  double px0 = 0.0, py0 = 0.0, x0 = 0.0, y0 = 0.0, bx = 1.0, by = 1.0;
  double X(double px) const { return x0 + (px - px0) / bx; }
  double Y(double py) const { return y0 + (py - py0) / by; }
  double dx() const { return 0.04 / std::abs(bx); }
  double dy() const { return 0.04 / std::abs(by); }
  double ZeroPy() const { return py0 - by * y0; }  // the px of y = 0
};

CsvLineFit FitOnCsvLine(const std::vector<SvgPolyline>& lines, int c, const std::vector<double>& x,
                        const std::vector<double>& y) {
  CsvLineFit fit;
  for (const SvgPolyline& line : lines) {
    if (!line.dashed && static_cast<int>(line.vertices.size()) == c &&
        (!fit.line || line.vertices.front().first < fit.line->vertices.front().first)) {
      fit.line = &line;
    }
  }
  if (fit.line == nullptr) return fit;
  const auto first = fit.line->vertices.front(), last = fit.line->vertices.back();
  fit.px0 = first.first;
  fit.py0 = first.second;
  fit.x0 = x[0];
  fit.y0 = y[0];
  fit.bx = (last.first - first.first) / (x[c - 1] - x[0]);
  fit.by = (last.second - first.second) / (y[c - 1] - y[0]);
  return fit;
}

// varpi_1 of the trivial branch has a square-root end at the pitchfork:
// with the one-mode basis varpi_1^2 = 162/13 - (81/52) p exactly (docs/model.md
// 4, p_c = 8), and the frequency chart draws the last segment on each side
// from that law (mu linear to zero at the located load) instead of a chord.
// SVG x, y map linearly on p, varpi, fitted from the solid CSV polyline's
// first and last vertices (rows 0 and c - 1). Every vertex is rounded to
// 0.01 px and the fit's two ends too, extrapolated by at most 1.5 times
// their span (to p = 8, varpi = 0): 0.04 px in each coordinate, so a vertex
// (p, v) must have |v |v| - mu(p)| <= 2 |v| dv + (81/52) dp with dv, dp that
// many px. The chord would miss the law by ~0.2 in varpi (checked).
TEST_F(PlotCli, FrequencyCurveEndsOnTheSquareRootLawAtThePitchfork) {
  const std::string dir = Trace("paper_translation.ini", "root_end", "--ritz.basis paper");
  ASSERT_EQ(Run("plot '" + dir + "' --format svg").exit_code, 0);
  auto csv = CsvColumns(fs::path(dir) / "branch_0_primary.csv");
  const std::vector<double>&p = csv["lambda"], &varpi = csv["varpi_1"];
  int c = -1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (csv["type"][i] == 1.0) c = static_cast<int>(i);
  }
  ASSERT_GT(c, 1);
  ASSERT_NEAR(p[c], 8.0, 1e-9) << "p_c = 8 (docs/model.md 4)";
  const auto mu = [](double load) { return 162.0 / 13.0 - (81.0 / 52.0) * load; };
  const std::string svg = ReadFile(fs::path(dir) / "frequencies.svg");
  const std::vector<SvgPolyline> lines = PolylinesOf(svg, 0, 0, 0);  // 1st bending: the first colour
  // The primary's solid CSV polyline: rows 0..c-1 (row c, the pitchfork, is drawn by the root ends).
  const CsvLineFit fit = FitOnCsvLine(lines, c, p, varpi);
  ASSERT_NE(fit.line, nullptr) << "a solid polyline of rows 0..c-1";
  const auto last = fit.line->vertices.back();
  const auto load_of = [&](double x) { return fit.X(x); };
  const auto varpi_of = [&](double y) { return fit.Y(y); };
  const double dp = fit.dx(), dv = fit.dy();
  int ends = 0;
  for (const SvgPolyline& line : lines) {
    const auto start = line.vertices.front(), stop = line.vertices.back();
    const bool from_row = std::abs(start.first - last.first) < 0.02 && std::abs(start.second - last.second) < 0.02;
    const auto at_root = [&](const std::pair<double, double>& vertex) {
      return std::abs(load_of(vertex.first) - 8.0) < dp && std::abs(varpi_of(vertex.second)) < dv;
    };
    const bool from_root = at_root(start) || at_root(stop);  // the unstable side is sampled toward the root
    if (!from_row && !from_root) continue;
    if (from_row && line.dashed) continue;
    if (!from_row && !line.dashed) continue;  // the stable buckled branch bif1+ starts at the root too
    ++ends;
    EXPECT_EQ(line.dashed, !from_row) << "solid before the pitchfork, dashed after it";
    EXPECT_GE(line.vertices.size(), 20u) << "the law sampled, not a chord";
    const auto root = from_row || at_root(stop) ? stop : start;
    EXPECT_NEAR(load_of(root.first), 8.0, dp);
    EXPECT_NEAR(varpi_of(root.second), 0.0, dv);
    double chord_miss = 0.0;
    for (const auto& vertex : line.vertices) {
      const double load = load_of(vertex.first), v = varpi_of(vertex.second);
      EXPECT_NEAR(v * std::abs(v), mu(load), 2.0 * std::abs(v) * dv + (81.0 / 52.0) * dp + 1e-12)
          << "p = " << load << ", varpi = " << v;
      if (from_row) {
        const double chord = varpi[c - 1] * (8.0 - load) / (8.0 - p[c - 1]);
        chord_miss = std::max(chord_miss, std::abs(chord - std::sqrt(std::max(mu(load), 0.0))));
      }
    }
    if (from_row) {
      EXPECT_GT(chord_miss, 100.0 * dv) << "the test tells the law from the chord";
    }
  }
  EXPECT_EQ(ends, 2) << "one root end on each side of the pitchfork";
  // No solid (stable) line of any mode is drawn below varpi = 0.
  const double zero = fit.ZeroPy();
  for (const auto& rgb : std::vector<std::tuple<int, int, int>>{{0, 0, 0}, {0, 114, 178}, {213, 94, 0}}) {
    for (const SvgPolyline& line : PolylinesOf(svg, std::get<0>(rgb), std::get<1>(rgb), std::get<2>(rgb))) {
      if (line.dashed) continue;
      for (const auto& vertex : line.vertices) EXPECT_LE(vertex.second, zero + 0.04) << "a solid point below zero";
    }
  }
}

// The Campbell chart's curves end on the same law at a pitchfork: with the
// one-mode basis varpi_1^2 is exactly linear in gamma^2 (docs/model.md 4:
// (K_b + gamma^2 G) / M, one mode), and f^2 (Hz) with it in Omega^2, so
// between the first row (Omega_0, f_0) and the pitchfork (Omega_c, 0),
//   f |f| = f_0 |f_0| (Omega_c^2 - Omega^2) / (Omega_c^2 - Omega_0^2),
// with Omega_c from gamma_c^2 = -72 / (1 + 9 r) = 72/17 at r = -2. The SVG is
// mapped on (rpm, Hz) as in the test above (0.04 px per coordinate); every
// vertex of the sampled ends (>= 20 vertices) must lie on the law, and no solid
// vertex below f = 0.
TEST_F(PlotCli, CampbellCurvesEndOnTheSquareRootLawAtThePitchfork) {
  const std::string dir = Trace("internal_rotation.ini", "campbell_root_end", "--ritz.basis paper");
  ASSERT_EQ(Run("plot '" + dir + "' --campbell --format svg").exit_code, 0);
  auto csv = CsvColumns(fs::path(dir) / "branch_0_primary.csv");
  const std::vector<double>& hz = csv["hz_1"];
  std::vector<double> rpm;
  for (const double omega : csv["physical"]) rpm.push_back(omega * 30.0 / M_PI);
  int c = -1;
  for (std::size_t i = 0; i < rpm.size(); ++i) {
    if (csv["type"][i] == 1.0) c = static_cast<int>(i);
  }
  ASSERT_GT(c, 1);
  ASSERT_NEAR(csv["lambda"][c], 72.0 / 17.0, 1e-9 * 72.0 / 17.0) << "gamma_c^2 = 72/17 (docs/model.md 4)";
  const double rpm_c = rpm[c];
  const auto mu = [&](double x) {
    return hz[0] * std::abs(hz[0]) * (rpm_c * rpm_c - x * x) / (rpm_c * rpm_c - rpm[0] * rpm[0]);
  };
  const std::string svg = ReadFile(fs::path(dir) / "campbell.svg");
  const std::vector<SvgPolyline> lines = PolylinesOf(svg, 0, 0, 0);  // 1st bending: the first colour
  const CsvLineFit fit = FitOnCsvLine(lines, c, rpm, hz);
  ASSERT_NE(fit.line, nullptr) << "a solid polyline of rows 0..c-1";
  const auto rpm_of = [&](double x) { return fit.X(x); };
  const auto hz_of = [&](double y) { return fit.Y(y); };
  const double dx = fit.dx(), dy = fit.dy();
  const double slope = 2.0 * std::abs(mu(0.0)) * rpm_c / (rpm_c * rpm_c - rpm[0] * rpm[0]);  // max |dmu/dOmega|
  int ends = 0;
  for (const SvgPolyline& line : lines) {
    if (line.vertices.size() < 20) continue;
    const bool near_root = std::abs(rpm_of(line.vertices.back().first) - rpm_c) < dx ||
                           std::abs(rpm_of(line.vertices.front().first) - rpm_c) < dx;
    // The primary's: solid before the pitchfork, dashed after it (the stable
    // bif1+ also starts there, solid, on another law).
    const bool before = rpm_of(line.vertices.front().first) < rpm_c - dx;
    if (!near_root || before == line.dashed) continue;
    ++ends;
    for (const auto& vertex : line.vertices) {
      const double x = rpm_of(vertex.first), f = hz_of(vertex.second);
      EXPECT_NEAR(f * std::abs(f), mu(x), 2.0 * std::abs(f) * dy + slope * dx + 1e-12)
          << "Omega = " << x << " rpm, f = " << f << " Hz";
    }
  }
  EXPECT_EQ(ends, 2) << "one sampled end on each side of the pitchfork";
  const double zero = fit.ZeroPy();
  for (const SvgPolyline& line : lines) {
    if (line.dashed) continue;
    for (const auto& vertex : line.vertices) EXPECT_LE(vertex.second, zero + 0.04) << "a solid point below zero";
  }
}

// The 8 x 4 square plate (c = 1) has one row where the engine's per-point
// classification calls a mode mixed (at the pitchfork row, K_T singular
// there): each of the five modes is still one solid polyline from the first
// row to the pitchfork, every vertex at its mode's varpi_k of that row (the
// y fit and its 0.02 px resolution as in the crossing test above). The 1st
// bending's rows end one before the pitchfork and its root end goes on from
// that vertex.
TEST_F(PlotCli, EveryModeIsOneCurveUpToThePitchforkOnTheSquarePlate) {
  const std::string dir = Trace("paper_translation.ini", "square", "--plate.b 1.0 --ritz.nx 8 --ritz.ny 4");
  ASSERT_EQ(Run("plot '" + dir + "' --frequencies 5 --format svg").exit_code, 0);
  auto csv = CsvColumns(fs::path(dir) / "branch_0_primary.csv");
  int c = -1;
  for (std::size_t i = 0; i < csv["type"].size(); ++i) {
    if (csv["type"][i] == 1.0) c = static_cast<int>(i);
  }
  ASSERT_GT(c, 1);
  bool mixed = false;
  for (int row = 0; row <= c; ++row) {
    for (int k = 1; k <= 5; ++k) mixed = mixed || csv["parity_" + std::to_string(k)][row] == 0.0;
  }
  ASSERT_TRUE(mixed) << "the case holds a mixed row up to the pitchfork";
  const std::string svg = ReadFile(fs::path(dir) / "frequencies.svg");
  // Colours of the first five characters (output/plot_script.cc's table).
  const std::vector<std::tuple<int, int, int>> colours = {
      {0, 0, 0}, {0, 114, 178}, {213, 94, 0}, {0, 158, 115}, {170, 68, 153}};
  std::vector<std::vector<std::pair<double, double>>> curves;
  for (const auto& rgb : colours) {
    std::vector<std::pair<double, double>> from_rest;
    int solid_from_rest = 0;
    for (const SvgPolyline& line : PolylinesOf(svg, std::get<0>(rgb), std::get<1>(rgb), std::get<2>(rgb))) {
      if (line.dashed) continue;
      if (!curves.empty() && std::abs(line.vertices.front().first - curves.front().front().first) > 0.02) continue;
      if (curves.empty() && !from_rest.empty() && line.vertices.front().first > from_rest.front().first) continue;
      ++solid_from_rest;
      from_rest = line.vertices;
    }
    EXPECT_EQ(solid_from_rest, 1) << "one solid polyline from the first row, colour " << std::get<1>(rgb);
    curves.push_back(from_rest);
  }
  ASSERT_EQ(curves.size(), 5u);
  EXPECT_EQ(static_cast<int>(curves[0].size()), c) << "1st bending: rows 0..c-1, then its root end";
  const double b = (curves[4].front().second - curves[0].front().second) / (csv["varpi_5"][0] - csv["varpi_1"][0]);
  const double a = curves[0].front().second - b * csv["varpi_1"][0];
  const double resolution = 0.02 / std::abs(b);
  for (int t = 1; t < 5; ++t) {
    ASSERT_EQ(static_cast<int>(curves[t].size()), c + 1) << "mode " << t + 1 << ": rows 0..c, unbroken";
    EXPECT_NEAR(curves[t].back().first, curves[1].back().first, 0.02) << "every curve reaches the pitchfork";
    for (int row = 0; row <= c; ++row) {
      const double v = (curves[t][row].second - a) / b;
      double nearest = HUGE_VAL;
      for (int k = 1; k <= 5; ++k) nearest = std::min(nearest, std::abs(csv["varpi_" + std::to_string(k)][row] - v));
      EXPECT_LT(nearest, resolution) << "mode " << t + 1 << ", row " << row;
    }
  }
}

// A crossing on the second pitchfork's buckled branch (bif2+) is re-solved
// like bif1+'s, from the pitchfork nearest its first row. Independent value:
// the linear interpolation of varpi_k - n gamma on two dense traces (steps
// 0.1 and 0.05 in arclength; the continuation's own corrector, not the
// re-solve's): its error is second order in the step, so the finer one is off
// by about a third of their difference, and the re-solved gamma^2 must lie
// within that difference of it (on the 6 x 3 basis, which keeps the dense
// traces under a second; the default step's interpolation misses by 3e-3).
TEST_F(PlotCli, CampbellCrossingsOfTheSecondPitchforkBranchAreResolved) {
  const std::string base = "--depth 2 --continuation.to 60 --ritz.nx 6 --ritz.ny 3";
  const std::string dir = Trace("internal_rotation.ini", "second", base);
  ASSERT_EQ(Run("plot '" + dir + "' --campbell --format svg").exit_code, 0);
  std::map<std::string, std::map<std::string, std::vector<double>>> traces;
  for (const std::string step : {"0.1", "0.05"}) {
    traces[step] =
        CsvColumns(fs::path(Trace("internal_rotation.ini", "dense" + step, base + " --continuation.ds_max " + step)) /
                   "branch_3_bif2+.csv");
  }
  const auto dense = [&](const std::string& step, int n, double near) {
    auto& rows = traces[step];
    double best = HUGE_VAL;
    for (int k = 1; k <= 5; ++k) {
      const std::vector<double>& v = rows["varpi_" + std::to_string(k)];
      for (std::size_t i = 0; i + 1 < v.size(); ++i) {
        const double g0 = std::sqrt(rows["lambda"][i]), g1 = std::sqrt(rows["lambda"][i + 1]);
        const double f0 = v[i] - n * g0, f1 = v[i + 1] - n * g1;
        if (!(f0 * f1 < 0.0)) continue;
        const double gamma = g0 + (g1 - g0) * f0 / (f0 - f1);
        if (std::abs(gamma * gamma - near) < std::abs(best - near)) best = gamma * gamma;
      }
    }
    return best;
  };
  int checked = 0;
  for (const auto& crossing : CsvRecords(fs::path(dir) / "campbell_crossings.csv")) {
    if (crossing.at("branch") != "bif2+") continue;
    ASSERT_EQ(crossing.at("located"), "solved") << crossing.at("mode");
    const double solved = std::stod(crossing.at("gamma2"));
    const int n = std::stoi(crossing.at("n"));
    const double coarse = dense("0.1", n, solved), fine = dense("0.05", n, solved);
    EXPECT_NEAR(solved, fine, std::abs(coarse - fine) + 1e-9) << crossing.at("mode") << ", n = " << n;
    EXPECT_LT(std::abs(coarse - fine), 1e-3) << "the dense traces converge";
    ++checked;
  }
  EXPECT_EQ(checked, 3) << "bif2+ meets the excitation lines three times up to gamma^2 = 60";
}

TEST_F(PlotCli, DirectoryWithoutSummarySaysWhatIsMissing) {
  fs::create_directories(directory_ / "empty");
  const RunResult result = Run("plot '" + Path("empty") + "'");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err, "platebif plot: " + Path("empty") +
                            " has no summary.json: it is not a platebif trace output directory (make one with "
                            "platebif trace --scene FILE --out " +
                            Path("empty") + ")\n");
  EXPECT_EQ(result.out, "");
}

TEST_F(PlotCli, OptionsThatDoNotFitTheDiagramAreUsageErrors) {
  // A dimensionless scene: no physical plate.
  const RunResult traced =
      Run("trace --scene.kind translation --plate.model strip --plate.c 0.5 --motion.p 2 --continuation.to 10 "
          "--out '" +
          Path("strip") + "' --quiet");
  ASSERT_EQ(traced.exit_code, 0) << traced.err;
  const RunResult physical = Run("plot '" + Path("strip") + "' --load physical");
  EXPECT_EQ(physical.exit_code, 2);
  EXPECT_EQ(physical.err, "platebif plot: --load physical: the diagram in " + Path("strip") +
                              " has no physical plate (scene.physical_plate = false); use --load dimensionless, or "
                              "trace a scene with plate.a, b, h, E and rho\n");
  const RunResult campbell = Run("plot '" + Path("strip") + "' --campbell");
  EXPECT_EQ(campbell.exit_code, 2);
  EXPECT_EQ(campbell.err, "platebif plot: --campbell: the diagram in " + Path("strip") +
                              " is a translation scene; a Campbell chart needs a rotation scene\n");
  const RunResult frequencies = Run("plot '" + Path("strip") + "' --frequencies 6");
  EXPECT_EQ(frequencies.exit_code, 2);
  EXPECT_EQ(frequencies.err, "platebif plot: --frequencies 6: the branch files in " + Path("strip") +
                                 " hold varpi_1..varpi_5; give 1 to 5 (trace with --modes.count 6 for more)\n");
  EXPECT_FALSE(fs::exists(fs::path(Path("strip")) / "plot.gp")) << "nothing is written for a refused request";
}

TEST_F(PlotCli, BadCommandLinesAreUsageErrors) {
  const auto expect = [&](const std::string& arguments, const std::string& message) {
    const RunResult result = Run(arguments);
    EXPECT_EQ(result.exit_code, 2) << arguments;
    EXPECT_EQ(result.err, "platebif plot: " + message + "\n") << arguments;
  };
  expect("plot",
         "missing the diagram directory DIR (the --out of platebif trace); usage: platebif plot DIR "
         "[--load dimensionless|physical] [--campbell] [--format png,svg,pdf,tex] [--frequencies K]");
  expect("plot a b", "unexpected argument 'b'; give one directory");
  expect("plot a --format gif",
         "--format gif: 'gif' is not a format; give a comma-separated list of png, svg, pdf, tex");
  expect("plot a --format png,png", "--format png,png: png is given twice");
  expect("plot a --load metric", "--load metric: not a load axis; give dimensionless or physical");
  expect("plot a --frequencies two", "--frequencies two: not an integer");
  expect("plot a --frequencies 0", "--frequencies 0: must be at least 1");
  expect("plot a --campbel", "unrecognised option '--campbel' (see platebif plot --help)");
  expect("plot '" + Path("nowhere") + "'",
         Path("nowhere") + ": no such directory; give the output directory of platebif trace");
}

TEST_F(PlotCli, HelpDescribesThePictures) {
  const RunResult result = Run("plot --help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* text : {"usage: platebif plot DIR", "--load", "--campbell", "--format", "--frequencies",
                           "bifurcation.png|svg", "plot.gp"}) {
    EXPECT_NE(result.out.find(text), std::string::npos) << "help lacks " << text << ":\n" << result.out;
  }
}

}  // namespace
}  // namespace platebif
