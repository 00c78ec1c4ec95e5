#ifndef PLATEBIF_CONTINUATION_USER_POINT_LOCATOR_H_
#define PLATEBIF_CONTINUATION_USER_POINT_LOCATOR_H_

#include <string>
#include <vector>

#include "continuation/bifurcation_diagram.h"
#include "continuation/parameterized_system.h"
#include "continuation/user_point.h"

namespace platebif {

// Finds, on every branch of a diagram, the states at the parameter values
// `targets` (AUTO's UZ points). For each pair of neighbouring accepted points
// whose parameters bracket a value (or a point exactly at it), the state is
// solved from F(x, lambda) = 0 at that lambda by Newton's method with the
// exact Jacobian, started from the chord between the two points (from a
// pitchfork's trivial state, along the parabola q ~ sqrt(lambda - lambda_c)
// through the next point instead: the chord starts too near the trivial
// state, where Newton would go): lambda is
// then exact, and x is converged to rounding (iterated until the Newton step
// stops shrinking, after the residual is below the tolerance). A result
// farther from the chord's point than the two neighbours are from each other
// went to another branch and is reported unconverged.
class UserPointLocator {
 public:
  struct Options {
    // Converged when ||F||_inf <= residual_tolerance (> 0).
    double residual_tolerance = 1e-10;
    int max_iterations = 30;   // Newton iterations per point, >= 1
    int eigenvalue_count = 5;  // lowest eigenvalues kept per point, >= 0
    bool IsValid(std::string* error) const;
  };

  // Throws std::invalid_argument for invalid options.
  UserPointLocator(const ParameterizedSystem& system, const Options& options);

  // In branch order, then by arclength; each with its target's 1-based index.
  std::vector<UserPoint> Locate(const BifurcationDiagram& diagram, const std::vector<double>& targets) const;

  // Newton at fixed lambda from `guess` (exposed for tests).
  UserPoint Solve(const Eigen::VectorXd& guess, double lambda) const;

 private:
  void Analyze(UserPoint* point) const;
  const ParameterizedSystem& system_;
  Options options_;
};

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_USER_POINT_LOCATOR_H_
