#ifndef PLATEBIF_OUTPUT_PLOT_SCRIPT_H_
#define PLATEBIF_OUTPUT_PLOT_SCRIPT_H_

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "output/diagram_files.h"

namespace platebif {

// Which load the pictures put on their load axis.
enum class PlotLoad {
  kDimensionless,  // the column lambda: p (translation) or gamma^2 (rotation), docs/model.md 3
  kPhysical,       // the column physical: A [m/s^2] or Omega [rad/s]; needs a physical plate
};
std::string ToString(PlotLoad load);  // "dimensionless", "physical"
bool FromString(const std::string& name, PlotLoad* load);

// kPdf: a vector PDF (pdfcairo); kTex: LaTeX-ready (cairolatex eps), a
// CHART.tex holding the text, typeset by LaTeX, and a CHART.eps holding the
// lines: \input{CHART.tex} in a document (the labels are UTF-8, with Greek
// letters: lualatex or xelatex).
enum class PictureFormat { kPng, kSvg, kPdf, kTex };
std::string ToString(PictureFormat format);  // "png", "svg", "pdf", "tex"
bool FromString(const std::string& name, PictureFormat* format);

// The one figure size of every format: width x height pixels for PNG, SVG
// user units, and width/100 x height/100 inches for PDF and LaTeX, all with
// the 12 pt DejaVu Sans font (LaTeX: the document's font). The gnuplot command.
std::string GnuplotTerminal(PictureFormat format, int width, int height);
// The files one chart writes in a format: "NAME.png"; for kTex NAME.tex and NAME.eps.
std::vector<std::string> PictureFiles(const std::string& name, PictureFormat format);

// What `platebif plot` draws, and how.
struct PlotOptions {
  PlotLoad load = PlotLoad::kDimensionless;
  // Also the Campbell chart of a rotation scene: f_i [Hz] against Omega [rpm]
  // (physical plate) or varpi_i against gamma = sqrt(gamma^2) (dimensionless),
  // with the excitation lines f = n Omega / (2 pi), n = 1, 2.
  bool campbell = false;
  // Picture files per chart; non-empty, no format twice.
  std::vector<PictureFormat> formats = {PictureFormat::kPng, PictureFormat::kSvg};
  // varpi_1..varpi_k drawn in the frequency diagram and the Campbell chart.
  // 0: min(kDefaultFrequencies, what the branch files hold); otherwise
  // 1 <= k <= DiagramFiles::frequency_count.
  static constexpr int kDefaultFrequencies = 3;
  int frequency_count = 0;
  int width = 1000;  // picture size [px] (PNG), SVG user units, 1/100 in (PDF, LaTeX); 200 <= width <= 10000
  int height = 700;  // 200 <= height <= 10000
  // Messages name the field, the value and the rule
  // ("PlotOptions::width = 10. Violated: 200 <= width <= 10000").
  bool IsValid(std::string* error) const;
};

// The gnuplot script (plot.gp) of a diagram's pictures. It reads only the
// branch CSVs of the diagram's own directory (by plain file name, so it runs
// from that directory: `gnuplot plot.gp`), and writes into that directory
//   bifurcation.<format>  load against tip deflection W/h, every branch,
//                         stable runs solid, unstable dashed, special points
//                         marked and labelled with their type and load;
//   frequencies.<format>  varpi_1..k against the load along every branch
//                         (a verified mirror image is drawn once, with its
//                         source: its frequencies are the same), one curve
//                         per mode track (output/mode_tracking.h), titled
//                         with the branch and the mode's character;
//   frequencies_squared.<format>  varpi_i |varpi_i| = mu_i against the load: the
//                         straight line through zero at a simple critical load;
//   campbell.<format>     with PlotOptions::campbell (rotation only), ranged
//                         to the modes the excitation lines n x Omega (n = 1,
//                         2, labelled) can meet; their crossings are marked
//                         and listed in the table campbell_crossings.csv.
// With --load physical the frequencies are f in Hz (columns hz_k).
// Special-point positions and labels come from summary.json and are written
// into the script as numbers. If the gnuplot variable output_prefix is
// defined (gnuplot -e "output_prefix='dir/'"), picture names are prefixed
// with it (platebif plot writes them through a staging directory).
struct PlotScript {
  std::string text;
  // Tables platebif plot writes beside the pictures: (file name, CSV text).
  std::vector<std::pair<std::string, std::string>> tables;
  std::vector<std::string> inputs;   // data files read, relative to the directory
  std::vector<std::string> outputs;  // pictures written, relative to the directory
};

// A resonance of the Campbell chart: where mode `mode` of branch `branch`
// meets the excitation line n x Omega (f = n Omega / (2 pi); dimensionless
// varpi = n gamma, docs/model.md 3), bracketed by two computed points of the
// branch (campbell_crossings.csv).
struct CampbellCrossing {
  static constexpr int kOrders = 2;  // excitation lines n = 1..kOrders
  std::string branch;                // "primary"
  std::string mode;                  // the mode track's label, "1st bending (sym)"
  int order = 0;                     // n
  // The bracket: gamma = sqrt(gamma^2) at the two points, and k of varpi_k
  // the track follows there (equal unless two modes cross in between).
  double gamma_low = 0.0, gamma_high = 0.0;
  int mode_low = 0, mode_high = 0;
  double varpi_low = 0.0;      // varpi_k of the file at the low end (a rebuilt model must reproduce it)
  bool trivial_state = false;  // on the unbuckled branch W = 0 (the primary)
  bool first_buckled = false;  // on a buckled half of the first pitchfork (bif1+, bif1-)
  // On a buckled half of any pitchfork of the primary (bifN+, bifN-): its
  // critical load, the branch's first row; NaN on the primary and on deeper
  // branches (bif3+.5+, from a pitchfork of a buckled branch).
  double pitchfork_load = std::numeric_limits<double>::quiet_NaN();
  // Re-solved by a CampbellLocator to its tolerance. Otherwise x and y are
  // the linear interpolation between the bracket's points (error second
  // order in the step), good for the chart's marker only: the CSV prints no
  // number for it, and says why (why_not_located).
  bool located = false;
  std::string why_not_located;  // fixed text: "a branch from a pitchfork of a buckled branch is not re-solved", ...
  double gamma = 0.0;           // the crossing
  double x = 0.0;               // Omega [rpm] (physical plate) or gamma
  double y = 0.0;               // f [Hz] or varpi: n Omega / (2 pi), n gamma
};

// Re-solves a crossing of the trivial state or of a buckled half of one of its pitchforks inside its bracket (the model
// lives above this layer: studies/campbell_crossing.h); true and *gamma on
// success; false: the crossing is not located (the CSV prints no number for it).
using CampbellLocator = std::function<bool(const CampbellCrossing& bracket, double* gamma)>;

// `text` as a gnuplot single-quoted string literal, safe in any script
// position: a quote is doubled (gnuplot's only escape there), and every
// control character (newline, carriage return, tab, ...), backquote and
// backslash becomes '?', so the literal cannot end its line, continue it, or
// hold a command substitution even if it were pasted between double quotes.
std::string GnuplotString(const std::string& text);

// The symbol a picture shows for a parameter name of the files: "gamma2" ->
// "γ²", "Omega" -> "Ω", "lambda" -> "λ", "nu" -> "ν"; any other name as it is.
std::string PlotSymbol(const std::string& name);

// `text` for a '#' comment line of a script: GnuplotString's replacements
// without the quotes (a newline or a final backslash would end or continue
// the comment into a command).
std::string GnuplotCommentText(const std::string& text);

// Throws std::invalid_argument for options that are not IsValid() (a
// programmer error), and UsageError (io/usage_error.h) for a branch
// file name outside IsBranchFileName (output/diagram_files.h: gnuplot would
// run "< cmd") and for options that do not fit this diagram, naming the
// command-line option:
//   --load physical: the diagram in DIR has no physical plate (scene.physical_plate = false); use --load dimensionless
//   --campbell: the diagram in DIR is a translation scene; a Campbell chart needs a rotation scene
//   --frequencies 7: the branch files in DIR hold varpi_1..varpi_5; give 1 to 5 (trace with --modes.count 7 for more)
// `locate`, if given, re-solves each Campbell crossing of the trivial state.
PlotScript MakePlotScript(const DiagramFiles& files, const PlotOptions& options, const CampbellLocator& locate = {});

}  // namespace platebif

#endif  // PLATEBIF_OUTPUT_PLOT_SCRIPT_H_
