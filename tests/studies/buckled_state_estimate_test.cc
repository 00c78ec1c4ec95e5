#include "studies/buckled_state_estimate.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/linalg/generalized_eigen.h"
#include "problems/plate_model.h"
#include "problems/post_buckled_state.h"
#include "tests/studies/translation_setup.h"

namespace platebif {
namespace {

double RelativeError(double value, double reference) { return std::abs(value - reference) / std::abs(reference); }

// The buckled states of the first pitchfork of `setup`'s own discretization
// at `loads`, as a trace on it would report them: tip, ||q|| and the lowest
// `count` varpi^2 of K_T(q) with M.
std::vector<BuckledStateTarget> StatesAt(const SceneSetup& setup, const std::vector<double>& loads, int count) {
  const PlateModel model(setup.scene.model, MakePlateBasis(setup.ritz, setup.scene.model));
  const PostBuckledSolver solver{PostBuckledSolver::Options()};
  std::vector<BuckledStateTarget> targets;
  for (const double load : loads) {
    const PostBuckledSolver::Summary state = solver.Solve(model, load);
    EXPECT_TRUE(state.IsUsable()) << state.BriefReport();
    BuckledStateTarget target;
    target.critical_load = state.critical_load;
    target.load = load;
    target.tip = state.tip;
    target.state_norm = state.state.norm();
    const SymmetricEigenResult spectrum =
        SolveGeneralizedSymmetric(model.Hessian(state.state, load), model.MassMatrix(), false);
    target.varpi2 = spectrum.eigenvalues.head(count);
    targets.push_back(target);
  }
  return targets;
}

// The estimates of a coarse discretization's buckled states against the
// same states of a far finer run: every certified estimate must be at least
// half the true error (the promise of docs/accuracy.md); returns how many
// values were compared.
int CheckAgainstReference(const std::vector<BuckledStateTarget>& coarse,
                          const std::vector<StateErrorEstimate>& estimates,
                          const std::vector<BuckledStateTarget>& reference, bool frequencies) {
  int compared = 0;
  for (size_t i = 0; i < coarse.size(); ++i) {
    const StateErrorEstimate& estimate = estimates[i];
    if (estimate.tip.Certified()) {
      const double truth = RelativeError(coarse[i].tip, reference[i].tip);
      EXPECT_LE(truth, 2.0 * estimate.tip.relative_error + 1e-15)
          << "tip at p = " << coarse[i].load << ": true error " << truth << " against the estimate "
          << estimate.tip.relative_error << " (" << estimate.tip.method << ")";
      ++compared;
    }
    if (!frequencies) continue;
    for (Eigen::Index k = 0; k < coarse[i].varpi2.size(); ++k) {
      if (!estimate.varpi2[k].Certified()) continue;
      const double truth = RelativeError(coarse[i].varpi2(k), reference[i].varpi2(k));
      EXPECT_LE(truth, 2.0 * estimate.varpi2[k].relative_error + 1e-15)
          << "varpi_" << k + 1 << "^2 at p = " << coarse[i].load << ": true error " << truth << " against the estimate "
          << estimate.varpi2[k].relative_error << " (" << estimate.varpi2[k].method << ")";
      ++compared;
    }
  }
  return compared;
}

// The strip's Legendre series converges geometrically (docs/accuracy.md): at
// nx = 40 its buckled states agree with nx = 36 to about 1e-13, so it is the
// reference for the estimates of nx = 14 and 18 (runs 8 .. 14 and 12 .. 18;
// true errors 1e-9 .. 1e-12 in the tip, up to 1e-5 in varpi_5^2) along the branch from just above
// Greenhill's load (p_c = 7.837) to twice it.
TEST(BuckledStateEstimate, StripEstimatesBoundTheTrueErrorAlongTheBranch) {
  const std::vector<double> loads = {7.9, 8.5, 10.0, 12.0, 15.6};
  const std::vector<BuckledStateTarget> reference =
      StatesAt(TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 40, 1), loads, 5);
  for (const int nx : {14, 18}) {
    const SceneSetup setup = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, nx, 1);
    const std::vector<BuckledStateTarget> coarse = StatesAt(setup, loads, 5);
    const std::vector<StateErrorEstimate> estimates = EstimateBuckledBranch(setup, coarse);
    ASSERT_EQ(estimates.size(), loads.size());
    const int compared = CheckAgainstReference(coarse, estimates, reference, true);
    // Most values certified: 5 tips and 25 frequencies, a few of the
    // highest frequencies may lack a regime at nx = 14.
    EXPECT_GE(compared, 24) << "nx = " << nx;
  }
  // Runs below nx = 8 are not used: nx = 12 (runs 6 .. 12) is not certified.
  {
    const SceneSetup setup = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 12, 1);
    const std::vector<StateErrorEstimate> estimates = EstimateBuckledBranch(setup, StatesAt(setup, {12.0}, 1));
    EXPECT_FALSE(estimates[0].tip.Certified());
    EXPECT_NE(estimates[0].tip.reason.find("too coarse"), std::string::npos) << estimates[0].tip.reason;
  }
}

// docs/model.md 7: with nu = 0 the plate's cylindrical bending decouples
// from the width, so its first pitchfork's buckled states are the strip's
// (the tips agree to 1e-11 at Legendre 14 x 14): the strip at nx = 40 is an
// independent reference for the tip estimates of the plate families.
TEST(BuckledStateEstimate, PoissonFreePlateTipEstimatesBoundTheirErrorAgainstTheStrip) {
  const std::vector<double> loads = {8.0, 10.0, 12.0, 15.6};
  const std::vector<BuckledStateTarget> reference =
      StatesAt(TranslationSetup(PlateModelKind::kStrip, 1.0, 0.0, RitzBasisKind::kLegendre, 40, 1), loads, 0);
  const SceneSetup plate = TranslationSetup(PlateModelKind::kPlate, 1.0, 0.0, RitzBasisKind::kLegendre, 14, 14);
  const std::vector<BuckledStateTarget> coarse = StatesAt(plate, loads, 0);
  const std::vector<StateErrorEstimate> estimates = EstimateBuckledBranch(plate, coarse);
  EXPECT_GE(CheckAgainstReference(coarse, estimates, reference, false), 3);
}

// The lowest positive critical load of `setup`'s own discretization.
double OwnCriticalLoad(const SceneSetup& setup) {
  const PlateModel model(setup.scene.model, MakePlateBasis(setup.ritz, setup.scene.model));
  return PostBuckledSolver(PostBuckledSolver::Options()).Solve(model, 0.0).critical_load;
}

// States nearest the pitchfork, below the critical load of the family's
// smallest run (nx - 6), which has no buckled state there: each is estimated
// at the same distance above every run's own pitchfork, plus the propagated
// error of the critical load. Returns how many values were compared.
int CheckNearPitchfork(const SceneSetup& setup, const SceneSetup& reference_setup, const std::vector<double>& deltas,
                       int count) {
  const double critical = OwnCriticalLoad(setup);
  SceneSetup smallest = setup;
  smallest.ritz.nx -= 6;
  if (smallest.ritz.ny > 1) smallest.ritz.ny -= 6;
  std::vector<double> loads;
  for (const double delta : deltas) {
    loads.push_back(critical + delta);
    EXPECT_LT(loads.back(), OwnCriticalLoad(smallest)) << "delta = " << delta << " is not below the smallest run's";
  }
  const std::vector<BuckledStateTarget> coarse = StatesAt(setup, loads, count);
  const std::vector<StateErrorEstimate> estimates = EstimateBuckledBranch(setup, coarse);
  for (const StateErrorEstimate& estimate : estimates) {
    EXPECT_TRUE(estimate.tip.Certified()) << estimate.tip.reason;
    EXPECT_NE(estimate.tip.method.find("same distance above each run's pitchfork"), std::string::npos)
        << estimate.tip.method;
  }
  return CheckAgainstReference(coarse, estimates, StatesAt(reference_setup, loads, count), true);
}

// The strip's smallest run (nx = 8) has p_c 7.4e-11 above nx = 14's, so the
// states up to there have no buckled state on it. Reference: nx = 40, whose
// p_c is Greenhill's to 4e-15 (docs/model.md 7), so its tip at delta >= 2e-11
// is within 1e-4 relative of the exact one (the tip ~ sqrt(delta)), ten times
// below the estimates there (about 2e-3: the strip's critical load is known
// to its noise level, 1e-14 relative, and tip / (2 delta) amplifies that).
TEST(BuckledStateEstimate, StripStatesBelowTheSmallestRunsPitchforkAreEstimated) {
  const SceneSetup strip = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 14, 1);
  const SceneSetup reference = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 40, 1);
  EXPECT_GE(CheckNearPitchfork(strip, reference, {2e-11, 5e-11}, 3), 2);
}

// The c = 1, nu = 0.3 plate on Legendre 14 x 14: its p_c (7.6217857) is
// 2.0e-4 above the exact one and 2.5e-3 below that of Legendre 8 x 8, so the
// states nearest the pitchfork have relative errors of the order of 0.1.
// Reference: the corner-enriched basis at 20 x 20 (another family), whose p_c
// is within 1.5e-10 of its 28 x 28 run's, so its tip at delta >= 1e-3 is
// within 1e-7 relative of the exact one and its varpi^2 closer still.
TEST(BuckledStateEstimate, PlateStatesBelowTheSmallestRunsPitchforkAreEstimated) {
  const SceneSetup plate = TranslationSetup(PlateModelKind::kPlate, 1.0, 0.3, RitzBasisKind::kLegendre, 14, 14);
  const SceneSetup reference = TranslationSetup(PlateModelKind::kPlate, 1.0, 0.3, RitzBasisKind::kEnriched, 20, 20);
  EXPECT_GE(CheckNearPitchfork(plate, reference, {1e-3, 2e-3}, 3), 6);
  // Nearer than twice the critical load's estimated error (2.4e-4), the
  // first order of that error no longer bounds its effect: not certified.
  const std::vector<StateErrorEstimate> nearest =
      EstimateBuckledBranch(plate, StatesAt(plate, {OwnCriticalLoad(plate) + 3e-4}, 1));
  EXPECT_FALSE(nearest[0].tip.Certified());
  EXPECT_NE(nearest[0].tip.reason.find("nearer the pitchfork"), std::string::npos) << nearest[0].tip.reason;
}

// A state that the family does not reproduce on the same discretization (a
// branch the load-stepped solves do not follow) is not certified, and the
// reason says so.
TEST(BuckledStateEstimate, AStateOfAnotherEquilibriumIsNotCertified) {
  const SceneSetup setup = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 16, 1);
  std::vector<BuckledStateTarget> targets = StatesAt(setup, {10.0}, 2);
  targets[0].tip *= 1.01;
  targets[0].state_norm *= 1.01;
  const std::vector<StateErrorEstimate> estimates = EstimateBuckledBranch(setup, targets);
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_FALSE(estimates[0].tip.Certified());
  EXPECT_NE(estimates[0].tip.reason.find("another equilibrium"), std::string::npos) << estimates[0].tip.reason;
  EXPECT_FALSE(estimates[0].varpi2[1].Certified());
}

// The second pitchfork of the strip (p_c,2 = 55.98..., the second
// eigenvalue of the pencil) is selected by its critical load, and its
// buckled state is the one the estimate follows: the finest run reproduces
// the state solved directly for that pitchfork.
TEST(BuckledStateEstimate, TheSecondPitchforkIsFollowedByItsCriticalLoad) {
  const SceneSetup setup = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 16, 1);
  const PlateModel model(setup.scene.model, MakePlateBasis(setup.ritz, setup.scene.model));
  const SymmetricEigenResult buckling = SolveBucklingEigenproblem(model.BendingMatrix(), model.LoadMatrix(), false);
  double second = 0.0;
  int positive = 0;
  for (Eigen::Index j = 0; j < buckling.eigenvalues.size() && positive < 2; ++j) {
    if (buckling.eigenvalues(j) > 0.0 && ++positive == 2) second = buckling.eigenvalues(j);
  }
  ASSERT_EQ(positive, 2);
  PostBuckledSolver::Options options;
  options.near_critical_load = second;
  const PostBuckledSolver::Summary state = PostBuckledSolver(options).Solve(model, 1.2 * second);
  ASSERT_TRUE(state.IsUsable()) << state.BriefReport();
  EXPECT_NEAR(state.critical_load, second, 1e-12 * second);
  BuckledStateTarget target;
  target.critical_load = second;
  target.load = 1.2 * second;
  target.tip = state.tip;
  target.state_norm = state.state.norm();
  const std::vector<StateErrorEstimate> estimates = EstimateBuckledBranch(setup, {target});
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_TRUE(estimates[0].tip.Certified()) << estimates[0].tip.reason;
}

}  // namespace
}  // namespace platebif
