#include "cli/sweep_runner.h"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/command_dispatch.h"
#include "cli/exit_codes.h"
#include "cli/interrupt_signal.h"
#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/number_text.h"
#include "io/report_format.h"
#include "io/text_file.h"

namespace platebif {
namespace {

// A summary.json or a case record: a few hundred kilobytes at most.
constexpr std::size_t kMaxResultBytes = 64 << 20;

bool FileExists(const std::string& path) {
  struct stat status;
  return stat(path.c_str(), &status) == 0;
}

JsonValue ReadResult(const SweepPlan& plan, const std::string& directory, std::size_t index, const std::string& report,
                     std::string* problem) {
  std::string text = report, error;
  if (plan.command != "modes") {
    const std::string path = directory + "/cases/" + plan.CaseName(index) + "/summary.json";
    if (!ReadSmallFile(path, kMaxResultBytes, &text, &error)) {
      *problem = path + ": " + error;
      return JsonValue();
    }
  }
  JsonValue result;
  if (!ParseJson(text, &result, &error)) {
    *problem = "the result is not JSON: " + error;
    return JsonValue();
  }
  return result;
}

std::vector<std::string> CsvCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string::size_type begin = 0;
  while (true) {
    const std::string::size_type comma = line.find(',', begin);
    cells.push_back(line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (comma == std::string::npos) return cells;
    begin = comma + 1;
  }
}

JsonValue CellNumber(const std::vector<std::string>& header, const std::vector<std::string>& row,
                     const std::string& column) {
  for (std::size_t c = 0; c < header.size() && c < row.size(); ++c) {
    double value = 0.0;
    if (header[c] == column && ReadFiniteDouble(row[c], &value) == NumberText::kNumber) return JsonValue::Number(value);
  }
  return JsonValue();
}

// The last row of every branch CSV a trace case wrote (docs/outputs.md):
// where each branch ended, under the CSV's own column names.
JsonValue BranchEnds(const std::string& case_directory, const JsonValue& summary) {
  const JsonValue* branches = summary.Find("branches");
  if (branches == nullptr) return JsonValue();
  std::vector<JsonValue> ends;
  for (const JsonValue& branch : branches->Elements()) {
    const JsonValue* label = branch.Find("label");
    const JsonValue* file = branch.Find("file");
    std::string text, error;
    if (label == nullptr || file == nullptr ||
        !ReadSmallFile(case_directory + "/" + file->AsString(), kMaxResultBytes, &text, &error)) {
      continue;
    }
    const std::string::size_type end = text.find_last_not_of('\n');
    const std::string::size_type header_end = text.find('\n');
    if (end == std::string::npos || header_end == std::string::npos || end <= header_end) continue;
    const std::string::size_type last_start = text.rfind('\n', end);
    const std::vector<std::string> header = CsvCells(text.substr(0, header_end));
    const std::vector<std::string> row = CsvCells(text.substr(last_start + 1, end - last_start));
    ends.push_back(JsonValue::Object({{"label", JsonValue::String(label->AsString())},
                                      {"lambda", CellNumber(header, row, "lambda")},
                                      {"physical", CellNumber(header, row, "physical")},
                                      {"tip", CellNumber(header, row, "tip")}}));
  }
  return JsonValue::Array(std::move(ends));
}

// Serializes progress and the claim of the next case among the pool's threads.
class SweepProgress {
 public:
  SweepProgress(const SweepPlan& plan, std::size_t total, const SweepRunOptions& options, const CommandIo& io)
      : plan_(plan), total_(total), options_(options), io_(io) {}

  void Finished(const SweepCaseRecord& record) {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    if (record.status != SweepCaseStatus::kOk) ++failed_;
    if (options_.quiet) return;
    if (io_.err_is_terminal) {
      io_.err << "\rplatebif sweep: " << done_ << "/" << total_ << " cases done, " << failed_ << " failed"
              << (done_ == total_ ? "\n" : "") << std::flush;
      return;
    }
    io_.err << "platebif sweep: case " << plan_.CaseName(record.index) << " " << ToString(record.status) << " ("
            << DescribeSweepCase(plan_.grid, record.index) << ") " << FormatForReport(record.seconds, 3) << " s, "
            << done_ << "/" << total_ << " done\n";
  }

  void EndLine() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!options_.quiet && io_.err_is_terminal && done_ != total_) io_.err << "\n";
  }

 private:
  const SweepPlan& plan_;
  const std::size_t total_;
  const SweepRunOptions& options_;
  const CommandIo& io_;
  std::mutex mutex_;
  std::size_t done_ = 0, failed_ = 0;
};

}  // namespace

SweepCaseRecord RunSweepCase(const SweepPlan& plan, const std::string& directory, std::size_t index) {
  SweepCaseRecord record;
  record.index = index;
  record.inputs = plan.grid.Case(index);
  record.command = plan.command;
  record.arguments = SweepCaseCommandLine(plan, directory, index);
  std::ostringstream out, err;
  const ReportClock::time_point start = ReportClock::now();
  record.exit_code = RunPlatebifCommand(record.arguments, CommandIo{out, err});
  record.seconds = SecondsSince(start);
  record.status = SweepCaseStatusOfExitCode(record.exit_code);
  record.message = err.str();
  if (record.status == SweepCaseStatus::kOk) {
    std::string problem;
    record.result = ReadResult(plan, directory, index, out.str(), &problem);
    if (plan.command == "trace" && problem.empty()) {
      record.branch_ends = BranchEnds(directory + "/cases/" + plan.CaseName(index), record.result);
    }
    if (!problem.empty()) {
      record.status = SweepCaseStatus::kError;
      record.message += "platebif sweep: " + problem + "\n";
    }
  }
  return record;
}

std::string SweepCaseRecordPath(const SweepPlan& plan, const std::string& directory, std::size_t index) {
  return directory + "/cases/" + plan.CaseName(index) + ".json";
}

bool WriteSweepCaseRecord(const SweepPlan& plan, const std::string& directory, const SweepCaseRecord& record,
                          std::string* error) {
  return WriteFileAtomically(SweepCaseRecordPath(plan, directory, record.index), SweepCaseRecordText(record), error);
}

SweepRunSummary RunSweepCases(const SweepPlan& plan, const std::string& directory,
                              const std::vector<std::size_t>& pending, const SweepRunOptions& options,
                              const CommandIo& io) {
  SweepRunSummary summary;
  SweepProgress progress(plan, pending.size(), options, io);
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // guards summary
  std::vector<bool> started(pending.size(), false);
  auto work = [&]() {
    while (true) {
      const std::size_t slot = next.fetch_add(1);
      if (slot >= pending.size()) return;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        if (InterruptSignal::Pending() || !summary.write_error.empty()) continue;
        started[slot] = true;
      }
      const SweepCaseRecord record = RunSweepCase(plan, directory, pending[slot]);
      std::string error;
      const bool interrupted = record.status == SweepCaseStatus::kInterrupted;
      const bool written = interrupted || WriteSweepCaseRecord(plan, directory, record, &error);
      const std::lock_guard<std::mutex> lock(mutex);
      if (interrupted) {
        summary.interrupted.push_back(record.index);
      } else if (!written) {
        if (summary.write_error.empty()) summary.write_error = error;
      } else {
        ++summary.finished;
        if (record.status != SweepCaseStatus::kOk) ++summary.failed;
      }
      if (!interrupted && written) progress.Finished(record);
    }
  };
  std::vector<std::thread> pool;
  const int threads = std::max(1, std::min<int>(options.jobs, static_cast<int>(pending.size())));
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (std::thread& thread : pool) thread.join();
  progress.EndLine();
  for (std::size_t slot = 0; slot < pending.size(); ++slot) {
    if (!started[slot]) summary.not_run.push_back(pending[slot]);
  }
  std::sort(summary.interrupted.begin(), summary.interrupted.end());
  return summary;
}

std::vector<std::size_t> CasesWithoutRecord(const SweepPlan& plan, const std::string& directory) {
  std::vector<std::size_t> pending;
  for (std::size_t k = 0; k < plan.grid.CaseCount(); ++k) {
    if (!FileExists(SweepCaseRecordPath(plan, directory, k))) pending.push_back(k);
  }
  return pending;
}

bool WriteSweepTables(const SweepPlan& plan, const std::string& directory, const std::vector<std::size_t>& interrupted,
                      SweepTableCounts* counts, std::string* error) {
  std::vector<SweepCaseRecord> records;
  *counts = SweepTableCounts();
  for (std::size_t k = 0; k < plan.grid.CaseCount(); ++k) {
    SweepCaseRecord record;
    const std::string path = SweepCaseRecordPath(plan, directory, k);
    std::string text, problem;
    if (FileExists(path)) {
      if (!ReadSmallFile(path, kMaxResultBytes, &text, &problem) || !ParseSweepCaseRecord(text, &record, &problem) ||
          record.index != k) {
        *error = path + ": " + (problem.empty() ? "the record of another case" : problem);
        return false;
      }
      if (record.status == SweepCaseStatus::kOk) {
        ++counts->ok;
      } else {
        ++counts->failed;
      }
    } else {
      record.index = k;
      record.inputs = plan.grid.Case(k);
      record.command = plan.command;
      const bool stopped = std::find(interrupted.begin(), interrupted.end(), k) != interrupted.end();
      record.status = stopped ? SweepCaseStatus::kInterrupted : SweepCaseStatus::kNotRun;
      ++counts->missing;
    }
    record.command = plan.command;
    records.push_back(std::move(record));
  }
  std::vector<std::string> keys;
  for (const SweepAxis& axis : plan.grid.axes) keys.push_back(axis.key);
  const SweepTable table = MakeSweepTable(keys, records);
  return WriteFileAtomically(directory + "/sweep.csv", SweepTableCsv(table), error) &&
         WriteFileAtomically(directory + "/sweep.jsonl", SweepTableJsonLines(table), error);
}

}  // namespace platebif
