#include "studies/polished_branch_states.h"

#include "core/linalg/generalized_eigen.h"
#include "studies/state_rounding_floor.h"

namespace platebif {
namespace {

// One point polished in place; false: interrupted (the point unchanged).
bool PolishPoint(const PlateModel& model, BranchPoint* point, Eigen::MatrixXd* hessian,
                 PlateModel::Workspace* workspace, const InterruptPoll& interrupt_requested) {
  Eigen::VectorXd polished = point->state;
  if (!PolishToRounding(model, point->parameter, &polished, hessian, workspace, interrupt_requested)) return false;
  const Eigen::Index count = point->eigenvalues.size();
  if (count > 0) {
    const SymmetricEigenResult spectrum = SolveGeneralizedSymmetric(*hessian, model.MassMatrix(), false);
    // A failed eigensolve keeps the point as the continuation left it.
    if (!spectrum.success || spectrum.eigenvalues.size() < count) return true;
    point->eigenvalues = spectrum.eigenvalues.head(count);
  }
  point->state = polished;
  point->residual_norm = model.Gradient(polished, point->parameter).lpNorm<Eigen::Infinity>();
  return true;
}

}  // namespace

void PolishBranchStates(const PlateModel& model, BifurcationDiagram* diagram,
                        const InterruptPoll& interrupt_requested) {
  Eigen::MatrixXd hessian(model.Size(), model.Size());
  PlateModel::Workspace workspace;
  for (Branch& branch : diagram->branches) {
    for (BranchPoint& point : branch.points) {
      if (point.state.size() != model.Size() || !(point.state.array() != 0.0).any()) continue;
      if (!PolishPoint(model, &point, &hessian, &workspace, interrupt_requested)) return;
    }
  }
}

}  // namespace platebif
