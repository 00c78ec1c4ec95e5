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
};

inline std::string ToString(RunStatus status) {
  switch (status) {
    case RunStatus::kNotRun: return "not_run";
    case RunStatus::kCompleted: return "completed";
    case RunStatus::kIncomplete: return "incomplete";
    case RunStatus::kFailed: return "failed";
  }
  return "unknown";
}

}  // namespace platebif

#endif  // PLATEBIF_CORE_RUN_STATUS_H_
