#ifndef PLATEBIF_CORE_RUN_STATUS_H_
#define PLATEBIF_CORE_RUN_STATUS_H_

#include <functional>
#include <string>

namespace platebif {

// The outcome of a long computation reported in a Summary (diagram, locus,
// convergence study): one enum so every Summary reads and prints alike.
enum class RunStatus {
  kNotRun,
  kCompleted,   // everything reached a regular end
  kIncomplete,  // a result exists, but something ended early (see the message)
  kFailed,      // no result
  // Stopped on request (SIGINT/SIGTERM) at a safe point: what exists is
  // valid, but the computation did not finish.
  kInterrupted,
};

inline std::string ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kNotRun: return "not_run";
    case RunStatus::kCompleted: return "completed";
    case RunStatus::kIncomplete: return "incomplete";
    case RunStatus::kFailed: return "failed";
    case RunStatus::kInterrupted: return "interrupted";
  }
  return "unknown";
}

// A request to stop a long computation at its next safe point (SIGINT or
// SIGTERM in the command-line tool): the loops of the eigensolvers, the
// assembly and the studies poll it and end early with a result whose status
// says RunStatus::kInterrupted (read the status, never the message). Empty
// means never.
using InterruptPoll = std::function<bool()>;
inline bool StopRequested(const InterruptPoll& interrupt_requested) {
  return interrupt_requested && interrupt_requested();
}
// The human-readable message of a result ended early by an InterruptPoll;
// code tells such a result by its RunStatus::kInterrupted.
inline constexpr char kInterruptedMessage[] = "interrupted";

// A status whose Summary comes with a result worth reading or writing.
inline bool HasResult(RunStatus status) {
  return status == RunStatus::kCompleted || status == RunStatus::kIncomplete || status == RunStatus::kInterrupted;
}

}  // namespace platebif

#endif  // PLATEBIF_CORE_RUN_STATUS_H_
