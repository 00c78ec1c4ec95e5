#ifndef PLATEBIF_CONTINUATION_SEGMENT_ROOT_H_
#define PLATEBIF_CONTINUATION_SEGMENT_ROOT_H_

#include <functional>
#include <string>

#include <Eigen/Dense>

#include "continuation/arclength_corrector.h"
#include "continuation/branch.h"
#include "continuation/location_status.h"

namespace platebif {

// Where a scalar test function g changes sign between two consecutive points
// of a branch. Points between them are the branch's intersections with the
// hyperplanes t_a . (y - y_a) = s, 0 <= s <= s_b (t_a the tangent at the
// first point), computed by the corrector; Brent's method (inverse quadratic
// interpolation safeguarded by bisection; Brent 1973, ch. 4) drives s. It
// stops when the parameter (the last component of y) is bracketed to
// tolerance * |parameter| and, for a parameter stationary in s (a fold), the
// s bracket is below sqrt(tolerance) s_b.
struct SegmentRoot {
  bool converged = false;
  LocationStatus status = LocationStatus::kNotRun;
  std::string message;    // "converged" or why not
  Eigen::VectorXd best;   // y where |g| is smallest
  Eigen::VectorXd other;  // the other end of the final bracket
  double g_best = 0.0;
  int evaluations = 0;  // g evaluations (corrector + g)
};

// g(y, &value) returns false if g cannot be evaluated at y.
using SegmentFunction = std::function<bool(const Eigen::VectorXd& y, double* value)>;

// g_before and g_after are g at the two points and must differ in sign.
SegmentRoot FindRootOnSegment(ArclengthCorrector* corrector, const BranchPoint& before, const BranchPoint& after,
                              double g_before, double g_after, const SegmentFunction& g, double tolerance,
                              int max_iterations);

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_SEGMENT_ROOT_H_
