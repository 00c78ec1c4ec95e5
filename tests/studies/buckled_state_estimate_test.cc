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
