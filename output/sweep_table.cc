#include "output/sweep_table.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "io/json_writer.h"
#include "io/number_text.h"
#include "io/report_format.h"

namespace platebif {
namespace {

// The outputs of each command taken into the table: whole-document fields and
// lists whose elements become numbered column groups.
struct ListColumns {
  std::string list;  // dotted path of the array in the result document
  std::vector<std::string> fields;
};
struct CommandColumns {
  std::vector<std::string> scalars;  // dotted paths
  std::vector<ListColumns> lists;
};

CommandColumns ColumnsOf(const std::string& command) {
  if (command == "modes") {
    return {
        {"accuracy.status", "accuracy.worst_error_estimate", "discretization.basis", "discretization.nx",
         "discretization.ny", "discretization.size"},
        {{"critical_loads", {"lambda", "physical", "symmetry", "error_estimate", "certified", "uncertified_value"}},
         {"frequencies", {"varpi2", "varpi", "hz", "symmetry", "error_estimate", "certified", "uncertified_value"}}}};
  }
  if (command == "trace") {
    return {{"status.status", "accuracy.status", "accuracy.worst_error_estimate", "accuracy.states_status",
             "discretization.nx", "discretization.ny"},
            {{"special_points",
              {"type", "branch", "lambda", "physical", "uncertified_value", "precision", "error_estimate",
               "criticality", "tip"}},
             {"accuracy.critical_loads", {"value", "error_estimate", "uncertified_value"}},
             {"accuracy.buckled_branches",
              {"branch_label", "certified_points", "worst_tip_error_estimate", "worst_varpi2_error_estimate"}},
             {"branch_ends", {"label", "lambda", "physical", "tip"}}}};
  }
  if (command == "locus") {
    return {{"summary.status", "summary.points", "vary"},
            {{"events", {"type", "r", "c", "nu", "lambda", "precision", "converged"}}}};
  }
  return {};
}

const JsonValue* FindPath(const JsonValue& document, const std::string& path) {
  const JsonValue* value = &document;
  std::string::size_type begin = 0;
  while (value != nullptr) {
    const std::string::size_type dot = path.find('.', begin);
    value = value->Find(path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin));
    if (dot == std::string::npos) return value;
    begin = dot + 1;
  }
  return nullptr;
}

JsonValue ScalarOrNull(const JsonValue* value) {
  if (value == nullptr || value->IsArray() || value->IsObject()) return JsonValue();
  return *value;
}

JsonValue InputValue(const std::string& text) {
  double number = 0.0;
  if (ReadFiniteDouble(text, &number) == NumberText::kNumber) return JsonValue::Number(number);
  return JsonValue::String(text);
}

std::string OneLine(const std::string& text) {
  std::string line;
  std::string::size_type begin = 0;
  while (begin < text.size()) {
    std::string::size_type end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    if (end > begin) line += (line.empty() ? "" : "; ") + text.substr(begin, end - begin);
    begin = end + 1;
  }
  line.erase(std::remove(line.begin(), line.end(), '\r'), line.end());
  return line;
}

// Whether element k of the list has `field` in any record: a column of no value is left out.
bool AnyHas(const std::vector<SweepCaseRecord>& records, const std::string& list, std::size_t k,
            const std::string& field) {
  for (const SweepCaseRecord& record : records) {
    const JsonValue* elements = FindPath(record.result, list);
    if (elements != nullptr && k < elements->Elements().size() && elements->Elements()[k].Find(field) != nullptr) {
      return true;
    }
  }
  return false;
}

// What the table reads of a case: its result, and its branch ends beside it.
SweepCaseRecord TableView(const SweepCaseRecord& record) {
  if (record.branch_ends.IsNull()) return record;
  SweepCaseRecord view = record;
  std::vector<std::pair<std::string, JsonValue>> members = record.result.Members();
  members.emplace_back("branch_ends", record.branch_ends);
  view.result = JsonValue::Object(std::move(members));
  return view;
}

void AppendOutputs(const std::string& command, const std::vector<SweepCaseRecord>& original,
                   std::vector<std::string>* columns, std::vector<std::vector<JsonValue>>* rows) {
  std::vector<SweepCaseRecord> records;
  for (const SweepCaseRecord& record : original) records.push_back(TableView(record));
  const CommandColumns outputs = ColumnsOf(command);
  for (const std::string& path : outputs.scalars) {
    const bool any = std::any_of(records.begin(), records.end(),
                                 [&path](const SweepCaseRecord& record) { return FindPath(record.result, path); });
    if (!any) continue;
    columns->push_back(path);
    for (std::size_t r = 0; r < records.size(); ++r)
      (*rows)[r].push_back(ScalarOrNull(FindPath(records[r].result, path)));
  }
  for (const ListColumns& list : outputs.lists) {
    std::size_t longest = 0;
    for (const SweepCaseRecord& record : records) {
      const JsonValue* elements = FindPath(record.result, list.list);
      if (elements != nullptr) longest = std::max(longest, elements->Elements().size());
    }
    for (std::size_t k = 0; k < longest; ++k) {
      for (const std::string& field : list.fields) {
        if (!AnyHas(records, list.list, k, field)) continue;
        columns->push_back(list.list + "." + std::to_string(k + 1) + "." + field);
        for (std::size_t r = 0; r < records.size(); ++r) {
          const JsonValue* elements = FindPath(records[r].result, list.list);
          const bool present = elements != nullptr && k < elements->Elements().size();
          (*rows)[r].push_back(present ? ScalarOrNull(elements->Elements()[k].Find(field)) : JsonValue());
        }
      }
    }
  }
}

std::string CsvWord(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// A column is numeric unless one of its cells is a word.
std::vector<bool> NumericColumns(const SweepTable& table) {
  std::vector<bool> numeric(table.columns.size(), true);
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (row[c].IsString()) numeric[c] = false;
    }
  }
  return numeric;
}

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (const unsigned char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          out += buffer;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string JsonScalar(const JsonValue& value) {
  switch (value.kind()) {
    case JsonValue::Kind::kBool: return value.AsBool() ? "true" : "false";
    case JsonValue::Kind::kNumber: return FormatShortest(value.AsNumber(0.0));
    case JsonValue::Kind::kString: return JsonString(value.AsString());
    default: return "null";
  }
}

void WriteValue(const JsonValue& value, JsonWriter* writer) {
  switch (value.kind()) {
    case JsonValue::Kind::kNull: writer->Null(); break;
    case JsonValue::Kind::kBool: writer->Bool(value.AsBool()); break;
    case JsonValue::Kind::kNumber: writer->Number(value.AsNumber(0.0)); break;
    case JsonValue::Kind::kString: writer->String(value.AsString()); break;
    case JsonValue::Kind::kArray:
      writer->BeginArray();
      for (const JsonValue& element : value.Elements()) WriteValue(element, writer);
      writer->EndArray();
      break;
    case JsonValue::Kind::kObject:
      writer->BeginObject();
      for (const auto& [key, member] : value.Members()) {
        writer->Key(key);
        WriteValue(member, writer);
      }
      writer->EndObject();
      break;
  }
}

const std::vector<std::pair<SweepCaseStatus, const char*>>& StatusNames() {
  static const std::vector<std::pair<SweepCaseStatus, const char*>> names = {
      {SweepCaseStatus::kOk, "ok"},
      {SweepCaseStatus::kFailed, "failed"},
      {SweepCaseStatus::kBadInput, "bad_input"},
      {SweepCaseStatus::kError, "error"},
      {SweepCaseStatus::kInterrupted, "interrupted"},
      {SweepCaseStatus::kNotRun, "not run"}};
  return names;
}

bool StatusFromString(const std::string& text, SweepCaseStatus* status) {
  for (const auto& [value, name] : StatusNames()) {
    if (text == name) {
      *status = value;
      return true;
    }
  }
  return false;
}

}  // namespace

std::string ToString(SweepCaseStatus status) {
  for (const auto& [value, name] : StatusNames()) {
    if (value == status) return name;
  }
  return "error";
}

SweepCaseStatus SweepCaseStatusOfExitCode(int exit_code) {
  switch (exit_code) {
    case 0: return SweepCaseStatus::kOk;
    case 2: return SweepCaseStatus::kBadInput;
    case 3: return SweepCaseStatus::kFailed;
    case 130: return SweepCaseStatus::kInterrupted;
    default: return SweepCaseStatus::kError;
  }
}

std::string SweepCaseRecordText(const SweepCaseRecord& record) {
  std::ostringstream text;
  JsonWriter writer(&text);
  writer.BeginObject();
  writer.Field("schema", kJsonSchema);
  writer.Field("kind", "sweep_case");
  writer.Field("case", static_cast<long long>(record.index));
  writer.Key("inputs");
  writer.BeginObject();
  for (const auto& [key, value] : record.inputs) writer.Field(key, value);
  writer.EndObject();
  writer.Field("command", record.command);
  writer.Key("arguments");
  writer.BeginArray();
  for (const std::string& argument : record.arguments) writer.String(argument);
  writer.EndArray();
  writer.Field("exit_code", record.exit_code);
  writer.Field("status", ToString(record.status));
  writer.Field("message", record.message);
  writer.Field("seconds", record.seconds);
  writer.Key("result");
  WriteValue(record.result, &writer);
  if (!record.branch_ends.IsNull()) {
    writer.Key("branch_ends");
    WriteValue(record.branch_ends, &writer);
  }
  writer.EndObject();
  return text.str() + "\n";
}

bool ParseSweepCaseRecord(const std::string& text, SweepCaseRecord* record, std::string* error) {
  JsonValue document;
  if (!ParseJson(text, &document, error)) return false;
  const JsonValue* kind = document.Find("kind");
  const JsonValue* index = document.Find("case");
  const JsonValue* status = document.Find("status");
  const JsonValue* inputs = document.Find("inputs");
  if (kind == nullptr || kind->AsString() != "sweep_case" || index == nullptr || !index->IsNumber() ||
      status == nullptr || inputs == nullptr || !inputs->IsObject()) {
    *error = "not a sweep case record (kind sweep_case with case, inputs and status)";
    return false;
  }
  *record = SweepCaseRecord();
  if (!StatusFromString(status->AsString(), &record->status)) {
    *error = "status '" + status->AsString() + "' is not one a sweep writes";
    return false;
  }
  record->index = static_cast<std::size_t>(index->AsNumber(0.0));
  for (const auto& [key, value] : inputs->Members()) record->inputs.emplace_back(key, value.AsString());
  if (const JsonValue* command = document.Find("command")) record->command = command->AsString();
  if (const JsonValue* arguments = document.Find("arguments")) {
    for (const JsonValue& argument : arguments->Elements()) record->arguments.push_back(argument.AsString());
  }
  if (const JsonValue* code = document.Find("exit_code")) record->exit_code = static_cast<int>(code->AsNumber(-1));
  if (const JsonValue* message = document.Find("message")) record->message = message->AsString();
  if (const JsonValue* seconds = document.Find("seconds")) record->seconds = seconds->AsNumber(0.0);
  if (const JsonValue* result = document.Find("result")) record->result = *result;
  if (const JsonValue* ends = document.Find("branch_ends")) record->branch_ends = *ends;
  return true;
}

SweepTable MakeSweepTable(const std::vector<std::string>& varied_keys, const std::vector<SweepCaseRecord>& records) {
  SweepTable table;
  table.columns = {"case"};
  table.columns.insert(table.columns.end(), varied_keys.begin(), varied_keys.end());
  table.columns.insert(table.columns.end(), {"status", "exit_code", "message"});
  std::string command;
  for (const SweepCaseRecord& record : records) {
    std::vector<JsonValue> row = {JsonValue::Number(static_cast<double>(record.index))};
    for (const std::string& key : varied_keys) {
      const auto input = std::find_if(record.inputs.begin(), record.inputs.end(),
                                      [&key](const auto& entry) { return entry.first == key; });
      row.push_back(input == record.inputs.end() ? JsonValue() : InputValue(input->second));
    }
    row.push_back(JsonValue::String(ToString(record.status)));
    row.push_back(record.exit_code < 0 ? JsonValue() : JsonValue::Number(record.exit_code));
    row.push_back(JsonValue::String(OneLine(record.message)));
    table.rows.push_back(std::move(row));
    if (command.empty()) command = record.command;
  }
  AppendOutputs(command, records, &table.columns, &table.rows);
  return table;
}

std::string SweepTableCsv(const SweepTable& table) {
  const std::vector<bool> numeric = NumericColumns(table);
  std::string text;
  for (std::size_t c = 0; c < table.columns.size(); ++c) text += (c ? "," : "") + CsvWord(table.columns[c]);
  text += "\n";
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) text += ",";
      const JsonValue& cell = row[c];
      if (cell.IsNumber()) {
        text += FormatShortest(cell.AsNumber(0.0));
      } else if (cell.IsBool()) {
        text += cell.AsBool() ? "1" : "0";
      } else if (cell.IsString()) {
        text += CsvWord(OneLine(cell.AsString()));
      } else if (numeric[c]) {
        text += "nan";
      }
    }
    text += "\n";
  }
  return text;
}

std::string SweepTableJsonLines(const SweepTable& table) {
  std::string text;
  for (const auto& row : table.rows) {
    text += "{";
    for (std::size_t c = 0; c < row.size(); ++c) {
      text += (c ? "," : "") + JsonString(table.columns[c]) + ":" + JsonScalar(row[c]);
    }
    text += "}\n";
  }
  return text;
}

}  // namespace platebif
