#include "settings/option_registration.h"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>

#include "io/usage_error.h"
#include "settings/option_values.h"

namespace platebif {
namespace po = boost::program_options;
namespace {

// The default text is the shortest decimal of the struct's value
// (settings/option_table.cc), so strtod gives that value back exactly.
po::value_semantic* Semantic(const OptionSpec& spec) {
  const std::string& text = spec.default_text;
  switch (spec.type) {
    case OptionType::kReal: {
      auto* value = po::value<double>();
      return text.empty() ? value : value->default_value(std::strtod(text.c_str(), nullptr), text);
    }
    case OptionType::kInteger: {
      auto* value = po::value<int>();
      return text.empty() ? value : value->default_value(std::atoi(text.c_str()), text);
    }
    case OptionType::kFlag: {
      auto* value = po::value<bool>();
      return text.empty() ? value : value->default_value(text == "true", text);
    }
    case OptionType::kWord: {
      auto* value = po::value<std::string>();
      return text.empty() ? value : value->default_value(text, text);
    }
  }
  return po::value<std::string>();
}

bool Holds(const OptionSpec& spec, double value) { return CheckValueRule(spec).Holds(value); }

}  // namespace

void AddOptionTable(const OptionTable& table, po::options_description* description) {
  std::vector<std::string> captions;
  for (const OptionSpec& spec : table) {
    bool listed = false;
    for (const std::string& caption : captions) listed = listed || caption == spec.caption;
    if (!listed) captions.push_back(spec.caption);
  }
  for (const std::string& caption : captions) {
    po::options_description group(caption);
    po::options_description* target = caption.empty() ? description : &group;
    for (const OptionSpec& spec : table) {
      if (spec.caption == caption) target->add_options()(spec.name.c_str(), Semantic(spec), spec.help.c_str());
    }
    if (!caption.empty()) description->add(group);
  }
}

void CheckOptionValues(const OptionTable& table, const po::variables_map& values) {
  for (const OptionSpec& spec : table) {
    if (spec.check == OptionCheck::kNone) continue;
    std::optional<double> value;
    if (spec.type == OptionType::kReal) value = GivenOption<double>(values, spec.name);
    if (spec.type == OptionType::kInteger) {
      if (const std::optional<int> given = GivenOption<int>(values, spec.name)) value = *given;
    }
    if (value && !Holds(spec, *value))
      throw UsageError(spec.name, RuleMessage(spec, OptionValueText(values, spec.name)));
  }
}

std::string OptionValueText(const po::variables_map& values, const std::string& name) {
  const auto found = values.find(name);
  if (found == values.end() || found->second.empty()) return "";
  const boost::any& value = found->second.value();
  if (const double* real = boost::any_cast<double>(&value)) return FormatOptionValue(*real);
  if (const int* integer = boost::any_cast<int>(&value)) return std::to_string(*integer);
  if (const bool* flag = boost::any_cast<bool>(&value)) return *flag ? "true" : "false";
  if (const std::string* word = boost::any_cast<std::string>(&value)) return *word;
  return "";
}

}  // namespace platebif
