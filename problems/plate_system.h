#ifndef PLATEBIF_PROBLEMS_PLATE_SYSTEM_H_
#define PLATEBIF_PROBLEMS_PLATE_SYSTEM_H_

#include <vector>

#include "continuation/parameterized_system.h"
#include "problems/plate_model.h"

namespace platebif {

// The plate's static equilibrium F(q, lambda) = dPiBar/dq = 0 (docs/model.md 2-3)
// seen by the continuation layer: a symmetric Jacobian K_T, the mass matrix
// M of Leissa's frequency form, the tip deflection W(1, 1/2) as observable,
// and the symmetries W -> -W (docs/model.md 2: the problem is odd in W) and, when
// the basis has both parities, eta -> 1 - eta and their composite.
class PlateSystem final : public ParameterizedSystem {
 public:
  // The model must outlive the system. assembly_interrupt, if given, is
  // polled inside each Jacobian's assembly (PlateModel::Hessian); a Jacobian
  // it stopped is all NaN, which every caller's finiteness check refuses (the
  // corrector's, the eigensolves'), and the caller's own poll of the same flag
  // then ends its work interrupted.
  explicit PlateSystem(const PlateModel& model, InterruptPoll assembly_interrupt = {});

  int Dimension() const override { return model_.Size(); }
  void Residual(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda,
                Eigen::Ref<Eigen::VectorXd> residual) const override;
  void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda,
                Eigen::Ref<Eigen::MatrixXd> jacobian) const override;
  void ParameterDerivative(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda,
                           Eigen::Ref<Eigen::VectorXd> derivative) const override;
  bool IsJacobianSymmetric() const override { return true; }
  const Eigen::MatrixXd* MassMatrix() const override { return &model_.MassMatrix(); }
  std::vector<Symmetry> Symmetries() const override { return symmetries_; }
  double Observable(const Eigen::Ref<const Eigen::VectorXd>& x) const override { return model_.TipDeflection(x); }

  const PlateModel& model() const { return model_; }

 private:
  const PlateModel& model_;
  InterruptPoll assembly_interrupt_;
  std::vector<Symmetry> symmetries_;
  // The model's scratch, kept between evaluations so that a step allocates no
  // large temporaries (PlateModel::Workspace); one evaluation at a time per system.
  mutable PlateModel::Workspace workspace_;
};

}  // namespace platebif

#endif  // PLATEBIF_PROBLEMS_PLATE_SYSTEM_H_
