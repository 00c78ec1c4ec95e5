#include "continuation/segment_root.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "tests/continuation/test_systems.h"

namespace platebif {
namespace {

using testing_systems::LambdaSystem;
using testing_systems::Vec;

// The branch x = (lambda - lambda0)^3 crosses lambda0 = 0.3 vertically in
// the (x, lambda) plane at x = 0, and the test function g = lambda - lambda0
// has its root exactly there (the independent value every location below is
// checked against). It is written two ways, so that each corrector solve is
// linear in the unknown its hyperplane leaves free (Newton on a cube root
// diverges): F = x - (lambda - lambda0)^3 for hyperplanes lambda = const,
// F = lambda - lambda0 - cbrt(x) for hyperplanes x = const.
constexpr double kRootLoad = 0.3;

LambdaSystem CubicBranch() {
  return LambdaSystem(
      1, [](const Eigen::VectorXd& x, double l) { return Vec({x(0) - std::pow(l - kRootLoad, 3)}); },
      [](const Eigen::VectorXd&, double) { return Eigen::MatrixXd::Identity(1, 1); },
      [](const Eigen::VectorXd&, double l) { return Vec({-3.0 * std::pow(l - kRootLoad, 2)}); }, true);
}

LambdaSystem CubeRootBranch() {
  return LambdaSystem(
      1, [](const Eigen::VectorXd& x, double l) { return Vec({l - kRootLoad - std::cbrt(x(0))}); },
      [](const Eigen::VectorXd& x, double) {
        // dF/dx = -1 / (3 x^(2/3)), finite at the probes (x = 0 itself is a
        // point the root finder nudges away from).
        Eigen::MatrixXd j(1, 1);
        j << -1.0 / (3.0 * std::max(std::pow(std::cbrt(x(0)), 2), 1e-200));
        return j;
      },
      [](const Eigen::VectorXd&, double) { return Vec({1.0}); }, true);
}

BranchPoint PointAt(double lambda, const Eigen::VectorXd& tangent) {
  BranchPoint point;
  point.parameter = lambda;
  point.state = Vec({std::pow(lambda - kRootLoad, 3)});
  point.tangent = tangent.normalized();
  return point;
}

SegmentRoot Locate(const LambdaSystem& system, const Eigen::VectorXd& tangent, double tolerance) {
  KinsolNewton::Options newton;
  ArclengthCorrector corrector(system, newton);
  const BranchPoint before = PointAt(kRootLoad - 0.1, tangent), after = PointAt(kRootLoad + 0.1, tangent);
  const SegmentFunction g = [](const Eigen::VectorXd& y, double* value) {
    *value = y(1) - kRootLoad;
    return true;
  };
  return FindRootOnSegment(&corrector, before, after, -0.1, 0.1, g, tolerance, 200);
}

// Hyperplanes across the branch (normal along lambda): lambda is linear in
// s, and the root is located to the tolerance.
TEST(SegmentRoot, HyperplanesAcrossTheBranchLocateTheRootToTheTolerance) {
  constexpr double kTolerance = 1e-10;
  const SegmentRoot root = Locate(CubicBranch(), Vec({0.0, 1.0}), kTolerance);
  ASSERT_TRUE(root.converged) << root.message << " at " << root.best.transpose();
  EXPECT_EQ(root.status, LocationStatus::kConverged);
  EXPECT_NEAR(root.best(1), kRootLoad, kTolerance * kRootLoad);
}

// Hyperplanes x = const (normal along x) meet the branch where it is
// vertical: lambda - lambda0 = cbrt(s - s0), so an s bracket at double
// precision's resolution (4 eps s_b = 1.8e-18) still leaves lambda bracketed
// to about cbrt(1.8e-18) = 1.2e-6, far above the tolerance. The result says so
// (rounding_limited, with the tolerance in the message) and its bracket holds
// the true root: the precision it reports is honest.
TEST(SegmentRoot, ABracketAtTheRoundingLimitIsReportedWithItsTrueWidth) {
  constexpr double kTolerance = 1e-10;
  const SegmentRoot root = Locate(CubeRootBranch(), Vec({1.0, 0.0}), kTolerance);
  EXPECT_FALSE(root.converged);
  EXPECT_EQ(root.status, LocationStatus::kRoundingLimited) << root.message;
  const double low = std::min(root.best(1), root.other(1)), high = std::max(root.best(1), root.other(1));
  EXPECT_LE(low, kRootLoad);
  EXPECT_GE(high, kRootLoad);
  EXPECT_GT(high - low, kTolerance * kRootLoad) << "a bracket this narrow would have converged";
  EXPECT_LT(high - low, 1e-4) << "the bracket stops at the rounding limit, about 1e-6 here";
  EXPECT_NE(root.message.find("above the tolerance 1e-10"), std::string::npos)
      << root.message << " at " << root.best.transpose() << " / " << root.other.transpose();
}

}  // namespace
}  // namespace platebif
