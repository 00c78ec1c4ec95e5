#ifndef PLATEBIF_CLI_PROGRESS_REPORTER_H_
#define PLATEBIF_CLI_PROGRESS_REPORTER_H_

#include <chrono>
#include <functional>
#include <ostream>
#include <string>

#include "continuation/pseudo_arclength.h"

namespace platebif {

// Progress of a continuation run on a stream (stderr), fed by
// PseudoArclength::Options::on_step.
//   kNormal on a terminal: one status line rewritten in place with '\r'
//     (at most every min_interval_s): the trace, the load, the step number
//     and size in this trace, and the points of this trace / of the run, e.g.
//       switch 1: p = 7.9413 (A = 471.35 m/s^2)  step 4  ds 0.059  points 4/45
//     and a closing summary line from Finish().
//   kNormal elsewhere (a pipe, a file): nothing, so logs stay clean.
//   kVerbose, anywhere: a line per trace and per step (accepted or rejected,
//     with corrector iterations, residual and the reason of a rejection).
//   kQuiet: nothing.
// The engine does not say which branch a step belongs to; the reporter
// counts traces (a new one starts when the point count restarts): the first
// two ("primary up", "primary down") are the primary branch from its start
// point towards increasing and decreasing load, each later one ("switch k")
// a branch switched onto at a special point (a verified mirror image is not
// traced, so it never appears).
class ProgressReporter {
 public:
  enum class Verbosity { kQuiet, kNormal, kVerbose };

  struct Options {
    Verbosity verbosity = Verbosity::kNormal;
    bool terminal = false;        // the stream is a terminal (isatty)
    double min_interval_s = 0.1;  // between status-line rewrites [s], >= 0
    // Terminal width: the status line is cut to columns - 1 characters so it
    // never wraps (a wrapped line cannot be rewritten). 0: no limit.
    int columns = 0;
    std::string load_name = "lambda";  // "p", "gamma2"
    // lambda -> physical load; empty for none. Shown in parentheses.
    std::function<double(double)> physical_load;
    std::string physical_name;  // "A", "Omega"
    std::string physical_unit;  // "m/s^2", "rad/s"
  };

  ProgressReporter(std::ostream& stream, Options options);

  // For PseudoArclength::Options::on_step. Never throws.
  void OnStep(const StepReport& step);
  // Ends the status line (terminal) with a summary; idempotent.
  void Finish();

  // Whether anything at all is written.
  bool Active() const;

 private:
  std::string LoadText(double lambda) const;
  std::string TraceName() const;
  void WriteStatusLine(const std::string& line);

  std::ostream* stream_;
  Options options_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_update_;
  bool updated_ = false;
  bool finished_ = false;
  int traces_ = 0;        // traces begun
  int trace_size_ = 0;    // points of the current trace (its start included)
  int trace_steps_ = 0;   // steps tried in the current trace
  int total_points_ = 0;  // accepted points over every trace
  int rejected_steps_ = 0;
  std::size_t status_width_ = 0;  // length of the last status line, to blank it
};

}  // namespace platebif

#endif  // PLATEBIF_CLI_PROGRESS_REPORTER_H_
