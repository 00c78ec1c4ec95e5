#include "cli/sweep_case_check.h"

#include <sstream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "cli/option_parsing.h"
#include "io/usage_error.h"
#include "settings/option_registration.h"
#include "settings/option_table.h"
#include "settings/scene_options.h"
#include "settings/tolerance_option.h"
#include "settings/trace_options.h"

namespace platebif {
namespace {

namespace po = boost::program_options;

// The options each command registers besides the scene's, as in its Run*Command
// (cli/modes_command.cc, trace_command.cc, locus_command.cc); their help texts
// are not shown here, so they are left empty.
void AddCommandOptions(const std::string& command, po::options_description* options, CommandLineSpec* spec) {
  if (command == "modes") {
    AddToleranceOption(options);
    options->add_options()("shapes", po::value<std::string>(), "")("output.grid", po::value<std::string>(), "");
    spec->accepts_json = true;
    spec->ignored_file_sections = {"continuation", "output"};
  } else if (command == "trace") {
    AddTraceOptions(options);
    AddToleranceOption(options);
    options->add_options()("out", po::value<std::string>(), "")("force", po::bool_switch(), "")(
        "plot", po::bool_switch(), "")("shapes", po::bool_switch(), "")("quiet", po::bool_switch(), "")(
        "verbose", po::bool_switch(), "");
  } else if (command == "locus") {
    AddOptionTable(LocusOptionTable(), options);
    options->add_options()("vary", po::value<std::string>(), "")("from", po::value<double>(), "")(
        "to", po::value<double>(), "")("out", po::value<std::string>(), "")("force", po::bool_switch(), "");
    spec->ignored_file_sections = {"continuation", "output"};
  } else {
    throw UsageError("--command " + command + ": a sweep runs modes, trace or locus");
  }
}

}  // namespace

void CheckSweepCaseArguments(const std::vector<std::string>& arguments) {
  if (arguments.empty()) throw UsageError("a sweep case has no command");
  po::options_description options;
  AddSceneOptions(&options);
  CommandLineSpec spec;
  AddCommandOptions(arguments.front(), &options, &spec);
  std::vector<const char*> argv;
  for (const std::string& argument : arguments) argv.push_back(argument.c_str());
  argv.push_back(nullptr);
  std::ostringstream help;
  OptionSources sources;
  try {
    const ParsedCommandLine parsed =
        ParseCommandLine(static_cast<int>(arguments.size()), argv.data(), spec, options, help);
    sources = parsed.sources;
    const SceneSetup setup = SceneSetupFromOptions(parsed.values);
    if (arguments.front() != "locus") ToleranceFromOptions(parsed.values, setup);
  } catch (const UsageError& error) {
    throw UsageError(sources.Describe(error));
  }
}

}  // namespace platebif
