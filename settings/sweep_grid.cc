#include "settings/sweep_grid.h"

#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "io/number_text.h"
#include "io/report_format.h"
#include "io/usage_error.h"

namespace platebif {
namespace {

const char kRangeForm[] = "a range is first:last:count (e.g. 0.25:4:16) or log:first:last:count";

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string::size_type begin = 0;
  while (true) {
    const std::string::size_type end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

std::string Trimmed(const std::string& text) {
  const std::string::size_type first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

UsageError SpecError(const std::string& text, const std::string& what) {
  return UsageError("--vary " + text + ": " + what);
}

double RangeEnd(const std::string& text, const std::string& part, const char* name) {
  double value = 0.0;
  if (ReadFiniteDouble(part, &value) != NumberText::kNumber) {
    throw SpecError(text, std::string(name) + " '" + part + "' is not a finite number; " + kRangeForm);
  }
  return value;
}

int RangeCount(const std::string& text, const std::string& part) {
  int count = 0;
  if (ReadInteger(part, &count) != NumberText::kNumber || count < 2 || count > kMaxRangeCount) {
    throw SpecError(text, "count '" + part + "' must be an integer from 2 to " + std::to_string(kMaxRangeCount) +
                              " (both ends are included); " + kRangeForm);
  }
  return count;
}

// first + (last - first) k / (count - 1), or its logarithmic counterpart;
// the ends exactly as given, whatever the rounding of the steps.
std::vector<std::string> RangeValues(const std::string& text, std::vector<std::string> parts, bool logarithmic) {
  if (parts.size() != 3) throw SpecError(text, kRangeForm);
  const double first = RangeEnd(text, parts[0], "first");
  const double last = RangeEnd(text, parts[1], "last");
  const int count = RangeCount(text, parts[2]);
  if (logarithmic && !(first > 0.0 && last > 0.0)) {
    throw SpecError(text, "a logarithmic range needs first > 0 and last > 0");
  }
  std::vector<std::string> values;
  for (int k = 0; k < count; ++k) {
    const double t = static_cast<double>(k) / (count - 1);
    double value =
        logarithmic ? std::exp(std::log(first) + t * (std::log(last) - std::log(first))) : first + t * (last - first);
    if (k == 0) value = first;
    if (k == count - 1) value = last;
    values.push_back(FormatShortest(value));
  }
  return values;
}

std::vector<std::string> ListValues(const std::string& text, const std::string& spec) {
  std::vector<std::string> values;
  for (const std::string& part : Split(spec, ',')) {
    const std::string value = Trimmed(part);
    if (value.empty())
      throw SpecError(text, "an empty value in the list; give values as v1,v2,... or " + std::string(kRangeForm));
    values.push_back(value);
  }
  return values;
}

}  // namespace

std::size_t SweepGrid::CaseCount() const {
  if (axes.empty()) return 0;
  if (zip) return axes.front().values.size();
  std::size_t count = 1;
  for (const SweepAxis& axis : axes) count *= axis.values.size();
  return count;
}

std::vector<std::pair<std::string, std::string>> SweepGrid::Case(std::size_t index) const {
  std::vector<std::pair<std::string, std::string>> values(axes.size());
  // Crossed: the index in mixed radix, the last axis the fastest digit.
  for (std::size_t a = axes.size(); a-- > 0;) {
    const std::size_t size = axes[a].values.size();
    const std::size_t k = zip ? index : index % size;
    values[a] = {axes[a].key, axes[a].values[k]};
    if (!zip) index /= size;
  }
  return values;
}

SweepAxis ParseSweepAxis(const std::string& text) {
  const std::string::size_type equals = text.find('=');
  SweepAxis axis;
  if (equals != std::string::npos) {
    axis.key = Trimmed(text.substr(0, equals));
    axis.spec = Trimmed(text.substr(equals + 1));
  }
  if (axis.key.empty() || axis.spec.empty()) {
    throw SpecError(text, "expected KEY=SPEC with KEY a section.key option (e.g. plate.c=0.25:4:16)");
  }
  if (axis.spec.rfind("log:", 0) == 0) {
    axis.values = RangeValues(text, Split(axis.spec.substr(4), ':'), true);
  } else if (axis.spec.find(':') != std::string::npos) {
    axis.values = RangeValues(text, Split(axis.spec, ':'), false);
  } else {
    axis.values = ListValues(text, axis.spec);
  }
  return axis;
}

SweepGrid MakeSweepGrid(std::vector<SweepAxis> axes, bool zip) {
  if (axes.empty()) throw UsageError("--vary: missing; give at least one --vary KEY=SPEC (e.g. plate.c=0.25:4:16)");
  std::set<std::string> keys;
  for (const SweepAxis& axis : axes) {
    if (!keys.insert(axis.key).second)
      throw UsageError("--vary " + axis.key + " is given twice; vary each option once");
  }
  if (zip) {
    for (const SweepAxis& axis : axes) {
      if (axis.values.size() != axes.front().values.size()) {
        throw UsageError("--zip: --vary " + axes.front().key + " has " + std::to_string(axes.front().values.size()) +
                         " values and --vary " + axis.key + " has " + std::to_string(axis.values.size()) +
                         "; zipped options need the same number of values (or leave out --zip for the full grid)");
      }
    }
  } else {
    double count = 1.0;
    for (const SweepAxis& axis : axes) count *= static_cast<double>(axis.values.size());
    if (count > static_cast<double>(kMaxSweepCases)) {
      throw UsageError("--vary: the grid has " + FormatForReport(count, 6) + " cases, more than the " +
                       std::to_string(kMaxSweepCases) + " a sweep holds; vary fewer values");
    }
  }
  SweepGrid grid;
  grid.axes = std::move(axes);
  grid.zip = zip;
  return grid;
}

std::vector<std::string> SweepCaseArguments(const SweepGrid& grid, std::size_t index) {
  std::vector<std::string> arguments;
  for (const auto& [key, value] : grid.Case(index)) {
    arguments.push_back("--" + key);
    arguments.push_back(value);
  }
  return arguments;
}

std::string DescribeSweepCase(const SweepGrid& grid, std::size_t index) {
  std::string text;
  for (const auto& [key, value] : grid.Case(index)) text += (text.empty() ? "" : ", ") + key + " = " + value;
  return text;
}

}  // namespace platebif
