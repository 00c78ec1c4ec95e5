#ifndef PLATEBIF_SETTINGS_TRACE_OPTIONS_H_
#define PLATEBIF_SETTINGS_TRACE_OPTIONS_H_

#include <boost/program_options.hpp>

#include "problems/scene.h"
#include "settings/trace_settings.h"

// Boost.Program_options glue of the trace options (TraceSettings,
// settings/trace_settings.h); the names and rules are TraceOptionTable()'s.

namespace platebif {

// Registers continuation.* and output.*, generated from TraceOptionTable().
void AddTraceOptions(boost::program_options::options_description* description);

// Reads and validates them for a scene; `first_critical_load` (lambda, from
// the direct eigen solve, or NaN) supplies the default continuation.to.
// Throws UsageError naming the option, its value and the rule.
TraceSettings TraceSettingsFromOptions(const boost::program_options::variables_map& values, const Scene& scene,
                                       int mode_count, double first_critical_load);

// The same rules before the direct eigen solve: all of them with
// continuation.to given; else those that do not depend on the range's
// default end (the first critical load). Throws as TraceSettingsFromOptions.
void CheckTraceOptionsBeforeTheWork(const boost::program_options::variables_map& values, const Scene& scene,
                                    int mode_count);

}  // namespace platebif

#endif  // PLATEBIF_SETTINGS_TRACE_OPTIONS_H_
