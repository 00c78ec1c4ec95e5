#include "studies/campbell_crossing.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

#include "core/linalg/lowest_eigenpairs.h"
#include "problems/post_buckled_state.h"
#include "problems/trivial_state_modes.h"

namespace platebif {
namespace {

// g(gamma) = varpi_k - n gamma; false when the eigensolver fails.
// mu_k of the buckled state at lambda: K_T(q, lambda) phi = mu M phi.
bool BuckledEigenvalue(const PlateModel& model, double lambda, int k, double near_critical_load,
                       const InterruptPoll& interrupt_requested, double* mu) {
  PostBuckledSolver::Options options;
  options.newton.residual_tolerance = 1e-12;
  options.near_critical_load = near_critical_load;
  options.interrupt_requested = interrupt_requested;
  const PostBuckledSolver::Summary state = PostBuckledSolver(options).Solve(model, lambda);
  if (!state.IsUsable() || k > model.Size()) return false;
  Eigen::MatrixXd tangent(model.Size(), model.Size());
  PlateModel::Workspace workspace;
  if (!model.Hessian(state.state, lambda, tangent, &workspace, interrupt_requested)) return false;
  // The shift-invert subspace iteration, as the trace computes the branch's
  // frequencies: the dense solve through M's Cholesky factor loses the lowest
  // eigenvalues to cond(M) (measured on a buckled state at enriched 24 x 24,
  // cond(M) ~1e10: varpi_1 8.7e-7 from the iteration's, which agrees with the
  // trace's to 5e-13 and with 28 x 28 to 4e-12); dense where the
  // iteration does not apply (small n) or cannot certify its result.
  LowestEigenpairsOptions eigen_options;
  eigen_options.interrupt_requested = interrupt_requested;
  const LowestEigenpairs lowest =
      ComputeLowestEigenpairs(tangent, model.MassMatrix(), k, Eigen::MatrixXd(), eigen_options);
  if (lowest.status == RunStatus::kInterrupted) return false;
  if (lowest.success && lowest.eigenvalues.size() >= k) {
    *mu = lowest.eigenvalues(k - 1);
    return true;
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(tangent, model.MassMatrix(),
                                                                         Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success) return false;
  *mu = solver.eigenvalues()(k - 1);
  return true;
}

bool Gap(const PlateModel& model, const CampbellBracket& bracket, double gamma,
         const InterruptPoll& interrupt_requested, double* gap, int* evaluations) {
  ++*evaluations;
  double varpi = 0.0;
  if (!CampbellFrequency(model, bracket, gamma, &varpi, interrupt_requested)) return false;
  *gap = varpi - bracket.order * gamma;
  return true;
}

}  // namespace

bool CampbellFrequency(const PlateModel& model, const CampbellBracket& bracket, double gamma, double* varpi,
                       const InterruptPoll& interrupt_requested) {
  double mu = 0.0;
  if (bracket.buckled) {
    if (!BuckledEigenvalue(model, gamma * gamma, bracket.mode, bracket.near_critical_load, interrupt_requested, &mu)) {
      return false;
    }
  } else {
    const TrivialStateModes modes = ComputeTrivialStateModes(model, gamma * gamma, bracket.mode);
    if (!modes.success || static_cast<int>(modes.frequencies.size()) < bracket.mode) return false;
    mu = modes.frequencies[bracket.mode - 1].varpi_squared;
  }
  *varpi = std::copysign(std::sqrt(std::abs(mu)), mu);
  return true;
}

LocatedCampbellCrossing LocateCampbellCrossing(const PlateModel& model, const CampbellBracket& bracket,
                                               double relative_tolerance, int max_evaluations,
                                               const InterruptPoll& interrupt_requested) {
  if (bracket.mode < 1 || bracket.order < 1 || !(bracket.gamma_low >= 0.0) ||
      !(bracket.gamma_high > bracket.gamma_low) || !std::isfinite(bracket.gamma_high) || !(relative_tolerance > 0.0) ||
      max_evaluations < 2) {
    throw std::invalid_argument(
        "LocateCampbellCrossing: need mode, order >= 1, 0 <= gamma_low < gamma_high, "
        "relative_tolerance > 0, max_evaluations >= 2");
  }
  LocatedCampbellCrossing result;
  double a = bracket.gamma_low, b = bracket.gamma_high, ga = 0.0, gb = 0.0;
  if (!Gap(model, bracket, a, interrupt_requested, &ga, &result.evaluations) ||
      !Gap(model, bracket, b, interrupt_requested, &gb, &result.evaluations)) {
    result.status = LocatedCampbellCrossing::Status::kEigenFailure;
    result.message = "the eigensolver failed at an end of the bracket";
    return result;
  }
  if (ga == 0.0 || gb == 0.0) {
    result.status = LocatedCampbellCrossing::Status::kLocated;
    result.message = "located";
    result.gamma = ga == 0.0 ? a : b;
    result.varpi = bracket.order * result.gamma;
    return result;
  }
  if ((ga < 0.0) == (gb < 0.0)) {
    result.status = LocatedCampbellCrossing::Status::kNoSignChange;
    result.message = "varpi_k - n gamma has one sign at both ends of the bracket";
    return result;
  }
  int side = 0;  // which end was kept last: Illinois halves its g to avoid stagnation
  while (result.evaluations < max_evaluations) {
    const double c = (a * gb - b * ga) / (gb - ga);
    double gc = 0.0;
    if (!Gap(model, bracket, c, interrupt_requested, &gc, &result.evaluations)) {
      result.status = LocatedCampbellCrossing::Status::kEigenFailure;
      result.message = "the eigensolver failed inside the bracket";
      return result;
    }
    if ((gc < 0.0) == (gb < 0.0)) {
      b = c;
      gb = gc;
      if (side == -1) ga /= 2.0;
      side = -1;
    } else {
      a = c;
      ga = gc;
      if (side == 1) gb /= 2.0;
      side = 1;
    }
    if (gc == 0.0 || std::abs(b - a) <= relative_tolerance * std::abs(c)) {
      result.status = LocatedCampbellCrossing::Status::kLocated;
      result.message = "located";
      result.gamma = gc == 0.0 ? c : (std::abs(ga) < std::abs(gb) ? a : b);
      result.varpi = bracket.order * result.gamma;
      return result;
    }
  }
  result.status = LocatedCampbellCrossing::Status::kNotConverged;
  result.message =
      "the bracket did not shrink to the tolerance in " + std::to_string(max_evaluations) + " eigenproblems";
  return result;
}

}  // namespace platebif
