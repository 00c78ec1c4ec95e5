#include "cli/option_parsing.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>

#include "io/edit_distance.h"
#include "io/ini_text.h"
#include "io/message_text.h"
#include "io/number_text.h"
#include "io/text_file.h"
#include "settings/scene_file.h"

namespace platebif {
namespace {

namespace po = boost::program_options;

// Boost keeps the offending token of a parse error in a protected map and
// offers no getter; a member pointer named through a derived class is the
// standard-conforming way to read it. Never instantiated.
class ErrorSubstitutions : public po::error_with_option_name {
 public:
  static std::string Find(const po::error_with_option_name& error, const std::string& key) {
    const std::map<std::string, std::string>& substitutions = error.*(&ErrorSubstitutions::m_substitutions);
    const auto found = substitutions.find(key);
    return found == substitutions.end() ? std::string() : found->second;
  }
};

std::string StripDashes(const std::string& name) {
  const std::size_t first = name.find_first_not_of('-');
  return first == std::string::npos ? name : name.substr(first);
}

std::string Shown(const std::string& value) { return value.empty() ? "''" : value; }

std::string Lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// "plate.nu = abc" for a section.key option, "--tol abc" for a command-line one.
std::string NameAndValue(const std::string& name, const std::string& value) {
  return name.find('.') == std::string::npos ? "--" + name + " " + Shown(value) : name + " = " + Shown(value);
}

// "not a number" / "not an integer" by the declared type of the option.
std::string ExpectedKind(const po::options_description& options, const std::string& name) {
  const po::option_description* option = options.find_nothrow(name, false);
  if (option == nullptr) return "not a valid value";
  const po::value_semantic* semantic = option->semantic().get();
  if (dynamic_cast<const po::typed_value<double>*>(semantic)) return "not a number";
  if (dynamic_cast<const po::typed_value<int>*>(semantic)) return "not an integer";
  if (dynamic_cast<const po::typed_value<bool>*>(semantic)) return "not a boolean (true or false)";
  return "not a valid value";
}

// Why `text` is no value of a number option, or "" when it is one (or the
// option takes text). Boost's lexical_cast would take "nan", "inf" and
// "1e999" (as inf) for a double, so every number is read here first.
std::string ValueTextProblem(const po::option_description& option, const std::string& name, const std::string& text) {
  const po::value_semantic* semantic = option.semantic().get();
  std::string problem;
  if (dynamic_cast<const po::typed_value<double>*>(semantic)) {
    double value = 0.0;
    switch (ReadFiniteDouble(text, &value)) {
      case NumberText::kNumber: return "";
      case NumberText::kNotANumber: problem = "not a number"; break;
      case NumberText::kNotFinite: problem = "not a finite number"; break;
      case NumberText::kOutOfRange: problem = "too large or too small in magnitude for a double"; break;
    }
  } else if (dynamic_cast<const po::typed_value<int>*>(semantic)) {
    int value = 0;
    switch (ReadInteger(text, &value)) {
      case NumberText::kNumber: return "";
      case NumberText::kNotANumber:
      case NumberText::kNotFinite: problem = "not an integer"; break;
      case NumberText::kOutOfRange: problem = "too large in magnitude for an int"; break;
    }
  } else {
    return "";
  }
  return NameAndValue(name, text) + ": " + problem + " (" + option.description() + ")";
}

std::string KeyOf(const std::string& name) {
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

// The registered names a mistyped `name` most likely meant: the same name in
// another case (motion.omega), the same key in another section (ritz.nu ->
// plate.nu), or the nearest names by edit distance (plate.nuu -> plate.nu)
// within the typo threshold of the key, at most three of them.
std::vector<std::string> SuggestNamesAmong(const std::string& name, const std::vector<std::string>& candidates);

// As SuggestNamesAmong, with the scene's descriptive aliases (plate.thickness)
// as further candidates, each answered by the option it stands for (plate.h).
std::vector<std::string> SuggestNames(const std::string& name, const std::vector<std::string>& candidates) {
  std::vector<std::string> extended = candidates;
  for (const OptionAlias& alias : SceneOptionAliases()) {
    if (std::find(candidates.begin(), candidates.end(), alias.option) != candidates.end()) {
      extended.push_back(alias.alias);
    }
  }
  std::vector<std::string> suggestions;
  for (std::string suggestion : SuggestNamesAmong(name, extended)) {
    for (const OptionAlias& alias : SceneOptionAliases()) {
      if (suggestion == alias.alias) suggestion = alias.option;
    }
    if (std::find(suggestions.begin(), suggestions.end(), suggestion) == suggestions.end()) {
      suggestions.push_back(suggestion);
    }
  }
  return suggestions;
}

std::vector<std::string> SuggestNamesAmong(const std::string& name, const std::vector<std::string>& candidates) {
  // No option is this long: a pasted paragraph is not worth an O(n m) search.
  if (name.size() > 64) return {};
  for (const std::string& candidate : candidates) {
    if (Lower(candidate) == Lower(name)) return {candidate};
  }
  std::vector<std::string> moved;
  for (const std::string& candidate : candidates) {
    if (candidate.find('.') != std::string::npos && Lower(KeyOf(candidate)) == Lower(KeyOf(name))) {
      moved.push_back(candidate);
    }
  }
  if (!moved.empty() && moved.size() <= 3) return moved;
  std::vector<std::string> nearest = NearestCandidates(name, candidates, TypoThreshold(KeyOf(name)));
  if (nearest.size() > 3) nearest.clear();
  return nearest;
}

std::vector<std::string> LongNames(const po::options_description& options, bool sectioned_only) {
  std::vector<std::string> names;
  for (const auto& option : options.options()) {
    const std::string& name = option->long_name();
    if (name.empty() || (sectioned_only && name.find('.') == std::string::npos)) continue;
    names.push_back(name);
  }
  return names;
}

// "; did you mean 'plate.nu'?" or "".
std::string DidYouMean(const std::vector<std::string>& suggestions, const std::string& prefix) {
  if (suggestions.empty()) return "";
  std::vector<std::string> shown;
  for (const std::string& suggestion : suggestions) shown.push_back(prefix + suggestion);
  return "; did you mean " + QuotedAlternatives(shown) + "?";
}

// One line for a Boost parse error of the command line, in the form of
// io/usage_error.h.
std::string DescribeBoostError(const po::error& error, const po::options_description& options) {
  if (const auto* unknown = dynamic_cast<const po::unknown_option*>(&error)) {
    const std::string given = unknown->get_option_name();
    std::string message = "unrecognised option '" + given + "'";
    if (given.rfind("--", 0) == 0)
      message += DidYouMean(SuggestNames(StripDashes(given), LongNames(options, false)), "--");
    return message;
  }
  if (const auto* invalid = dynamic_cast<const po::invalid_option_value*>(&error)) {
    const std::string name = StripDashes(invalid->get_option_name());
    return NameAndValue(name, ErrorSubstitutions::Find(*invalid, "value")) + ": " + ExpectedKind(options, name);
  }
  if (const auto* syntax = dynamic_cast<const po::invalid_command_line_syntax*>(&error)) {
    const std::string name = syntax->get_option_name();
    if (syntax->kind() == po::invalid_syntax::missing_parameter) return name + ": missing its value";
    if (syntax->kind() == po::invalid_syntax::extra_parameter) return name + " takes no value";
  }
  return error.what();
}

po::options_description GeneralOptions(const CommandLineSpec& spec) {
  po::options_description general("General options");
  general.add_options()("help,h", "print this help (every option with its default and unit) and exit")(
      "scene", po::value<std::string>()->value_name("FILE"),
      "read section.key options from the INI file FILE ([plate] then nu = 0.3); the command line "
      "wins over the file");
  if (spec.accepts_json) {
    general.add_options()("json", po::bool_switch(), "print one JSON object instead of text");
  }
  return general;
}

bool HelpRequested(int argc, const char* const argv[]) {
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--help" || argument == "-h") return true;
  }
  return false;
}

void PrintHelp(const CommandLineSpec& spec, const po::options_description& all, std::ostream& out) {
  out << "usage: " << spec.usage << "\n\n"
      << spec.summary << "\n\n"
      << all << "\n"
      << "Every section.key option may also be given in the scene file as\n"
      << "  [section]\n  key = value\n"
      << "The command line wins over the file. Unknown options are errors.\n";
}

bool InIgnoredSection(const std::string& section, const CommandLineSpec& spec) {
  return std::find(spec.ignored_file_sections.begin(), spec.ignored_file_sections.end(), section) !=
         spec.ignored_file_sections.end();
}

// Checks the command line's options before store(): each given once, each
// number well formed.
void CheckCommandLineOptions(const po::parsed_options& given, const po::options_description& all) {
  std::map<std::string, std::string> first_value;
  for (const po::option& option : given.options) {
    if (option.string_key.empty()) continue;
    const std::string value = option.value.empty() ? "" : option.value.front();
    const auto [previous, inserted] = first_value.emplace(option.string_key, value);
    if (!inserted) {
      const bool has_values = !previous->second.empty() || !value.empty();
      throw UsageError("--" + option.string_key + " is given twice" +
                       (has_values ? " (" + Shown(previous->second) + ", then " + Shown(value) + ")" : "") +
                       "; give it once");
    }
    const po::option_description* description = all.find_nothrow(option.string_key, false);
    if (description == nullptr || option.value.size() != 1) continue;
    const std::string problem = ValueTextProblem(*description, option.string_key, value);
    if (!problem.empty()) throw UsageError(option.string_key, problem);
  }
}

// "scene file x.ini: no such file", with the nearest file of that directory
// when the name looks mistyped (paper_translaton.ini).
std::string NoSuchFileMessage(const std::string& path) {
  namespace fs = std::filesystem;
  std::string message = "scene file " + path + ": no such file";
  const fs::path given(path);
  const std::string name = given.filename().string();
  if (name.empty() || name.size() > 255) return message;
  std::error_code code;
  const fs::path directory = given.has_parent_path() ? given.parent_path() : fs::path(".");
  std::vector<std::string> names;
  fs::directory_iterator entry(directory, code), end;
  for (int seen = 0; !code && entry != end && seen < 1000; entry.increment(code), ++seen) {
    if (entry->is_regular_file(code)) names.push_back(entry->path().filename().string());
  }
  std::sort(names.begin(), names.end());
  std::vector<std::string> nearest = NearestCandidates(name, names, TypoThreshold(name));
  if (nearest.empty() || nearest.size() > 3) return message;
  for (std::string& candidate : nearest) candidate = (given.parent_path() / candidate).string();
  return message + "; did you mean " + QuotedAlternatives(nearest) + "?";
}

// ", column C (counted in characters)" of the invisible character `message` quotes from `text`, or "".
std::string InvisibleColumn(const std::string& text, const std::string& message) {
  const std::size_t column = InvisibleCharacterColumn(text, message);
  return column == 0 ? "" : ", column " + std::to_string(column) + " (counted in characters)";
}

// "command line, argument N, column C (counted in characters): " for the
// first argument whose invisible character `message` quotes, or "".
std::string ArgumentPlace(const std::vector<std::string>& arguments, const std::string& message) {
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string column = InvisibleColumn(arguments[i], message);
    if (!column.empty()) return "command line, argument " + std::to_string(i + 1) + column + ": ";
  }
  return "";
}

// The text's lines without their line ends (LF, CR LF), and without the
// byte order mark that may start a file (ParseIniText skips it; an editor
// does not show it).
std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

// "scene file FILE, line N[, column C (counted in characters)]: " + message.
std::string AtFileLine(const std::string& path, const std::vector<std::string>& lines, int line,
                       const std::string& message) {
  const std::string column =
      line >= 1 && line <= static_cast<int>(lines.size()) ? InvisibleColumn(lines[line - 1], message) : "";
  return "scene file " + path + ", line " + std::to_string(line) + column + ": " + message;
}

void StoreSceneFile(const std::string& path, const CommandLineSpec& spec, const po::options_description& options,
                    po::variables_map* values, OptionSources* sources) {
  std::string text, error;
  if (!ReadSmallFile(path, kMaxSceneFileBytes, &text, &error)) {
    if (error == "no such file") throw UsageError(NoSuchFileMessage(path));
    if (error.rfind("is larger than", 0) == 0) error += "; a scene file is a few lines of text";
    throw UsageError("scene file " + path + ": " + error);
  }
  StoreSceneText(text, path, spec, options, values, sources);
}

}  // namespace

std::string OptionSources::Describe(const UsageError& error) const {
  const auto found = file_lines.find(error.option());
  if (error.option().empty() || found == file_lines.end()) {
    return ReadableMessage(ArgumentPlace(arguments, error.what()) + error.what());
  }
  return ReadableMessage(AtFileLine(scene_file, file_text, found->second, error.what()));
}

void StoreSceneText(const std::string& text, const std::string& path, const CommandLineSpec& spec,
                    const po::options_description& options, po::variables_map* values, OptionSources* sources) {
  const std::string file = "scene file " + path;
  const std::vector<std::string> lines = SplitLines(text);
  const auto at = [&](int line, const std::string& message) { return AtFileLine(path, lines, line, message); };
  std::vector<IniEntry> entries;
  IniError syntax;
  if (!ParseIniText(text, &entries, &syntax)) {
    throw UsageError(syntax.line == 0 ? file + ": " + syntax.message : at(syntax.line, syntax.message));
  }
  if (entries.empty()) {
    const bool blank = text.find_first_not_of(" \t\r\n") == std::string::npos;
    throw UsageError(file + ": " +
                     (blank ? std::string("is empty") : "holds no options, only comments or section headers") +
                     "; give at least one [section] and key = value, or leave out --scene for the documented "
                     "defaults");
  }
  const std::vector<std::string> known = LongNames(options, true);
  std::map<std::string, int> first_line;
  std::vector<const IniEntry*> taken;
  for (const IniEntry& entry : entries) {
    const std::string name = entry.Name();
    if (entry.section.empty()) {
      throw UsageError(at(entry.line, "'" + entry.key +
                                          "' is outside any section (a scene file needs [section] before key = value)" +
                                          DidYouMean(SuggestNames(name, known), "")));
    }
    const po::option_description* option = options.find_nothrow(name, false);
    if (option == nullptr && InIgnoredSection(entry.section, spec)) continue;
    if (option == nullptr) {
      throw UsageError(
          at(entry.line, "unrecognised option '" + name + "'" + DidYouMean(SuggestNames(name, known), "")));
    }
    const auto [previous, inserted] = first_line.emplace(name, entry.line);
    if (!inserted) {
      throw UsageError(at(
          entry.line, name + " is given twice (first on line " + std::to_string(previous->second) + "); give it once"));
    }
    const std::string problem = ValueTextProblem(*option, name, entry.value);
    if (!problem.empty()) throw UsageError(at(entry.line, problem));
    taken.push_back(&entry);
  }
  sources->scene_file = path;
  sources->file_text = lines;
  for (const IniEntry* entry : taken) {
    const std::string name = entry->Name();
    // The command line's value stands (store() skips this one).
    const auto existing = values->find(name);
    const bool overridden = existing != values->end() && !existing->second.defaulted() && !existing->second.empty();
    po::parsed_options parsed(&options);
    po::option option(name, {entry->value});
    option.original_tokens = {name, entry->value};
    parsed.options.push_back(option);
    try {
      po::store(parsed, *values);
    } catch (const po::invalid_option_value& error) {
      throw UsageError(at(entry->line, NameAndValue(name, entry->value) + ": " + ExpectedKind(options, name)));
    } catch (const po::error& error) {
      throw UsageError(at(entry->line, name + ": " + error.what()));
    }
    if (!overridden) sources->file_lines[name] = entry->line;
  }
}

ParsedCommandLine ParseCommandLine(int argc, const char* const argv[], const CommandLineSpec& spec,
                                   const po::options_description& options, std::ostream& help_output) {
  po::options_description all;
  all.add(GeneralOptions(spec)).add(options);
  ParsedCommandLine parsed;
  parsed.sources.arguments.assign(argv, argv + argc);
  if (HelpRequested(argc, argv)) {
    PrintHelp(spec, all, help_output);
    parsed.help_printed = true;
    return parsed;
  }
  // No prefix guessing: --plate.n must not silently mean --plate.nu.
  const int style = po::command_line_style::unix_style & ~po::command_line_style::allow_guessing;
  try {
    const po::parsed_options options_given = po::command_line_parser(argc, argv).options(all).style(style).run();
    // Without a positional description Boost keeps stray tokens unnamed and
    // store() would drop them silently.
    const std::vector<std::string> stray = po::collect_unrecognized(options_given.options, po::include_positional);
    if (!stray.empty()) {
      throw UsageError("unexpected argument '" + stray.front() + "'; options are --section.key value");
    }
    CheckCommandLineOptions(options_given, all);
    po::store(options_given, parsed.values);
  } catch (const po::error& error) {
    const std::string message = DescribeBoostError(error, all);
    throw UsageError(ArgumentPlace(parsed.sources.arguments, message) + message);
  } catch (const UsageError& error) {
    throw UsageError(ArgumentPlace(parsed.sources.arguments, error.what()) + error.what());
  }
  if (parsed.values.count("scene")) {
    parsed.scene_file = parsed.values["scene"].as<std::string>();
    StoreSceneFile(parsed.scene_file, spec, options, &parsed.values, &parsed.sources);
  }
  try {
    po::notify(parsed.values);
  } catch (const po::error& error) {
    throw UsageError(DescribeBoostError(error, all));
  }
  parsed.json = spec.accepts_json && parsed.values["json"].as<bool>();
  return parsed;
}

}  // namespace platebif
