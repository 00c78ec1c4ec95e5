#include "cli/option_parsing.h"

#include <filesystem>
#include <fstream>
#include <map>

#include "problems/usage_error.h"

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

// One line for a Boost parse error, in the form of problems/usage_error.h.
std::string DescribeBoostError(const po::error& error, const po::options_description& options) {
  if (const auto* unknown = dynamic_cast<const po::unknown_option*>(&error)) {
    return "unrecognised option '" + unknown->get_option_name() + "'";
  }
  if (const auto* invalid = dynamic_cast<const po::invalid_option_value*>(&error)) {
    const std::string name = StripDashes(invalid->get_option_name());
    const std::string value = ErrorSubstitutions::Find(*invalid, "value");
    return name + " = " + (value.empty() ? "''" : value) + ": " + ExpectedKind(options, name);
  }
  return error.what();
}

po::options_description GeneralOptions(const CommandLineSpec& spec) {
  po::options_description general("General options");
  general.add_options()
      ("help,h", "print this help (every option with its default and unit) and exit")
      ("scene", po::value<std::string>()->value_name("FILE"),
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
  out << "usage: " << spec.usage << "\n\n" << spec.summary << "\n\n" << all << "\n"
      << "Every section.key option may also be given in the scene file as\n"
      << "  [section]\n  key = value\n"
      << "The command line wins over the file. Unknown options are errors.\n";
}

bool InIgnoredSection(const std::string& name, const CommandLineSpec& spec) {
  const std::string section = name.substr(0, name.find('.'));
  for (const std::string& ignored : spec.ignored_file_sections) {
    if (section == ignored && name.size() > section.size()) return true;
  }
  return false;
}

void StoreSceneFile(const std::string& path, const CommandLineSpec& spec, const po::options_description& options,
                    po::variables_map* values) {
  const std::string where = "scene file " + path + ": ";
  std::error_code code;
  if (!std::filesystem::exists(path, code)) throw UsageError(where + "no such file");
  if (std::filesystem::is_directory(path, code)) throw UsageError(where + "is a directory, not a file");
  std::ifstream in(path);
  if (!in) throw UsageError(where + "cannot be read");
  try {
    // Unregistered options are let through only to skip the ignored
    // sections; any other is rejected below exactly as Boost would.
    const po::parsed_options parsed = po::parse_config_file(in, options, !spec.ignored_file_sections.empty());
    for (const po::option& option : parsed.options) {
      if (option.unregistered && !InIgnoredSection(option.string_key, spec)) {
        throw UsageError(where + "unrecognised option '" + option.string_key + "'");
      }
    }
    po::store(parsed, *values);
  } catch (const po::error& error) {
    throw UsageError(where + DescribeBoostError(error, options));
  }
}

}  // namespace

ParsedCommandLine ParseCommandLine(int argc, const char* const argv[], const CommandLineSpec& spec,
                                   const po::options_description& options, std::ostream& help_output) {
  po::options_description all;
  all.add(GeneralOptions(spec)).add(options);
  ParsedCommandLine parsed;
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
    po::store(options_given, parsed.values);
  } catch (const po::error& error) {
    throw UsageError(DescribeBoostError(error, all));
  }
  if (parsed.values.count("scene")) {
    parsed.scene_file = parsed.values["scene"].as<std::string>();
    StoreSceneFile(parsed.scene_file, spec, options, &parsed.values);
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
