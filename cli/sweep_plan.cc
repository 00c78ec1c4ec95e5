#include "cli/sweep_plan.h"

#include <cstdint>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "io/json_reader.h"
#include "io/json_writer.h"

namespace platebif {

bool SweepPlan::SameSweepAs(const SweepPlan& other) const {
  if (command != other.command || scene_hash != other.scene_hash || extra != other.extra ||
      grid.zip != other.grid.zip || grid.axes.size() != other.grid.axes.size()) {
    return false;
  }
  for (std::size_t a = 0; a < grid.axes.size(); ++a) {
    if (grid.axes[a].key != other.grid.axes[a].key || grid.axes[a].values != other.grid.axes[a].values) return false;
  }
  return true;
}

std::string SweepPlan::CaseName(std::size_t index) const {
  const std::size_t count = grid.CaseCount();
  const std::size_t width = std::to_string(count > 0 ? count - 1 : 0).size();
  std::string name = std::to_string(index);
  return std::string(width > name.size() ? width - name.size() : 0, '0') + name;
}

std::string ContentHash(const std::string& bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (const unsigned char byte : bytes) {
    hash ^= byte;
    hash *= 1099511628211ull;
  }
  char text[32];
  std::snprintf(text, sizeof(text), "fnv1a64:%016llx", static_cast<unsigned long long>(hash));
  return text;
}

std::string SweepPlanText(const SweepPlan& plan) {
  std::ostringstream text;
  JsonWriter writer(&text);
  writer.BeginObject();
  writer.Field("schema", kJsonSchema);
  writer.Field("kind", "sweep");
  writer.Field("command", plan.command);
  // Not "scene": that name is the scene block of the result documents (output/scene_json.h).
  writer.Key("scene_file");
  writer.BeginObject();
  writer.Field("path", plan.scene_file);
  writer.Field("hash", plan.scene_hash);
  writer.EndObject();
  writer.Field("zip", plan.grid.zip);
  writer.Key("vary");
  writer.BeginArray();
  for (const SweepAxis& axis : plan.grid.axes) {
    writer.BeginObject();
    writer.Field("key", axis.key);
    writer.Field("spec", axis.spec);
    writer.Key("values");
    writer.BeginArray();
    for (const std::string& value : axis.values) writer.String(value);
    writer.EndArray();
    writer.EndObject();
  }
  writer.EndArray();
  writer.Key("extra");
  writer.BeginArray();
  for (const std::string& option : plan.extra) writer.String(option);
  writer.EndArray();
  writer.Field("cases", static_cast<long long>(plan.grid.CaseCount()));
  writer.EndObject();
  return text.str() + "\n";
}

bool ParseSweepPlan(const std::string& text, SweepPlan* plan, std::string* error) {
  JsonValue document;
  if (!ParseJson(text, &document, error)) return false;
  const JsonValue* kind = document.Find("kind");
  const JsonValue* command = document.Find("command");
  const JsonValue* scene = document.Find("scene_file");
  const JsonValue* vary = document.Find("vary");
  if (kind == nullptr || kind->AsString() != "sweep" || command == nullptr || scene == nullptr || vary == nullptr ||
      !vary->IsArray() || vary->Elements().empty()) {
    *error = "not a sweep file (kind sweep with command, scene_file and vary)";
    return false;
  }
  *plan = SweepPlan();
  plan->command = command->AsString();
  if (const JsonValue* file = scene->Find("path")) plan->scene_file = file->AsString();
  if (const JsonValue* hash = scene->Find("hash")) plan->scene_hash = hash->AsString();
  if (const JsonValue* zip = document.Find("zip")) plan->grid.zip = zip->AsBool();
  for (const JsonValue& entry : vary->Elements()) {
    SweepAxis axis;
    if (const JsonValue* key = entry.Find("key")) axis.key = key->AsString();
    if (const JsonValue* spec = entry.Find("spec")) axis.spec = spec->AsString();
    if (const JsonValue* values = entry.Find("values")) {
      for (const JsonValue& value : values->Elements()) axis.values.push_back(value.AsString());
    }
    if (axis.key.empty() || axis.values.empty()) {
      *error = "a vary entry without key or values";
      return false;
    }
    plan->grid.axes.push_back(axis);
  }
  if (plan->grid.zip) {
    for (const SweepAxis& axis : plan->grid.axes) {
      if (axis.values.size() != plan->grid.axes.front().values.size()) {
        *error = "zipped vary entries of different lengths";
        return false;
      }
    }
  }
  if (const JsonValue* extra = document.Find("extra")) {
    for (const JsonValue& option : extra->Elements()) plan->extra.push_back(option.AsString());
  }
  return true;
}

std::vector<std::string> SweepCaseCommandLine(const SweepPlan& plan, const std::string& directory, std::size_t index) {
  std::vector<std::string> arguments = {plan.command, "--scene", plan.scene_file};
  for (const std::string& argument : SweepCaseArguments(plan.grid, index)) arguments.push_back(argument);
  arguments.insert(arguments.end(), plan.extra.begin(), plan.extra.end());
  if (plan.command == "modes") {
    arguments.push_back("--json");
  } else {
    arguments.insert(arguments.end(), {"--out", directory + "/cases/" + plan.CaseName(index), "--force"});
    if (plan.command == "trace") arguments.push_back("--quiet");
  }
  return arguments;
}

}  // namespace platebif
