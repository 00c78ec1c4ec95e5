#include "cli/progress_reporter.h"

#include <cmath>
#include <cstdio>
#include <utility>

namespace platebif {
namespace {

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

}  // namespace

ProgressReporter::ProgressReporter(std::ostream& stream, Options options)
    : stream_(&stream), options_(std::move(options)), start_(std::chrono::steady_clock::now()) {}

bool ProgressReporter::Active() const {
  return options_.verbosity == Verbosity::kVerbose || (options_.verbosity == Verbosity::kNormal && options_.terminal);
}

std::string ProgressReporter::LoadText(double lambda) const {
  std::string text = options_.load_name + " = " + Format("%.5g", lambda);
  if (options_.physical_load) {
    const double physical = options_.physical_load(lambda);
    if (std::isfinite(physical)) {
      text += " (" + options_.physical_name + " = " + Format("%.5g", physical) +
              (options_.physical_unit.empty() ? "" : " " + options_.physical_unit) + ")";
    }
  }
  return text;
}

std::string ProgressReporter::TraceName() const {
  if (traces_ == 1) return "primary up";
  if (traces_ == 2) return "primary down";
  return "switch " + std::to_string(traces_ - 2);
}

void ProgressReporter::WriteStatusLine(const std::string& line) {
  std::string shown = line;
  if (options_.columns > 1 && shown.size() > static_cast<std::size_t>(options_.columns - 1)) {
    shown.resize(static_cast<std::size_t>(options_.columns - 1));
  }
  // Blank what is left of a longer previous line instead of relying on an
  // escape sequence the terminal may not know.
  const std::size_t width = shown.size();
  if (width < status_width_) shown += std::string(status_width_ - width, ' ');
  *stream_ << '\r' << shown << std::flush;
  status_width_ = width;
}

void ProgressReporter::OnStep(const StepReport& step) {
  if (!Active() || finished_) return;
  // A trace reports points = its size (start included): an accepted step
  // adds one point, a rejected one none. Anything else starts a new trace.
  const bool continues = traces_ > 0 && (step.accepted ? step.points == trace_size_ + 1 : step.points == trace_size_);
  const bool verbose = options_.verbosity == Verbosity::kVerbose;
  if (!continues) {
    ++traces_;
    trace_steps_ = 0;
    total_points_ += 1;  // the trace's start point
    if (verbose) {
      const char* const what = traces_ == 1   ? "the primary branch towards increasing load"
                               : traces_ == 2 ? "the primary branch towards decreasing load"
                                              : "a branch switched onto at a special point";
      *stream_ << "trace " << traces_ << " (" << TraceName() << "), " << what << ":\n";
    }
  }
  trace_size_ = step.points;
  ++trace_steps_;
  if (step.accepted) {
    ++total_points_;
  } else {
    ++rejected_steps_;
  }

  if (verbose) {
    std::string line = "  step " + std::to_string(trace_steps_) + (step.accepted ? " accepted: " : " rejected: ") +
                       LoadText(step.parameter) + ", ds " + Format("%.3g", step.ds);
    if (step.iterations > 0 || step.accepted) line += ", " + std::to_string(step.iterations) + " corrector iterations";
    if (std::isfinite(step.residual_norm)) line += ", residual " + Format("%.2e", step.residual_norm);
    if (step.accepted) {
      line += ", Morse index " + std::to_string(step.morse_index) + ", point " + std::to_string(step.points);
    }
    if (!step.note.empty()) line += "; " + step.note;
    *stream_ << line << '\n' << std::flush;
    return;
  }

  const auto now = std::chrono::steady_clock::now();
  if (updated_ && std::chrono::duration<double>(now - last_update_).count() < options_.min_interval_s) return;
  updated_ = true;
  last_update_ = now;
  WriteStatusLine(TraceName() + ": " + LoadText(step.parameter) + "  step " + std::to_string(trace_steps_) + "  ds " +
                  Format("%.3g", step.ds) + "  points " + std::to_string(step.points) + "/" +
                  std::to_string(total_points_));
}

void ProgressReporter::Finish() {
  if (!Active() || finished_) return;
  finished_ = true;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string line = "continuation: " + std::to_string(traces_) + (traces_ == 1 ? " trace, " : " traces, ") +
                           std::to_string(total_points_) + " points, " + std::to_string(rejected_steps_) +
                           " rejected steps, " + Format("%.3g", seconds) + " s";
  if (options_.verbosity == Verbosity::kVerbose) {
    *stream_ << line << '\n';
  } else {
    WriteStatusLine(line);
    *stream_ << '\n';
  }
  *stream_ << std::flush;
}

}  // namespace platebif
