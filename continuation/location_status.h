#ifndef PLATEBIF_CONTINUATION_LOCATION_STATUS_H_
#define PLATEBIF_CONTINUATION_LOCATION_STATUS_H_

#include <string>

namespace platebif {

// The range of a location tolerance, relative in the located parameter
// (BifurcationLocator::Options, EigenvalueLocus::Options): below 1e-14 a
// relative bracket is within a few rounding units.
inline constexpr double kMinLocationTolerance = 1e-14;
inline constexpr double kMaxLocationTolerance = 1e-2;
// "1e-14 <= name <= 0.01": the rule in words, for messages and --help.
std::string LocationToleranceRange(const std::string& name);
bool IsLocationTolerance(double tolerance);

// How locating a point of a branch ended: a special point (the sign change
// of an eigenvalue between two points), a user point at a named load, or an
// event along a locus. Beside it, a message says in words why a point is not
// converged ("converged" when it is).
enum class LocationStatus {
  kNotRun,
  kConverged,         // to the tolerance asked for
  kNoSignChange,      // the test function does not change sign over the bracket
  kBracketExhausted,  // the arclength bracket shrank to its resolution before the load did
  // The arclength bracket reached the resolution of double precision (a few
  // ulps of s) with the parameter bracketed wider than the tolerance: the
  // point is located to its bracket's width, the best this arithmetic gives
  // there (a near-degenerate root, or hyperplanes nearly tangent to the branch).
  kRoundingLimited,
  kNoPoint,        // the corrector found no point of the branch inside the bracket
  kMaxIterations,  // the root finder's iteration limit
  kNewtonFailed,   // Newton at the fixed load did not reach the residual tolerance
  kLeftBranch,     // Newton converged, but to a point farther away than the branch's neighbours
  kInterrupted,    // an interrupt request stopped it midway (the point is dropped)
};

// "not_run", "converged", "no_sign_change", "bracket_exhausted", "rounding_limited", "no_point",
// "max_iterations", "newton_failed", "left_branch", "interrupted" (the JSON
// values, docs/outputs.md).
std::string ToString(LocationStatus status);

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_LOCATION_STATUS_H_
