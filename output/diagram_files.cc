#include "output/diagram_files.h"

#include <cmath>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/usage_error.h"

namespace platebif {
namespace {

namespace fs = std::filesystem;

std::string Join(const std::string& directory, const std::string& name) {
  return (fs::path(directory) / name).string();
}

bool ReadText(const std::string& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream contents;
  contents << in.rdbuf();
  *text = contents.str();
  return true;
}

// Accessors that name the missing key, so a hand-edited or foreign summary
// gets a message instead of a wrong picture.
class SummaryReader {
 public:
  explicit SummaryReader(std::string path) : path_(std::move(path)) {}

  const JsonValue& Member(const JsonValue& object, const std::string& key, JsonValue::Kind kind,
                          const std::string& where) const {
    const JsonValue* value = object.Find(key);
    if (value == nullptr || value->kind() != kind) {
      throw UsageError(path_ + ": no " + KindName(kind) + " '" + Qualified(where, key) +
                       "'; was it written by platebif trace?");
    }
    return *value;
  }
  std::string String(const JsonValue& object, const std::string& key, const std::string& where) const {
    return Member(object, key, JsonValue::Kind::kString, where).AsString();
  }
  bool Bool(const JsonValue& object, const std::string& key, const std::string& where) const {
    return Member(object, key, JsonValue::Kind::kBool, where).AsBool();
  }
  int Integer(const JsonValue& object, const std::string& key, const std::string& where) const {
    return static_cast<int>(Member(object, key, JsonValue::Kind::kNumber, where).AsNumber(0.0));
  }
  // A number, or NaN for null / absent (JsonWriter writes a non-finite number as null).
  static double NumberOrNaN(const JsonValue& object, const std::string& key) {
    const JsonValue* value = object.Find(key);
    return value == nullptr ? DiagramFiles::kNaN : value->AsNumber(DiagramFiles::kNaN);
  }

 private:
  static std::string KindName(JsonValue::Kind kind) {
    switch (kind) {
      case JsonValue::Kind::kString: return "string";
      case JsonValue::Kind::kBool: return "boolean";
      case JsonValue::Kind::kNumber: return "number";
      case JsonValue::Kind::kArray: return "array";
      case JsonValue::Kind::kObject: return "object";
      case JsonValue::Kind::kNull: break;
    }
    return "value";
  }
  static std::string Qualified(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }
  std::string path_;
};

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

void ReadBranchCsv(const std::string& directory, DiagramFiles::BranchFile* branch) {
  const std::string path = Join(directory, branch->file);
  std::string text;
  if (!fs::is_regular_file(path) || !ReadText(path, &text)) {
    throw UsageError(path + ": listed in summary.json but missing; trace again (platebif trace ... --force)");
  }
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw UsageError(path + ": empty; expected a header line");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  branch->columns = SplitCsvLine(line);
  // The physical load column was named lambda_physical before the versioned
  // schema (docs/outputs.md); such a file reads as the same layout.
  for (std::string& column : branch->columns) {
    if (column == "lambda_physical") column = "physical";
  }
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = SplitCsvLine(line);
    if (fields.size() != branch->columns.size()) {
      throw UsageError(path + ": line " + std::to_string(line_number) + " has " + std::to_string(fields.size()) +
                       " fields, the header " + std::to_string(branch->columns.size()));
    }
    std::vector<double> row;
    row.reserve(fields.size());
    for (const std::string& field : fields) {
      char* end = nullptr;
      const double value = std::strtod(field.c_str(), &end);
      if (field.empty() || *end != '\0') {
        throw UsageError(path + ": line " + std::to_string(line_number) + ": '" + field + "' is not a number");
      }
      row.push_back(value);
    }
    branch->rows.push_back(std::move(row));
  }
}

int FrequencyColumns(const DiagramFiles::BranchFile& branch) {
  int count = 0;
  while (branch.Column("varpi_" + std::to_string(count + 1)) >= 0) ++count;
  return count;
}

bool AllOf(const std::string& text, std::size_t least, std::size_t most, const char* extra) {
  if (text.size() < least || text.size() > most) return false;
  return std::all_of(text.begin(), text.end(), [extra](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           (c != '\0' && std::strchr(extra, c) != nullptr);
  });
}

// Refuses a string outside its grammar (diagram_files.h), naming the key.
void Require(bool valid, const std::string& summary_path, const std::string& key, const std::string& value,
             const std::string& grammar) {
  if (valid) return;
  throw UsageError(summary_path + ": " + key + " '" + Printable(value) + "' is not " + grammar +
                   "; was it written by platebif trace?");
}

void CheckNames(const std::string& summary_path, const DiagramFiles& files) {
  const std::string name = "a name (1 to 32 of A-Z a-z 0-9 _)";
  Require(IsPlainName(files.scene_kind), summary_path, "scene.kind", files.scene_kind, name);
  Require(files.basis.empty() || IsPlainName(files.basis), summary_path, "discretization.basis", files.basis, name);
  Require(IsPlainName(files.parameter), summary_path, "parameter", files.parameter, name);
  Require(IsPlainName(files.physical_parameter), summary_path, "physical_parameter", files.physical_parameter, name);
  Require(IsUnitName(files.physical_parameter_unit), summary_path, "physical_parameter_unit",
          files.physical_parameter_unit, "a unit (0 to 32 of A-Z a-z 0-9 / ^ * _ .)");
  for (const DiagramFiles::SpecialPointEntry& point : files.special_points) {
    Require(IsPlainName(point.type), summary_path, "special_points[].type", point.type, name);
    Require(point.criticality.empty() || IsPlainName(point.criticality), summary_path, "special_points[].criticality",
            point.criticality, name);
  }
}

}  // namespace

bool IsPlainName(const std::string& text) { return AllOf(text, 1, 32, "_"); }

bool IsUnitName(const std::string& text) { return AllOf(text, 0, 32, "/^*_."); }

std::string Printable(const std::string& text) {
  constexpr std::size_t kShown = 40;
  std::string shown;
  for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      shown += static_cast<char>(c);
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02x", c);
      shown += escaped;
    }
  }
  if (text.size() > kShown) shown += "... (" + std::to_string(text.size()) + " bytes)";
  return shown;
}

int DiagramFiles::BranchFile::Column(const std::string& name) const {
  const auto found = std::find(columns.begin(), columns.end(), name);
  return found == columns.end() ? -1 : static_cast<int>(found - columns.begin());
}

double DiagramFiles::BranchFile::Value(int row, const std::string& name) const {
  const int column = Column(name);
  if (column < 0 || row < 0 || row >= static_cast<int>(rows.size())) return kNaN;
  return rows[row][column];
}

int DiagramFiles::BranchFile::StableRows() const {
  const int column = Column("stable");
  if (column < 0) return 0;
  return static_cast<int>(
      std::count_if(rows.begin(), rows.end(), [column](const std::vector<double>& row) { return row[column] == 1.0; }));
}

const DiagramFiles::BranchFile* DiagramFiles::FindBranch(int id) const {
  for (const BranchFile& branch : branches) {
    if (branch.id == id) return &branch;
  }
  return nullptr;
}

namespace {

// summary.json of a trace directory, parsed and of a schema this reader takes.
JsonValue ReadSummaryJson(const std::string& directory, const std::string& summary_path) {
  std::error_code code;
  if (!fs::exists(directory, code)) {
    throw UsageError(directory + ": no such directory; give the output directory of platebif trace");
  }
  if (!fs::is_directory(directory, code)) {
    throw UsageError(directory + ": not a directory; give the output directory of platebif trace");
  }
  std::string text;
  if (!fs::exists(summary_path, code)) {
    throw UsageError(directory +
                     " has no summary.json: it is not a platebif trace output directory (make one with "
                     "platebif trace --scene FILE --out " +
                     directory + ")");
  }
  if (!ReadText(summary_path, &text)) throw UsageError(summary_path + ": cannot be read");
  JsonValue summary;
  std::string error;
  if (!ParseJson(text, &summary, &error)) throw UsageError(summary_path + ": " + error);
  if (!summary.IsObject())
    throw UsageError(summary_path + ": expected a JSON object; was it written by platebif trace?");
  if (const std::string problem = SchemaProblem(summary); !problem.empty()) {
    throw UsageError(summary_path + ": " + problem);
  }
  return summary;
}

// The scene block, the discretization and the load names.
void ReadSceneFields(const SummaryReader& read, const JsonValue& summary, DiagramFiles* out) {
  DiagramFiles& files = *out;
  const JsonValue& scene = read.Member(summary, "scene", JsonValue::Kind::kObject, "");
  files.scene_kind = read.String(scene, "kind", "scene");
  // "physical" since platebif/3 (the one scene block, output/scene_json.h), "physical_plate" before.
  files.physical_plate = scene.Find("physical") != nullptr ? read.Bool(scene, "physical", "scene")
                                                           : read.Bool(scene, "physical_plate", "scene");
  files.aspect_ratio = SummaryReader::NumberOrNaN(scene, "c");
  files.poisson_ratio = SummaryReader::NumberOrNaN(scene, "nu");
  files.hub_radius_ratio = SummaryReader::NumberOrNaN(scene, "r");
  if (const JsonValue* discretization = summary.Find("discretization")) {
    files.basis = discretization->Find("basis") ? discretization->Find("basis")->AsString() : "";
    const JsonValue* symmetry = discretization->Find("symmetry");
    files.symmetry = symmetry != nullptr && symmetry->IsString() ? symmetry->AsString() : "";
    // A size from a file someone else wrote: absent, NaN or absurd is 0
    // (unknown), never a conversion of NaN to int (found by the plot-file fuzzer).
    const auto size = [&](const char* key) {
      const double value = SummaryReader::NumberOrNaN(*discretization, key);
      return std::isfinite(value) && value >= 0.0 && value <= 1e6 ? static_cast<int>(std::lround(value)) : 0;
    };
    files.nx = size("nx");
    files.ny = size("ny");
  }
  files.parameter = read.String(summary, "parameter", "");
  files.physical_parameter = read.String(summary, "physical_parameter", "");
  files.physical_parameter_unit = read.String(summary, "physical_parameter_unit", "");
  if (const JsonValue* status = summary.Find("status")) {
    files.complete = status->Find("complete") != nullptr && status->Find("complete")->AsBool();
  }
}

// The ordinate the trace chose (output.observable); older directories plot the tip.
void ReadObservable(const std::string& summary_path, const JsonValue& summary, DiagramFiles* files) {
  // Only a name of the fixed grammar [a-z0-9_]+: it becomes a column reference of the plot script.
  if (const JsonValue* observable = summary.Find("observable"); observable != nullptr && observable->IsString()) {
    const std::string& name = observable->AsString();
    if (name.empty() || name.size() > 32 ||
        name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
      throw UsageError(summary_path + ": observable '" + name + "' is not a column name ([a-z0-9_]+)");
    }
    files->observable_column = name;
  }
}

// The special points drawn as markers.
void ReadSpecialPoints(const SummaryReader& read, const JsonValue& summary, DiagramFiles* out) {
  DiagramFiles& files = *out;
  for (const JsonValue& entry : read.Member(summary, "special_points", JsonValue::Kind::kArray, "").Elements()) {
    DiagramFiles::SpecialPointEntry point;
    point.type = read.String(entry, "type", "special_points[]");
    // A user point (continuation.at) is a row of its branch, not a marker: three
    // at one load would stack their captions (docs/shapes.md).
    if (point.type == "user") continue;
    point.branch = read.Integer(entry, "branch", "special_points[]");
    point.lambda = SummaryReader::NumberOrNaN(entry, "lambda");
    point.physical = SummaryReader::NumberOrNaN(entry, "physical");
    // A point whose load is not certified has its located number only under
    // uncertified_value (docs/outputs.md): the marker still sits on the curve
    // the branch files draw from the same digits.
    if (std::isnan(point.lambda)) {
      point.lambda = SummaryReader::NumberOrNaN(entry, "uncertified_value");
      // Its physical load from the location's bracket (relative width
      // `precision`, far below a marker's size).
      const JsonValue* bracket = entry.Find("bracket_physical");
      if (bracket != nullptr && bracket->Elements().size() == 2) {
        point.physical = 0.5 * (bracket->Elements()[0].AsNumber(DiagramFiles::kNaN) +
                                bracket->Elements()[1].AsNumber(DiagramFiles::kNaN));
      }
    }
    point.observable = SummaryReader::NumberOrNaN(entry, files.observable_column);
    if (const JsonValue* criticality = entry.Find("criticality")) point.criticality = criticality->AsString();
    if (const JsonValue* converged = entry.Find("converged")) point.converged = converged->AsBool();
    files.special_points.push_back(point);
  }
}

// Every branch with its CSV, each file a name of this directory.
void ReadBranches(const std::string& directory, const std::string& summary_path, const SummaryReader& read,
                  const JsonValue& summary, DiagramFiles* out) {
  DiagramFiles& files = *out;
  const JsonValue& branches = read.Member(summary, "branches", JsonValue::Kind::kArray, "");
  if (branches.Elements().empty()) throw UsageError(summary_path + ": lists no branches; nothing to plot");
  for (const JsonValue& entry : branches.Elements()) {
    DiagramFiles::BranchFile branch;
    branch.id = read.Integer(entry, "id", "branches[]");
    branch.label = read.String(entry, "label", "branches[]");
    branch.file = read.String(entry, "file", "branches[]");
    Require(IsBranchLabel(branch.label), summary_path, "branches[].label", branch.label,
            "a branch label (" + BranchLabelGrammar() + ")");
    // The picture must be drawn from this directory's own files only.
    Require(IsBranchFileName(branch.file) &&
                branch.file.compare(7, std::to_string(branch.id).size() + 1, std::to_string(branch.id) + "_") == 0,
            summary_path, "branches[].file", branch.file,
            "a branch file name of this directory (branch_" + std::to_string(branch.id) + "_LABEL.csv)");
    branch.mirrored = entry.Find("mirrored") != nullptr && entry.Find("mirrored")->AsBool();
    branch.mirror_of = branch.mirrored ? read.Integer(entry, "mirror_of", "branches[]") : -1;
    ReadBranchCsv(directory, &branch);
    for (const std::string& column :
         {std::string("lambda"), std::string("physical"), files.observable_column, std::string("stable")}) {
      if (branch.Column(column) < 0) {
        throw UsageError(Join(directory, branch.file) + ": no column '" + column + "' in its header");
      }
    }
    files.branches.push_back(std::move(branch));
  }
  files.frequency_count = FrequencyColumns(files.branches.front());
  for (const DiagramFiles::BranchFile& branch : files.branches) {
    files.frequency_count = std::min(files.frequency_count, FrequencyColumns(branch));
  }
}

DiagramFiles ReadDiagramFilesOnce(const std::string& directory) {
  const std::string summary_path = Join(directory, "summary.json");
  const JsonValue summary = ReadSummaryJson(directory, summary_path);
  const SummaryReader read(summary_path);
  DiagramFiles files;
  files.directory = directory;
  ReadSceneFields(read, summary, &files);
  ReadObservable(summary_path, summary, &files);
  ReadSpecialPoints(read, summary, &files);
  CheckNames(summary_path, files);
  ReadBranches(directory, summary_path, read, summary, &files);
  return files;
}

}  // namespace

DiagramFiles ReadDiagramFiles(const std::string& directory) {
  // A --force replace may swap the directory while it is read: a read counts
  // only if the directory is the same one before and after it
  // (io/atomic_file.h), so summary.json and the CSVs are of one run.
  constexpr int kAttempts = 20;
  for (int attempt = 1; attempt <= kAttempts; ++attempt) {
    DirectoryIdentity before, after;
    const bool identified = IdentifyDirectory(directory, &before);
    const auto unchanged = [&] { return !identified || (IdentifyDirectory(directory, &after) && after == before); };
    try {
      DiagramFiles files = ReadDiagramFilesOnce(directory);
      if (unchanged()) return files;
    } catch (const UsageError&) {
      if (unchanged()) throw;
    }
  }
  throw UsageError(directory + ": replaced " + std::to_string(kAttempts) +
                   " times while being read; run again when the run writing it has finished");
}

}  // namespace platebif
