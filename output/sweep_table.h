#ifndef PLATEBIF_OUTPUT_SWEEP_TABLE_H_
#define PLATEBIF_OUTPUT_SWEEP_TABLE_H_

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "io/json_reader.h"

namespace platebif {

// What became of one case of a sweep (docs/sweeps.md): its exit code read as
// a word, the status column of the table.
enum class SweepCaseStatus {
  kOk,           // exit 0: a result (a trace may still say "incomplete" in its own status)
  kFailed,       // exit 3: numerical failure, no result
  kBadInput,     // exit 2: the case's values were refused when it ran
  kError,        // exit 1: the environment (output not writable) or an internal error
  kInterrupted,  // exit 130: stopped by SIGINT/SIGTERM; runs again on resume
  kNotRun,       // not started (the sweep was interrupted first); runs on resume
};
std::string ToString(SweepCaseStatus status);  // "ok", "failed", "bad_input", "error", "interrupted", "not run"
SweepCaseStatus SweepCaseStatusOfExitCode(int exit_code);

// One case's record, DIR/cases/<K>.json: written once the case has finished.
struct SweepCaseRecord {
  std::size_t index = 0;
  std::vector<std::pair<std::string, std::string>> inputs;  // (section.key, value as passed)
  std::string command;                                      // modes, trace, locus
  std::vector<std::string> arguments;                       // after `platebif`, as run
  int exit_code = -1;                                       // -1: not run
  SweepCaseStatus status = SweepCaseStatus::kNotRun;
  std::string message;  // the command's stderr
  double seconds = 0.0;
  JsonValue result;  // modes: its --json; trace, locus: the case's summary.json; null on failure
  // trace: per branch of the summary, the last row of its CSV (the end the
  // branch reached): {label, lambda, physical, tip}; null otherwise.
  JsonValue branch_ends;
};

// The record as its file holds it (JSON, "schema": "platebif/2", "kind": "sweep_case").
std::string SweepCaseRecordText(const SweepCaseRecord& record);
// Reads one back; false with the reason for a file that is not one.
bool ParseSweepCaseRecord(const std::string& text, SweepCaseRecord* record, std::string* error);

// The tidy table: one row per case in case order, the columns
//   case, <every varied section.key>, status, exit_code, message,
// then the command's outputs under the names of its own JSON fields, a list
// element as <list>.<k>.<field> with k from 1 (docs/sweeps.md lists them):
//   modes  critical_loads.<k>.{lambda, physical, symmetry, error_estimate, certified},
//          frequencies.<k>.{varpi2, varpi, hz, symmetry, error_estimate, certified}, accuracy.*, discretization.*
//   trace  status.status, accuracy.states_status, special_points.<k>.{type, branch, lambda, physical, precision,
//          criticality, tip}, accuracy.critical_loads.<k>.{value, error_estimate}, accuracy.buckled_branches.<k>.*,
//          branch_ends.<k>.{label, lambda, physical, tip}
//   locus  summary.status, summary.points, vary, events.<k>.{type, <vary>, lambda, precision, converged}
// A list has as many column groups as its longest occurrence; shorter rows are null there.
// A field that no case has is left out.
struct SweepTable {
  std::vector<std::string> columns;
  std::vector<std::vector<JsonValue>> rows;
};
SweepTable MakeSweepTable(const std::vector<std::string>& varied_keys, const std::vector<SweepCaseRecord>& records);

// CSV: a header line, then a row per case; numbers in their shortest
// round-trip form (the text of the JSON they came from), null as nan (numbers) or empty (words), booleans 1 / 0, a cell
// with a comma or a quote in double quotes (RFC 4180), line breaks of a
// message as "; ".
std::string SweepTableCsv(const SweepTable& table);
// JSON Lines: one object per row, the columns as keys, numbers in their
// shortest round-trip form, null as null.
std::string SweepTableJsonLines(const SweepTable& table);

}  // namespace platebif

#endif  // PLATEBIF_OUTPUT_SWEEP_TABLE_H_
