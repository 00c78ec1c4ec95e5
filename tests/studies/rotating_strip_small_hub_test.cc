// The rotating strip on a small internal hub (studies/root_layer_series.h):
// the critical speed against the ODE reference, computed in 50 digits
// (tests/problems/strip_ode_reference.h, kSmallHubCriticalSpeeds).

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/trivial_state_modes.h"
#include "studies/discretization_choice.h"
#include "studies/root_layer_series.h"
#include "tests/problems/strip_ode_reference.h"
#include "tests/studies/rotation_setup.h"

namespace platebif {
namespace {

SceneSetup SmallHubStrip(double r) { return RotationSetup(r, 12, 1); }

double FirstCriticalLoad(const SceneSetup& setup, const RitzSettings& ritz) {
  const PlateModel model(setup.scene.model, MakePlateBasis(ritz, setup.scene.model));
  const TrivialStateModes modes = ComputeTrivialStateModes(model, 0.0, 1);
  if (!modes.success || modes.critical_loads.empty()) return std::nan("");
  return modes.critical_loads.front().load;
}

TEST(RotatingStripSmallHub, CriticalSpeedWithin1e8OfOdeReference) {
  // --tol 1e-8 and 1e-10 at r = -0.02, -0.01, -0.005, -0.001: the picked run's
  // gamma_c^2 is within the tolerance of the 50-digit ODE value, and its
  // estimate bounds the true error within a factor 2.
  for (const strip_ode::SmallHubCriticalSpeed& tabulated : strip_ode::kSmallHubCriticalSpeeds) {
    const double r = std::stod(tabulated.hub_radius_ratio);
    const double reference = std::stod(tabulated.gamma2);
    const SceneSetup setup = SmallHubStrip(r);
    for (const double tolerance : {1e-8, 1e-10}) {
      const DiscretizationChoice choice = ChooseDiscretization(setup, tolerance);
      ASSERT_TRUE(choice.reached) << "r = " << r << ": " << choice.Describe();
      EXPECT_EQ(choice.quantity, "gamma2") << "r = " << r;
      const double value = FirstCriticalLoad(setup, choice.ritz);
      ASSERT_TRUE(std::isfinite(value)) << "r = " << r << ": no critical speed at " << choice.Describe();
      const double error = std::abs(value - reference) / reference;
      EXPECT_LE(error, tolerance) << "r = " << r << ": " << value << " at " << choice.Describe();
      EXPECT_LE(error, 2.0 * choice.estimate) << "r = " << r << ": the estimate is optimistic, " << choice.Describe();
    }
  }
}

TEST(RotatingStripSmallHub, ToleranceSequenceIsTheRootLayerSeries) {
  const std::vector<DiscretizationSeries> sequence = ToleranceSequence(SmallHubStrip(-0.001));
  ASSERT_EQ(sequence.size(), 1u);
  EXPECT_EQ(sequence.front().name, "legendre strip, root layer");
  EXPECT_EQ(ConvergenceSequence(SmallHubStrip(-0.001)).front().name, "legendre strip, root layer");
  // nx_k = t_k / sqrt(0.001), t_k = 2.0 .. 4.0, rounded up to even.
  const std::vector<int> expected = {64, 76, 90, 102, 114, 128};
  ASSERT_EQ(sequence.front().steps.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(sequence.front().steps[k].nx, expected[k]) << k;
  // Beyond the largest size (r = -1e-4 needs nx ~ 400) the runs end at 200,
  // still six of them, so the estimate has its three runs.
  const DiscretizationSeries clipped = RootLayerSeries(-1e-4);
  ASSERT_EQ(clipped.steps.size(), 6u);
  EXPECT_EQ(clipped.steps.front().nx, 190);
  EXPECT_EQ(clipped.steps.back().nx, 200);
  // Translation and r >= 0 keep the strip's default series.
  SceneSetup external = SmallHubStrip(0.5);
  EXPECT_EQ(ToleranceSequence(external).front().name, "legendre strip");
  EXPECT_EQ(ToleranceSequence(SmallHubStrip(-0.5)).front().name, "legendre strip");
}

TEST(RotatingStripSmallHub, SeriesStaysPositiveDefiniteAndMonotone) {
  // The pencil's matrices at the series' largest run (nx = 128 at
  // r = -0.001): K_b is the identity (Legendre second derivatives are
  // orthonormal), M must factor; the nested runs' gamma_c^2 must not rise
  // above the rounding floor (min-max: nested spaces give decreasing
  // upper bounds).
  const SceneSetup setup = SmallHubStrip(-0.001);
  const DiscretizationSeries series = RootLayerSeries(-0.001);
  const RitzSettings& largest = series.steps.back();
  const PlateModel model(setup.scene.model, MakePlateBasis(largest, setup.scene.model));
  const Eigen::LLT<Eigen::MatrixXd> mass(model.MassMatrix());
  EXPECT_EQ(mass.info(), Eigen::Success) << "M lost definiteness at " << largest.Describe();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(model.Size(), model.Size());
  EXPECT_LE((model.BendingMatrix() - identity).cwiseAbs().maxCoeff(), 1e-12);
  double previous = std::numeric_limits<double>::infinity();
  const double reference = std::stod(strip_ode::kSmallHubCriticalSpeeds[3].gamma2);
  for (const RitzSettings& run : series.steps) {
    const double value = FirstCriticalLoad(setup, run);
    ASSERT_TRUE(std::isfinite(value)) << run.Describe();
    EXPECT_LE(value, previous * (1.0 + 1e-12)) << run.Describe();
    EXPECT_GE(value, reference * (1.0 - 1e-11)) << "below the converged value: " << run.Describe();
    previous = value;
  }
}

}  // namespace
}  // namespace platebif
