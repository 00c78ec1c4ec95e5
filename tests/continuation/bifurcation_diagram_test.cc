// Continuation on systems whose special points are known in closed form.

#include "continuation/bifurcation_diagram.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/continuation/test_systems.h"

namespace platebif {
namespace {

using testing_systems::Vec;

BifurcationDiagramBuilder::Options RangeOptions(double low, double high) {
  BifurcationDiagramBuilder::Options options;
  options.continuation.parameter_min = low;
  options.continuation.parameter_max = high;
  options.continuation.ds_initial = 0.05;
  options.continuation.ds_max = 0.2;
  return options;
}

TEST(BifurcationDiagram, FoldIsLocatedAndClassifiedAsFold) {
  const auto system = testing_systems::Fold();
  BifurcationDiagramBuilder builder(system, RangeOptions(-1.0, 2.0));
  BifurcationDiagram diagram;
  const auto summary = builder.Build(Vec({-1.0}), 0.0, &diagram);
  ASSERT_TRUE(summary.IsUsable()) << summary.FullReport();
  ASSERT_EQ(diagram.special_points.size(), 1u);
  const SpecialPoint& fold = diagram.special_points[0];
  EXPECT_EQ(fold.type, SpecialPointType::kFold) << "came " << ToString(fold.type);
  // Closed form lambda_c = 1. At a fold lambda is quadratic in the arclength,
  // so the 1e-12 location tolerance gives lambda to about that.
  EXPECT_NEAR(fold.parameter, 1.0, 1e-11);
  EXPECT_TRUE(fold.converged) << fold.message;
  // The branch came back down to lambda = -1 on the other side (x = +sqrt(2)).
  EXPECT_NEAR(diagram.branches[0].points.back().state(0), std::sqrt(2.0), 1e-9);
}

TEST(BifurcationDiagram, TranscriticalPointIsClassifiedAsTranscritical) {
  const auto system = testing_systems::Transcritical();
  BifurcationDiagramBuilder builder(system, RangeOptions(-1.0, 1.0));
  BifurcationDiagram diagram;
  const auto summary = builder.Build(Vec({0.0}), -1.0, &diagram);
  ASSERT_TRUE(summary.IsUsable()) << summary.FullReport();
  ASSERT_EQ(diagram.special_points.size(), 1u);
  EXPECT_EQ(diagram.special_points[0].type, SpecialPointType::kTranscritical)
      << "came " << ToString(diagram.special_points[0].type);
  // Closed form lambda_c = 0: an absolute tolerance, since relative is undefined at 0.
  EXPECT_NEAR(diagram.special_points[0].parameter, 0.0, 1e-12);
}

TEST(BifurcationDiagram, SeveralPitchforksAreLocatedWithKappaOne) {
  const auto system = testing_systems::DiagonalPitchforks(3, true);
  auto options = RangeOptions(0.0, 4.0);
  BifurcationDiagramBuilder builder(system, options);
  BifurcationDiagram diagram;
  const auto summary = builder.Build(Vec({0.0, 0.0, 0.0}), 0.0, &diagram);
  ASSERT_EQ(summary.status, BifurcationDiagramBuilder::Summary::Status::kCompleted) << summary.FullReport();
  std::vector<const SpecialPoint*> primary;
  for (const SpecialPoint& point : diagram.special_points) {
    if (point.branch == 0) primary.push_back(&point);
  }
  ASSERT_EQ(primary.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(primary[i]->type, SpecialPointType::kPitchfork);
    // Closed form lambda_i = i + 1, located to the default 1e-12 relative.
    EXPECT_NEAR(primary[i]->parameter, i + 1.0, 1e-12 * (i + 1.0)) << "pitchfork " << i;
    // x_i^2 = lambda - (i + 1): kappa = 1 in either normalization (|v| = 1 = v_i).
    EXPECT_NEAR(primary[i]->kappa, 1.0, 1e-9) << "pitchfork " << i;
    EXPECT_EQ(primary[i]->criticality, Criticality::kSupercritical);
    EXPECT_EQ(primary[i]->broken_symmetry, "x->-x");
    EXPECT_EQ(primary[i]->morse_after, i + 1);
  }
  // Both halves of the first pitchfork end at lambda = 4 with x_1 = +-sqrt(3).
  const SpecialPoint& first = *primary[0];
  ASSERT_EQ(first.child_branches.size(), 2u);
  const Branch& plus = diagram.branches[first.child_branches[0]];
  const Branch& minus = diagram.branches[first.child_branches[1]];
  EXPECT_NEAR(plus.points.back().parameter, 4.0, 1e-14);
  EXPECT_NEAR(plus.points.back().state(0), std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(minus.points.back().state(0), -std::sqrt(3.0), 1e-9);
  EXPECT_TRUE(minus.mirrored);
  EXPECT_LE(minus.mirror_max_residual, 1e-9);
  // The primary branch beyond lambda = 3 has three unstable directions.
  EXPECT_EQ(diagram.branches[0].points.back().morse_index, 3);
}

TEST(BifurcationDiagram, PitchforkWithoutDeclaredSymmetryUsesSecondOrderNormalForm) {
  const auto system = testing_systems::CoupledPitchfork();
  BifurcationDiagramBuilder builder(system, RangeOptions(-1.0, 1.0));
  BifurcationDiagram diagram;
  const auto summary = builder.Build(Vec({0.0, 0.0}), -1.0, &diagram);
  ASSERT_TRUE(summary.IsUsable()) << summary.FullReport();
  ASSERT_GE(diagram.special_points.size(), 1u);
  const SpecialPoint& point = diagram.special_points[0];
  EXPECT_EQ(point.type, SpecialPointType::kPitchfork) << "came " << ToString(point.type);
  // Closed form kappa = 1/2 (lambda = x1^2 / 2); exact stencils on a cubic F.
  EXPECT_NEAR(point.kappa, 0.5, 1e-9);
  ASSERT_EQ(point.child_branches.size(), 2u);
  // No symmetry declared: both halves are traced, and follow x2 = lambda = x1^2 / 2.
  for (const int child : point.child_branches) {
    const Branch& branch = diagram.branches[child];
    EXPECT_FALSE(branch.mirrored);
    const BranchPoint& last = branch.points.back();
    EXPECT_NEAR(last.parameter, 1.0, 1e-14);
    EXPECT_NEAR(last.state(0) * last.state(0) / 2.0, 1.0, 1e-9);
    EXPECT_NEAR(last.state(1), 1.0, 1e-9);
  }
}

TEST(BifurcationDiagram, DoubleCrossingIsReportedAsMultiple) {
  const auto system = testing_systems::DoublePitchfork();
  BifurcationDiagramBuilder builder(system, RangeOptions(0.0, 2.0));
  BifurcationDiagram diagram;
  const auto summary = builder.Build(Vec({0.0, 0.0}), 0.0, &diagram);
  ASSERT_TRUE(summary.IsUsable()) << summary.FullReport();
  ASSERT_EQ(diagram.special_points.size(), 1u);
  EXPECT_EQ(diagram.special_points[0].type, SpecialPointType::kMultiple)
      << "came " << ToString(diagram.special_points[0].type);
  // J = (1 - lambda) I: no negative eigenvalue below lambda = 1, two above.
  EXPECT_EQ(diagram.special_points[0].morse_after - diagram.special_points[0].morse_before, 2);
  EXPECT_NEAR(diagram.special_points[0].parameter, 1.0, 1e-12);
}

TEST(BifurcationDiagram, UnreachableToleranceEndsWithReasonNotHang) {
  const auto system = testing_systems::DiagonalPitchforks(1, true);
  auto options = RangeOptions(0.0, 2.0);
  // Far below what double precision allows in a residual of size O(1).
  options.continuation.newton.residual_tolerance = 1e-30;
  BifurcationDiagramBuilder builder(system, options);
  BifurcationDiagram diagram;
  // x = 0.5 is not a solution at lambda = 0 (F = -0.125): Newton must work, and cannot reach 1e-30.
  const auto summary = builder.Build(Vec({0.5}), 0.5, &diagram);
  EXPECT_FALSE(summary.status == BifurcationDiagramBuilder::Summary::Status::kCompleted) << summary.FullReport();
  EXPECT_FALSE(summary.message.empty());
}

TEST(BifurcationDiagram, StartFarFromAnySolutionFailsWithReason) {
  // F = x^2 + 1 + lambda^2 has no real solution at all.
  const testing_systems::LambdaSystem system(
      1, [](const Eigen::VectorXd& x, double l) { return Vec({x(0) * x(0) + 1.0 + l * l}); },
      [](const Eigen::VectorXd& x, double) { return Eigen::MatrixXd::Constant(1, 1, 2.0 * x(0)); },
      [](const Eigen::VectorXd&, double l) { return Vec({2.0 * l}); }, true);
  BifurcationDiagramBuilder builder(system, RangeOptions(-1.0, 1.0));
  BifurcationDiagram diagram;
  const auto summary = builder.Build(Vec({3.0}), 0.0, &diagram);
  EXPECT_EQ(summary.status, BifurcationDiagramBuilder::Summary::Status::kFailed) << summary.FullReport();
  EXPECT_NE(summary.message.find("no solution at lambda = 0"), std::string::npos) << summary.message;
}

TEST(PseudoArclengthOptions, InvalidStepBoundsNameTheField) {
  PseudoArclength::Options options;
  options.ds_min = 0.0;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "PseudoArclength::Options::ds_min = 0. Violated: ds_min > 0");
}

}  // namespace
}  // namespace platebif
