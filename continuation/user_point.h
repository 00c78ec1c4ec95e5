#ifndef PLATEBIF_CONTINUATION_USER_POINT_H_
#define PLATEBIF_CONTINUATION_USER_POINT_H_

#include <limits>
#include <string>

#include <Eigen/Dense>

#include "continuation/location_status.h"

namespace platebif {

// A solution of F(x, lambda) = 0 on a traced branch at a parameter value the
// user named (AUTO-07p's UZ output points): located between two accepted
// points whose parameters bracket the value, then solved exactly at it.
struct UserPoint {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  int target_index = 0;         // 1-based position of the value in the request
  int branch = -1;              // id of the branch it lies on
  int point_before = -1;        // index of the accepted point before it (by arclength)
  double parameter = kNaN;      // lambda, exactly the requested value
  double arclength = kNaN;      // s along the branch, interpolated between its neighbours
  Eigen::VectorXd state;        // x
  int morse_index = -1;         // negative eigenvalues of (J, M); -1 if not computed
  Eigen::VectorXd eigenvalues;  // lowest eigenvalues of J v = mu M v, ascending
  double residual_norm = kNaN;  // ||F(x, lambda)||_inf at the solution
  int iterations = 0;           // Newton iterations at fixed lambda
  bool converged = false;       // residual_norm <= the tolerance asked for
  LocationStatus status = LocationStatus::kNotRun;
  std::string message;  // "converged" or why not
  bool IsStable() const { return morse_index == 0; }
};

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_USER_POINT_H_
