#ifndef PLATEBIF_CLI_MODES_REPORT_H_
#define PLATEBIF_CLI_MODES_REPORT_H_

#include <optional>
#include <ostream>
#include <string>

#include "io/json_writer.h"
#include "problems/shape_field.h"
#include "problems/trivial_state_modes.h"
#include "settings/scene_file.h"
#include "studies/estimated_modes.h"

namespace platebif {

// What `platebif modes` found, with what it needs to say it.
struct ModesReport {
  SceneSetup setup;
  int basis_size = 0;  // n, the number of Ritz coefficients
  TrivialStateModes modes;
  // The error estimate of every value in `modes` (frequencies and
  // critical_loads parallel to those of `modes`).
  EstimatedModes estimate;
  // Character of each frequency's and critical load's mode (problems/shape_field.h),
  // parallel to modes.frequencies and modes.critical_loads; empty: not shown.
  std::vector<ModeCharacter> frequency_characters;
  std::vector<ModeCharacter> critical_characters;
};

// `value` with as many significant digits as its relative error estimate
// supports (one guard digit, at most 13), or "not certified" when it has none.
std::string FormatEstimated(double value, const RefinementError& error, double error_scale = 1.0);

// A value's estimate as JSON fields, the same in every command:
// error_estimate (relative; null when not certified), certified, and
// error_method or error_reason.
void WriteErrorJson(const RefinementError& error, JsonWriter* json);
// A JSON value field beside its estimate: the value when certified, else
// null; Uncertain is its complement, the field `uncertified_value`
// (docs/outputs.md), so that no number without an estimate passes for one.
std::optional<double> Certain(double value, const RefinementError& error);
std::optional<double> Uncertain(double value, const RefinementError& error);

// Why the critical-load list is empty ("" when it is not): a rest scene has
// no load; a rotation with r >= 0 stiffens every mode (proven, docs/model.md
// 6); for r < 0 the model has a critical speed, so an empty list is the
// basis's failure to resolve the root layer and is said to be.
std::string CriticalLoadNote(const ModesReport& report);

// The human-readable report: scene, discretization, a frequency table
// (varpi^2, varpi or "-" when unstable, Hz when physical, symmetry) and a
// critical-load table (lambda, physical load, symmetry, and the one-mode
// estimate of docs/model.md 4 beside the first).
void WriteModesText(const ModesReport& report, std::ostream& out);

// One JSON object (docs/modes_and_scenes.md): "scene", "discretization",
// "frequencies" [{index, varpi2, varpi, hz, symmetry, unstable}],
// "critical_loads" [{index, lambda, physical, symmetry}],
// "critical_loads_note", "one_mode_critical_load"; null for absent values.
void WriteModesJson(const ModesReport& report, std::ostream& out);

}  // namespace platebif

#endif  // PLATEBIF_CLI_MODES_REPORT_H_
