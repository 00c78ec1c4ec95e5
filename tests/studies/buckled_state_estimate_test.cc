#include "studies/buckled_state_estimate.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/linalg/generalized_eigen.h"
#include "problems/plate_model.h"
#include "problems/post_buckled_state.h"
#include "tests/studies/translation_setup.h"

namespace platebif {
namespace {

// Greenhill's load, docs/model.md 7: the strip's exact critical load.
constexpr double kGreenhill = 7.8373474389434839;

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

// The buckled state of `model` at `load`, polished to rounding: Newton at
// fixed lambda from the post-buckled solver's state until its step stops
// shrinking (that solver stops at a residual of 1e-10, which near the
// pitchfork, where K_T nearly vanishes along the branch, leaves 4e-8 in the
// tip at delta = 1e-2: the same in every run, so no run's reference).
Eigen::VectorXd PolishedState(const PlateModel& model, double load) {
  const PostBuckledSolver::Summary state = PostBuckledSolver(PostBuckledSolver::Options()).Solve(model, load);
  EXPECT_TRUE(state.IsUsable()) << state.BriefReport();
  Eigen::VectorXd q = state.state;
  double previous = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8; ++k) {
    const Eigen::VectorXd step = model.Hessian(q, load).ldlt().solve(model.Gradient(q, load));
    if (!(step.norm() < 0.5 * previous)) break;
    q -= step;
    previous = step.norm();
  }
  return q;
}

// The buckled states of the converged strip (nx = 40) at the same distance
// above its own pitchfork as each load is above Greenhill's: near the
// pitchfork a state is its distance delta above the pitchfork (the tip ~
// sqrt(delta)), and a comparison at the same lambda would charge the
// reference's own rounding of p_c (its p_c is 1.3e-14 below Greenhill's,
// which at delta = 1e-10 moves its tip by 6e-5) to the estimate. Along the
// branch nx = 40 is within 1e-13 of the exact states
// (StripEstimatesBoundTheTrueErrorAlongTheBranch). Its higher varpi^2 come
// from K_T + s M, s = 100: the dense solve of K_T itself loses
// eps varpi_k^2 / varpi_1^2 relative there (core/linalg/generalized_eigen.h),
// the shifted one only eps varpi_k^2 / s. varpi_1^2, which vanishes like
// delta, is resolved by no double-precision solve of the larger basis below
// delta = 1e-5 (its K_T's rounding, eps ||K_T||, is 1e-7 absolute): there it
// is Koiter's a delta + b delta^2 (docs/model.md 3, the critical mode's
// varpi^2 is analytic in delta on the branch), a and b from delta = 1e-5 and
// 2e-5 (the neglected cubic term is below 1e-10 relative).
std::vector<BuckledStateTarget> ConvergedStripStates(const std::vector<double>& loads, int count) {
  const SceneSetup setup = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 40, 1);
  const PlateModel model(setup.scene.model, MakePlateBasis(setup.ritz, setup.scene.model));
  const double critical = OwnCriticalLoad(setup);
  const auto spectrum = [&](double delta) {
    const double load = critical + delta;
    const Eigen::VectorXd q = PolishedState(model, load);
    const Eigen::MatrixXd hessian = model.Hessian(q, load);
    const Eigen::VectorXd lowest = SolveGeneralizedSymmetric(hessian, model.MassMatrix(), false).eigenvalues;
    // Far from varpi_1^2 ~ delta and below varpi_2^2 (418 near p_c): K_T + s M is
    // positive definite and the solve loses only eps varpi_k^2 / s.
    constexpr double shift = 100.0;
    const SymmetricEigenResult shifted =
        SolveGeneralizedSymmetric(hessian + shift * model.MassMatrix(), model.MassMatrix(), false);
    EXPECT_TRUE(shifted.success) << shifted.message;
    // Every eigenvalue of the shifted pencil is near or above s; the portable
    // build's solve also returns zeros for the directions it drops.
    std::vector<double> kept;
    for (const double value : shifted.eigenvalues) {
      if (value > 0.5 * shift) kept.push_back(value - shift);
    }
    EXPECT_GE(kept.size(), static_cast<size_t>(count));
    Eigen::VectorXd varpi2 = Eigen::Map<const Eigen::VectorXd>(kept.data(), count);
    varpi2(0) = lowest(0);
    return varpi2;
  };
  constexpr double kKoiterStep = 1e-5;
  const double at_step = spectrum(kKoiterStep)(0);
  const double at_twice = spectrum(2.0 * kKoiterStep)(0);
  const double slope = (4.0 * at_step - at_twice) / (2.0 * kKoiterStep);
  const double curvature = (at_twice - 2.0 * at_step) / (2.0 * kKoiterStep * kKoiterStep);
  std::vector<BuckledStateTarget> states;
  for (const double load : loads) {
    const double delta = load - kGreenhill;
    BuckledStateTarget target;
    target.load = load;
    target.tip = model.TipDeflection(PolishedState(model, critical + delta));
    target.varpi2 = spectrum(delta);
    if (delta < kKoiterStep) target.varpi2(0) = slope * delta + curvature * delta * delta;
    states.push_back(target);
  }
  return states;
}

// From 1e-10 to 1e-2 above the pitchfork of the strip at nx = 14, where the
// Newton solve amplifies rounding by about p_c / delta (the tip's true error
// 4e-5 at delta = 1e-10, 4e-9 at 1e-6: the rounding of p_c, some 1e-15
// relative, over 2 delta), each estimate carries the rounding floor of the
// state and bounds its true error in either build (the portable one rounds
// differently from the native one); the states at 2e-11 and 5e-11 lie below
// the critical load of the smallest run (nx = 8, 7.4e-11 above) and are
// estimated at the same distance above each run's pitchfork, where the runs'
// differences are rounding (tip floor 4e-3): no regime, not certified. The
// reference is polished to rounding: the solver's own stop leaves 3.6e-8 in
// the tip at delta = 1e-2, which the measured residual floor carries. Every
// tip from 1e-10 on is certified (the floor's load shift, 8e-14, is below a
// twentieth of each delta); the frequencies where the runs show a regime
// and the eigensolve resolves them.
TEST(BuckledStateEstimate, StripStatesNearThePitchforkBoundTheirTrueErrorAboveTheRoundingFloor) {
  const SceneSetup strip = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 14, 1);
  const double critical = OwnCriticalLoad(strip);
  const std::vector<double> deltas = {2e-11, 5e-11, 1e-10, 1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2};
  std::vector<double> loads;
  for (const double delta : deltas) loads.push_back(critical + delta);
  const std::vector<BuckledStateTarget> coarse = StatesAt(strip, loads, 3);
  const std::vector<StateErrorEstimate> estimates = EstimateBuckledBranch(strip, coarse);
  for (size_t i = 2; i < deltas.size(); ++i) {
    EXPECT_TRUE(estimates[i].tip.Certified()) << "delta = " << deltas[i] << ": " << estimates[i].Describe();
  }
  const std::vector<BuckledStateTarget> reference = ConvergedStripStates(loads, 3);
  if (std::getenv("PLATEBIF_PRINT_TABLE") != nullptr) {
    for (size_t i = 0; i < deltas.size(); ++i) {
      std::printf("delta %.0e tip est %s true %.2e\n", deltas[i], estimates[i].tip.Describe().c_str(),
                  RelativeError(coarse[i].tip, reference[i].tip));
      for (int k = 0; k < 3; ++k)
        std::printf("   varpi_%d^2 %.12g (reference %.12g) est %s true %.2e\n", k + 1, coarse[i].varpi2(k),
                    reference[i].varpi2(k), estimates[i].varpi2[k].Describe().c_str(),
                    RelativeError(coarse[i].varpi2(k), reference[i].varpi2(k)));
    }
  }
  EXPECT_GE(CheckAgainstReference(coarse, estimates, reference, true), 9 + 10)
      << "the tips from 1e-10 on and the frequencies where certified";
  // Asked for 1e-6, the states whose rounding floor exceeds it say so
  // instead of carrying an estimate: the tip's floor is about 4e-14 / delta.
  const std::vector<StateErrorEstimate> within = EstimateBuckledBranch(strip, {coarse[2], coarse.back()}, {}, 1e-6);
  EXPECT_FALSE(within[0].tip.Certified()) << within[0].Describe();
  EXPECT_NE(within[0].tip.reason.find("rounding floor"), std::string::npos) << within[0].tip.reason;
  EXPECT_TRUE(within[1].tip.Certified()) << within[1].Describe();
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
