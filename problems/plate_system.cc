#include "problems/plate_system.h"

#include <limits>
#include <utility>

namespace platebif {

PlateSystem::PlateSystem(const PlateModel& model, InterruptPoll assembly_interrupt)
    : model_(model), assembly_interrupt_(std::move(assembly_interrupt)) {
  symmetries_.push_back({"w->-w", -Eigen::VectorXd::Ones(model_.Size())});
  const Eigen::VectorXd eta_signs = model_.EtaReflectionSigns();
  // Only a basis with both parities has a non-trivial eta reflection.
  if (eta_signs.size() > 0 && eta_signs.cwiseAbs().minCoeff() > 0.0 && (eta_signs.array() < 0.0).any()) {
    symmetries_.push_back({"eta->1-eta", eta_signs});
    // The composite leaves the eta-antisymmetric branches invariant, so
    // pitchforks off them are recognized as symmetry breaking too.
    symmetries_.push_back({"w->-w,eta->1-eta", -eta_signs});
  }
}

void PlateSystem::Residual(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda,
                           Eigen::Ref<Eigen::VectorXd> residual) const {
  model_.Gradient(x, lambda, residual, &workspace_);
}

void PlateSystem::Jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda,
                           Eigen::Ref<Eigen::MatrixXd> jacobian) const {
  if (!model_.Hessian(x, lambda, jacobian, &workspace_, assembly_interrupt_)) {
    jacobian.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
}

void PlateSystem::ParameterDerivative(const Eigen::Ref<const Eigen::VectorXd>& x, double /*lambda*/,
                                      Eigen::Ref<Eigen::VectorXd> derivative) const {
  derivative = model_.LoadDerivative(x);
}

}  // namespace platebif
