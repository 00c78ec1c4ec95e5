#ifndef PLATEBIF_SETTINGS_OPTION_TABLE_H_
#define PLATEBIF_SETTINGS_OPTION_TABLE_H_

#include <string>
#include <vector>

#include "io/value_rule.h"

namespace platebif {

// The one declaration of every section.key option a command takes: its name,
// type, default, help text (meaning, unit, allowed values), the rule a message
// states when a value breaks it, and the settings field it sets. The Boost
// registration, the scene-file reading, the validation messages and --help
// are generated from it (settings/option_registration.h).
//
// Defaults are read from default-constructed settings structs (SceneSetup,
// TraceSettings, EigenvalueLocus::Options), never written here: the struct
// is the one place a default is stated. A rule is checked once: either here
// (`check`, for a value the option layer owns) or by the IsValid of the
// options struct the option fills, which names the failing `field`.
enum class OptionType { kReal, kInteger, kFlag, kWord };

// A rule on a single given value that no lower layer checks.
enum class OptionCheck {
  kNone,         // no rule of its own, or its struct's IsValid checks it (see `field`)
  kFinite,       // finite
  kPositive,     // finite and > 0
  kNonNegative,  // finite and >= 0
  kOpenRange,    // lower < value < upper
  kAtLeast,      // value >= lower (integers)
};

struct OptionSpec {
  std::string name;  // "plate.nu": [plate] nu = ... in a scene file, --plate.nu on the command line
  OptionType type = OptionType::kReal;
  // The default as --help shows it, the shortest text that reads back as the
  // struct's value; empty when none is registered (an absent option then has
  // a meaning of its own, e.g. a default derived from other options).
  std::string default_text;
  // What it sets and its unit; the table appends the allowed values (from
  // `check`, or the rule of the struct's IsValid as `range`) and a derived
  // default (`default_note`), so that neither is written twice.
  std::string help;
  // "must satisfy -1 < nu < 0.5": the message's rule for a bad value; made
  // from `check` when the table owns the rule.
  std::string rule;
  OptionCheck check = OptionCheck::kNone;
  double lower = 0.0;  // kOpenRange, kAtLeast
  double upper = 0.0;  // kOpenRange
  // The field its value lands in, as the IsValid of that struct names it
  // ("continuation.ds_min" of BifurcationDiagramBuilder::Options); empty if none.
  std::string field;
  std::string caption;  // the --help group it is listed in; empty: the command's own options
  std::string symbol;   // kOpenRange: the value's name in the rule ("nu")
  // The allowed values in words when a struct's IsValid owns the rule
  // (">= 2"), made from that struct's constants.
  std::string range;
  // A default derived from other options or the struct ("default 0",
  // "default: chosen from --tol"), made from the constants that compute it.
  std::string default_note;
  // Its rules read the load range's end, which without continuation.to is
  // derived from the first critical load: a check made before that load is
  // known (settings/trace_options.h, CheckTraceOptionsBeforeTheWork) leaves
  // them to the full reading.
  bool needs_range_end = false;
};

// A table-owned check as a rule (io/value_rule.h): what the reader tests and
// what CheckRange and CheckRule state; a rule that always holds for kNone.
ValueRule CheckValueRule(const OptionSpec& spec);
// The allowed values of a table-owned check in words ("finite, > 0",
// "-1 < nu < 0.5", ">= 1"); empty for kNone.
std::string CheckRange(const OptionSpec& spec);
// The message rule of a table-owned check ("must be finite and > 0").
std::string CheckRule(const OptionSpec& spec);

using OptionTable = std::vector<OptionSpec>;

// scene.*, plate.*, motion.*, ritz.*, modes.* (settings/scene_file.h's SceneSetup).
const OptionTable& SceneOptionTable();
// continuation.*, output.* and --depth (settings/trace_settings.h's TraceSettings).
const OptionTable& TraceOptionTable();
// locus.* (studies/locus_study.h).
const OptionTable& LocusOptionTable();
// locus.ds_max's default: (to - from) / 100.
inline constexpr double kLocusStepsPerRange = 100.0;

// The entry of `name`; throws std::logic_error if the table lacks it.
const OptionSpec& FindOption(const OptionTable& table, const std::string& name);
// The entry whose value lands in `field`; nullptr if none does.
const OptionSpec* FindOptionOfField(const OptionTable& table, const std::string& field);
// "plate.nu = 0.7: must satisfy -1 < nu < 0.5".
std::string RuleMessage(const OptionSpec& spec, const std::string& value_text);

}  // namespace platebif

#endif  // PLATEBIF_SETTINGS_OPTION_TABLE_H_
