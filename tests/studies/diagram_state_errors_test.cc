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

// The lowest positive critical load of a discretization.
double FirstCriticalLoad(const SceneSetup& setup) {
  const PlateModel model(setup.scene.model, MakePlateBasis(setup.ritz, setup.scene.model));
  const SymmetricEigenResult buckling = SolveBucklingEigenproblem(model.BendingMatrix(), model.LoadMatrix(), false);
  for (Eigen::Index j = 0; j < buckling.eigenvalues.size(); ++j) {
    if (buckling.eigenvalues(j) > 0.0) return buckling.eigenvalues(j);
  }
  return 0.0;
}

// The states nearest the pitchfork of a small plate trace (the c = 1,
// nu = 0.3 plate on Legendre 14 x 14, p_c = 7.6217857, 2.0e-4 above the exact
// one and 2.5e-3 below Legendre 8 x 8's, traced with a first step small
// enough to put points there): below the smallest run's own critical load,
// they are estimated at the same distance above each run's pitchfork with
// the critical load's error propagated. Reference: the corner-enriched basis
// at 20 x 20 (another family; its p_c within 1.5e-10 of its 28 x 28 run's),
// whose tip and varpi^2 there are within 1e-7 of the exact ones, against
// relative errors of 1e-4 to 0.2 here: each true error at most twice its
// estimate. A user point 1e-3 above the pitchfork, between it and each
// buckled half's first point, is located on the buckled branch (not on the
// trivial state, which solves the equations there too): its state is the
// post-buckled solver's on the same discretization (load stepping from
// Koiter's predictor, another route), and it carries its own estimate.
TEST(DiagramStateErrors, StatesAndUserPointsNearestThePitchforkOfAPlateTraceBoundTheirTrueError) {
  const SceneSetup setup = TranslationSetup(PlateModelKind::kPlate, 1.0, 0.3, RitzBasisKind::kLegendre, 14, 14);
  const double critical = FirstCriticalLoad(setup);
  const double smallest =
      FirstCriticalLoad(TranslationSetup(PlateModelKind::kPlate, 1.0, 0.3, RitzBasisKind::kLegendre, 8, 8));
  const PlateModel model(setup.scene.model, MakePlateBasis(setup.ritz, setup.scene.model));
  BifurcationDiagramBuilder::Options options;
  options.continuation.parameter_min = 0.0;
  options.continuation.parameter_max = 1.05 * critical;
  options.continuation.eigenvalue_count = 3;
  options.continuation.ds_initial = 0.004;
  options.switch_amplitude = 0.012;  // the first point 1.4e-3 above the pitchfork
  const PlateSystem system(model);
  BifurcationDiagramBuilder builder(system, options);
  BifurcationDiagram diagram;
  ASSERT_TRUE(builder.Build(Eigen::VectorXd::Zero(model.Size()), 0.0, &diagram).IsUsable());
  UserPointLocator::Options at;
  at.eigenvalue_count = 3;
  const double user_load = critical + 1e-3;
  diagram.user_points = UserPointLocator(system, at).Locate(diagram, {user_load});

  const DiagramStateErrors errors = EstimateDiagramStates(setup, model, diagram);

  const SceneSetup fine = TranslationSetup(PlateModelKind::kPlate, 1.0, 0.3, RitzBasisKind::kEnriched, 20, 20);
  const PostBuckledSolver::Summary same = PostBuckledSolver({}).Solve(model, user_load);
  ASSERT_TRUE(same.IsUsable()) << same.BriefReport();
  int buckled_users = 0;
  for (size_t k = 0; k < diagram.user_points.size(); ++k) {
    const UserPoint& user = diagram.user_points[k];
    if (diagram.branches[user.branch].depth != 1) continue;
    ASSERT_TRUE(user.converged) << user.message;
    const double tip = std::abs(model.TipDeflection(user.state));
    EXPECT_LE(RelativeError(tip, same.tip), 1e-8)
        << "user point on branch " << user.branch << ": tip " << tip << ", the buckled state's " << same.tip;
    const StateErrorEstimate* estimate = errors.ForUserPoint(static_cast<int>(k));
    ASSERT_NE(estimate, nullptr);
    ASSERT_TRUE(estimate->tip.Certified()) << estimate->Describe();
    const PlateModel finer(fine.scene.model, MakePlateBasis(fine.ritz, fine.scene.model));
    const PostBuckledSolver::Summary truth = PostBuckledSolver({}).Solve(finer, user_load);
    ASSERT_TRUE(truth.IsUsable()) << truth.BriefReport();
    EXPECT_LE(RelativeError(tip, truth.tip), 2.0 * estimate->tip.relative_error) << estimate->Describe();
    ++buckled_users;
  }
  EXPECT_EQ(buckled_users, 2) << "both buckled halves cross p_c + 1e-3";
  const PlateModel reference(fine.scene.model, MakePlateBasis(fine.ritz, fine.scene.model));
  int compared = 0;
  for (const Branch& branch : diagram.branches) {
    if (branch.depth != 1) continue;
    for (const BranchPoint& point : branch.points) {
      if (!(point.parameter > critical && point.parameter < smallest)) continue;
      const double tip = model.TipDeflection(point.state);
      if (tip == 0.0) continue;  // the pitchfork itself, located within 2.5e-13
      const StateErrorEstimate* estimate = errors.ForState(point.parameter, std::abs(tip));
      ASSERT_NE(estimate, nullptr) << "branch " << branch.id << " at p = " << point.parameter;
      ASSERT_TRUE(estimate->tip.Certified()) << estimate->Describe();
      EXPECT_NE(estimate->tip.method.find("same distance above each run's pitchfork"), std::string::npos)
          << estimate->tip.method;
      const PostBuckledSolver::Summary buckled = PostBuckledSolver({}).Solve(reference, point.parameter);
      ASSERT_TRUE(buckled.IsUsable()) << buckled.BriefReport();
      const double truth = RelativeError(std::abs(tip), buckled.tip);
      EXPECT_LE(truth, 2.0 * estimate->tip.relative_error) << "tip at p = " << point.parameter << ": true error "
                                                           << truth << " against " << estimate->tip.relative_error;
      ++compared;
      const Eigen::VectorXd truth_varpi2 =
          SolveGeneralizedSymmetric(reference.Hessian(buckled.state, point.parameter), reference.MassMatrix(), false)
              .eigenvalues.head(3);
      for (int j = 0; j < 3; ++j) {
        ASSERT_TRUE(estimate->varpi2[j].Certified()) << estimate->Describe();
        const double error = RelativeError(point.eigenvalues(j), truth_varpi2(j));
        EXPECT_LE(error, 2.0 * estimate->varpi2[j].relative_error)
            << "varpi_" << j + 1 << "^2 at p = " << point.parameter << ": true error " << error << " against "
            << estimate->varpi2[j].relative_error;
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 2 * 4) << "points of both buckled halves below Legendre 8 x 8's critical load";
}

}  // namespace
}  // namespace platebif
