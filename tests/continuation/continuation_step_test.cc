// The continuation step (predict, correct, accept, adapt) and the diagram
// built from it, on analytic systems whose branches and special points are
// known in closed form. Each expected value says where it comes from.

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "continuation/bifurcation_diagram.h"
#include "continuation/pseudo_arclength.h"
#include "tests/continuation/test_systems.h"

namespace platebif {
namespace {

using testing_systems::LambdaSystem;
using testing_systems::Vec;

// Corrector tolerance 1e-10 (KinsolNewton::Options' default) on F, and every
// system below has |dx/dF| <= ~2 on the traced branches, so a corrected
// state is within a few 1e-10 of the closed form: 1e-9 is the state tolerance.
constexpr double kStateTolerance = 1e-9;

BifurcationDiagramBuilder::Options RangeOptions(double low, double high, int depth) {
  BifurcationDiagramBuilder::Options options;
  options.continuation.parameter_min = low;
  options.continuation.parameter_max = high;
  options.continuation.ds_initial = 0.05;
  options.continuation.ds_max = 0.1;
  options.max_depth = depth;
  return options;
}

PseudoArclength::Options LineOptions(double low, double high) {
  PseudoArclength::Options options;
  options.parameter_min = low;
  options.parameter_max = high;
  return options;
}

// `system` traced with `options` from its start point x = 2 at lambda = -3
// (the fold's branch x^2 = 1 - lambda), lambda increasing.
void TraceFromTwo(const LambdaSystem& system, const PseudoArclength::Options& options,
                  PseudoArclength::Summary* summary, std::vector<BranchPoint>* points) {
  PseudoArclength continuation(system, options);
  BranchPoint start;
  std::string message;
  ASSERT_TRUE(continuation.MakeStartPoint(Vec({2.0}), -3.0, +1.0, &start, &message)) << message;
  *summary = continuation.Trace(start, points);
}

// F = (x1 - lambda x2, x2 + lambda x1 - 1): J = [1, -lambda; lambda, 1] is
// not symmetric; the branch is x1 = lambda / (1 + lambda^2), x2 = 1 / (1 +
// lambda^2) (Cramer), and J's eigenvalues 1 +- i lambda have real part 1, so
// no point has an eigenvalue with negative real part.
LambdaSystem RotationSystem() {
  return LambdaSystem(
      2,
      [](const Eigen::VectorXd& x, double l) {
        return Vec({x(0) - l * x(1), x(1) + l * x(0) - 1.0});
      },
      [](const Eigen::VectorXd&, double l) {
        Eigen::MatrixXd m(2, 2);
        m << 1.0, -l, l, 1.0;
        return m;
      },
      [](const Eigen::VectorXd& x, double) {
        return Vec({-x(1), x(0)});
      },
      false);
}

TEST(ContinuationStep, NonSymmetricJacobianFollowsTheClosedFormBranch) {
  const LambdaSystem system = RotationSystem();
  PseudoArclength continuation(system, LineOptions(-3.0, 3.0));
  BranchPoint start;
  std::string message;
  ASSERT_TRUE(continuation.MakeStartPoint(Vec({-0.3, 0.1}), -3.0, +1.0, &start, &message)) << message;
  std::vector<BranchPoint> points;
  const PseudoArclength::Summary result = continuation.Trace(start, &points);
  EXPECT_EQ(result.end, BranchEnd::kParameterBound) << result.message;
  EXPECT_EQ(result.status, RunStatus::kCompleted);
  EXPECT_EQ(result.points, static_cast<int>(points.size()));
  EXPECT_GE(result.seconds, 0.0);
  EXPECT_DOUBLE_EQ(points.back().parameter, 3.0);
  EXPECT_TRUE(result.events.empty());
  for (const BranchPoint& point : points) {
    const double l = point.parameter;
    EXPECT_NEAR(point.state(0), l / (1.0 + l * l), kStateTolerance) << "at lambda = " << l;
    EXPECT_NEAR(point.state(1), 1.0 / (1.0 + l * l), kStateTolerance) << "at lambda = " << l;
    EXPECT_EQ(point.morse_index, 0);
    // The eigenvalues kept are the real parts, 1 and 1.
    ASSERT_EQ(point.eigenvalues.size(), 2);
    EXPECT_NEAR(point.eigenvalues(0), 1.0, 1e-12);
  }
}

// F = ((lambda - 1) x1 + 3 x2 - x1^3, 2 x2): J = [lambda - 1 - 3 x1^2, 3; 0, 2]
// is not symmetric. Trivial branch x = 0; pitchfork at lambda = 1 (J's
// eigenvalue lambda - 1 crosses zero), symmetric under x -> -x, with the
// branch x2 = 0, x1^2 = lambda - 1: kappa = 1 with v = (1, 0).
LambdaSystem NonSymmetricPitchfork() {
  return LambdaSystem(
      2,
      [](const Eigen::VectorXd& x, double l) {
        return Vec({(l - 1.0) * x(0) + 3.0 * x(1) - x(0) * x(0) * x(0), 2.0 * x(1)});
      },
      [](const Eigen::VectorXd& x, double l) {
        Eigen::MatrixXd m(2, 2);
        m << l - 1.0 - 3.0 * x(0) * x(0), 3.0, 0.0, 2.0;
        return m;
      },
      [](const Eigen::VectorXd& x, double) {
        return Vec({x(0), 0.0});
      },
      false, {{"x->-x", -Eigen::VectorXd::Ones(2)}});
}

TEST(ContinuationStep, NonSymmetricPitchforkIsLocatedAndItsBranchFollowed) {
  const LambdaSystem system = NonSymmetricPitchfork();
  BifurcationDiagramBuilder builder(system, RangeOptions(0.0, 2.0, 1));
  BifurcationDiagram diagram;
  const auto summary = builder.Build(Vec({0.0, 0.0}), 0.0, &diagram);
  ASSERT_EQ(summary.status, BifurcationDiagramBuilder::Summary::Status::kCompleted) << summary.FullReport();
  ASSERT_EQ(diagram.special_points.size(), 1u);
  const SpecialPoint& point = diagram.special_points[0];
  EXPECT_EQ(point.type, SpecialPointType::kPitchfork) << "came " << ToString(point.type);
  // Closed form lambda_c = 1, to the locator's 1e-12 relative tolerance.
  EXPECT_NEAR(point.parameter, 1.0, 1e-12);
  EXPECT_TRUE(point.converged) << point.message;
  EXPECT_NEAR(std::abs(point.null_vector(0)), 1.0, 1e-9);
  // lambda - 1 = x1^2: kappa = 1 (observable x1, v = (1, 0)); exact stencils on a cubic F.
  EXPECT_NEAR(point.kappa, 1.0, 1e-9);
  EXPECT_EQ(point.kappa_normalization, KappaNormalization::kObservable);
  // The new branches (lambda > 1) lie where the trivial branch has lost its
  // negative eigenvalue (count 1 below lambda = 1, 0 above): subcritical by
  // SpecialPoint's convention.
  EXPECT_EQ(point.criticality, Criticality::kSubcritical);
  ASSERT_EQ(point.child_branches.size(), 2u);
  for (const int child : point.child_branches) {
    const Branch& branch = diagram.branches[child];
    for (const BranchPoint& p : branch.points) {
      EXPECT_NEAR(p.state(0) * p.state(0), p.parameter - 1.0, kStateTolerance) << "on " << branch.label;
      EXPECT_NEAR(p.state(1), 0.0, kStateTolerance);
    }
    EXPECT_DOUBLE_EQ(branch.points.back().parameter, 2.0);
    EXPECT_NEAR(std::abs(branch.points.back().state(0)), 1.0, kStateTolerance);
  }
}

// F = x - lambda^2, defined only within |F| <= 0.01 of its branch x =
// lambda^2 (NaN outside, as a model outside its domain): a predictor that
// misses by more than that fails the corrector at once. From (0, 0) with
// tangent (0, 1) the predictor (0, ds) has F = -ds^2: ds = 0.15 fails (F =
// -0.0225), the halved ds = 0.075 succeeds (F = -0.005625).
LambdaSystem ParabolaWithNarrowDomain() {
  return LambdaSystem(
      1,
      [](const Eigen::VectorXd& x, double l) {
        const double f = x(0) - l * l;
        return Vec({std::abs(f) <= 0.01 ? f : std::numeric_limits<double>::quiet_NaN()});
      },
      [](const Eigen::VectorXd&, double) { return Eigen::MatrixXd::Ones(1, 1); },
      [](const Eigen::VectorXd&, double l) { return Vec({-2.0 * l}); }, true);
}

TEST(ContinuationStep, FailedCorrectorHalvesTheStepAndTheRunGoesOn) {
  const LambdaSystem system = ParabolaWithNarrowDomain();
  PseudoArclength::Options options = LineOptions(-1.0, 1.0);
  options.ds_initial = 0.15;
  std::vector<StepReport> reports;
  options.on_step = [&reports](const StepReport& report) { reports.push_back(report); };
  PseudoArclength continuation(system, options);
  BranchPoint start;
  std::string message;
  ASSERT_TRUE(continuation.MakeStartPoint(Vec({0.0}), 0.0, +1.0, &start, &message)) << message;
  std::vector<BranchPoint> points;
  const PseudoArclength::Summary result = continuation.Trace(start, &points);
  ASSERT_GE(reports.size(), 2u);
  EXPECT_FALSE(reports[0].accepted);
  EXPECT_DOUBLE_EQ(reports[0].ds, 0.15);
  EXPECT_EQ(reports[0].note.rfind("corrector:", 0), 0u) << reports[0].note;
  EXPECT_TRUE(reports[1].accepted);
  EXPECT_DOUBLE_EQ(reports[1].ds, 0.075);
  // The hyperplane through the predictor orthogonal to the tangent (0, 1)
  // fixes lambda = 0.075; the point is (0.075^2, 0.075).
  ASSERT_GE(points.size(), 2u);
  EXPECT_NEAR(points[1].parameter, 0.075, 1e-15);
  EXPECT_NEAR(points[1].state(0), 0.075 * 0.075, 1e-12);
  EXPECT_GE(result.rejected_steps, 1);
  EXPECT_EQ(result.end, BranchEnd::kParameterBound) << result.message;
  EXPECT_DOUBLE_EQ(points.back().parameter, 1.0);
  for (const BranchPoint& point : points) {
    EXPECT_NEAR(point.state(0), point.parameter * point.parameter, kStateTolerance);
  }
}

// A stop requested inside the corrector's Newton iterations (the poll of
// KinsolNewton::Options, which a large basis needs: one step takes seconds)
// ends the trace at once as interrupted, not as a rejected step or a
// convergence failure; the points accepted before stay on the fold's branch
// x^2 = 1 - lambda.
TEST(ContinuationStep, AStopInsideTheCorrectorEndsTheTraceInterrupted) {
  const LambdaSystem system = testing_systems::Fold();
  PseudoArclength::Options options = LineOptions(-3.0, 0.99);
  int polls = 0;
  options.newton.interrupt_requested = [&polls] { return ++polls >= 10; };
  int rejected = 0;
  options.on_step = [&rejected](const StepReport& report) { rejected += report.accepted ? 0 : 1; };
  PseudoArclength::Summary result;
  std::vector<BranchPoint> points;
  ASSERT_NO_FATAL_FAILURE(TraceFromTwo(system, options, &result, &points));
  EXPECT_EQ(result.end, BranchEnd::kInterrupted) << result.message;
  EXPECT_EQ(result.status, RunStatus::kInterrupted) << result.BriefReport();
  EXPECT_EQ(result.message.rfind("interrupted in the corrector after lambda = ", 0), 0u) << result.message;
  EXPECT_EQ(rejected, 0);
  EXPECT_EQ(result.rejected_steps, 0);
  EXPECT_EQ(polls, 10) << "nothing polled after the stop";
  ASSERT_GE(points.size(), 2u);
  for (const BranchPoint& point : points) {
    EXPECT_NEAR(point.state(0) * point.state(0), 1.0 - point.parameter, kStateTolerance);
  }
}

// Without a poll of its own the corrector polls the trace's: more polls than
// the one before each step.
TEST(ContinuationStep, TheCorrectorPollsTheTracesInterruptToo) {
  const LambdaSystem system = testing_systems::Fold();
  PseudoArclength::Options options = LineOptions(-3.0, 0.99);
  int polls = 0, steps = 0;
  options.interrupt_requested = [&polls] { return ++polls < 0; };
  options.on_step = [&steps](const StepReport&) { ++steps; };
  PseudoArclength::Summary result;
  std::vector<BranchPoint> points;
  ASSERT_NO_FATAL_FAILURE(TraceFromTwo(system, options, &result, &points));
  EXPECT_EQ(result.end, BranchEnd::kParameterBound) << result.message;
  EXPECT_GT(polls, steps + 1) << "the corrector's callbacks polled";
}

// F = x - 2 lambda, undefined (NaN) for lambda > 0.3: no step can pass 0.3,
// so the step is halved down to ds_min there.
TEST(ContinuationStep, StepBelowDsMinEndsTheRunWithStepTooSmall) {
  const LambdaSystem system(
      1,
      [](const Eigen::VectorXd& x, double l) {
        return Vec({l > 0.3 ? std::numeric_limits<double>::quiet_NaN() : x(0) - 2.0 * l});
      },
      [](const Eigen::VectorXd&, double) { return Eigen::MatrixXd::Ones(1, 1); },
      [](const Eigen::VectorXd&, double) { return Vec({-2.0}); }, true);
  PseudoArclength::Options options = LineOptions(-1.0, 1.0);
  options.ds_min = 1e-3;
  PseudoArclength continuation(system, options);
  BranchPoint start;
  std::string message;
  ASSERT_TRUE(continuation.MakeStartPoint(Vec({0.0}), 0.0, +1.0, &start, &message)) << message;
  std::vector<BranchPoint> points;
  const PseudoArclength::Summary result = continuation.Trace(start, &points);
  EXPECT_EQ(result.end, BranchEnd::kStepTooSmall) << result.message;
  EXPECT_EQ(result.status, RunStatus::kIncomplete) << "a numerical early end";
  EXPECT_EQ(result.message.rfind("step below ds_min = 0.001 at lambda = ", 0), 0u) << result.message;
  EXPECT_EQ(result.BriefReport().rfind("step_too_small: ", 0), 0u) << result.BriefReport();
  // The last failed step was shorter than 2 ds_min and reached past 0.3
  // along the unit tangent (2, 1) / sqrt(5): the last point is within
  // 2 ds_min / sqrt(5) below 0.3.
  const double last = points.back().parameter;
  EXPECT_LE(last, 0.3);
  EXPECT_GT(last, 0.3 - 2.0 * options.ds_min / std::sqrt(5.0));
  EXPECT_NEAR(points.back().state(0), 2.0 * last, kStateTolerance);
}

// lambda = x - x^3 / 3, i.e. F = x - x^3 / 3 - lambda: folds where
// dlambda/dx = 1 - x^2 = 0, at (x, lambda) = (1, 2/3) and (-1, -2/3). J = 1 -
// x^2 is positive between them and negative outside.
TEST(ContinuationStep, CubicIsFollowedAroundBothFolds) {
  const LambdaSystem system(
      1, [](const Eigen::VectorXd& x, double l) { return Vec({x(0) - x(0) * x(0) * x(0) / 3.0 - l}); },
      [](const Eigen::VectorXd& x, double) { return Eigen::MatrixXd::Constant(1, 1, 1.0 - x(0) * x(0)); },
      [](const Eigen::VectorXd&, double) { return Vec({-1.0}); }, true);
  BifurcationDiagramBuilder builder(system, RangeOptions(-1.0, 1.0, 0));
  BifurcationDiagram diagram;
  const auto summary = builder.Build(Vec({0.0}), 0.0, &diagram);
  ASSERT_EQ(summary.status, BifurcationDiagramBuilder::Summary::Status::kCompleted) << summary.FullReport();
  ASSERT_EQ(diagram.special_points.size(), 2u);
  for (const SpecialPoint& fold : diagram.special_points) {
    EXPECT_EQ(fold.type, SpecialPointType::kFold) << "came " << ToString(fold.type);
    const double side = fold.parameter > 0.0 ? 1.0 : -1.0;
    // lambda to the 1e-12 relative location tolerance; lambda is quadratic in
    // x there (lambda_c - lambda = (x - x_c)^2 + ...), so x to its square root.
    EXPECT_NEAR(fold.parameter, side * 2.0 / 3.0, 1e-11);
    EXPECT_NEAR(fold.state(0), side, 1e-5);
    EXPECT_TRUE(fold.converged) << fold.message;
  }
  // Both ends on the other bound, where x^3 - 3 x -+ 3 = 0: by Cardano x = +-(cbrt((3 + sqrt 5) / 2) +
  // cbrt((3 - sqrt 5) / 2)), on the unstable outer parts.
  const double end = std::cbrt((3.0 + std::sqrt(5.0)) / 2.0) + std::cbrt((3.0 - std::sqrt(5.0)) / 2.0);
  const std::vector<BranchPoint>& points = diagram.branches[0].points;
  EXPECT_DOUBLE_EQ(points.front().parameter, 1.0);
  EXPECT_NEAR(points.front().state(0), -end, kStateTolerance);
  EXPECT_DOUBLE_EQ(points.back().parameter, -1.0);
  EXPECT_NEAR(points.back().state(0), end, kStateTolerance);
  EXPECT_EQ(points.front().morse_index, 1);
  EXPECT_EQ(points.back().morse_index, 1);
  for (const BranchPoint& point : points) {
    const double x = point.state(0);
    EXPECT_NEAR(point.parameter, x - x * x * x / 3.0, 1e-9);
  }
}

// F = x ((lambda - 1)(lambda - 2) + x^2), odd in x: pitchforks on x = 0 at
// lambda = 1 and 2, joined by the circle (lambda - 3/2)^2 + x^2 = 1/4. Near
// lambda = 1, lambda - 1 = x^2 (kappa = 1); near 2, lambda - 2 = -x^2 (kappa =
// -1). The circle lies where the trivial branch is unstable (J = (lambda -
// 1)(lambda - 2) < 0): both are supercritical.
//
// The traced half of the first pitchfork runs round the circle into the
// second, a singular point of F where the corrector's residual tolerance
// leaves it 2e-5 away: it must still be recognized as reaching it (and end on it).
TEST(ContinuationStep, BranchFromOnePitchforkConnectsToTheNext) {
  const LambdaSystem system(
      1, [](const Eigen::VectorXd& x, double l) { return Vec({x(0) * ((l - 1.0) * (l - 2.0) + x(0) * x(0))}); },
      [](const Eigen::VectorXd& x, double l) {
        return Eigen::MatrixXd::Constant(1, 1, (l - 1.0) * (l - 2.0) + 3.0 * x(0) * x(0));
      },
      [](const Eigen::VectorXd& x, double l) { return Vec({x(0) * (2.0 * l - 3.0)}); }, true,
      {{"x->-x", -Eigen::VectorXd::Ones(1)}});
  BifurcationDiagramBuilder builder(system, RangeOptions(0.0, 3.0, 1));
  BifurcationDiagram diagram;
  const auto summary = builder.Build(Vec({0.0}), 0.0, &diagram);
  ASSERT_EQ(summary.status, BifurcationDiagramBuilder::Summary::Status::kCompleted) << summary.FullReport();
  ASSERT_EQ(diagram.special_points.size(), 2u);
  const double expected_kappa[2] = {1.0, -1.0};
  for (int k = 0; k < 2; ++k) {
    const SpecialPoint& point = diagram.special_points[k];
    EXPECT_EQ(point.type, SpecialPointType::kPitchfork) << "came " << ToString(point.type);
    EXPECT_NEAR(point.parameter, k + 1.0, 1e-12 * (k + 1.0));
    EXPECT_NEAR(point.kappa, expected_kappa[k], 1e-9);
    EXPECT_EQ(point.criticality, Criticality::kSupercritical);
  }
  // The first pitchfork's traced half ends on the second, which is not traced again.
  const SpecialPoint& first = diagram.special_points[0];
  ASSERT_EQ(first.child_branches.size(), 2u);
  const Branch& traced = diagram.branches[first.child_branches[0]];
  EXPECT_EQ(traced.end_forward, BranchEnd::kConnected) << traced.end_message;
  EXPECT_EQ(traced.connects_to, 1);
  EXPECT_NEAR(traced.points.back().parameter, 2.0, 1e-8);
  for (const BranchPoint& point : traced.points) {
    const double x = point.state(0), l = point.parameter;
    EXPECT_NEAR((l - 1.5) * (l - 1.5) + x * x, 0.25, kStateTolerance) << "at lambda = " << l;
  }
  // Every branch in the diagram: the trivial one and the two halves of the circle.
  EXPECT_EQ(diagram.branches.size(), 3u);
}

// Energy (1 - lambda) x1^2 / 2 + (2 - lambda) x2^2 / 2 + x1^4 / 4 + x2^4 / 4 +
// x1^2 x2^2 / 4 (coupling beta = 1/2). On the branch x2 = 0, x1^2 = lambda - 1
// of the first pitchfork, J_22 = 2 - lambda + x1^2 / 2 = (3 - lambda) / 2
// vanishes at lambda = 3: a secondary pitchfork breaking x2 -> -x2, from
// which the mixed branch x1^2 = 2 lambda / 3, x2^2 = 2 (lambda - 3) / 3 (the
// two equations x1^2 + x2^2 / 2 = lambda - 1, x1^2 / 2 + x2^2 = lambda - 2)
// leaves with lambda - 3 = 3 x2^2 / 2.
TEST(ContinuationStep, SecondaryPitchforkAtDepthTwo) {
  const double beta = 0.5;
  const LambdaSystem system(
      2,
      [beta](const Eigen::VectorXd& x, double l) {
        return Vec({(1.0 - l) * x(0) + x(0) * x(0) * x(0) + beta * x(0) * x(1) * x(1),
                    (2.0 - l) * x(1) + x(1) * x(1) * x(1) + beta * x(0) * x(0) * x(1)});
      },
      [beta](const Eigen::VectorXd& x, double l) {
        Eigen::MatrixXd m(2, 2);
        m << 1.0 - l + 3.0 * x(0) * x(0) + beta * x(1) * x(1), 2.0 * beta * x(0) * x(1), 2.0 * beta * x(0) * x(1),
            2.0 - l + 3.0 * x(1) * x(1) + beta * x(0) * x(0);
        return m;
      },
      [](const Eigen::VectorXd& x, double) { return Eigen::VectorXd(-x); }, true,
      {{"x1->-x1", Vec({-1.0, 1.0})}, {"x2->-x2", Vec({1.0, -1.0})}});
  BifurcationDiagramBuilder builder(system, RangeOptions(0.0, 4.0, 2));
  BifurcationDiagram diagram;
  const auto summary = builder.Build(Vec({0.0, 0.0}), 0.0, &diagram);
  ASSERT_EQ(summary.status, BifurcationDiagramBuilder::Summary::Status::kCompleted) << summary.FullReport();
  const SpecialPoint* secondary = nullptr;
  for (const SpecialPoint& point : diagram.special_points) {
    if (diagram.branches[point.branch].depth == 1 && point.same_as < 0) {
      ASSERT_EQ(secondary, nullptr) << "a second secondary point at lambda = " << point.parameter;
      secondary = &point;
    }
  }
  ASSERT_NE(secondary, nullptr);
  EXPECT_EQ(secondary->type, SpecialPointType::kPitchfork) << "came " << ToString(secondary->type);
  EXPECT_NEAR(secondary->parameter, 3.0, 3e-12);
  EXPECT_NEAR(std::abs(secondary->state(0)), std::sqrt(2.0), kStateTolerance);
  EXPECT_EQ(secondary->broken_symmetry, "x2->-x2");
  // Observable x1 of v = (0, 1) vanishes: kappa is against ||v||_2 = 1.
  EXPECT_EQ(secondary->kappa_normalization, KappaNormalization::kNorm);
  ASSERT_EQ(secondary->child_branches.size(), 2u);
  for (const int child : secondary->child_branches) {
    const Branch& branch = diagram.branches[child];
    EXPECT_EQ(branch.depth, 2);
    for (const BranchPoint& p : branch.points) {
      EXPECT_NEAR(p.state(0) * p.state(0), 2.0 * p.parameter / 3.0, kStateTolerance) << "on " << branch.label;
      EXPECT_NEAR(p.state(1) * p.state(1), 2.0 * (p.parameter - 3.0) / 3.0, kStateTolerance) << "on " << branch.label;
    }
    EXPECT_DOUBLE_EQ(branch.points.back().parameter, 4.0);
  }
}

}  // namespace
}  // namespace platebif
