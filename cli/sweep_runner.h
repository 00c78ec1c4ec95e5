#ifndef PLATEBIF_CLI_SWEEP_RUNNER_H_
#define PLATEBIF_CLI_SWEEP_RUNNER_H_

#include <cstddef>
#include <string>
#include <vector>

#include "cli/command_io.h"
#include "cli/sweep_plan.h"
#include "output/sweep_table.h"

namespace platebif {

// Runs one case in this process (RunPlatebifCommand with string streams of
// its own) and makes its record: the exit code, its status, the command's
// stderr as the message, and its result (modes: the --json report; trace and
// locus: DIR/cases/<K>/summary.json).
SweepCaseRecord RunSweepCase(const SweepPlan& plan, const std::string& directory, std::size_t index);

// DIR/cases/<K>.json, written atomically (io/atomic_file.h).
std::string SweepCaseRecordPath(const SweepPlan& plan, const std::string& directory, std::size_t index);
bool WriteSweepCaseRecord(const SweepPlan& plan, const std::string& directory, const SweepCaseRecord& record,
                          std::string* error);

struct SweepRunOptions {
  // Threads that run cases at once, >= 1.
  int jobs = 1;
  // No line per finished case on stderr.
  bool quiet = false;
};

struct SweepRunSummary {
  std::size_t finished = 0;  // records written
  std::size_t failed = 0;    // of them, cases whose status is not ok
  // Cases stopped by SIGINT/SIGTERM, and cases never started after it.
  std::vector<std::size_t> interrupted, not_run;
  std::string write_error;  // a record that could not be written (then the sweep stops)
};

// Runs `pending` (case indices, in order) on a pool of options.jobs threads;
// each finished case's record is written as it finishes. After SIGINT or
// SIGTERM (cli/interrupt_signal.h) no case starts, running cases stop at
// their safe point, and neither writes a record: a rerun runs them again.
// Progress on io.err: a line per finished case, or one status line
// rewritten in place on a terminal.
SweepRunSummary RunSweepCases(const SweepPlan& plan, const std::string& directory,
                              const std::vector<std::size_t>& pending, const SweepRunOptions& options,
                              const CommandIo& io);

// Counts of the rows of a written table.
struct SweepTableCounts {
  std::size_t ok = 0, failed = 0, missing = 0;
};

// The tidy table of every case from the records in DIR/cases/ (a case
// without one is "not run", or "interrupted" if listed), written atomically
// as DIR/sweep.csv and DIR/sweep.jsonl.
bool WriteSweepTables(const SweepPlan& plan, const std::string& directory, const std::vector<std::size_t>& interrupted,
                      SweepTableCounts* counts, std::string* error);

// The indices of the cases without a record in DIR/cases/.
std::vector<std::size_t> CasesWithoutRecord(const SweepPlan& plan, const std::string& directory);

}  // namespace platebif

#endif  // PLATEBIF_CLI_SWEEP_RUNNER_H_
