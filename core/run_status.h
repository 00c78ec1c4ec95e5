#ifndef PLATEBIF_CORE_RUN_STATUS_H_
#define PLATEBIF_CORE_RUN_STATUS_H_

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

// A status whose Summary comes with a result worth reading or writing.
inline bool HasResult(RunStatus status) {
  return status == RunStatus::kCompleted || status == RunStatus::kIncomplete || status == RunStatus::kInterrupted;
}

}  // namespace platebif

#endif  // PLATEBIF_CORE_RUN_STATUS_H_
