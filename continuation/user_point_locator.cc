#include "continuation/user_point_locator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/linalg/generalized_eigen.h"

namespace platebif {

bool UserPointLocator::Options::IsValid(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = "UserPointLocator::Options::" + message;
    return false;
  };
  if (!(residual_tolerance > 0.0)) return fail("residual_tolerance. Violated: residual_tolerance > 0");
  if (max_iterations < 1) return fail("max_iterations. Violated: max_iterations >= 1");
  if (eigenvalue_count < 0) return fail("eigenvalue_count. Violated: eigenvalue_count >= 0");
  return true;
}

UserPointLocator::UserPointLocator(const ParameterizedSystem& system, const Options& options)
    : system_(system), options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
}

namespace {

// The chord's state at `fraction` of the way from a to b. From a pitchfork
// (a is the trivial state, b on a branch leaving it) the state grows like
// sqrt(lambda - lambda_c) (Koiter, docs/model.md 3): the linear chord would
// start Newton a factor sqrt(fraction) too near the trivial state, which is
// a solution too and where Newton goes, so the guess follows the parabola.
Eigen::VectorXd ChordGuess(const BranchPoint& a, const BranchPoint& b, double fraction) {
  const bool from_pitchfork = a.state.lpNorm<Eigen::Infinity>() == 0.0 && b.state.lpNorm<Eigen::Infinity>() > 0.0;
  if (from_pitchfork) return std::sqrt(fraction) * b.state;
  return a.state + fraction * (b.state - a.state);
}

}  // namespace

UserPoint UserPointLocator::Solve(const Eigen::VectorXd& guess, double lambda) const {
  const int n = system_.Dimension();
  UserPoint point;
  point.parameter = lambda;
  point.state = guess;
  Eigen::VectorXd residual(n);
  Eigen::MatrixXd jacobian(n, n);
  system_.Residual(point.state, lambda, residual);
  double previous_step = std::numeric_limits<double>::infinity();
  for (int k = 0; k < options_.max_iterations; ++k) {
    if (residual.lpNorm<Eigen::Infinity>() == 0.0) break;
    system_.Jacobian(point.state, lambda, jacobian);
    const Eigen::VectorXd step = jacobian.fullPivLu().solve(-residual);
    if (!step.allFinite()) break;
    const double size = step.norm();
    const bool small = residual.lpNorm<Eigen::Infinity>() <= options_.residual_tolerance;
    // Past the tolerance, a step that no longer shrinks is rounding: stop
    // without taking it (quadratic convergence has ended).
    if (small && size >= 0.5 * previous_step) break;
    point.state += step;
    ++point.iterations;
    previous_step = size;
    system_.Residual(point.state, lambda, residual);
    if (size <= 1e-16 * std::max(1.0, point.state.norm())) break;
  }
  point.residual_norm = residual.lpNorm<Eigen::Infinity>();
  point.converged = std::isfinite(point.residual_norm) && point.residual_norm <= options_.residual_tolerance;
  point.status = point.converged ? LocationStatus::kConverged : LocationStatus::kNewtonFailed;
  point.message = point.converged ? "converged" : "Newton did not reach the residual tolerance";
  return point;
}

void UserPointLocator::Analyze(UserPoint* point) const {
  if (!point->converged || !system_.IsJacobianSymmetric()) return;
  const int n = system_.Dimension();
  Eigen::MatrixXd jacobian(n, n);
  system_.Jacobian(point->state, point->parameter, jacobian);
  const Eigen::MatrixXd* mass = system_.MassMatrix();
  const SymmetricEigenResult eigen =
      SolveGeneralizedSymmetric(jacobian, mass ? *mass : Eigen::MatrixXd::Identity(n, n), false);
  if (!eigen.success) return;
  point->morse_index = static_cast<int>((eigen.eigenvalues.array() < 0.0).count());
  const int count = std::min<int>(options_.eigenvalue_count, static_cast<int>(eigen.eigenvalues.size()));
  point->eigenvalues = eigen.eigenvalues.head(count);
}

std::vector<UserPoint> UserPointLocator::Locate(const BifurcationDiagram& diagram,
                                                const std::vector<double>& targets) const {
  std::vector<UserPoint> found;
  for (const Branch& branch : diagram.branches) {
    const std::vector<BranchPoint>& points = branch.points;
    std::vector<UserPoint> on_branch;
    for (size_t t = 0; t < targets.size(); ++t) {
      const double value = targets[t];
      for (size_t p = 0; p < points.size(); ++p) {
        const double low = points[p].parameter - value;
        const bool exact = low == 0.0;
        const bool last = p + 1 == points.size();
        const double high = last ? low : points[p + 1].parameter - value;
        if (!exact && (last || high == 0.0 || (low > 0.0) == (high > 0.0))) continue;
        // The chord's point at lambda = value (t = 0 for a point exactly at it).
        const double fraction = exact ? 0.0 : low / (low - high);
        const BranchPoint& a = points[p];
        const BranchPoint& b = last ? a : points[p + 1];
        const Eigen::VectorXd guess = ChordGuess(a, b, fraction);
        UserPoint point = Solve(guess, value);
        point.target_index = static_cast<int>(t) + 1;
        point.branch = branch.id;
        point.point_before = static_cast<int>(p);
        point.arclength = a.arclength + fraction * (b.arclength - a.arclength);
        const double reach = (b.state - a.state).norm() + 1e-8 * std::max(1.0, guess.norm());
        if (point.converged && (point.state - guess).norm() > reach) {
          point.converged = false;
          point.status = LocationStatus::kLeftBranch;
          point.message = "Newton left the branch (moved farther than its neighbouring points are apart)";
        }
        Analyze(&point);
        on_branch.push_back(std::move(point));
      }
    }
    std::stable_sort(on_branch.begin(), on_branch.end(),
                     [](const UserPoint& x, const UserPoint& y) { return x.arclength < y.arclength; });
    found.insert(found.end(), on_branch.begin(), on_branch.end());
  }
  return found;
}

}  // namespace platebif
