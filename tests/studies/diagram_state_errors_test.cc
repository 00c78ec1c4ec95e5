#include "studies/diagram_state_errors.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "continuation/bifurcation_diagram.h"
#include "continuation/user_point_locator.h"
#include "core/linalg/generalized_eigen.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/plate_system.h"
#include "problems/post_buckled_state.h"
#include "tests/studies/translation_setup.h"

namespace platebif {
namespace {

// Greenhill's load, docs/model.md 7.
constexpr double kGreenhill = 7.8373474389434839;

double RelativeError(double value, double reference) { return std::abs(value - reference) / std::abs(reference); }

// A trace's user points are written states: each one on the trivial branch or
// on a buckled branch of the first pitchfork carries the estimate of its tip
// and frequencies, made with its branch. Checked against the strip at nx = 40
// (its Legendre series converges geometrically: about 1e-13 there,
// docs/accuracy.md), at 1.5 p_c, where the nx = 14 trace's errors are 1e-12
// (tip) to 1e-6 (varpi_3^2): each true error at most twice its estimate.
TEST(DiagramStateErrors, UserPointsCarryEstimatesThatBoundTheirTrueError) {
  const SceneSetup setup = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 14, 1);
  const PlateModel model(setup.scene.model, MakePlateBasis(setup.ritz, setup.scene.model));
  BifurcationDiagramBuilder::Options options;
  options.continuation.parameter_min = 0.0;
  options.continuation.parameter_max = 2.0 * kGreenhill;
  options.continuation.eigenvalue_count = 3;
  const PlateSystem system(model);
  BifurcationDiagramBuilder builder(system, options);
  BifurcationDiagram diagram;
  ASSERT_TRUE(builder.Build(Eigen::VectorXd::Zero(model.Size()), 0.0, &diagram).IsUsable());
  const double load = 1.5 * kGreenhill;
  UserPointLocator::Options at;
  at.eigenvalue_count = 3;
  diagram.user_points = UserPointLocator(system, at).Locate(diagram, {load});
  ASSERT_EQ(diagram.user_points.size(), 3u) << "the trivial branch and both buckled halves cross 1.5 p_c";

  const DiagramStateErrors errors = EstimateDiagramStates(setup, model, diagram);

  const SceneSetup fine = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 40, 1);
  const PlateModel reference(fine.scene.model, MakePlateBasis(fine.ritz, fine.scene.model));
  const PostBuckledSolver::Summary buckled = PostBuckledSolver({}).Solve(reference, load);
  ASSERT_TRUE(buckled.IsUsable()) << buckled.BriefReport();
  const Eigen::VectorXd trivial_varpi2 =
      SolveGeneralizedSymmetric(reference.BendingMatrix() + load * reference.LoadMatrix(), reference.MassMatrix(),
                                false)
          .eigenvalues.head(3);
  const Eigen::VectorXd buckled_varpi2 =
      SolveGeneralizedSymmetric(reference.Hessian(buckled.state, load), reference.MassMatrix(), false)
          .eigenvalues.head(3);
  int compared = 0;
  for (size_t k = 0; k < diagram.user_points.size(); ++k) {
    const UserPoint& user = diagram.user_points[k];
    const StateErrorEstimate* estimate = errors.ForUserPoint(static_cast<int>(k));
    ASSERT_NE(estimate, nullptr) << "user point on branch " << user.branch;
    // The branch file's row of the user point (looked up by load and |tip|,
    // so a mirror image finds its source's) carries the same estimate.
    const StateErrorEstimate* row = errors.ForState(user.parameter, std::abs(model.TipDeflection(user.state)));
    ASSERT_NE(row, nullptr);
    EXPECT_EQ(row->Describe(), estimate->Describe());
    const double tip = model.TipDeflection(user.state);
    const bool trivial = tip == 0.0;
    ASSERT_TRUE(estimate->tip.Certified()) << estimate->Describe();
    if (!trivial) {
      const double truth = RelativeError(std::abs(tip), buckled.tip);
      EXPECT_LE(truth, 2.0 * estimate->tip.relative_error + 1e-15)
          << "tip: true error " << truth << " against " << estimate->tip.relative_error;
      ++compared;
    }
    const Eigen::VectorXd& truth_varpi2 = trivial ? trivial_varpi2 : buckled_varpi2;
    ASSERT_EQ(estimate->varpi2.size(), 3u);
    for (int j = 0; j < 3; ++j) {
      ASSERT_TRUE(estimate->varpi2[j].Certified()) << estimate->Describe();
      const double truth = RelativeError(user.eigenvalues(j), truth_varpi2(j));
      EXPECT_LE(truth, 2.0 * estimate->varpi2[j].relative_error + 1e-15)
          << "varpi_" << j + 1 << "^2 on branch " << user.branch << ": true error " << truth << " against "
          << estimate->varpi2[j].relative_error;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 2 + 3 * 3);
}

}  // namespace
}  // namespace platebif
