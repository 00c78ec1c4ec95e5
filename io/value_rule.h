#ifndef PLATEBIF_IO_VALUE_RULE_H_
#define PLATEBIF_IO_VALUE_RULE_H_

#include <cmath>
#include <string>

#include "io/report_format.h"

namespace platebif {

// A rule on one numeric value, stated once as data: the IsValid that owns it
// tests Holds(), and that IsValid's message, the option layer's message and
// --help state Range() or Rule(), so the check and its words cannot disagree.
// A bound is a number or, for a rule between fields, the other field's value
// (`lower_field`, `upper_field`, named as the owning IsValid names its fields).
struct ValueRule {
  enum class Bound { kNone, kOpen, kClosed };  // no bound, < or <=
  Bound lower_kind = Bound::kNone;
  double lower = 0.0;
  Bound upper_kind = Bound::kNone;
  double upper = 0.0;
  bool finite = false;                // NaN and +-inf break the rule too
  bool zero_is_default = false;       // 0 also holds: "use the default"
  const char* lower_field = nullptr;  // the lower bound is this field's value
  const char* upper_field = nullptr;  // the upper bound is this field's value

  // `lower_value` (`upper_value`) is the value of `lower_field` (`upper_field`; unused without one).
  bool Holds(double value, double lower_value = 0.0, double upper_value = 0.0) const {
    if (zero_is_default && value == 0.0) return true;
    if (finite && !std::isfinite(value)) return false;
    const double low = lower_field != nullptr ? lower_value : lower;
    const double high = upper_field != nullptr ? upper_value : upper;
    if (lower_kind == Bound::kClosed && !(value >= low)) return false;
    if (lower_kind == Bound::kOpen && !(value > low)) return false;
    if (upper_kind == Bound::kClosed && !(value <= high)) return false;
    if (upper_kind == Bound::kOpen && !(value < high)) return false;
    return true;
  }

  // The allowed values: ">= 2", "finite, > 0", "0 < value <= 1", "nx = 1",
  // "0 (default) or 2 <= degree <= 20"; `lower_name` (`upper_name`) names
  // `lower_field` (`upper_field`).
  std::string Range(const std::string& symbol, const std::string& lower_name = "",
                    const std::string& upper_name = "") const {
    const std::string bounds = Bounds(symbol, lower_name, upper_name);
    if (zero_is_default) return "0 (default) or " + bounds;
    if (bounds.empty()) return finite ? "finite" : "any value";
    return finite ? "finite, " + bounds : bounds;
  }

  // The words of a message: "must be >= 2", "must be finite and > 0",
  // "must satisfy 0 < value <= 1", "must be 0 (default) or 0 < grading < 1",
  // "must be 1".
  std::string Rule(const std::string& symbol, const std::string& lower_name = "",
                   const std::string& upper_name = "") const {
    if (Exact()) return "must be " + FormatShortest(lower);
    const std::string bounds = Bounds(symbol, lower_name, upper_name);
    if (zero_is_default) return "must be 0 (default) or " + bounds;
    const bool two_sided = lower_kind != Bound::kNone && upper_kind != Bound::kNone;
    if (bounds.empty()) return finite ? "must be finite" : "may be any value";
    return std::string(two_sided ? "must satisfy " : "must be ") + (finite ? "finite and " : "") + bounds;
  }

  // The rule as an IsValid states it of its field, finiteness aside:
  // "max_points >= 2", "max_steps >= max_points", "0 < switch_amplitude <= 1",
  // "ds_min <= ds_initial <= ds_max", "nx = 1".
  std::string Statement(const std::string& symbol) const {
    const std::string bounds = Bounds(symbol, "", "");
    const bool two_sided = lower_kind != Bound::kNone && upper_kind != Bound::kNone;
    return two_sided ? bounds : symbol + " " + bounds;
  }

 private:
  // One allowed value (Exactly).
  bool Exact() const {
    return lower_kind == Bound::kClosed && upper_kind == Bound::kClosed && lower_field == nullptr &&
           upper_field == nullptr && lower == upper;
  }
  std::string Bounds(const std::string& symbol, const std::string& lower_name, const std::string& upper_name) const {
    const std::string low =
        lower_field != nullptr ? (lower_name.empty() ? lower_field : lower_name) : FormatShortest(lower);
    const std::string high =
        upper_field != nullptr ? (upper_name.empty() ? upper_field : upper_name) : FormatShortest(upper);
    const char* below = lower_kind == Bound::kOpen ? "<" : "<=";
    const char* above = upper_kind == Bound::kOpen ? "<" : "<=";
    if (Exact()) return symbol + " = " + low;
    if (lower_kind != Bound::kNone && upper_kind != Bound::kNone) {
      return low + " " + below + " " + symbol + " " + above + " " + high;
    }
    if (lower_kind != Bound::kNone) return std::string(lower_kind == Bound::kOpen ? "> " : ">= ") + low;
    if (upper_kind != Bound::kNone) return std::string(above) + " " + high;
    return "";
  }
};

// value >= lower.
constexpr ValueRule AtLeast(double lower) { return {ValueRule::Bound::kClosed, lower, ValueRule::Bound::kNone, 0.0}; }
// Finite and > lower.
constexpr ValueRule FiniteAbove(double lower) {
  return {ValueRule::Bound::kOpen, lower, ValueRule::Bound::kNone, 0.0, true};
}
// value >= the value of `field` (a rule between two fields).
constexpr ValueRule AtLeastField(const char* field, bool finite = false) {
  return {ValueRule::Bound::kClosed, 0.0, ValueRule::Bound::kNone, 0.0, finite, false, field};
}
// The value of `lower_field` <= value <= the value of `upper_field`.
constexpr ValueRule BetweenFields(const char* lower_field, const char* upper_field) {
  return {ValueRule::Bound::kClosed, 0.0, ValueRule::Bound::kClosed, 0.0, false, false, lower_field, upper_field};
}
// value == exactly (an integer count that one choice fixes).
constexpr ValueRule Exactly(double exactly) {
  return {ValueRule::Bound::kClosed, exactly, ValueRule::Bound::kClosed, exactly};
}
// lower <= value <= upper.
constexpr ValueRule Between(double lower, double upper) {
  return {ValueRule::Bound::kClosed, lower, ValueRule::Bound::kClosed, upper};
}
// lower < value <= upper.
constexpr ValueRule AboveUpTo(double lower, double upper) {
  return {ValueRule::Bound::kOpen, lower, ValueRule::Bound::kClosed, upper};
}
// lower <= value <= upper, or 0 for "the default".
constexpr ValueRule ZeroOrBetween(double lower, double upper) {
  return {ValueRule::Bound::kClosed, lower, ValueRule::Bound::kClosed, upper, false, true};
}
// lower < value < upper, or 0 for "the default".
constexpr ValueRule ZeroOrStrictlyBetween(double lower, double upper) {
  return {ValueRule::Bound::kOpen, lower, ValueRule::Bound::kOpen, upper, false, true};
}

}  // namespace platebif

#endif  // PLATEBIF_IO_VALUE_RULE_H_
