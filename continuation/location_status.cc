#include "continuation/location_status.h"

#include "io/report_format.h"

namespace platebif {

std::string LocationToleranceRange(const std::string& name) {
  return FormatShortest(kMinLocationTolerance) + " <= " + name + " <= " + FormatShortest(kMaxLocationTolerance);
}

bool IsLocationTolerance(double tolerance) {
  return tolerance >= kMinLocationTolerance && tolerance <= kMaxLocationTolerance;
}

std::string ToString(LocationStatus status) {
  switch (status) {
    case LocationStatus::kNotRun: return "not_run";
    case LocationStatus::kConverged: return "converged";
    case LocationStatus::kNoSignChange: return "no_sign_change";
    case LocationStatus::kBracketExhausted: return "bracket_exhausted";
    case LocationStatus::kRoundingLimited: return "rounding_limited";
    case LocationStatus::kNoPoint: return "no_point";
    case LocationStatus::kMaxIterations: return "max_iterations";
    case LocationStatus::kNewtonFailed: return "newton_failed";
    case LocationStatus::kLeftBranch: return "left_branch";
    case LocationStatus::kInterrupted: return "interrupted";
  }
  return "not_run";
}

}  // namespace platebif
