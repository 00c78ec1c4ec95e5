#include "continuation/branch.h"

namespace platebif {

std::string ToString(BranchEnd end) {
  switch (end) {
    case BranchEnd::kNotRun: return "not_run";
    case BranchEnd::kParameterBound: return "parameter_bound";
    case BranchEnd::kMaxPoints: return "max_points";
    case BranchEnd::kStateNormBound: return "state_norm_bound";
    case BranchEnd::kStepTooSmall: return "step_too_small";
    case BranchEnd::kStartFailed: return "start_failed";
    case BranchEnd::kConnected: return "connected";
    case BranchEnd::kMaxSteps: return "max_steps";
    case BranchEnd::kInterrupted: return "interrupted";
  }
  return "unknown";
}

}  // namespace platebif
