#include "output/shape_plot_script.h"

#include "output/plot_script.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/json_reader.h"
#include "io/usage_error.h"
#include "output/shape_files.h"

namespace platebif {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Format(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

int IntegerField(const JsonValue& entry, const char* key, const std::string& path) {
  const JsonValue* value = entry.Find(key);
  const double number = value ? value->AsNumber(kNaN) : kNaN;
  if (!(std::abs(number) < 1e6) || number != std::floor(number)) {
    throw UsageError(path + ": shapes[]." + key + " is not an integer");
  }
  return static_cast<int>(number);
}

double NumberOrNaN(const JsonValue& entry, const char* key) {
  const JsonValue* value = entry.Find(key);
  return value ? value->AsNumber(kNaN) : kNaN;
}

// Fixed text for a fixed set of kinds.
std::string KindText(const std::string& kind) {
  if (kind == "state") return "state";
  if (kind == "vibration_mode") return "vibration mode";
  return "critical mode";
}

std::string Title(const ShapeIndex& index, const ShapeIndex::Entry& shape) {
  std::string title = KindText(shape.kind);
  if (shape.branch >= 0) title += ", branch " + std::to_string(shape.branch);
  if (!index.load_name.empty() && std::isfinite(shape.lambda))
    title += ", " + PlotSymbol(index.load_name) + " = " + Format(shape.lambda);
  if (std::isfinite(shape.varpi2)) {
    title += shape.varpi2 >= 0.0 ? ", ϖ = " + Format(std::sqrt(shape.varpi2)) : ", ϖ² = " + Format(shape.varpi2);
  }
  if (shape.kind != "state") title += ", " + shape.character.Name();
  return title;
}

// The pm3d map of one shape with its nodal lines; `panel_title` fixed text and numbers only.
std::string Panel(const ShapeIndex::Entry& shape, const std::string& panel_title) {
  const std::string file = "'" + shape.name + ".csv'";
  // A mode is scaled to max |W| = 1 (docs/output_shapes.md): one symmetric colour range for all.
  return std::string(shape.kind == "state" ? "set autoscale cb\n" : "set cbrange [-1:1]\n") + "set title '" +
         panel_title +
         "'\n"
         "splot " +
         file +
         " skip 3 using 1:2:5 with pm3d notitle, \\\n"
         // From the second xi block: W = 0 on the clamped root itself is no nodal line.
         "      " +
         file + " skip 3 every :::1 using 1:2:5 nosurface with lines lc rgb 'black' lw 2 notitle\n";
}

std::string Preamble() {
  return "if (!exists('output_prefix')) output_prefix = ''\n"
         "set datafile separator ','\n"
         "set view map\n"
         "set contour base\n"
         "set cntrparam levels discrete 0\n"
         "unset clabel\n"
         "set palette defined (-1 '#2166ac', 0 '#f7f7f7', 1 '#b2182b')\n"
         "set encoding utf8\n"
         "set xlabel 'ξ = x/a (root to tip)'\n"
         "set ylabel 'η = y/b'\n"
         "set size ratio -1\n"
         "set xrange [0:1]\n"
         "set yrange [0:1]\n"
         // The nodal lines are named in the (multiplot) title or a line at the
         // picture's foot, never by a key squeezed between a panel and its tics.
         "unset key\n";
}

}  // namespace

bool IsShapeDirectory(const std::string& directory) {
  std::error_code code;
  return std::filesystem::is_regular_file(std::filesystem::path(directory) / "index.json", code);
}

ShapeIndex ReadShapeIndex(const std::string& directory) {
  const std::string path = (std::filesystem::path(directory) / "index.json").string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  JsonValue json;
  std::string error;
  if (!ParseJson(text.str(), &json, &error)) throw UsageError(path + ": " + error);
  if (const std::string problem = SchemaProblem(json); !problem.empty()) throw UsageError(path + ": " + problem);
  const JsonValue* format = json.Find("format");
  if (format == nullptr || format->AsString() != "platebif-shapes-1") {
    throw UsageError(path + ": not a platebif shapes index (format platebif-shapes-1)");
  }
  ShapeIndex index;
  const JsonValue* load_name = json.Find("load_name");
  const std::string load = load_name ? load_name->AsString() : "";
  if (load != "p" && load != "gamma2" && !load.empty()) throw UsageError(path + ": load_name '" + load + "' unknown");
  index.load_name = load;
  const JsonValue* shapes = json.Find("shapes");
  if (shapes == nullptr || !shapes->IsArray()) throw UsageError(path + ": no array 'shapes'");
  for (const JsonValue& entry : shapes->Elements()) {
    ShapeIndex::Entry shape;
    shape.name = entry.Find("name") ? entry.Find("name")->AsString() : "";
    if (!IsShapeName(shape.name)) throw UsageError(path + ": shape name '" + shape.name + "' is not of [A-Za-z0-9_.-]");
    shape.kind = entry.Find("kind") ? entry.Find("kind")->AsString() : "";
    if (shape.kind != "state" && shape.kind != "vibration_mode" && shape.kind != "critical_mode") {
      throw UsageError(path + ": shape " + shape.name + " has an unknown kind");
    }
    shape.branch = IntegerField(entry, "branch", path);
    shape.lambda = NumberOrNaN(entry, "lambda");
    shape.varpi2 = NumberOrNaN(entry, "varpi2");
    const std::string symmetry = entry.Find("symmetry") ? entry.Find("symmetry")->AsString() : "";
    shape.character.symmetry = symmetry == "symmetric"       ? ModeSymmetry::kSymmetric
                               : symmetry == "antisymmetric" ? ModeSymmetry::kAntisymmetric
                                                             : ModeSymmetry::kMixed;
    shape.character.nodal_across = IntegerField(entry, "nodal_across", path);
    shape.character.nodal_along = IntegerField(entry, "nodal_along", path);
    index.shapes.push_back(shape);
  }
  return index;
}

ShapePlotScript MakeShapePlotScript(const ShapeIndex& index) {
  ShapePlotScript script;
  std::string& text = script.text;
  text = "# platebif shape pictures: W(xi, eta) with its nodal lines (docs/shapes.md)\n" + Preamble();
  text +=
      "set terminal pngcairo size 900,700 noenhanced\n"
      "set label 1 'black lines: nodal lines W = 0' at screen 0.5, screen 0.03 center\n";
  for (const ShapeIndex::Entry& shape : index.shapes) {
    const std::string picture = shape.name + ".png";
    text += "set output output_prefix.'" + picture + "'\n" + Panel(shape, Title(index, shape)) + "unset output\n";
    script.outputs.push_back(picture);
  }
  // The gallery: the straight plate's lowest vibration modes (modes), else the primary branch's first point.
  std::vector<const ShapeIndex::Entry*> gallery;
  for (const ShapeIndex::Entry& shape : index.shapes) {
    const bool straight = shape.branch < 0 || shape.name.rfind("start_b0_", 0) == 0;
    if (shape.kind == "vibration_mode" && straight && gallery.size() < 6) gallery.push_back(&shape);
  }
  if (!gallery.empty()) {
    const int columns = gallery.size() <= 3 ? static_cast<int>(gallery.size()) : 3;
    const int rows = (static_cast<int>(gallery.size()) + columns - 1) / columns;
    text += "unset label 1\nset terminal pngcairo size " + std::to_string(520 * columns) + "," +
            std::to_string(460 * rows) + " noenhanced font ',9'\nset output output_prefix.'gallery.png'\n";
    text += "set multiplot layout " + std::to_string(rows) + "," + std::to_string(columns) +
            " title 'lowest vibration modes of the straight plate (black lines: nodal lines W = 0)'\nunset "
            "colorbox\n";
    int k = 1;
    for (const ShapeIndex::Entry* shape : gallery) {
      std::string title = "mode " + std::to_string(k++) + ": " + shape->character.Name();
      if (std::isfinite(shape->varpi2) && shape->varpi2 >= 0.0) title += ", ϖ = " + Format(std::sqrt(shape->varpi2));
      text += Panel(*shape, title);
    }
    text += "unset multiplot\nset colorbox\nunset output\n";
    script.outputs.push_back("gallery.png");
  }
  // The critical mode beside the buckled state at the largest load.
  const ShapeIndex::Entry* critical = nullptr;
  const ShapeIndex::Entry* buckled = nullptr;
  for (const ShapeIndex::Entry& shape : index.shapes) {
    if (shape.kind == "critical_mode" && shape.branch == 0 && critical == nullptr) critical = &shape;
    if (shape.kind == "state" && shape.branch > 0 && std::isfinite(shape.lambda) &&
        (buckled == nullptr || shape.lambda > buckled->lambda)) {
      buckled = &shape;
    }
  }
  if (critical != nullptr && buckled != nullptr) {
    text +=
        "unset label 1\nset terminal pngcairo size 1100,520 noenhanced font ',10'\nset output "
        "output_prefix.'buckling.png'\n"
        "set multiplot layout 1,2 title 'critical mode and buckled state (black lines: nodal lines W = 0)'\n";
    text += Panel(*critical, Title(index, *critical)) + Panel(*buckled, Title(index, *buckled));
    text += "unset multiplot\nunset output\n";
    script.outputs.push_back("buckling.png");
  }
  return script;
}

}  // namespace platebif
