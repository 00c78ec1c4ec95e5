// Numerical failure ends the affected branch with its reason,
// never an escaping exception, an abort or a hang; an interrupt ends the run
// at a safe point with everything found so far kept and valid.
//
// The plate is the paper's one-mode model (docs/model.md 4): p_c = 8 exactly, so
// what still works beside an injected failure is checked against a closed form.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "continuation/bifurcation_diagram.h"
#include "continuation/diagram_writer.h"
#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/plate_system.h"
#include "tests/continuation/test_systems.h"

namespace platebif {
namespace {

PlateModel OneModeTranslation() {
  PlateModelParameters parameters;
  parameters.kind = SceneKind::kTranslation;
  RitzSettings ritz;
  ritz.basis = RitzBasisKind::kPaper;
  ritz.nx = 1;
  return PlateModel(parameters, MakePlateBasis(ritz));
}

// The plate with a fault injected: for lambda above `poisoned_above`, the
// residual (and the Jacobian) are NaN, as an overflow or a 0/0 in a model
// would make them.
class PoisonedPlateSystem final : public ParameterizedSystem {
 public:
  PoisonedPlateSystem(const PlateSystem& plate, double poisoned_above)
      : plate_(plate), poisoned_above_(poisoned_above) {}
  int Dimension() const override { return plate_.Dimension(); }
  void Residual(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda,
                Eigen::Ref<Eigen::VectorXd> residual) const override {
    plate_.Residual(x, lambda, residual);
    if (lambda > poisoned_above_) residual.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda,
                Eigen::Ref<Eigen::MatrixXd> jacobian) const override {
    plate_.Jacobian(x, lambda, jacobian);
    if (lambda > poisoned_above_) jacobian.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  void ParameterDerivative(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda,
                           Eigen::Ref<Eigen::VectorXd> derivative) const override {
    plate_.ParameterDerivative(x, lambda, derivative);
  }
  bool IsJacobianSymmetric() const override { return true; }
  const Eigen::MatrixXd* MassMatrix() const override { return plate_.MassMatrix(); }
  std::vector<Symmetry> Symmetries() const override { return plate_.Symmetries(); }
  double Observable(const Eigen::Ref<const Eigen::VectorXd>& x) const override { return plate_.Observable(x); }

 private:
  const PlateSystem& plate_;
  double poisoned_above_;
};

BifurcationDiagramBuilder::Options RangeOptions(double from, double to) {
  BifurcationDiagramBuilder::Options options;
  options.continuation.parameter_min = from;
  options.continuation.parameter_max = to;
  options.continuation.ds_max = (to - from) / 20.0;
  options.continuation.ds_initial = (to - from) / 50.0;
  return options;
}

TEST(NumericalFailure, NanInTheModelEndsEachBranchAtTheFaultWithItsReason) {
  const PlateModel model = OneModeTranslation();
  const PlateSystem plate(model);
  const double poisoned_above = 10.0;
  const PoisonedPlateSystem system(plate, poisoned_above);
  const BifurcationDiagramBuilder::Options options = RangeOptions(0.0, 12.0);
  BifurcationDiagramBuilder builder(system, options);
  BifurcationDiagram diagram;
  BifurcationDiagramBuilder::Summary summary;
  ASSERT_NO_THROW(summary = builder.Build(Eigen::VectorXd::Zero(1), 0.0, &diagram));

  // A result with a numerical reason for its early ends: usable, not complete.
  EXPECT_EQ(summary.status, RunStatus::kIncomplete) << summary.FullReport();
  ASSERT_GE(diagram.branches.size(), 3u) << summary.FullReport();
  const Branch& primary = diagram.branches[0];
  EXPECT_EQ(primary.end_forward, BranchEnd::kStepTooSmall) << primary.end_message;
  EXPECT_NE(primary.end_message.find("non-finite"), std::string::npos) << primary.end_message;
  // The branch ends only once a step below ds_min fails, so its last point is
  // within 2 ds_min of the fault along the arclength (= lambda on W = 0).
  const double ds_min = options.continuation.ds_min;
  EXPECT_LE(primary.points.back().parameter, poisoned_above);
  EXPECT_GT(primary.points.back().parameter, poisoned_above - 2.0 * ds_min - 1e-12);
  // Below the fault everything still holds: docs/model.md 4, p_c = 8.
  ASSERT_FALSE(diagram.special_points.empty());
  EXPECT_NEAR(diagram.special_points[0].parameter, 8.0, 8e-12);
  for (const Branch& branch : diagram.branches) {
    for (const BranchPoint& point : branch.points) {
      ASSERT_TRUE(point.state.allFinite() && std::isfinite(point.parameter)) << branch.label;
      EXPECT_LE(point.parameter, poisoned_above) << branch.label;
    }
    if (!branch.mirrored) {
      EXPECT_NE(branch.end_message.find("non-finite"), std::string::npos) << branch.label << ": " << branch.end_message;
    }
  }
  // And such a diagram is written whole: every file parses.
  const std::string directory = ::testing::TempDir() + "/platebif_nan_diagram";
  std::filesystem::remove_all(directory);  // a scratch directory (an earlier version's lacks the marker)
  StagingDirectory staging(directory);
  std::string error;
  ASSERT_TRUE(staging.Open(true, &error)) << error;
  const DiagramWriter writer(system, DiagramPresentation());
  ASSERT_TRUE(writer.Write(staging.path(), diagram, summary, nullptr, &error)) << error;
  ASSERT_TRUE(staging.Commit(&error)) << error;
  std::ifstream in(directory + "/summary.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  JsonValue json;
  ASSERT_TRUE(ParseJson(text, &json, &error)) << error;
  const JsonValue* status = json.Find("status");
  ASSERT_NE(status, nullptr);
  EXPECT_EQ(status->Find("status")->AsString(), "incomplete");
}

TEST(NumericalFailure, MaxStepsBoundsATraceWhoseStepsAllFail) {
  // ds_min = 1e-300 would allow ~1000 halvings per point; max_steps stops it first.
  const PlateModel model = OneModeTranslation();
  const PlateSystem plate(model);
  const PoisonedPlateSystem system(plate, 0.5);
  PseudoArclength::Options options;
  options.parameter_min = 0.0;
  options.parameter_max = 12.0;
  options.ds_min = 1e-300;
  options.ds_initial = 1.0;
  options.max_points = 10;
  options.max_steps = 50;
  PseudoArclength continuation(system, options);
  BranchPoint start;
  std::string message;
  ASSERT_TRUE(continuation.MakeStartPoint(Eigen::VectorXd::Zero(1), 0.0, +1.0, &start, &message)) << message;
  std::vector<BranchPoint> points;
  const PseudoArclength::Summary result = continuation.Trace(start, &points);
  EXPECT_EQ(result.end, BranchEnd::kMaxSteps) << result.message;
  EXPECT_EQ(result.status, RunStatus::kIncomplete);
  EXPECT_EQ(result.message.rfind("reached max_steps = 50", 0), 0u) << result.message;
  // Every tried step was counted: accepted points - 1 + rejections = max_steps.
  EXPECT_EQ(static_cast<int>(points.size()) - 1 + result.rejected_steps, 50);
}

// F = x for lambda < 1 and F = 0 (with J = 0, dF/dlambda = 0) beyond: there
// every (x, lambda) solves F = 0 and the bordered matrix [J, F_lambda; t^T] has
// rank 1 < 2, so no tangent exists.
testing_systems::LambdaSystem DegenerateBeyondOne() {
  using testing_systems::Vec;
  return testing_systems::LambdaSystem(
      1, [](const Eigen::VectorXd& x, double l) { return Vec({l < 1.0 ? x(0) : 0.0}); },
      [](const Eigen::VectorXd&, double l) { return Eigen::MatrixXd::Constant(1, 1, l < 1.0 ? 1.0 : 0.0); },
      [](const Eigen::VectorXd&, double) { return Vec({0.0}); }, true);
}

TEST(NumericalFailure, SingularBorderedMatrixEndsTheBranchWithItsReason) {
  const testing_systems::LambdaSystem system = DegenerateBeyondOne();
  BifurcationDiagramBuilder::Options options = RangeOptions(0.0, 2.0);
  BifurcationDiagramBuilder builder(system, options);
  BifurcationDiagram diagram;
  BifurcationDiagramBuilder::Summary summary;
  ASSERT_NO_THROW(summary = builder.Build(Eigen::VectorXd::Zero(1), 0.0, &diagram));
  EXPECT_EQ(summary.status, RunStatus::kIncomplete) << summary.FullReport();
  ASSERT_EQ(diagram.branches.size(), 1u);
  const Branch& branch = diagram.branches[0];
  EXPECT_EQ(branch.end_forward, BranchEnd::kStepTooSmall) << branch.end_message;
  EXPECT_NE(branch.end_message.find("singular tangent system"), std::string::npos) << branch.end_message;
  // It stops within 2 ds_min of lambda = 1, where the matrix becomes singular.
  EXPECT_LT(branch.points.back().parameter, 1.0);
  EXPECT_GT(branch.points.back().parameter, 1.0 - 2.0 * options.continuation.ds_min - 1e-12);
}

TEST(NumericalFailure, SingularStartIsAFailureWithItsReasonNotAThrow) {
  const testing_systems::LambdaSystem system = DegenerateBeyondOne();
  BifurcationDiagramBuilder builder(system, RangeOptions(1.5, 2.0));
  BifurcationDiagram diagram;
  BifurcationDiagramBuilder::Summary summary;
  ASSERT_NO_THROW(summary = builder.Build(Eigen::VectorXd::Zero(1), 1.5, &diagram));
  EXPECT_EQ(summary.status, RunStatus::kFailed);
  EXPECT_FALSE(summary.IsUsable());
  EXPECT_EQ(summary.message, "the start point at lambda = 1.5 is singular (no unique tangent)");
}

TEST(NumericalFailure, MaxStepsBelowMaxPointsIsRejectedWithTheRule) {
  PseudoArclength::Options options;
  options.max_points = 100;
  options.max_steps = 99;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "PseudoArclength::Options::max_steps = 99. Violated: max_steps >= max_points");
}

TEST(Interrupt, ARequestEndsTheRunAtTheNextStepKeepingValidBranches) {
  const PlateModel model = OneModeTranslation();
  const PlateSystem system(model);
  BifurcationDiagramBuilder::Options options = RangeOptions(0.0, 12.0);
  // The "signal" arrives while the trivial branch is traced past p_c = 8,
  // after 15 accepted steps (the poll is the stability analyses' too, so its
  // calls are not counted).
  int steps = 0;
  const int steps_before_interrupt = 15;
  options.continuation.on_step = [&steps](const StepReport& step) { steps += step.accepted ? 1 : 0; };
  options.continuation.interrupt_requested = [&steps, steps_before_interrupt] {
    return steps >= steps_before_interrupt;
  };
  BifurcationDiagramBuilder builder(system, options);
  BifurcationDiagram diagram;
  const BifurcationDiagramBuilder::Summary summary = builder.Build(Eigen::VectorXd::Zero(1), 0.0, &diagram);
  EXPECT_EQ(summary.status, RunStatus::kInterrupted) << summary.FullReport();
  EXPECT_TRUE(summary.IsUsable());
  ASSERT_EQ(diagram.branches.size(), 1u) << "no switching after the interrupt";
  const Branch& primary = diagram.branches[0];
  EXPECT_EQ(primary.end_forward, BranchEnd::kInterrupted);
  // The start and the 15 steps accepted before the request, nothing after it.
  EXPECT_EQ(static_cast<int>(primary.points.size()), steps_before_interrupt + 1);
  EXPECT_LT(primary.points.back().parameter, 12.0);
  Eigen::VectorXd residual(1);
  for (const BranchPoint& point : primary.points) {
    system.Residual(point.state, point.parameter, residual);
    EXPECT_LE(residual.cwiseAbs().maxCoeff(), options.continuation.newton.residual_tolerance);
  }
  EXPECT_TRUE(diagram.special_points.empty()) << "events are not located after the interrupt";
}

// The location of the pitchfork at p_c = 8 (docs/model.md 4) polls too: a
// request at any poll ends the build interrupted, and a location stopped
// midway leaves no special point (never a half-located one).
TEST(Interrupt, ARequestDuringTheLocationLeavesNoHalfLocatedPoint) {
  const PlateModel model = OneModeTranslation();
  const PlateSystem system(model);
  BifurcationDiagramBuilder::Options options = RangeOptions(0.0, 12.0);
  options.max_depth = 0;
  int polls = 0;
  options.continuation.interrupt_requested = [&polls] { return ++polls < 0; };
  {
    BifurcationDiagramBuilder builder(system, options);
    BifurcationDiagram diagram;
    ASSERT_EQ(builder.Build(Eigen::VectorXd::Zero(1), 0.0, &diagram).status, RunStatus::kCompleted);
    ASSERT_EQ(diagram.special_points.size(), 1u);
    EXPECT_NEAR(diagram.special_points[0].parameter, 8.0, 1e-10);
  }
  const int total = polls;
  int stopped_after_the_branch = 0;  // polls between the primary branch's end and the located point
  for (int stop_at = 1; stop_at <= total; ++stop_at) {
    polls = 0;
    options.continuation.interrupt_requested = [&polls, stop_at] { return ++polls >= stop_at; };
    BifurcationDiagramBuilder builder(system, options);
    BifurcationDiagram diagram;
    const BifurcationDiagramBuilder::Summary summary = builder.Build(Eigen::VectorXd::Zero(1), 0.0, &diagram);
    EXPECT_EQ(summary.status, RunStatus::kInterrupted) << "stop at poll " << stop_at;
    for (const SpecialPoint& point : diagram.special_points) {
      EXPECT_TRUE(point.converged) << "stop at poll " << stop_at << ": " << point.message;
      EXPECT_NEAR(point.parameter, 8.0, 1e-10);
    }
    const Branch& primary = diagram.branches[0];
    const bool branch_whole =
        primary.end_forward != BranchEnd::kInterrupted && primary.end_backward != BranchEnd::kInterrupted;
    stopped_after_the_branch += branch_whole && diagram.special_points.empty();
  }
  // Two polls of the builder's loops, the rest inside the location's eigen solves.
  EXPECT_GE(stopped_after_the_branch, 4) << "the location polls";
}

}  // namespace
}  // namespace platebif
