#ifndef PLATEBIF_CLI_OPTION_PARSING_H_
#define PLATEBIF_CLI_OPTION_PARSING_H_

#include <ostream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace platebif {

// How one subcommand presents itself; its section.key options are passed to
// ParseCommandLine separately (an options_description cannot be assigned).
struct CommandLineSpec {
  // One line, e.g. "platebif modes --scene FILE [--section.key value ...] [--json]".
  std::string usage;
  // What the command does, printed by --help under the usage line.
  std::string summary;
  // Registers the flag --json (ParsedCommandLine::json).
  bool accepts_json = false;
  // Sections (e.g. "continuation") that belong to other commands: a shared
  // scene file may hold them and this command skips them when reading the
  // file. On the command line they stay unknown options, hence errors.
  std::vector<std::string> ignored_file_sections;
};

struct ParsedCommandLine {
  // --help (or -h) was given: the help went to help_output and nothing was
  // parsed; the command should return 0.
  bool help_printed = false;
  bool json = false;        // --json
  std::string scene_file;   // --scene FILE; empty when not given
  // Every section.key option: command line first, then the scene file, so
  // the command line wins (store() keeps the first value); then notify()d.
  boost::program_options::variables_map values;
};

// Parses a subcommand's arguments (argv[0] is the command name and is
// skipped) against the general options --help/-h, --scene FILE and (if
// spec.accepts_json) --json, plus `options`, which the command composes from
// AddSceneOptions (problems/scene_file.h) and sections of its own. The scene
// file is INI read by boost::program_options::parse_config_file: [plate] then
// nu = 0.3 is plate.nu; only `options` may appear in it (not --scene, --json).
// Long options must be spelt out in full (no prefix guessing) and negative
// values may follow as a separate token (--motion.R -2).
//
// Throws UsageError (problems/usage_error.h), one line naming the option and
// the value, prefixed "scene file FILE: " when it came from the file:
//   unrecognised option '--plate.nuu'
//   scene file scenes/x.ini: unrecognised option 'plate.nuu'
//   plate.nu = abc: not a number          (ritz.nx = 1.5: not an integer)
//   scene file scenes/x.ini: no such file
// and Boost's own wording, prefixed the same way, for anything else (an
// option given twice, a missing value, a malformed line of the file).
ParsedCommandLine ParseCommandLine(int argc, const char* const argv[], const CommandLineSpec& spec,
                                   const boost::program_options::options_description& options,
                                   std::ostream& help_output);

}  // namespace platebif

#endif  // PLATEBIF_CLI_OPTION_PARSING_H_
