#include "output/locus_plot_script.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "continuation/eigenvalue_locus.h"
#include "io/json_reader.h"
#include "io/report_format.h"
#include "io/usage_error.h"
#include "output/diagram_files.h"

namespace platebif {
namespace fs = std::filesystem;

bool IsLocusDirectory(const std::string& directory) {
  return fs::is_regular_file(fs::path(directory) / "locus.csv") &&
         fs::is_regular_file(fs::path(directory) / "summary.json");
}

namespace {

// The smallest and largest positive critical load of locus.csv (columns 2,
// the Ritz value, and 7, the one-mode estimate); {0, 0} if there is none.
std::pair<double, double> PositiveLoadRange(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  double low = HUGE_VAL, high = 0.0;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string cell;
    for (int column = 1; std::getline(cells, cell, ','); ++column) {
      if (column != 2 && column != 7) continue;
      const double value = std::strtod(cell.c_str(), nullptr);
      if (!std::isfinite(value) || value <= 0.0) continue;
      low = std::min(low, value);
      high = std::max(high, value);
    }
  }
  return high > 0.0 ? std::make_pair(low, high) : std::make_pair(0.0, 0.0);
}

// Refuses a name outside the documented grammar (output/diagram_files.h):
// only such names reach the script.
void RequireName(const std::string& directory, const std::string& key, const std::string& value) {
  if (!IsPlainName(value)) {
    throw UsageError(directory + "/summary.json: " + key + " '" + Printable(value) +
                     "' is not a name (1 to 32 of A-Z a-z 0-9 _); was it written by platebif locus?");
  }
}

// The locus directory's summary.json, parsed and of a schema this reader takes.
JsonValue ReadLocusSummary(const std::string& directory) {
  std::ifstream in(fs::path(directory) / "summary.json");
  std::ostringstream text;
  text << in.rdbuf();
  JsonValue summary;
  std::string error;
  if (!ParseJson(text.str(), &summary, &error)) {
    throw UsageError(directory + "/summary.json: not readable JSON: " + error);
  }
  if (const std::string problem = SchemaProblem(summary); !problem.empty()) {
    throw UsageError(directory + "/summary.json: " + problem);
  }
  return summary;
}

// "; legendre basis 12 × 12" from the discretization block; empty without one.
std::string BasisCaption(const JsonValue& summary) {
  std::string basis;
  if (const JsonValue* discretization = summary.Find("discretization")) {
    const JsonValue* name = discretization->Find("basis");
    const JsonValue* nx = discretization->Find("nx");
    const JsonValue* ny = discretization->Find("ny");
    if (name && nx && ny && IsPlainName(name->AsString()) && nx->IsNumber() && ny->IsNumber()) {
      basis = "; " + name->AsString() + " basis " + std::to_string(static_cast<int>(nx->AsNumber(0.0))) + " × " +
              std::to_string(static_cast<int>(ny->AsNumber(0.0)));
    }
  }
  return basis;
}

// A dashed line at every event of the locus; returns the key entries that
// name them (each event's caption is a key entry, never text over the curves).
std::string WriteEventMarkers(const std::string& directory, const JsonValue& summary, const std::string& parameter,
                              std::ostream& gp) {
  const std::string parameter_symbol = PlotSymbol(parameter);
  int label = 0;
  std::string event_keys;
  if (const JsonValue* events = summary.Find("events")) {
    for (const JsonValue& event : events->Elements()) {
      const JsonValue* type = event.Find("type");
      const JsonValue* where = event.Find(parameter);
      if (!type || !where || !where->IsNumber()) continue;
      RequireName(directory, "events[].type", type->AsString());
      // Only the event types `platebif locus` writes (continuation/eigenvalue_locus.h).
      const std::string& type_name = type->AsString();
      if (type_name != ToString(LocusEventType::kModeInteraction) &&
          type_name != ToString(LocusEventType::kThreshold) &&
          type_name != ToString(LocusEventType::kKappaSignChange)) {
        throw UsageError(
            directory + "/summary.json: events[].type '" + type_name +
            "' is not one of mode_interaction, threshold, kappa_sign_change; was it written by platebif locus?");
      }
      const double x = where->AsNumber(0.0);
      if (!std::isfinite(x)) continue;
      ++label;
      gp << "set arrow " << label << " from first " << x << ", graph 0 to first " << x
         << ", graph 1 nohead dashtype 3 linecolor rgb '#666666'\n";
      event_keys += ", \\\n     keyentry with lines dashtype 3 linecolor rgb '#666666' title " +
                    GnuplotString(type->AsString() + ", " + parameter_symbol + " = " + FormatForReport(x, 6)) +
                    " noenhanced";
    }
  }
  return event_keys;
}

}  // namespace

PlotScript MakeLocusPlotScript(const std::string& directory, const PlotOptions& options) {
  const JsonValue summary = ReadLocusSummary(directory);
  const JsonValue* vary = summary.Find("vary");
  // "load_name" since platebif/3, "load" before.
  const JsonValue* load = summary.Find("load_name") != nullptr ? summary.Find("load_name") : summary.Find("load");
  const std::string parameter = vary ? vary->AsString() : "mu";
  const std::string load_name = load && !load->AsString().empty() ? load->AsString() : "lambda";
  // Only names of the documented grammar reach the script (output/diagram_files.h).
  RequireName(directory, "vary", parameter);
  RequireName(directory, "load", load_name);

  const std::pair<double, double> range = PositiveLoadRange(fs::path(directory) / "locus.csv");
  // A log axis only where the loads span more than a decade (towards a
  // softening threshold they diverge, docs/model.md 6); otherwise it would
  // flatten them.
  const bool logarithmic = range.first > 0.0 && range.second > 10.0 * range.first;
  const std::string basis = BasisCaption(summary);
  const std::string load_symbol = PlotSymbol(load_name), parameter_symbol = PlotSymbol(parameter);
  PlotScript script;
  script.inputs = {"locus.csv"};
  std::ostringstream gp;
  gp << "# plot.gp: the pitchfork locus of `platebif locus` (reads locus.csv only).\n"
     << "# Restyle here, then run `gnuplot plot.gp` in this directory.\n"
     << "if (!exists('output_prefix')) output_prefix = ''\n"
     << "set datafile separator ','\n"
     << "set datafile missing 'nan'\n"
     << "set key tmargin center horizontal box   # outside the plot: it covers no curve\n"
     << "set grid\n"
     << "set encoding utf8\n"
     << (logarithmic ? "set logscale y\n" : "") << "set xlabel " << GnuplotString(parameter_symbol) << " noenhanced\n"
     << "set ylabel " << GnuplotString("critical " + load_symbol + (logarithmic ? " (log scale)" : ""))
     << " noenhanced\n"
     << "set title "
     << GnuplotString("Pitchfork locus: critical " + load_symbol + " against " + parameter_symbol + basis)
     << " noenhanced\n";
  const std::string event_keys = WriteEventMarkers(directory, summary, parameter, gp);
  for (const PictureFormat format : options.formats) {
    const std::vector<std::string> files = PictureFiles("locus", format);
    for (const std::string& file : files) script.outputs.push_back(file);
    gp << GnuplotTerminal(format, options.width, options.height) << "\n"
       << "set output output_prefix.'" << files.front() << "'\n"
       << "plot 'locus.csv' using 1:($2 > 0 ? $2 : 1/0) skip 1 with lines lw 2 "
          "title "
       << GnuplotString("Ritz critical " + load_symbol) << " noenhanced, \\\n"
       << "     'locus.csv' using 1:($7 > 0 ? $7 : 1/0) skip 1 with lines dt 2 lw 1.5 "
          "title 'one-mode estimate (docs/model.md 4)'"
       << event_keys << "\n"
       << "unset output\n";
  }
  script.text = gp.str();
  return script;
}

}  // namespace platebif
