#include "output/plot_script.h"

#include "output/mode_tracking.h"
#include "problems/plate_observables.h"

#include "io/report_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "io/usage_error.h"

namespace platebif {
namespace {

// Okabe-Ito first, without its yellow, orange, sky blue and pink, then dark
// entries of Paul Tol's muted scheme and ColorBrewer: every colour has a
// contrast of at least 3.4:1 on white (WCAG 2.1's 3:1 for graphics); curve i
// takes entry i mod 12.
const char* const kBranchColors[] = {"#000000", "#0072b2", "#d55e00", "#009e73", "#aa4499", "#332288",
                                     "#8c510a", "#117733", "#882255", "#666666", "#c51b7d", "#01665e"};
constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kBranchColorCount = sizeof(kBranchColors) / sizeof(kBranchColors[0]);

std::string Quote(const std::string& text) { return GnuplotString(text); }

// Exact, for coordinates.
std::string Exact(double value) { return FormatForReport(value, 17); }

// Short, for labels.
std::string Short(double value) { return FormatForReport(value, 6); }

const char* const kSubscriptDigits[] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};

std::string Subscript(int number) {
  std::string text;
  for (const char digit : std::to_string(number)) text += kSubscriptDigits[digit - '0'];
  return text;
}

// "m/s^2" -> "m/s²": every text of the pictures is Unicode and marked
// noenhanced, so no gnuplot markup (_ ^ { } @ &) can garble a label taken
// from the files. (The terminals stay enhanced: only then does the SVG name
// each curve's group with its title.)
std::string PrettyUnit(std::string unit) {
  const std::pair<const char*, const char*> powers[] = {{"^2", "²"}, {"^3", "³"}, {"^4", "⁴"}};
  for (const auto& power : powers) {
    for (std::size_t at = unit.find(power.first); at != std::string::npos; at = unit.find(power.first)) {
      unit.replace(at, 2, power.second);
    }
  }
  return unit;
}

bool IsRotation(const DiagramFiles& files) { return files.scene_kind == "rotation"; }

// The load axis of the bifurcation and frequency diagrams.
struct LoadAxis {
  std::string column;  // CSV column
  std::string label;   // axis title
  std::string symbol;  // in special-point labels: "p", "A", ...
  std::string unit;    // "" or " m/s²"
  double Of(const DiagramFiles::SpecialPointEntry& point, bool physical) const {
    return physical ? point.physical : point.lambda;
  }
};

LoadAxis MakeLoadAxis(const DiagramFiles& files, PlotLoad load) {
  LoadAxis axis;
  if (load == PlotLoad::kPhysical) {
    axis.column = "physical";
    axis.symbol = PlotSymbol(files.physical_parameter);
    const std::string unit = PrettyUnit(files.physical_parameter_unit);
    axis.unit = unit.empty() ? "" : " " + unit;
    axis.label = files.scene_kind == "translation" ? "hub acceleration A [" + unit + "]"
                 : IsRotation(files)               ? "spin rate Ω [" + unit + "]"
                                                   : axis.symbol + " [" + unit + "]";
  } else {
    axis.column = "lambda";
    axis.symbol = PlotSymbol(files.parameter);
    axis.label = files.parameter == "p" ? "p = ρhAa³/D" : files.parameter == "gamma2" ? "γ² = ρhΩ²a⁴/D" : axis.symbol;
  }
  return axis;
}

std::string SceneCaption(const DiagramFiles& files) {
  std::string caption = files.scene_kind;
  if (std::isfinite(files.aspect_ratio)) caption += ", c = " + Short(files.aspect_ratio);
  if (std::isfinite(files.poisson_ratio)) caption += ", ν = " + Short(files.poisson_ratio);
  if (IsRotation(files) && std::isfinite(files.hub_radius_ratio)) caption += ", r = " + Short(files.hub_radius_ratio);
  if (!files.basis.empty() && files.nx > 0) {
    caption += "; " + files.basis + " basis " + std::to_string(files.nx) + " × " + std::to_string(files.ny);
  }
  if (!files.complete) caption += "; INCOMPLETE, see summary.json";
  return caption;
}

// "pitchfork, p = 7.83735 (A = 465.18 m/s²)": the axis' load first, the other in parentheses.
std::string PointCaption(const DiagramFiles& files, const DiagramFiles::SpecialPointEntry& point, const LoadAxis& axis,
                         const LoadAxis& other_axis, bool physical) {
  const double load = axis.Of(point, physical), other = other_axis.Of(point, !physical);
  std::string caption = point.type + ", " + axis.symbol + " = " + Short(load) + axis.unit;
  if (files.physical_plate && std::isfinite(other)) {
    caption += " (" + other_axis.symbol + " = " + Short(other) + other_axis.unit + ")";
  }
  if (!point.converged) caption += ", NOT CONVERGED";
  return caption;
}

std::string Color(int branch_index) { return "color_" + std::to_string(branch_index); }

// One curve of a branch split into its stable and unstable runs: the two
// plot elements that draw y against x, the title on the first one drawn.
void AppendRunsOf(const DiagramFiles::BranchFile& branch, const std::string& color, const std::string& x,
                  const std::string& y, const std::string& title, std::vector<std::string>* elements) {
  const int stable = branch.StableRows();
  const int unstable = static_cast<int>(branch.rows.size()) - stable;
  bool titled = title.empty();
  const auto element = [&](const char* run, const char* dash) {
    std::string text = "stability = -1, " + Quote(branch.file) + " using " + x + ":(" + run + "(" + y +
                       ")) with lines lw line_width lc rgb " + color + " dt " + dash + " ";
    text += titled ? std::string("notitle") : "title " + Quote(title) + " noenhanced";
    titled = true;
    elements->push_back(text);
  };
  if (stable > 0) element("on_stable_run", "stable_dash");
  if (unstable > 0) element("on_unstable_run", "unstable_dash");
}

// The same for one column of the branch file.
void AppendRuns(const DiagramFiles::BranchFile& branch, int branch_index, const std::string& x,
                const std::string& y_column, const std::string& title, std::vector<std::string>* elements) {
  AppendRunsOf(branch, Color(branch_index), x, "column(" + Quote(y_column) + ")", title, elements);
}

std::string PlotCommand(const std::vector<std::string>& elements) {
  std::string text = "  plot \\\n";
  for (std::size_t i = 0; i < elements.size(); ++i) {
    text += "    " + elements[i] + (i + 1 < elements.size() ? ", \\\n" : "\n");
  }
  return text;
}

// The key's style entries: only the styles some branch has (a diagram that
// stays stable throughout names no unstable style).
std::vector<std::string> StabilityKey(const DiagramFiles& files) {
  int stable = 0, rows = 0;
  for (const DiagramFiles::BranchFile& branch : files.branches) {
    stable += branch.StableRows();
    rows += static_cast<int>(branch.rows.size());
  }
  std::vector<std::string> key;
  if (stable > 0)
    key.push_back("keyentry with lines lw line_width lc rgb 'gray40' dt stable_dash title 'stable' noenhanced");
  if (stable < rows) {
    key.push_back("keyentry with lines lw line_width lc rgb 'gray40' dt unstable_dash title 'unstable' noenhanced");
  }
  return key;
}

// Opens one chart: the loop over formats and what every chart shares.
std::string BeginChart(const std::string& name, const std::string& title) {
  return "do for [format in formats] {\n"
         "  reset\n"
         "  eval common_settings\n"
         "  eval value(format.'_terminal')\n"
         "  set output output_prefix." +
         Quote(name + ".") +
         ".format\n"
         "  set title " +
         Quote(title) + " noenhanced\n";
}

std::string EndChart() { return "  set output\n}\n\n"; }

// A special load in the frequency charts: where the vertical line goes, and
// its label alone ("full") or within a cluster of nearby loads ("type" and "value").
struct LoadMarker {
  double x = 0.0;
  std::string type;   // "pitchfork"
  std::string value;  // "p = 7.83735"
  std::string full;   // "pitchfork, p = 7.83735 (A = 465.18 m/s²)"
};

// The smallest and largest finite value of `of(branch, row)` over every row.
template <typename ValueOf>
std::pair<double, double> DataRange(const DiagramFiles& files, const ValueOf& of) {
  double low = HUGE_VAL, high = -HUGE_VAL;
  for (const DiagramFiles::BranchFile& branch : files.branches) {
    for (int row = 0; row < static_cast<int>(branch.rows.size()); ++row) {
      const double value = of(branch, row);
      if (!std::isfinite(value)) continue;
      low = std::min(low, value);
      high = std::max(high, value);
    }
  }
  if (low > high) return {0.0, 1.0};
  if (high - low < 1e-300) return {low - 1.0, high + 1.0};
  return {low, high};
}

// A dotted vertical line at each distinct special load, and one key entry
// per cluster of loads closer than 3% of the axis (one caption for lines that
// cannot be told apart).
std::string SpecialLoadMarkers(std::vector<LoadMarker> markers, std::pair<double, double> range,
                               std::vector<std::string>* key) {
  markers.erase(
      std::remove_if(markers.begin(), markers.end(), [](const LoadMarker& marker) { return !std::isfinite(marker.x); }),
      markers.end());
  std::sort(markers.begin(), markers.end(), [](const LoadMarker& a, const LoadMarker& b) { return a.x < b.x; });
  // A mirrored branch repeats its source's special points: one line each.
  markers.erase(std::unique(markers.begin(), markers.end(),
                            [](const LoadMarker& a, const LoadMarker& b) {
                              return a.type == b.type && Short(a.x) == Short(b.x);
                            }),
                markers.end());
  const double near = 0.03 * (range.second - range.first);
  std::string text;
  for (std::size_t first = 0; first < markers.size();) {
    std::size_t end = first + 1;
    while (end < markers.size() && markers[end].x - markers[first].x <= near) ++end;
    std::string caption = markers[first].full;
    if (end - first > 1) {
      bool same_type = true;
      for (std::size_t i = first; i < end; ++i) same_type = same_type && markers[i].type == markers[first].type;
      caption = same_type ? markers[first].type + "s: " : "";
      for (std::size_t i = first; i < end; ++i) {
        if (i > first) caption += same_type ? ", " : "; ";
        caption += same_type ? markers[i].value : markers[i].type + ", " + markers[i].value;
      }
    }
    for (std::size_t i = first; i < end; ++i) {
      text += "  set arrow from " + Exact(markers[i].x) + ", graph 0 to " + Exact(markers[i].x) +
              ", graph 1 nohead dt 3 lw 1.5 lc rgb 'gray40' back\n";
    }
    // The caption goes into the key, never over the curves.
    key->push_back("keyentry with lines dt 3 lw 1.5 lc rgb 'gray40' title " + Quote(caption) + " noenhanced");
    first = end;
  }
  return text;
}

std::string TrackArray(int branch_index, int track) {
  return "track_" + std::to_string(branch_index) + "_" + std::to_string(track);
}

// The mode tracks of every drawn branch (output/mode_tracking.h) as gnuplot
// arrays, one entry per row: k of the column varpi_k (hz_k) the track is at
// that row, 0 where it is not drawn. Numbers only.
std::string TrackArrays(const DiagramFiles& files, const std::vector<std::vector<ModeTrack>>& tracks) {
  std::string text =
      "# Mode tracks: a curve follows one mode by its parity and its order within the\n"
      "# parity (modes of opposite parity cross, modes of one parity repel), so two\n"
      "# modes that cross keep their curves. Entry i: the k of varpi_k at row i, 0: none.\n"
      "track_value(k, prefix) = k > 0 ? column(sprintf(prefix.'%d', k)) : NaN\n";
  for (std::size_t b = 0; b < tracks.size(); ++b) {
    if (files.branches[b].mirrored) continue;
    for (std::size_t t = 0; t < tracks[b].size(); ++t) {
      const std::vector<int>& index = tracks[b][t].index;
      text += "array " + TrackArray(static_cast<int>(b), static_cast<int>(t)) + "[" + std::to_string(index.size()) +
              "] = [";
      for (std::size_t row = 0; row < index.size(); ++row) text += (row ? "," : "") + std::to_string(index[row]);
      text += "]   # branch " + std::to_string(files.branches[b].id) + ": " + tracks[b][t].Label() + "\n";
    }
  }
  return text + "\n";
}

// The value of a track at the current row: column <prefix>k, NaN where k = 0.
std::string TrackValue(int branch_index, int track, const std::string& column_prefix) {
  return "track_value(" + TrackArray(branch_index, track) + "[int(column(0)) + 1], " + Quote(column_prefix) + ")";
}

// The lowest value of a track (HUGE_VAL if it has none).
double Lowest(const DiagramFiles::BranchFile& branch, const ModeTrack& track, const std::string& column_prefix) {
  double lowest = HUGE_VAL;
  for (std::size_t row = 0; row < track.index.size(); ++row) {
    if (track.index[row] <= 0) continue;
    const double value = branch.Value(static_cast<int>(row), column_prefix + std::to_string(track.index[row]));
    if (std::isfinite(value)) lowest = std::min(lowest, value);
  }
  return lowest;
}

// A segment of a mode's curve that ends at a branch point (type 1) of its
// branch where the mode's mu = varpi |varpi| vanishes (|mu| there <= 1e-6 of
// |mu| at the neighbouring row): K_T is singular there and mu is linear in the
// load beside it (a simple eigenvalue, smooth in lambda; exactly linear for
// the one-mode basis, docs/model.md 4), so varpi = ±sqrt|mu| has a square-root
// end with a vertical tangent that a chord between the rows misses. The
// frequency chart draws such a segment from that law instead: mu linear from
// the computed row to zero at the located load.
struct RootEnd {
  std::size_t branch = 0, track = 0;
  int row = 0;          // the computed row
  int root_row = 0;     // the branch point's row, its neighbour
  bool stable = false;  // the segment's style: that of its first row (the runs' rule)
  std::string block;    // the datablock of its samples
};
using RootEnds = std::vector<RootEnd>;

RootEnds RootEndsOf(const RootEnds& all, std::size_t branch, std::size_t track) {
  RootEnds ends;
  for (const RootEnd& end : all) {
    if (end.branch == branch && end.track == track) ends.push_back(end);
  }
  return ends;
}

// Every root end of the drawn tracks, numbered in order for their datablocks.
// `block_prefix` names them per chart ("$root_end_", "$campbell_root_end_").
RootEnds FindRootEnds(const DiagramFiles& files, const std::vector<std::vector<ModeTrack>>& tracks,
                      const std::string& column_prefix, const std::string& block_prefix) {
  RootEnds ends;
  for (std::size_t b = 0; b < files.branches.size(); ++b) {
    const DiagramFiles::BranchFile& branch = files.branches[b];
    if (branch.mirrored) continue;
    const int rows = static_cast<int>(branch.rows.size());
    for (std::size_t t = 0; t < tracks[b].size(); ++t) {
      const std::vector<int>& index = tracks[b][t].index;
      const auto mu = [&](int row) {
        const double v = branch.Value(row, column_prefix + std::to_string(index[row]));
        return v * std::abs(v);
      };
      for (int root = 0; root < rows; ++root) {
        if (branch.Value(root, "type") != 1.0 || index[root] <= 0 || !std::isfinite(mu(root))) continue;
        for (const int row : {root - 1, root + 1}) {
          if (row < 0 || row >= rows || index[row] <= 0 || !std::isfinite(mu(row))) continue;
          if (!(std::abs(mu(root)) <= 1e-6 * std::abs(mu(row)))) continue;
          RootEnd end;
          end.branch = b;
          end.track = t;
          end.row = row;
          end.root_row = root;
          end.stable = branch.Value(std::min(row, root), "stable") == 1.0;
          end.block = block_prefix + std::to_string(ends.size() + 1);
          ends.push_back(end);
        }
      }
    }
  }
  return ends;
}

// The samples of a root end as a datablock: tau from 0 (the computed row) to 1
// (the branch point), graded 1 - (1 - i/n)^2 toward the vertical tangent;
// mu = (1 - tau) mu_row, y = sign(mu) sqrt|mu| (varpi or Hz: both scale with
// sqrt(mu)); x linear in tau on a load axis linear in lambda, and x^2 linear on
// an axis proportional to the spin rate (Omega or gamma: Omega^2 is linear in
// gamma^2, docs/model.md 3). x_of gives a row's x on the chart.
std::string RootEndBlock(const DiagramFiles& files, const std::vector<std::vector<ModeTrack>>& tracks,
                         const RootEnd& end, const std::function<double(const DiagramFiles::BranchFile&, int)>& x_of,
                         const std::string& column_prefix, bool squared_x) {
  constexpr int kSamples = 40;
  const DiagramFiles::BranchFile& branch = files.branches[end.branch];
  const std::vector<int>& index = tracks[end.branch][end.track].index;
  const double v = branch.Value(end.row, column_prefix + std::to_string(index[end.row]));
  const double mu = v * std::abs(v);
  const double x0 = x_of(branch, end.row), x1 = x_of(branch, end.root_row);
  std::string text = end.block + " << EOD\nx,y\n";
  for (int i = 0; i <= kSamples; ++i) {
    const double tau = 1.0 - std::pow(1.0 - static_cast<double>(i) / kSamples, 2);
    const double x = squared_x ? std::sqrt(x0 * x0 + tau * (x1 * x1 - x0 * x0)) : x0 + tau * (x1 - x0);
    const double m = (1.0 - tau) * mu;
    text += Exact(x) + "," + Exact(std::copysign(std::sqrt(std::abs(m)), m)) + "\n";
  }
  return text + "EOD\n";
}

// One curve per mode track of every branch drawn (a verified mirror image is
// not: its frequencies are its source's). The colour and the key entry belong
// to the mode's character where its track starts ("1st bending (sym)"): the
// same mode on the primary and on a buckled branch shares both, the style
// tells the branches apart (stable solid, unstable dashed), and the key holds
// each character once.
void AppendTracks(const DiagramFiles& files, const std::vector<std::vector<ModeTrack>>& tracks, const std::string& x,
                  const std::string& column_prefix, std::vector<std::string>* elements,
                  const std::string& function = "", double top = HUGE_VAL, const RootEnds* root_ends = nullptr) {
  std::vector<std::string> characters;  // in the order of their first curve
  for (std::size_t b = 0; b < files.branches.size(); ++b) {
    const DiagramFiles::BranchFile& branch = files.branches[b];
    if (branch.mirrored) continue;
    for (std::size_t t = 0; t < tracks[b].size(); ++t) {
      if (Lowest(branch, tracks[b][t], column_prefix) > top) continue;  // wholly above the chart: not in its key
      const std::string character = tracks[b][t].Label();
      const std::size_t colour = std::find(characters.begin(), characters.end(), character) - characters.begin();
      const bool first = colour == characters.size();
      if (first) characters.push_back(character);
      std::string value = TrackValue(static_cast<int>(b), static_cast<int>(t), column_prefix);
      const std::string rgb = Quote(kBranchColors[colour % kBranchColorCount]);
      const std::vector<RootEnd> ends = root_ends ? RootEndsOf(*root_ends, b, t) : std::vector<RootEnd>();
      for (const RootEnd& end : ends)
        value = "(int(column(0)) == " + std::to_string(end.root_row) + " ? NaN : " + value + ")";
      AppendRunsOf(branch, rgb, x, function.empty() ? value : function + "(" + value + ")", first ? character : "",
                   elements);
      for (const RootEnd& end : ends) {
        elements->push_back(end.block + " using 1:2 with lines lw line_width lc rgb " + rgb + " dt " +
                            (end.stable ? "stable_dash" : "unstable_dash") + " notitle");
      }
    }
  }
}

// Whether any of the columns <prefix>1..k is negative in a drawn row (an
// unstable direction): only then do the axis titles explain negative values.
bool AnyNegative(const DiagramFiles& files, const std::string& column_prefix, int k) {
  for (const DiagramFiles::BranchFile& branch : files.branches) {
    for (int row = 0; row < static_cast<int>(branch.rows.size()); ++row) {
      for (int i = 1; i <= k; ++i) {
        if (branch.Value(row, column_prefix + std::to_string(i)) < 0.0) return true;
      }
    }
  }
  return false;
}

// The frequency axis: dimensionless varpi (docs/model.md 3) or, on a physical
// load axis, f in Hz, so both axes are in one system of units.
struct FrequencyAxis {
  std::string column_prefix;  // "varpi_" or "hz_"
  std::string symbol;         // "ϖ" or "f"
  std::string label;          // axis title
  std::string squared_label;  // axis title of the squared chart
};

FrequencyAxis MakeFrequencyAxis(const DiagramFiles& files, bool physical, int k) {
  FrequencyAxis axis;
  axis.column_prefix = physical ? "hz_" : "varpi_";
  axis.symbol = physical ? "f" : "ϖ";
  const bool negative = AnyNegative(files, axis.column_prefix, k);
  axis.label = physical ? "natural frequency f [Hz]" : "ϖ = ωa²√(ρh/D)";
  axis.squared_label = physical ? "f·|f| [Hz²]" : "ϖ·|ϖ| = μ";
  if (negative) {
    axis.label +=
        physical ? "   (negative: −√|μ|, an unstable direction)" : "   (negative: −√|μ| of an unstable direction)";
    axis.squared_label += "   (negative: an unstable direction)";
  }
  return axis;
}

// Mode labels varpi_1.. at the first point of the primary branch.
std::string ModeLabels(const DiagramFiles::BranchFile& primary, const std::string& x_column, bool x_in_rpm,
                       bool x_is_sqrt, const std::string& prefix, const std::string& column_prefix, int k) {
  std::string text;
  double x = primary.Value(0, x_column);
  if (x_in_rpm) x *= 30.0 / kPi;
  if (x_is_sqrt) x = std::sqrt(std::max(x, 0.0));
  for (int i = 1; i <= k; ++i) {
    const double y = primary.Value(0, column_prefix + std::to_string(i));
    if (!std::isfinite(x) || !std::isfinite(y)) continue;
    text += "  set label " + Quote(prefix + Subscript(i)) + " at " + Exact(x) + ", " + Exact(y) +
            " offset char 0.6, 0.7 front noenhanced\n";
  }
  return text;
}

void CheckFits(const DiagramFiles& files, const PlotOptions& options, int* frequency_count) {
  if (options.load == PlotLoad::kPhysical && !files.physical_plate) {
    throw UsageError("--load physical: the diagram in " + files.directory +
                     " has no physical plate (scene.physical_plate = false); use --load dimensionless, or trace "
                     "a scene with plate.a, b, h, E and rho");
  }
  if (options.campbell && !IsRotation(files)) {
    throw UsageError("--campbell: the diagram in " + files.directory + " is a " + files.scene_kind +
                     " scene; a Campbell chart needs a rotation scene");
  }
  if (files.frequency_count < 1) {
    throw UsageError(files.directory + ": the branch files hold no varpi_1 column; nothing for the frequency diagram");
  }
  if (options.frequency_count > files.frequency_count) {
    const std::string k = std::to_string(options.frequency_count);
    const std::string available = std::to_string(files.frequency_count);
    throw UsageError("--frequencies " + k + ": the branch files in " + files.directory + " hold varpi_1..varpi_" +
                     available + "; give 1 to " + available + " (trace with --modes.count " + k + " for more)");
  }
  *frequency_count = options.frequency_count > 0 ? options.frequency_count
                                                 : std::min(PlotOptions::kDefaultFrequencies, files.frequency_count);
}

std::string Header(const DiagramFiles& files, const PlotOptions& options, int k) {
  std::ostringstream out;
  std::string formats;
  for (const PictureFormat format : options.formats) formats += (formats.empty() ? "" : " ") + ToString(format);
  out << "# plot.gp: the pictures of a platebif diagram, written by `platebif plot`.\n"
      << "# Reads only this directory's branch files; restyle freely, then run it\n"
      << "# from this directory:  gnuplot plot.gp   (platebif plot overwrites it).\n"
      << "#\n"
      << "# Scene: " << GnuplotCommentText(SceneCaption(files)) << ".\n"
      << "# Load axis: " << ToString(options.load) << "; frequencies drawn: varpi_1..varpi_" << k << ".\n"
      << "\n"
      << "# platebif plot stages the pictures in a subdirectory; standalone, they go here.\n"
      << "if (!exists('output_prefix')) output_prefix = ''\n"
      << "formats = " << Quote(formats) << "   # any of: png svg pdf tex\n"
      << "\n"
      << "# ---- Style ----\n"
      << "# One figure size and font for every format (png: pixels; pdf, tex: 1/100 in).\n";
  for (const PictureFormat format :
       {PictureFormat::kPng, PictureFormat::kSvg, PictureFormat::kPdf, PictureFormat::kTex}) {
    out << ToString(format) << "_terminal = " << Quote(GnuplotTerminal(format, options.width, options.height)) << "\n";
  }
  out << "common_settings = 'set encoding utf8; set datafile separator \",\"; set datafile columnheaders; "
         "set grid lc rgb \"gray85\"; set key tmargin center horizontal box; set style textbox opaque noborder; set "
         "zeroaxis lt 0'\n"
      << "line_width = 2\n"
      << "stable_dash = 1     # solid\n"
      << "unstable_dash = 2   # dashed\n";
  for (std::size_t b = 0; b < files.branches.size(); ++b) {
    out << Color(static_cast<int>(b)) << " = " << Quote(kBranchColors[b % kBranchColorCount]) << "   # branch "
        << files.branches[b].id << " " << GnuplotCommentText(files.branches[b].label) << "\n";
  }
  out << "\n"
      << "# ---- Stability runs ----\n"
      << "# A row belongs to the stable run if it or the row before it is stable (and\n"
      << "# likewise for the unstable run): the segment from one point to the next takes\n"
      << "# the style of the first, so solid and dashed runs meet without a gap. Rows\n"
      << "# outside a run become NaN, which breaks the line. `stability = -1` before each\n"
      << "# curve resets the memory of the row before.\n"
      << "on_stable_run(y) = (stability_before = stability, stability = column('stable'), "
         "(stability_before == 1 || stability == 1) ? y : NaN)\n"
      << "on_unstable_run(y) = (stability_before = stability, stability = column('stable'), "
         "(stability_before == 0 || stability == 0) ? y : NaN)\n"
      << "rpm(omega) = omega * 30 / pi   # rad/s -> revolutions per minute\n"
      << "signed_square(v) = v * abs(v)   # varpi -> mu = varpi |varpi| (negative: unstable)\n"
      << "\n";
  return out.str();
}

// The datablock of the i-th special point, and its marker: filled circle,
// square, triangles up and down, diamond, pentagon, then their open forms.
std::string SpecialPointBlock(int i) { return "$special_point_" + std::to_string(i + 1); }
int SpecialPointType(int i) {
  const int types[] = {7, 5, 9, 11, 13, 15, 6, 4, 8, 10, 12, 14};
  return types[i % 12];
}

std::string BifurcationChart(const DiagramFiles& files, const PlotOptions& options) {
  const LoadAxis axis = MakeLoadAxis(files, options.load);
  const bool physical = options.load == PlotLoad::kPhysical;
  const LoadAxis other_axis = MakeLoadAxis(files, physical ? PlotLoad::kDimensionless : PlotLoad::kPhysical);
  std::string text = "# ---- 1. Bifurcation diagram: load against tip deflection ----\n";
  std::string data;  // the special points, as datablocks before the chart
  // A diagram without a special point is the unbuckled state alone (a lone
  // vertical line at W = 0): the title says so, not only the picture.
  text += BeginChart("bifurcation", "Bifurcation diagram: " + SceneCaption(files) +
                                        (files.special_points.empty() ? "; no special point in the traced range" : ""));
  text += "  set xlabel '" + ObservableLabel(files.observable_column) + "' noenhanced\n";
  text += "  set ylabel " + Quote(axis.label) + " noenhanced\n";
  // A load axis that starts at a zero load starts at zero: a margin below it
  // would show negative loads no branch reaches.
  const auto loads =
      DataRange(files, [&](const DiagramFiles::BranchFile& branch, int row) { return branch.Value(row, axis.column); });
  if (loads.first >= 0.0) {
    text += "  set offsets graph 0.05, graph 0.05, graph 0.04, 0\n  set yrange [0:*]\n";
  } else {
    text += "  set offsets graph 0.05, graph 0.05, graph 0.04, graph 0.02\n";
  }
  // A diagram of the unbuckled state alone (e.g. external rotation, R > 0,
  // docs/model.md 2) has W = 0 on every row: an axis of width zero, which
  // gnuplot cannot autoscale ("empty x range"). It gets a unit range around it.
  double largest_deflection = 0.0;
  for (const DiagramFiles::BranchFile& branch : files.branches) {
    for (int row = 0; row < static_cast<int>(branch.rows.size()); ++row) {
      const double value = std::abs(branch.Value(row, files.observable_column));
      if (std::isfinite(value)) largest_deflection = std::max(largest_deflection, value);
    }
  }
  if (largest_deflection < 1e-9) text += "  set xrange [-1:1]\n";
  std::vector<std::string> elements = StabilityKey(files);
  for (std::size_t b = 0; b < files.branches.size(); ++b) {
    const DiagramFiles::BranchFile& branch = files.branches[b];
    AppendRuns(branch, static_cast<int>(b), "(column(" + Quote(files.observable_column) + "))", axis.column,
               branch.label, &elements);
  }
  // Each special point a marker of its own, drawn over the curves and named
  // in the key with its type and load: no text inside the plot can cover a curve.
  // In the key by increasing load.
  std::vector<DiagramFiles::SpecialPointEntry> points = files.special_points;
  const auto key = [&](const DiagramFiles::SpecialPointEntry& point) {
    const double load = axis.Of(point, physical);
    return std::isfinite(load) ? load : HUGE_VAL;  // NaN would break the ordering
  };
  std::stable_sort(points.begin(), points.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
  int marker = 0;
  for (const DiagramFiles::SpecialPointEntry& point : points) {
    const double load = axis.Of(point, physical);
    if (!std::isfinite(load) || !std::isfinite(point.observable)) continue;
    const std::string name = SpecialPointBlock(marker);
    data += name + " << EOD\nx,y\n" + Exact(point.observable) + "," + Exact(load) + "\nEOD\n";
    elements.push_back(name + " using 1:2 with points pt " + std::to_string(SpecialPointType(marker)) +
                       " ps 1.6 lw 1.5 lc rgb 'black' title " +
                       Quote(PointCaption(files, point, axis, other_axis, physical)) + " noenhanced");
    ++marker;
  }
  text += PlotCommand(elements);
  if (!data.empty()) data = "# Special points, written in as numbers: one marker each.\n" + data;
  return data + text + EndChart();
}

// The frequency diagram (squared = false) or varpi_i |varpi_i| = mu_i against the
// load (squared = true): near a simple critical point mu_1 is linear in the
// load, so the straight line through zero reads off the critical load.
std::string FrequencyChart(const DiagramFiles& files, const PlotOptions& options, int k,
                           const std::vector<std::vector<ModeTrack>>& tracks, bool squared) {
  const LoadAxis axis = MakeLoadAxis(files, options.load);
  const bool physical = options.load == PlotLoad::kPhysical;
  const LoadAxis other_axis = MakeLoadAxis(files, physical ? PlotLoad::kDimensionless : PlotLoad::kPhysical);
  const FrequencyAxis frequency = MakeFrequencyAxis(files, physical, k);
  std::string text =
      squared ? "# ---- 3. Squared frequencies: mu_1..mu_" + std::to_string(k) + " against the load ----\n"
              : "# ---- 2. Frequency diagram: varpi_1..varpi_" + std::to_string(k) + " against the load ----\n";
  text += BeginChart(squared ? "frequencies_squared" : "frequencies",
                     (squared ? "Squared natural frequencies: " : "Natural frequencies: ") + SceneCaption(files));
  text += "  set xlabel " + Quote(axis.label) + " noenhanced\n";
  text += "  set ylabel " + Quote(squared ? frequency.squared_label : frequency.label) + " noenhanced\n";
  text += "  set offsets 0, 0, graph 0.05, graph 0.02\n";
  std::vector<LoadMarker> markers;
  for (const DiagramFiles::SpecialPointEntry& point : files.special_points) {
    const double x = axis.Of(point, physical);
    markers.push_back({x, point.type, axis.symbol + " = " + Short(x) + axis.unit,
                       PointCaption(files, point, axis, other_axis, physical)});
  }
  std::vector<std::string> elements = StabilityKey(files);
  text += SpecialLoadMarkers(
      markers,
      DataRange(files, [&](const DiagramFiles::BranchFile& branch, int row) { return branch.Value(row, axis.column); }),
      &elements);
  if (!squared)
    text += ModeLabels(files.branches.front(), axis.column, false, false, frequency.symbol, frequency.column_prefix, k);
  // The squared chart is where the critical load is read off mu_1's straight
  // line: ranged to mu_1 (10 % above, 5 % below), so the higher modes leave it
  // at the top (and its key when wholly above) instead of squashing that line.
  double top = HUGE_VAL;
  if (squared) {
    const auto first = DataRange(files, [&](const DiagramFiles::BranchFile& branch, int row) {
      const double v = branch.Value(row, frequency.column_prefix + "1");
      return v * std::abs(v);
    });
    const double span = std::max(first.second - first.first, 1e-300);
    top = first.second + 0.1 * span;
    text += "  set yrange [" + Exact(first.first - 0.05 * span) + ":" + Exact(top) + "]\n";
    top = std::copysign(std::sqrt(std::abs(top)), top);  // in varpi: v |v| is increasing
  }
  // The frequency chart draws square-root ends from their law; the squared
  // chart needs none (mu is linear there: the chord is the law).
  const RootEnds ends = squared ? RootEnds() : FindRootEnds(files, tracks, frequency.column_prefix, "$root_end_");
  std::string data;
  const auto x_of = [&](const DiagramFiles::BranchFile& branch, int row) { return branch.Value(row, axis.column); };
  for (const RootEnd& end : ends) {
    data += RootEndBlock(files, tracks, end, x_of, frequency.column_prefix, physical && IsRotation(files));
  }
  if (!data.empty()) data = "# Square-root ends of the frequency curves at branch points, as numbers.\n" + data;
  AppendTracks(files, tracks, "(column(" + Quote(axis.column) + "))", frequency.column_prefix, &elements,
               squared ? "signed_square" : "", top, &ends);
  text += PlotCommand(elements);
  return data + text + EndChart();
}

// The Campbell chart's axes: x is Omega in rpm (physical plate) or gamma =
// sqrt(gamma^2); y is f in Hz or varpi; an excitation line n x Omega is
// y = n * slope * x (f = n Omega / (2 pi) with Omega in rpm: slope 1/60;
// varpi = n gamma: slope 1, docs/model.md 3).
struct CampbellAxes {
  bool physical = false;
  std::string column_prefix;  // "hz_" or "varpi_"
  double slope = 1.0;
  double X(const DiagramFiles::BranchFile& branch, int row) const {
    const double lambda = branch.Value(row, physical ? "physical" : "lambda");
    return physical ? lambda * 30.0 / kPi : (lambda >= 0.0 ? std::sqrt(lambda) : kNaN);
  }
};

CampbellAxes MakeCampbellAxes(const DiagramFiles& files) {
  CampbellAxes axes;
  axes.physical = files.physical_plate;
  axes.column_prefix = axes.physical ? "hz_" : "varpi_";
  axes.slope = axes.physical ? 1.0 / 60.0 : 1.0;
  return axes;
}

// The chart's x per unit of gamma (rpm per gamma on a physical plate), from
// the branch's own rows: Omega = gamma sqrt(D / (rho h a^4)) (docs/model.md 3).
double ChartXPerGamma(const DiagramFiles::BranchFile& branch, const CampbellAxes& axes) {
  if (!axes.physical) return 1.0;
  for (int row = static_cast<int>(branch.rows.size()) - 1; row >= 0; --row) {
    const double lambda = branch.Value(row, "lambda"), rpm = axes.X(branch, row);
    if (lambda > 0.0 && std::isfinite(rpm)) return rpm / std::sqrt(lambda);
  }
  return kNaN;
}

// Whether a branch label is a half of a pitchfork of the primary: "bif" N
// and a sign (continuation/branch_file_name.h; deeper ones hold a '.').
bool LeavesThePrimary(const std::string& label) {
  if (label.size() < 5 || label.compare(0, 3, "bif") != 0 || (label.back() != '+' && label.back() != '-')) return false;
  return std::all_of(label.begin() + 3, label.end() - 1, [](char c) { return c >= '0' && c <= '9'; });
}

// Where a mode track meets an excitation line n x Omega: bracketed by each
// sign change of y - n slope x between two computed points; located by
// `locate` on the primary and on the halves of its pitchforks, or else
// not located (the chart marks the linear interpolation of that difference,
// error second order in the step; the CSV prints no number for it).
std::vector<CampbellCrossing> FindCrossings(const DiagramFiles& files,
                                            const std::vector<std::vector<ModeTrack>>& tracks, const CampbellAxes& axes,
                                            const CampbellLocator& locate) {
  std::vector<CampbellCrossing> crossings;
  for (std::size_t b = 0; b < files.branches.size(); ++b) {
    const DiagramFiles::BranchFile& branch = files.branches[b];
    if (branch.mirrored) continue;
    const double per_gamma = ChartXPerGamma(branch, axes);
    for (const ModeTrack& track : tracks[b]) {
      for (int n = 1; n <= CampbellCrossing::kOrders; ++n) {
        const auto gap = [&](int row, double* x) {
          const int k = track.index[row];
          *x = axes.X(branch, row);
          return k > 0 ? branch.Value(row, axes.column_prefix + std::to_string(k)) - n * axes.slope * *x : kNaN;
        };
        for (int row = 0; row + 1 < static_cast<int>(track.index.size()); ++row) {
          double x0 = 0.0, x1 = 0.0;
          const double g0 = gap(row, &x0), g1 = gap(row + 1, &x1);
          if (!std::isfinite(g0) || !std::isfinite(g1) || !std::isfinite(x0) || !std::isfinite(x1)) continue;
          if (g0 == 0.0 || (g0 < 0.0) == (g1 < 0.0)) continue;
          CampbellCrossing crossing;
          crossing.branch = branch.label;
          crossing.mode = track.Label();
          crossing.order = n;
          crossing.gamma_low = x0 / per_gamma;
          crossing.gamma_high = x1 / per_gamma;
          crossing.mode_low = track.index[row];
          crossing.mode_high = track.index[row + 1];
          crossing.varpi_low = branch.Value(row, "varpi_" + std::to_string(track.index[row]));
          crossing.trivial_state = branch.label == "primary";
          crossing.first_buckled = branch.label == "bif1+" || branch.label == "bif1-";
          if (LeavesThePrimary(branch.label)) crossing.pitchfork_load = branch.Value(0, "lambda");
          crossing.x = x0 + (x1 - x0) * g0 / (g0 - g1);
          crossing.gamma = crossing.x / per_gamma;
          double gamma = 0.0;
          // Where two modes swap their order inside the bracket, the ordered
          // eigenvalue the re-solve follows is one mode at one end and the other
          // at the other: its root may be the other mode's crossing.
          const bool swapped = crossing.mode_low != crossing.mode_high;
          if ((crossing.trivial_state || std::isfinite(crossing.pitchfork_load)) && !swapped && locate &&
              std::isfinite(per_gamma) && locate(crossing, &gamma)) {
            crossing.located = true;
            crossing.gamma = gamma;
            crossing.x = gamma * per_gamma;
          } else {
            crossing.why_not_located =
                !(crossing.trivial_state || std::isfinite(crossing.pitchfork_load))
                    ? "a branch from a pitchfork of a buckled branch is not re-solved"
                : swapped ? "two modes swap their order inside its bracket: the re-solve would not follow this one"
                : !locate || !std::isfinite(per_gamma)
                    ? "no model rebuilt from summary.json to re-solve it"
                    : "the re-solve failed or the rebuilt model does not reproduce the branch file";
          }
          crossing.y = n * axes.slope * crossing.x;
          crossings.push_back(crossing);
        }
      }
    }
  }
  return crossings;
}

std::string CampbellChart(const DiagramFiles& files, int k, const std::vector<std::vector<ModeTrack>>& tracks,
                          const std::vector<CampbellCrossing>& crossings) {
  const CampbellAxes axes = MakeCampbellAxes(files);
  const bool physical = axes.physical;
  std::string text = "# ---- 4. Campbell chart: frequencies against the spin rate ----\n";
  text += BeginChart("campbell", "Campbell chart: " + SceneCaption(files));
  const bool negative = AnyNegative(files, axes.column_prefix, k);
  std::string x, prefix, order_line_slope, excitation;
  std::vector<LoadMarker> markers;
  if (physical) {
    text += "  set xlabel 'spin rate Ω [rpm]' noenhanced\n";
    text += std::string("  set ylabel 'natural frequency f [Hz]") +
            (negative ? "   (negative: −√|μ|, an unstable direction)" : "") + "' noenhanced\n";
    x = "(rpm(column('physical')))";
    prefix = "f";
    order_line_slope = " * x / 60";  // f = n Omega / (2 pi), Omega in rpm
    excitation = "Ω/2π";
    for (const DiagramFiles::SpecialPointEntry& point : files.special_points) {
      const double rpm = point.physical * 30.0 / kPi;
      markers.push_back({rpm, point.type, "Ω = " + Short(rpm) + " rpm",
                         point.type + ", Ω = " + Short(rpm) + " rpm (" + Short(point.physical) + " rad/s)"});
    }
  } else {
    text += "  set xlabel 'γ = Ωa²√(ρh/D)' noenhanced\n";
    text += std::string("  set ylabel 'ϖ = ωa²√(ρh/D)") +
            (negative ? "   (negative: −√|μ| of an unstable direction)" : "") + "' noenhanced\n";
    x = "(sqrt(column('lambda')))";
    prefix = "ϖ";
    order_line_slope = " * x";  // varpi = n gamma
    excitation = "γ";
    for (const DiagramFiles::SpecialPointEntry& point : files.special_points) {
      const double gamma = std::sqrt(point.lambda);
      markers.push_back({gamma, point.type, "γ = " + Short(gamma), point.type + ", γ = " + Short(gamma)});
    }
  }
  // The modes that matter: those the excitation lines can meet in the spin
  // range, i.e. up to the highest line (n = kOrders) at the largest speed, and
  // the lowest mode in full; higher modes leave the chart at its top.
  const auto x_range =
      DataRange(files, [&](const DiagramFiles::BranchFile& branch, int row) { return axes.X(branch, row); });
  const auto first_mode = DataRange(files, [&](const DiagramFiles::BranchFile& branch, int row) {
    return branch.Value(row, axes.column_prefix + "1");
  });
  const double x_max = x_range.second;
  const double top = 1.1 * std::max(first_mode.second, CampbellCrossing::kOrders * axes.slope * x_max);
  const double bottom = std::min(0.0, first_mode.first - 0.05 * top);
  text += "  set xrange [0:" + Exact(x_max) + "]\n";
  text += "  set yrange [" + Exact(bottom) + ":" + Exact(top) + "]\n";
  std::vector<std::string> elements = StabilityKey(files);
  text += SpecialLoadMarkers(markers, {0.0, x_max}, &elements);
  text += ModeLabels(files.branches.front(), physical ? "physical" : "lambda", physical, !physical, prefix,
                     axes.column_prefix, k);
  // Each excitation line labelled where it leaves the chart (its right end or the top).
  for (int n = 1; n <= CampbellCrossing::kOrders; ++n) {
    const double end_x = std::min(x_max, top / (n * axes.slope)), end_y = n * axes.slope * end_x;
    text += "  set label " + Quote(std::to_string(n) + " × " + excitation) + " at " + Exact(end_x) + ", " +
            Exact(end_y) + " right offset char -0.5, 0.6 tc rgb 'gray30' front noenhanced\n";
  }
  for (const CampbellCrossing& crossing : crossings) {
    text += "  set label '' at " + Exact(crossing.x) + ", " + Exact(crossing.y) +
            " point pt 6 ps 1.6 lw 2 lc rgb 'black' front\n";
  }
  if (!crossings.empty()) {
    elements.push_back(
        "keyentry with points pt 6 ps 1.6 lw 2 lc rgb 'black' title "
        "'resonance (campbell_crossings.csv)' noenhanced");
  }
  for (int n = 1; n <= CampbellCrossing::kOrders; ++n) {
    elements.push_back(std::to_string(n) + order_line_slope + " with lines lw 1 lc rgb 'gray50' dt 4 " +
                       (n == 1 ? "title 'excitation n × Ω (n = 1, 2)' noenhanced" : std::string("notitle")));
  }
  // Square-root ends at the pitchforks, as on the frequency chart: the chart's
  // x (rpm or gamma) is proportional to the spin rate, so x^2 is linear in
  // the load there.
  const RootEnds ends = FindRootEnds(files, tracks, axes.column_prefix, "$campbell_root_end_");
  std::string data;
  const auto x_of = [&axes](const DiagramFiles::BranchFile& branch, int row) { return axes.X(branch, row); };
  for (const RootEnd& end : ends) data += RootEndBlock(files, tracks, end, x_of, axes.column_prefix, true);
  if (!data.empty()) data = "# Square-root ends of the Campbell chart's curves at branch points, as numbers.\n" + data;
  AppendTracks(files, tracks, x, axes.column_prefix, &elements, "", top, &ends);
  text += PlotCommand(elements);
  return data + text + EndChart();
}

// The crossings as CSV: the branch and mode, n, the crossing's speed and
// frequency in the chart's units, and how it was found: "solved" (the
// eigenproblem re-solved at trial speeds to 1e-10 relative in gamma, 10
// digits), or "not located (why)" with empty number cells: a linear
// interpolation between the computed points has no digit to stand behind
// (its error, second order in the step, is not estimated).
std::string CrossingsCsv(const std::vector<CampbellCrossing>& crossings, bool physical) {
  std::string text = physical ? "branch,mode,n,omega_rpm,omega_rad_s,f_hz,gamma2,located\n"
                              : "branch,mode,n,gamma,gamma2,varpi,located\n";
  for (const CampbellCrossing& crossing : crossings) {
    const double second = physical ? crossing.x * kPi / 30.0 : crossing.x * crossing.x;
    const auto number = [&](double value) { return crossing.located ? FormatForReport(value, 10) : std::string(); };
    // A mode label may hold a comma ("symmetric (0, 2) (sym)"): quoted; it has no quote.
    text += crossing.branch + ",\"" + crossing.mode + "\"," + std::to_string(crossing.order) + "," +
            number(crossing.x) + "," + number(second) + "," + number(crossing.y);
    if (physical) text += "," + number(crossing.gamma * crossing.gamma);
    text += "," + (crossing.located ? std::string("solved") : "not located (" + crossing.why_not_located + ")") + "\n";
  }
  return text;
}

}  // namespace

std::string PlotSymbol(const std::string& name) {
  if (name == "gamma2") return "γ²";
  if (name == "Omega") return "Ω";
  if (name == "lambda") return "λ";
  if (name == "nu") return "ν";
  return name;
}

std::string GnuplotCommentText(const std::string& text) {
  std::string safe;
  for (const char c : text) {
    const unsigned char byte = static_cast<unsigned char>(c);
    safe += (byte < 0x20 || byte == 0x7f || c == '`' || c == '\\') ? '?' : c;
  }
  return safe;
}

std::string GnuplotString(const std::string& text) {
  std::string quoted = "'";
  for (const char c : GnuplotCommentText(text)) quoted += (c == '\'') ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

std::string ToString(PlotLoad load) { return load == PlotLoad::kPhysical ? "physical" : "dimensionless"; }

bool FromString(const std::string& name, PlotLoad* load) {
  if (name == "dimensionless") {
    *load = PlotLoad::kDimensionless;
  } else if (name == "physical") {
    *load = PlotLoad::kPhysical;
  } else {
    return false;
  }
  return true;
}

std::string ToString(PictureFormat format) {
  switch (format) {
    case PictureFormat::kSvg: return "svg";
    case PictureFormat::kPdf: return "pdf";
    case PictureFormat::kTex: return "tex";
    case PictureFormat::kPng: break;
  }
  return "png";
}

bool FromString(const std::string& name, PictureFormat* format) {
  for (const PictureFormat candidate :
       {PictureFormat::kPng, PictureFormat::kSvg, PictureFormat::kPdf, PictureFormat::kTex}) {
    if (name == ToString(candidate)) {
      *format = candidate;
      return true;
    }
  }
  return false;
}

std::string GnuplotTerminal(PictureFormat format, int width, int height) {
  const std::string pixels = std::to_string(width) + "," + std::to_string(height);
  char inches[64];
  std::snprintf(inches, sizeof(inches), "%.2fin,%.2fin", width / 100.0, height / 100.0);
  switch (format) {
    case PictureFormat::kSvg: return "set terminal svg size " + pixels + " dynamic enhanced font \"DejaVu Sans,12\"";
    case PictureFormat::kPdf:
      return std::string("set terminal pdfcairo size ") + inches + " enhanced font \"DejaVu Sans,12\"";
    case PictureFormat::kTex: return std::string("set terminal cairolatex eps size ") + inches + " color";
    case PictureFormat::kPng: break;
  }
  return "set terminal pngcairo size " + pixels + " enhanced font \"DejaVu Sans,12\"";
}

std::vector<std::string> PictureFiles(const std::string& name, PictureFormat format) {
  if (format == PictureFormat::kTex) return {name + ".tex", name + ".eps"};
  return {name + "." + ToString(format)};
}

bool PlotOptions::IsValid(std::string* error) const {
  const auto fail = [error](const std::string& message) {
    if (error) *error = "PlotOptions::" + message;
    return false;
  };
  if (formats.empty()) return fail("formats is empty. Violated: at least one format");
  for (std::size_t i = 0; i < formats.size(); ++i) {
    for (std::size_t j = i + 1; j < formats.size(); ++j) {
      if (formats[i] == formats[j])
        return fail("formats lists " + ToString(formats[i]) + " twice. Violated: each once");
    }
  }
  if (frequency_count < 0) {
    return fail("frequency_count = " + std::to_string(frequency_count) + ". Violated: frequency_count >= 0");
  }
  if (width < 200 || width > 10000) {
    return fail("width = " + std::to_string(width) + ". Violated: 200 <= width <= 10000");
  }
  if (height < 200 || height > 10000) {
    return fail("height = " + std::to_string(height) + ". Violated: 200 <= height <= 10000");
  }
  return true;
}

PlotScript MakePlotScript(const DiagramFiles& files, const PlotOptions& options, const CampbellLocator& locate) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument(error);
  if (files.branches.empty()) throw std::invalid_argument("MakePlotScript: a diagram without branches");
  for (const DiagramFiles::BranchFile& branch : files.branches) {
    if (!IsBranchFileName(branch.file)) {
      throw UsageError(files.directory + ": branch file '" + Printable(branch.file) +
                       "' is not a branch file name (branch_ID_LABEL.csv)");
    }
  }
  int k = 0;
  CheckFits(files, options, &k);
  PlotScript script;
  std::vector<std::vector<ModeTrack>> tracks;
  for (const DiagramFiles::BranchFile& branch : files.branches) tracks.push_back(TrackModes(branch, k));
  script.text = Header(files, options, k) + BifurcationChart(files, options) + TrackArrays(files, tracks) +
                FrequencyChart(files, options, k, tracks, false) + FrequencyChart(files, options, k, tracks, true);
  std::vector<std::string> charts = {"bifurcation", "frequencies", "frequencies_squared"};
  if (options.campbell) {
    const std::vector<CampbellCrossing> crossings = FindCrossings(files, tracks, MakeCampbellAxes(files), locate);
    script.text += CampbellChart(files, k, tracks, crossings);
    charts.push_back("campbell");
    script.tables.emplace_back("campbell_crossings.csv", CrossingsCsv(crossings, files.physical_plate));
  }
  for (const DiagramFiles::BranchFile& branch : files.branches) script.inputs.push_back(branch.file);
  for (const std::string& chart : charts) {
    for (const PictureFormat format : options.formats) {
      for (const std::string& file : PictureFiles(chart, format)) script.outputs.push_back(file);
    }
  }
  return script;
}

}  // namespace platebif
