#include "studies/state_rounding_floor.h"

#include <cmath>
#include <limits>
#include <string>

#include "io/report_format.h"

namespace platebif {

double ResidualPerturbation(const PlateModel& model, const Eigen::Ref<const Eigen::VectorXd>& state, double load,
                            const Eigen::Ref<const Eigen::MatrixXd>& hessian) {
  const double norm = state.norm();
  if (norm == 0.0) return 0.0;
  // K_T is indefinite on unstable branches: a symmetric indefinite factorization.
  const Eigen::VectorXd correction = hessian.ldlt().solve(model.Gradient(state, load));
  return correction.norm() / norm;
}

StateRoundingFloor RoundingFloorAt(double critical_load, double load, double perturbation) {
  StateRoundingFloor floor;
  floor.delta = load - critical_load;
  floor.load_shift = kRefinementNoise * std::abs(critical_load) + 2.0 * floor.delta * perturbation;
  return floor;
}

RefinementError WithRoundingFloor(RefinementError error, double value, double slope, const StateRoundingFloor& floor,
                                  double tolerance) {
  if (!error.Certified() || error.relative_error == 0.0) return error;
  if (!floor.Resolved()) {
    return NotCertified(error.value, "rounding-dominated: " + FormatScientific(floor.delta, 1) +
                                         " above the pitchfork, where rounding moves the state as a load shift of " +
                                         FormatScientific(floor.load_shift, 1));
  }
  const double share = slope * floor.load_shift / std::abs(value);
  if (share > tolerance) {
    return NotCertified(error.value, "rounding floor " + FormatScientific(share, 1) + " above the tolerance " +
                                         FormatScientific(tolerance, 1) + " (" + FormatScientific(floor.delta, 1) +
                                         " above the pitchfork)");
  }
  error.relative_error += share;
  error.method += ", with the rounding floor " + FormatScientific(share, 1) + " (load shift " +
                  FormatScientific(floor.load_shift, 1) + ")";
  return error;
}

bool PolishToRounding(const PlateModel& model, double load, Eigen::VectorXd* state, Eigen::MatrixXd* hessian,
                      PlateModel::Workspace* workspace, const InterruptPoll& interrupt_requested) {
  Eigen::VectorXd gradient = model.Gradient(*state, load);
  for (int k = 0; k < kPolishSteps; ++k) {
    if (!model.Hessian(*state, load, *hessian, workspace, interrupt_requested)) return false;
    const Eigen::VectorXd step = hessian->ldlt().solve(gradient);
    if (!step.allFinite()) return true;
    const Eigen::VectorXd trial = *state - step;
    Eigen::VectorXd trial_gradient = model.Gradient(trial, load);
    // At rounding the residual no longer falls: the step is noise, not taken.
    if (!(trial_gradient.norm() < 0.5 * gradient.norm())) return true;
    *state = trial;
    gradient.swap(trial_gradient);
  }
  return model.Hessian(*state, load, *hessian, workspace, interrupt_requested);
}

double EigenRoundingFloor(const Eigen::Ref<const Eigen::VectorXd>& varpi2, Eigen::Index k) {
  const double smallest = varpi2.cwiseAbs().minCoeff();
  if (smallest == 0.0) return std::numeric_limits<double>::infinity();
  return kEigenRoundingFactor * std::numeric_limits<double>::epsilon() * std::abs(varpi2(k)) / smallest;
}

RefinementError WithEigenRoundingFloor(RefinementError error, const Eigen::Ref<const Eigen::VectorXd>& varpi2,
                                       Eigen::Index k, double largest, double tolerance) {
  if (!error.Certified()) return error;
  const double resolution = kEigenRoundingFactor * std::numeric_limits<double>::epsilon() * largest;
  if (!(std::abs(varpi2(k)) > resolution)) {
    return NotCertified(error.value, "rounding-dominated: |varpi^2| is within the eigensolve's rounding " +
                                         FormatScientific(resolution, 1) + " of zero (the pitchfork is near)");
  }
  const double floor = EigenRoundingFloor(varpi2, k);
  if (!(floor <= tolerance)) {
    return NotCertified(error.value, "eigensolve rounding floor " + FormatScientific(floor, 1) +
                                         " above the tolerance " + FormatScientific(tolerance, 1) +
                                         " (the lowest varpi^2 is near zero: the pitchfork is near)");
  }
  error.relative_error += floor;
  return error;
}

}  // namespace platebif
