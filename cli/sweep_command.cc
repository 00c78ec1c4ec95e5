#include "cli/sweep_command.h"

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli/exit_codes.h"
#include "cli/interrupt_signal.h"
#include "cli/option_parsing.h"
#include "cli/sweep_case_check.h"
#include "cli/sweep_plan.h"
#include "cli/sweep_runner.h"
#include "io/atomic_file.h"
#include "io/message_text.h"
#include "io/number_text.h"
#include "io/text_file.h"
#include "io/usage_error.h"
#include "settings/sweep_grid.h"

namespace platebif {
namespace {

const char kUsage[] =
    "usage: platebif sweep --scene FILE --vary KEY=SPEC [--vary ...] [--zip] [--command modes|trace|locus]\n"
    "                      --out DIR [--jobs N] [--force] [--quiet] [-- options for every case]\n"
    "       platebif sweep --scene FILE --vary ... --emit DIR     (case list, GNU parallel and Slurm scripts)\n"
    "       platebif sweep --out DIR --case K                     (one case of the sweep recorded in DIR)\n"
    "       platebif sweep --gather DIR                           (the table of the records in DIR)\n\n"
    "Runs the command (default modes) for every case of the grid in this process, on N threads\n"
    "(default: the machine's cores), and writes DIR/sweep.csv and DIR/sweep.jsonl: one row per case\n"
    "with every varied option, the status, exit code and message, and every output with its error\n"
    "estimate. SPEC: a list 0,0.3,0.45; a range first:last:count (both ends included); log:first:last:count.\n"
    "The grid is crossed (the first --vary slowest), --zip pairs the values. Rerunning the same sweep\n"
    "into DIR runs only the cases without a record; --force replaces a sweep directory. docs/sweeps.md.\n";

struct SweepOptions {
  std::string scene_file, out, emit, gather, command = "modes";
  std::vector<std::string> vary, extra;
  std::optional<std::size_t> case_index;
  bool zip = false, force = false, quiet = false, help = false;
  int jobs = 0;  // 0: std::thread::hardware_concurrency()
};

std::string ValueOf(const std::vector<std::string>& arguments, std::size_t* k) {
  if (*k + 1 >= arguments.size()) throw UsageError(arguments[*k] + ": missing its value");
  return arguments[++*k];
}

int PositiveInteger(const std::string& option, const std::string& text, int lowest) {
  int value = 0;
  if (ReadInteger(text, &value) != NumberText::kNumber || value < lowest) {
    throw UsageError(option + " " + text + ": must be an integer >= " + std::to_string(lowest));
  }
  return value;
}

SweepOptions ParseSweepOptions(const std::vector<std::string>& arguments) {
  SweepOptions options;
  for (std::size_t k = 1; k < arguments.size(); ++k) {
    const std::string& argument = arguments[k];
    if (argument == "--") {
      options.extra.assign(arguments.begin() + static_cast<long>(k) + 1, arguments.end());
      break;
    } else if (argument == "--help" || argument == "-h") {
      options.help = true;
    } else if (argument == "--scene") {
      options.scene_file = ValueOf(arguments, &k);
    } else if (argument == "--vary") {
      options.vary.push_back(ValueOf(arguments, &k));
    } else if (argument == "--command") {
      options.command = ValueOf(arguments, &k);
    } else if (argument == "--out") {
      options.out = ValueOf(arguments, &k);
    } else if (argument == "--emit") {
      options.emit = ValueOf(arguments, &k);
    } else if (argument == "--gather") {
      options.gather = ValueOf(arguments, &k);
    } else if (argument == "--jobs") {
      options.jobs = PositiveInteger("--jobs", ValueOf(arguments, &k), 1);
    } else if (argument == "--case") {
      options.case_index = static_cast<std::size_t>(PositiveInteger("--case", ValueOf(arguments, &k), 0));
    } else if (argument == "--zip") {
      options.zip = true;
    } else if (argument == "--force") {
      options.force = true;
    } else if (argument == "--quiet") {
      options.quiet = true;
    } else {
      throw UsageError("unexpected argument '" + argument +
                       "'; sweep options are --scene, --vary, --zip, --command, --out, --jobs, --force, --quiet, "
                       "--emit, --case, --gather; options for every case follow --");
    }
  }
  if (options.command != "modes" && options.command != "trace" && options.command != "locus") {
    throw UsageError("--command " + options.command + ": a sweep runs modes, trace or locus");
  }
  return options;
}

SweepPlan PlanOf(const SweepOptions& options) {
  if (options.scene_file.empty()) throw UsageError("--scene: missing; give the scene file every case starts from");
  std::string text, error;
  if (!ReadSmallFile(options.scene_file, kMaxSceneFileBytes, &text, &error)) {
    throw UsageError("--scene " + options.scene_file + ": " + error);
  }
  std::vector<SweepAxis> axes;
  for (const std::string& vary : options.vary) axes.push_back(ParseSweepAxis(vary));
  SweepPlan plan;
  plan.command = options.command;
  plan.scene_file = std::filesystem::absolute(options.scene_file).lexically_normal().string();
  plan.scene_hash = ContentHash(text);
  plan.grid = MakeSweepGrid(std::move(axes), options.zip);
  plan.extra = options.extra;
  return plan;
}

// Every case must parse before any runs (docs/sweeps.md).
void CheckEveryCase(const SweepPlan& plan, const std::string& directory) {
  for (std::size_t k = 0; k < plan.grid.CaseCount(); ++k) {
    try {
      CheckSweepCaseArguments(SweepCaseCommandLine(plan, directory, k));
    } catch (const UsageError& error) {
      throw UsageError("case " + std::to_string(k) + " (" + DescribeSweepCase(plan.grid, k) + "): " + error.what());
    }
  }
}

bool ReadPlan(const std::string& directory, SweepPlan* plan, std::string* error) {
  std::string text;
  const std::string path = directory + "/sweep.json";
  if (!ReadSmallFile(path, kMaxSceneFileBytes * 64, &text, error)) return false;
  if (!ParseSweepPlan(text, plan, error)) {
    *error = path + ": " + *error;
    return false;
  }
  return true;
}

bool IsEmptyDirectory(const std::string& path) {
  std::error_code code;
  return std::filesystem::is_directory(path, code) && std::filesystem::is_empty(path, code);
}

// A new sweep directory appears whole: sweep.json and cases/ staged, then
// renamed into place with the marker of a platebif output directory.
int CreateSweepDirectory(const SweepPlan& plan, const std::string& directory, bool replace, const CommandIo& io) {
  StagingDirectory staging(directory);
  std::string error;
  if (!staging.Open(replace, &error)) {
    io.err << "platebif sweep: " << error << "\n";
    return staging.refused() ? kExitBadInput : kExitFailure;
  }
  std::error_code code;
  std::filesystem::create_directory(staging.path() + "/cases", code);
  if (code || !WriteFileAtomically(staging.path() + "/sweep.json", SweepPlanText(plan), &error) ||
      !staging.Commit(&error)) {
    io.err << "platebif sweep: " << directory << ": " << (code ? code.message() : error) << "\n";
    return kExitFailure;
  }
  return kExitSuccess;
}

// The directory ready for `plan`: created, resumed (the same sweep), or
// replaced with --force; a different sweep without --force is refused.
int PrepareSweepDirectory(const SweepPlan& plan, const std::string& directory, bool force, const CommandIo& io) {
  std::error_code code;
  if (!std::filesystem::exists(directory, code)) return CreateSweepDirectory(plan, directory, false, io);
  if (IsEmptyDirectory(directory)) return CreateSweepDirectory(plan, directory, true, io);
  SweepPlan recorded;
  std::string error;
  if (!ReadPlan(directory, &recorded, &error)) {
    io.err << "platebif sweep: --out " << directory << " exists and is not a sweep directory (" << error
           << "); give another directory, or move it away yourself\n";
    return kExitBadInput;
  }
  if (recorded.SameSweepAs(plan)) return kExitSuccess;
  if (!force) {
    io.err << "platebif sweep: --out " << directory
           << " holds a different sweep (its sweep.json records another command, scene content, grid or extra "
              "options); give another directory, or --force to replace it\n";
    return kExitBadInput;
  }
  return CreateSweepDirectory(plan, directory, true, io);
}

int WriteTables(const SweepPlan& plan, const std::string& directory, const std::vector<std::size_t>& interrupted,
                SweepTableCounts* counts, const CommandIo& io) {
  std::string error;
  if (!WriteSweepTables(plan, directory, interrupted, counts, &error)) {
    io.err << "platebif sweep: the table of " << directory << " was not written: " << error << "\n";
    return kExitFailure;
  }
  return kExitSuccess;
}

int RunSweep(const SweepOptions& options, const CommandIo& io) {
  if (options.out.empty()) throw UsageError("--out: missing; give the sweep's directory (--out DIR)");
  const SweepPlan plan = PlanOf(options);
  CheckEveryCase(plan, options.out);
  if (const int code = PrepareSweepDirectory(plan, options.out, options.force, io)) return code;
  // Held for the whole sweep, so a signal between two cases is kept when the
  // sweep runs in a process whose main() holds none (cli/interrupt_signal.h).
  const InterruptSignal interrupt;
  const std::vector<std::size_t> pending = CasesWithoutRecord(plan, options.out);
  const std::size_t total = plan.grid.CaseCount();
  if (!options.quiet && pending.size() < total) {
    io.err << "platebif sweep: resuming: " << total - pending.size() << " of " << total
           << " cases have their record; running the other " << pending.size() << "\n";
  }
  SweepRunOptions run;
  run.jobs = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  run.quiet = options.quiet;
  const SweepRunSummary summary = RunSweepCases(plan, options.out, pending, run, io);
  SweepTableCounts counts;
  if (const int code = WriteTables(plan, options.out, summary.interrupted, &counts, io)) return code;
  if (!summary.write_error.empty()) {
    io.err << "platebif sweep: a case record was not written: " << summary.write_error << "\n";
    return kExitFailure;
  }
  if (interrupt.Requested()) {
    io.err << "platebif sweep: interrupted by " << interrupt.SignalName() << ": " << counts.ok + counts.failed << " of "
           << total << " cases done, the table written for them; rerun the same command to resume\n";
    return kExitInterrupted;
  }
  if (!options.quiet || counts.failed > 0) {
    io.err << "platebif sweep: " << total << " cases, " << counts.ok << " ok, " << counts.failed << " failed; table in "
           << options.out << "/sweep.csv and sweep.jsonl\n";
  }
  return counts.failed > 0 ? kExitNumerical : kExitSuccess;
}

int RunOneCase(const SweepOptions& options, const CommandIo& io) {
  if (options.out.empty()) throw UsageError("--case needs --out DIR, the directory of the recorded sweep");
  SweepPlan plan;
  std::string error, text;
  if (!ReadPlan(options.out, &plan, &error)) throw UsageError("--out " + options.out + ": " + error);
  const std::size_t index = *options.case_index;
  if (index >= plan.grid.CaseCount()) {
    throw UsageError("--case " + std::to_string(index) + ": the sweep has cases 0 to " +
                     std::to_string(plan.grid.CaseCount() - 1));
  }
  if (!ReadSmallFile(plan.scene_file, kMaxSceneFileBytes, &text, &error) || ContentHash(text) != plan.scene_hash) {
    throw UsageError("--case: the scene file " + plan.scene_file + " is not the one the sweep recorded (" +
                     (error.empty() ? "its content changed" : error) + ")");
  }
  if (access(SweepCaseRecordPath(plan, options.out, index).c_str(), F_OK) == 0) {
    if (!options.quiet) io.err << "platebif sweep: case " << index << " has its record already\n";
    return kExitSuccess;
  }
  const InterruptSignal interrupt;
  const SweepCaseRecord record = RunSweepCase(plan, options.out, index);
  if (record.status == SweepCaseStatus::kInterrupted) return kExitInterrupted;
  if (!WriteSweepCaseRecord(plan, options.out, record, &error)) {
    io.err << "platebif sweep: " << error << "\n";
    return kExitFailure;
  }
  return record.status == SweepCaseStatus::kOk ? kExitSuccess : kExitNumerical;
}

int Gather(const SweepOptions& options, const CommandIo& io) {
  SweepPlan plan;
  std::string error;
  if (!ReadPlan(options.gather, &plan, &error)) throw UsageError("--gather " + options.gather + ": " + error);
  SweepTableCounts counts;
  if (const int code = WriteTables(plan, options.gather, {}, &counts, io)) return code;
  if (!options.quiet || counts.failed + counts.missing > 0) {
    io.err << "platebif sweep: " << plan.grid.CaseCount() << " cases, " << counts.ok << " ok, " << counts.failed
           << " failed, " << counts.missing << " without a record (not run); table in " << options.gather
           << "/sweep.csv and sweep.jsonl\n";
  }
  return counts.failed + counts.missing > 0 ? kExitNumerical : kExitSuccess;
}

std::string ExecutablePath() {
  std::error_code code;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", code);
  return !code && self.filename() == "platebif" ? self.string() : "platebif";
}

std::string ShellQuoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::string CaseListText(const SweepPlan& plan) {
  std::string text;
  for (std::size_t k = 0; k < plan.grid.CaseCount(); ++k) {
    text += plan.CaseName(k);
    for (const auto& [key, value] : plan.grid.Case(k)) text += " " + key + "=" + value;
    text += "\n";
  }
  return text;
}

std::string ParallelScript(const SweepPlan& plan, const std::string& executable) {
  const std::string last = std::to_string(plan.grid.CaseCount() - 1);
  return "#!/bin/sh\n"
         "# Runs every case of the sweep recorded in this directory with GNU parallel, then\n"
         "# gathers the records into sweep.csv and sweep.jsonl (docs/sweeps.md). JOBS (default:\n"
         "# every core) and PLATEBIF (the executable) may be set in the environment.\n"
         "cd \"$(dirname \"$0\")\" || exit 1\n"
         "if [ -z \"${PLATEBIF:-}\" ]; then PLATEBIF=" +
         ShellQuoted(executable) +
         "; fi\n"
         "seq 0 " +
         last +
         " | parallel --will-cite --jobs \"${JOBS:-100%}\" --halt never \\\n"
         "  \"$PLATEBIF\" sweep --quiet --out . --case {}\n"
         "\"$PLATEBIF\" sweep --gather .\n";
}

std::string SlurmScript(const SweepPlan& plan, const std::string& directory, const std::string& executable) {
  const std::string absolute = std::filesystem::absolute(directory).lexically_normal().string();
  return "#!/bin/bash\n"
         "# A Slurm job array over the cases of the sweep recorded in this directory; each task\n"
         "# runs one case and writes its record. Submit, then gather once all tasks ended:\n"
         "#   jid=$(sbatch --parsable slurm.sbatch)\n"
         "#   sbatch --dependency=afterany:$jid --wrap \"platebif sweep --gather " +
         absolute +
         "\"\n"
         "#SBATCH --job-name=platebif-sweep\n"
         "#SBATCH --array=0-" +
         std::to_string(plan.grid.CaseCount() - 1) +
         "\n"
         "#SBATCH --ntasks=1\n"
         "#SBATCH --cpus-per-task=1\n"
         "#SBATCH --output=" +
         absolute +
         "/logs/%A_%a.out\n"
         "if [ -z \"${PLATEBIF:-}\" ]; then PLATEBIF=" +
         ShellQuoted(executable) +
         "; fi\n"
         "exec \"$PLATEBIF\" sweep --quiet --out " +
         ShellQuoted(absolute) + " --case \"$SLURM_ARRAY_TASK_ID\"\n";
}

int Emit(const SweepOptions& options, const CommandIo& io) {
  const SweepPlan plan = PlanOf(options);
  CheckEveryCase(plan, options.emit);
  if (const int code = PrepareSweepDirectory(plan, options.emit, options.force, io)) return code;
  const std::string executable = ExecutablePath();
  std::string error;
  std::error_code code;
  std::filesystem::create_directory(options.emit + "/logs", code);
  if (code || !WriteFileAtomically(options.emit + "/cases.txt", CaseListText(plan), &error) ||
      !WriteFileAtomically(options.emit + "/parallel.sh", ParallelScript(plan, executable), &error) ||
      !WriteFileAtomically(options.emit + "/slurm.sbatch", SlurmScript(plan, options.emit, executable), &error)) {
    io.err << "platebif sweep: --emit " << options.emit << ": " << (code ? code.message() : error) << "\n";
    return kExitFailure;
  }
  std::filesystem::permissions(options.emit + "/parallel.sh", std::filesystem::perms::owner_exec,
                               std::filesystem::perm_options::add, code);
  if (!options.quiet) {
    io.err << "platebif sweep: " << plan.grid.CaseCount() << " cases recorded in " << options.emit
           << "; run them with sh " << options.emit << "/parallel.sh (GNU parallel) or sbatch " << options.emit
           << "/slurm.sbatch (Slurm), then platebif sweep --gather " << options.emit << "\n";
  }
  return kExitSuccess;
}

int Dispatch(const SweepOptions& options, const CommandIo& io) {
  const int modes = !options.emit.empty() + !options.gather.empty() + options.case_index.has_value();
  if (modes > 1) throw UsageError("--emit, --case and --gather: give at most one");
  if (!options.gather.empty()) return Gather(options, io);
  if (options.case_index) return RunOneCase(options, io);
  if (!options.emit.empty()) return Emit(options, io);
  return RunSweep(options, io);
}

}  // namespace

int RunSweepCommand(int argc, char** argv, const CommandIo& io) {
  try {
    const SweepOptions options = ParseSweepOptions(std::vector<std::string>(argv, argv + argc));
    if (options.help) {
      io.out << kUsage;
      return kExitSuccess;
    }
    return Dispatch(options, io);
  } catch (const UsageError& error) {
    io.err << "platebif sweep: " << ReadableMessage(error.what()) << "\n";
    return kExitBadInput;
  }
}

}  // namespace platebif
