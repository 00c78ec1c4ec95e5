#ifndef PLATEBIF_CLI_SWEEP_CASE_CHECK_H_
#define PLATEBIF_CLI_SWEEP_CASE_CHECK_H_

#include <string>
#include <vector>

namespace platebif {

// Checks, before any case of a sweep runs, that one case's arguments
// (`arguments` as after `platebif`: "modes", "--scene", FILE, "--plate.c",
// "0.5", ...) parse as `arguments[0]` (modes, trace, locus) parses them and
// give a valid scene (settings/scene_options.h) and tolerance: every option
// known, every value well formed and within its rule. Throws UsageError with
// the command's own message. What a command can only check against its
// direct solve (a trace's continuation range against the critical load) is
// left to the case, which then ends as a row with exit code 2.
void CheckSweepCaseArguments(const std::vector<std::string>& arguments);

}  // namespace platebif

#endif  // PLATEBIF_CLI_SWEEP_CASE_CHECK_H_
