#include "continuation/branch_file_name.h"

#include <algorithm>
#include <cstring>

namespace platebif {
namespace {

constexpr char kPrefix[] = "branch_";
constexpr char kSuffix[] = ".csv";

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// A label must not start with these (see the header).
bool IsLeadingPunctuation(char c) { return c == '.' || c == '+' || c == '-'; }

}  // namespace

bool IsBranchLabelCharacter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || IsDigit(c) ||
         (c != '\0' && std::strchr(kBranchLabelPunctuation, c) != nullptr);
}

std::string BranchLabelGrammar() {
  std::string grammar = "1 to " + std::to_string(kMaxBranchLabelLength) + " of A-Z a-z 0-9";
  for (const char* c = kBranchLabelPunctuation; *c != '\0'; ++c) grammar += std::string(" ") + *c;
  return grammar;
}

bool IsBranchLabel(const std::string& text) {
  return !text.empty() && static_cast<int>(text.size()) <= kMaxBranchLabelLength &&
         std::all_of(text.begin(), text.end(), IsBranchLabelCharacter);
}

std::string BranchFileName(int id, const std::string& label) {
  std::string safe;
  for (const char c : label) safe += IsBranchLabelCharacter(c) ? c : '_';
  if (!safe.empty() && IsLeadingPunctuation(safe.front())) safe.front() = '_';
  return kPrefix + std::to_string(id) + "_" + safe + kSuffix;
}

bool IsBranchFileName(const std::string& text) {
  const std::string prefix = kPrefix, suffix = kSuffix;
  if (text.size() < prefix.size() + suffix.size() + 3 || text.compare(0, prefix.size(), prefix) != 0 ||
      text.compare(text.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return false;
  }
  const std::string middle = text.substr(prefix.size(), text.size() - prefix.size() - suffix.size());
  const std::size_t separator = middle.find('_');
  if (separator == 0 || separator == std::string::npos || separator > 9) return false;
  const std::string id = middle.substr(0, separator), label = middle.substr(separator + 1);
  return std::all_of(id.begin(), id.end(), IsDigit) && IsBranchLabel(label) && !IsLeadingPunctuation(label.front());
}

}  // namespace platebif
