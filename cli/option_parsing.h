#ifndef PLATEBIF_CLI_OPTION_PARSING_H_
#define PLATEBIF_CLI_OPTION_PARSING_H_

#include <cstddef>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "io/usage_error.h"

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

// Where the options' values came from, so that a later message about one of
// them (SceneSetupFromOptions, TraceSettingsFromOptions) names the scene file
// and line when the value was read there.
struct OptionSources {
  std::string scene_file;                 // --scene FILE as given; empty when none
  std::map<std::string, int> file_lines;  // option -> line of the file whose value was used
  std::vector<std::string> file_text;     // the scene file's lines, for the column of an invisible character
  std::vector<std::string> arguments;     // the command's arguments; arguments[0] is the command's name

  // error.what(), prefixed "scene file FILE, line N: " when error.option()
  // took its value from the scene file (the command line wins, so an option
  // given in both is the command line's), as ReadableMessage shows it
  // (io/message_text.h: invisible characters named, long runs cut). When the
  // message quotes an invisible character of that line, or of a command-line
  // argument, its place is said: "scene file FILE, line 4, column 9 (counted
  // in characters): " or "command line, argument 3, column 4 (counted in
  // characters): " (argument 1 is the command's name, as $1 of a shell).
  std::string Describe(const UsageError& error) const;
};

struct ParsedCommandLine {
  // --help (or -h) was given: the help went to help_output and nothing was
  // parsed; the command should return 0.
  bool help_printed = false;
  bool json = false;       // --json
  std::string scene_file;  // --scene FILE; empty when not given
  // Every section.key option: command line first, then the scene file, so
  // the command line wins (store() keeps the first value); then notify()d.
  boost::program_options::variables_map values;
  OptionSources sources;
};

// The largest scene file read; a scene is a few hundred bytes of text.
constexpr std::size_t kMaxSceneFileBytes = 1 << 20;

// Parses a subcommand's arguments (argv[0] is the command name and is
// skipped) against the general options --help/-h, --scene FILE and (if
// spec.accepts_json) --json, plus `options`, which the command composes from
// AddSceneOptions (settings/scene_options.h) and sections of its own, then reads
// the scene file (StoreSceneText). Long options must be spelt out in full (no
// prefix guessing) and negative values may follow as a separate token
// (--motion.R -2).
//
// Every value of a number option is read strictly (io/number_text.h), on
// the command line as in the file: no trailing text, no NaN or infinity, no
// overflow, no fraction for an integer. Throws UsageError, one line naming
// the option and the value and, for a malformed value, the option's help
// text (its unit and allowed range):
//   unrecognised option '--plate.nuu'; did you mean '--plate.nu'?
//   plate.nu = abc: not a number (Poisson's ratio nu [-]; -1 < nu < 0.5)
//   plate.a = inf: not a finite number (length a [m], ...)
//   plate.a = 1e999: too large or too small in magnitude for a double (...)
//   ritz.nx = 12.5: not an integer (...)
//   --plate.nu is given twice (0.3, then 0.4); give it once
//   unexpected argument 'extra'; options are --section.key value
ParsedCommandLine ParseCommandLine(int argc, const char* const argv[], const CommandLineSpec& spec,
                                   const boost::program_options::options_description& options,
                                   std::ostream& help_output);

// Reads the text of scene file `path` into `values` (after the command line,
// which wins) and records in `sources` the line of every value it supplies.
// The grammar is io/ini_text.h's (Boost's INI: [plate] then nu = 0.3 is
// plate.nu); only `options` may appear (not --scene, --json), each at most
// once, each inside a section. The file must hold at least one option: an
// empty file or one of comments only is refused (without --scene a command
// uses the documented defaults). Throws UsageError prefixed "scene file PATH: "
// (the file as a whole) or "scene file PATH, line N: ":
//   is empty; ...                         holds no options ...; ...
//   is not a text file (NUL byte on line 1, column 7)
//   is not UTF-8 text (byte 0xff on line 2, column 6)
//   'nu 0.3' is neither a [section] header nor key = value
//   'nu' is outside any section (...); did you mean 'plate.nu'?
//   unrecognised option 'ritz.nu'; did you mean 'plate.nu'?
//   plate.nu is given twice (first on line 3); give it once
//   plate.nu = 0.3x: not a number (...)
// The same code serves --scene FILE and the fuzz target
// (fuzz/scene_parser_fuzzer.cc).
void StoreSceneText(const std::string& text, const std::string& path, const CommandLineSpec& spec,
                    const boost::program_options::options_description& options,
                    boost::program_options::variables_map* values, OptionSources* sources);

}  // namespace platebif

#endif  // PLATEBIF_CLI_OPTION_PARSING_H_
