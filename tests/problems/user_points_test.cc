#include <cmath>

#include <gtest/gtest.h>

#include "continuation/bifurcation_diagram.h"
#include "continuation/user_point_locator.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/plate_system.h"
#include "problems/post_buckled_state.h"

namespace platebif {
namespace {

constexpr double kGreenhill = 7.837347438943484;  // docs/model.md 7

PlateModel TranslationStrip(RitzBasisKind basis, int nx) {
  PlateModelParameters parameters;
  parameters.kind = SceneKind::kTranslation;
  parameters.aspect_ratio = 0.5;
  return PlateModel(parameters, MakePlateBasis(MakeRitzSettings(basis, nx, 1, ParitySubspace::kAll)));
}

BifurcationDiagram Trace(const PlateSystem& system, double to) {
  BifurcationDiagramBuilder::Options options;
  options.continuation.parameter_min = 0.0;
  options.continuation.parameter_max = to;
  options.continuation.ds_initial = to / 50.0;
  options.continuation.ds_max = to / 20.0;
  BifurcationDiagramBuilder builder(system, options);
  BifurcationDiagram diagram;
  const BifurcationDiagramBuilder::Summary summary =
      builder.Build(Eigen::VectorXd::Zero(system.Dimension()), 0.0, &diagram);
  EXPECT_TRUE(summary.IsUsable()) << summary.message;
  return diagram;
}

// The strip's buckled state at a named load, against PostBuckledSolver
// (load steps from the pitchfork with KINSOL: another route to the same
// equilibrium, docs/model.md 3), to 1e-10; the trivial branch's point is
// W = 0 exactly, unstable past p_c and stable before it.
TEST(UserPointLocator, StripBuckledStateEqualsAnIndependentNewtonSolve) {
  const PlateModel model = TranslationStrip(RitzBasisKind::kLegendre, 12);
  const PlateSystem system(model);
  const BifurcationDiagram diagram = Trace(system, 2.0 * kGreenhill);
  const double above = 1.5 * kGreenhill, below = 3.0;
  UserPointLocator::Options options;
  const std::vector<UserPoint> points = UserPointLocator(system, options).Locate(diagram, {above, below});
  PostBuckledSolver::Options solver_options;
  solver_options.newton.residual_tolerance = 1e-13;
  const PostBuckledSolver::Summary independent = PostBuckledSolver(solver_options).Solve(model, above);
  ASSERT_TRUE(independent.IsUsable()) << independent.BriefReport();
  int buckled = 0, trivial_above = 0, trivial_below = 0;
  for (const UserPoint& point : points) {
    ASSERT_TRUE(point.converged) << point.message;
    EXPECT_LE(point.residual_norm, 1e-12);
    const Branch& branch = diagram.branches[point.branch];
    if (branch.depth == 0) {
      EXPECT_EQ(point.state.norm(), 0.0);
      EXPECT_EQ(point.morse_index, point.parameter > kGreenhill ? 1 : 0);
      (point.parameter > kGreenhill ? trivial_above : trivial_below)++;
      continue;
    }
    ASSERT_EQ(point.target_index, 1) << "no buckled state below p_c";
    EXPECT_EQ(point.parameter, above);
    EXPECT_EQ(point.morse_index, 0) << "supercritical: the buckled state is stable";
    // The two halves are W and -W.
    const double sign = model.TipDeflection(point.state) > 0.0 ? 1.0 : -1.0;
    EXPECT_LE((point.state - sign * independent.state).norm(), 1e-10 * independent.state.norm());
    ++buckled;
  }
  EXPECT_EQ(buckled, 2);
  EXPECT_EQ(trivial_above, 1);
  EXPECT_EQ(trivial_below, 1);
}

// docs/model.md 4: the one-mode branch is Z^2 = (91/2592)(p/8 - 1), tip 3 Z.
TEST(UserPointLocator, OneModeBuckledTipIsTheClosedForm) {
  const PlateModel model = TranslationStrip(RitzBasisKind::kPaper, 1);
  const PlateSystem system(model);
  const BifurcationDiagram diagram = Trace(system, 16.0);
  const std::vector<UserPoint> points = UserPointLocator(system, {}).Locate(diagram, {12.0});
  const double tip = 3.0 * std::sqrt(91.0 / 2592.0 * (12.0 / 8.0 - 1.0));
  int buckled = 0;
  for (const UserPoint& point : points) {
    if (diagram.branches[point.branch].depth == 0) continue;
    EXPECT_NEAR(std::abs(model.TipDeflection(point.state)), tip, 1e-14 * tip);
    ++buckled;
  }
  EXPECT_EQ(buckled, 2);
}

// A value outside every branch's range finds nothing; a value exactly at a
// computed point (the range's end) is that point.
TEST(UserPointLocator, ValuesAtAndBeyondTheEnds) {
  const PlateModel model = TranslationStrip(RitzBasisKind::kPaper, 1);
  const PlateSystem system(model);
  const BifurcationDiagram diagram = Trace(system, 16.0);
  EXPECT_TRUE(UserPointLocator(system, {}).Locate(diagram, {17.0}).empty());
  const std::vector<UserPoint> ends = UserPointLocator(system, {}).Locate(diagram, {16.0});
  EXPECT_EQ(ends.size(), 3u) << "the trivial branch and both halves end on p = 16";
  for (const UserPoint& point : ends) {
    const BranchPoint& last = diagram.branches[point.branch].points.back();
    EXPECT_EQ(point.point_before, static_cast<int>(diagram.branches[point.branch].points.size()) - 1);
    EXPECT_LE((point.state - last.state).norm(), 1e-12 * std::max(1.0, last.state.norm()));
  }
}

}  // namespace
}  // namespace platebif
