#include "problems/post_buckled_state.h"

#include <cmath>

#include <gtest/gtest.h>

#include "continuation/bifurcation_diagram.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/plate_system.h"

namespace platebif {
namespace {

PlateModel TranslationStrip(RitzBasisKind basis, int nx) {
  PlateModelParameters parameters;
  parameters.kind = SceneKind::kTranslation;
  parameters.aspect_ratio = 0.5;
  RitzSettings ritz;
  ritz.basis = basis;
  ritz.nx = nx;
  return PlateModel(parameters, MakePlateBasis(ritz));
}

// docs/model.md 4: the one-mode model is exactly Z^2 = (91/2592)(p/8 - 1), tip = 3 Z,
// at every load (its equilibrium equation is a cubic in Z).
TEST(PostBuckledSolver, ReproducesTheOneModeClosedFormAtAnyLoad) {
  const PlateModel model = TranslationStrip(RitzBasisKind::kPaper, 1);
  const PostBuckledSolver solver({});
  for (const double p : {8.5, 12.0, 80.0, 8.0e4}) {
    const PostBuckledSolver::Summary summary = solver.Solve(model, p);
    ASSERT_TRUE(summary.IsUsable()) << summary.BriefReport();
    const double expected_tip = 3.0 * std::sqrt(91.0 / 2592.0 * (p / 8.0 - 1.0));
    EXPECT_NEAR(summary.tip, expected_tip, 1e-12 * expected_tip) << "p = " << p;
    EXPECT_NEAR(summary.critical_load, 8.0, 1e-13);
    EXPECT_NEAR(summary.kappa, 8.0 * 2592.0 / 91.0, 1e-10);
    EXPECT_EQ(summary.morse_index, 0) << "the buckled state of a supercritical pitchfork is stable";
  }
}

// Without the Morse index the states are the same (docs/model.md 4's closed
// form, as above), Solve and Continue alike, and the index reads -1.
TEST(PostBuckledSolver, SkippingTheMorseIndexLeavesTheStatesAndMarksTheIndexUnknown) {
  const PlateModel model = TranslationStrip(RitzBasisKind::kPaper, 1);
  PostBuckledSolver::Options options;
  options.compute_morse_index = false;
  const PostBuckledSolver solver(options);
  const PostBuckledSolver::Summary first = solver.Solve(model, 12.0);
  ASSERT_TRUE(first.IsUsable()) << first.BriefReport();
  const PostBuckledSolver::Summary next = solver.Continue(model, first, 80.0);
  ASSERT_TRUE(next.IsUsable()) << next.BriefReport();
  for (const PostBuckledSolver::Summary* summary : {&first, &next}) {
    const double expected_tip = 3.0 * std::sqrt(91.0 / 2592.0 * (summary->load / 8.0 - 1.0));
    EXPECT_NEAR(summary->tip, expected_tip, 1e-12 * expected_tip) << "p = " << summary->load;
    EXPECT_EQ(summary->morse_index, -1) << "p = " << summary->load << ": the index was not asked for";
  }
}

// The same state as the continuation engine's buckled branch, traced from the
// pitchfork to the end of the load range.
TEST(PostBuckledSolver, AgreesWithTheTracedBuckledBranch) {
  const PlateModel model = TranslationStrip(RitzBasisKind::kLegendre, 12);
  const double greenhill = 7.837347438943484;
  BifurcationDiagramBuilder::Options options;
  options.continuation.parameter_min = 0.0;
  options.continuation.parameter_max = 1.5 * greenhill;
  options.continuation.ds_initial = 0.1;
  options.continuation.ds_max = 0.5;
  const PlateSystem system(model);
  BifurcationDiagramBuilder builder(system, options);
  BifurcationDiagram diagram;
  const BifurcationDiagramBuilder::Summary built = builder.Build(Eigen::VectorXd::Zero(model.Size()), 0.0, &diagram);
  ASSERT_TRUE(built.IsUsable()) << built.message;
  double traced_tip = std::nan("");
  for (const Branch& branch : diagram.branches) {
    const BranchPoint& last = branch.points.back();
    if (branch.depth == 1 && model.TipDeflection(last.state) > 0.0) {
      EXPECT_NEAR(last.parameter, 1.5 * greenhill, 1e-12);
      traced_tip = model.TipDeflection(last.state);
    }
  }
  ASSERT_TRUE(std::isfinite(traced_tip)) << "no positive buckled half in the diagram";
  const PostBuckledSolver::Summary summary = PostBuckledSolver({}).Solve(model, 1.5 * greenhill);
  ASSERT_TRUE(summary.IsUsable()) << summary.BriefReport();
  EXPECT_NEAR(summary.tip, traced_tip, 1e-9 * traced_tip);
  EXPECT_EQ(summary.load_steps, 1) << "1.5 p_c is reached from the Koiter predictor in one solve";
}

TEST(PostBuckledSolver, SaysWhyThereIsNoBuckledState) {
  const PostBuckledSolver solver({});
  EXPECT_EQ(solver.Solve(TranslationStrip(RitzBasisKind::kLegendre, 8), 5.0).status,
            PostBuckledSolver::Summary::Status::kBelowCritical);
  PlateModelParameters rest;
  rest.kind = SceneKind::kRest;
  EXPECT_EQ(solver.Solve(PlateModel(rest, MakePlateBasis(RitzSettings())), 10.0).status,
            PostBuckledSolver::Summary::Status::kNoCriticalLoad);
  PlateModelParameters external;
  external.kind = SceneKind::kRotation;
  external.hub_radius_ratio = 1.0;
  EXPECT_EQ(solver.Solve(PlateModel(external, MakePlateBasis(RitzSettings())), 10.0).status,
            PostBuckledSolver::Summary::Status::kNoCriticalLoad)
      << "an external cantilever (r > 0) stiffens every mode";
}

TEST(PostBuckledSolver, RejectsInvalidOptions) {
  PostBuckledSolver::Options options;
  options.growth = 1.0;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "PostBuckledSolver::Options::growth = 1. Violated: growth > 1");
  EXPECT_THROW(PostBuckledSolver{options}, std::invalid_argument);
}

}  // namespace
}  // namespace platebif
