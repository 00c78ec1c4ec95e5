#include "problems/williams_corner.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/SVD>

namespace platebif {
namespace {

using Complex = std::complex<double>;

// Kirchhoff's free-edge conditions on the edge X = 0 at (0, y): M ~ w_XX + nu w_YY = 0
// and V ~ w_XXX + (2 - nu) w_XYY = 0, the third derivatives from one-sided
// second-order differences into the wedge (X >= 0).
void ExpectFreeOnTheEdgeXZero(const WilliamsSolution& solution, Complex m, double nu, double y, double scale) {
  const double h = 1e-4;
  Complex at[6], at_h[6], at_2h[6];
  solution.Evaluate(0.0, y, at);
  solution.Evaluate(h, y, at_h);
  solution.Evaluate(2 * h, y, at_2h);
  EXPECT_LT(std::abs(at[3] + nu * at[5]), 1e-12 * scale) << "M on X = 0, m = " << m;
  const Complex w_xxx = (-3.0 * at[3] + 4.0 * at_h[3] - at_2h[3]) / (2 * h);
  const Complex w_xyy = (-3.0 * at[5] + 4.0 * at_h[5] - at_2h[5]) / (2 * h);
  EXPECT_LT(std::abs(w_xxx + (2.0 - nu) * w_xyy), 1e-6 * scale) << "V on X = 0, m = " << m;
}

// The Laplacian of the Laplacian at (x, y): five-point stencil on w_XX + w_YY.
Complex Bilaplacian(const WilliamsSolution& solution, double x, double y, double h) {
  const auto laplacian = [&](double px, double py) {
    Complex d[6];
    solution.Evaluate(px, py, d);
    return d[3] + d[5];
  };
  return (laplacian(x + h, y) + laplacian(x - h, y) + laplacian(x, y + h) + laplacian(x, y - h) -
          4.0 * laplacian(x, y)) /
         (h * h);
}

TEST(WilliamsCorner, LeadingExponentOfTheClampedFreeCornerAtNuPointThree) {
  // Williams (1952): w ~ rho^(s + 1) F(theta) with
  // s ~ 1.07 + 0.44 i for nu = 0.3 (two digits given, hence 0.005).
  const std::vector<WilliamsExponent> exponents = WilliamsExponents(0.3, 4.0);
  ASSERT_GE(exponents.size(), 1u);
  const Complex s = exponents[0].m - 1.0;
  EXPECT_NEAR(s.real(), 1.07, 0.005) << "m = " << exponents[0].m;
  EXPECT_NEAR(s.imag(), 0.44, 0.005) << "m = " << exponents[0].m;
  for (const WilliamsExponent& exponent : exponents) {
    EXPECT_GT(exponent.m.real(), 1.0);
    EXPECT_GE(exponent.m.imag(), 0.0);
    // A root: the condition matrix is singular (smallest singular value at rounding).
    const Eigen::JacobiSVD<Eigen::Matrix4cd> svd(WilliamsConditionMatrix(exponent.m, 0.3));
    EXPECT_LT(svd.singularValues()(3), 1e-12 * svd.singularValues()(0)) << "m = " << exponent.m;
  }
}

// The solutions checked against the wedge problem itself, by central
// differences of the evaluated derivatives (independent of how the
// characteristic matrix was set up): the biharmonic equation inside, w = w_Y = 0 on
// the clamped edge Y = 0, and Kirchhoff's free-edge conditions on X = 0,
// M ~ w_XX + nu w_YY = 0 and V ~ w_XXX + (2 - nu) w_XYY = 0.
TEST(WilliamsCorner, SolutionsSatisfyTheWedgeProblem) {
  for (const double nu : {0.3, 0.0, -0.5, 0.45}) {
    for (const WilliamsExponent& exponent : WilliamsExponents(nu, 5.0)) {
      const WilliamsSolution solution(exponent);
      Complex at[6], plus[6], minus[6];
      // Scale of the second derivatives near (0.5, 0.5) for relative checks.
      solution.Evaluate(0.4, 0.3, at);
      const double scale = std::abs(at[3]) + std::abs(at[5]) + std::abs(at[4]);
      // Clamped edge.
      for (const double x : {0.2, 0.7, 1.5}) {
        solution.Evaluate(x, 0.0, at);
        EXPECT_LT(std::abs(at[0]), 1e-13 * scale) << "w on the clamped edge, m = " << exponent.m;
        EXPECT_LT(std::abs(at[2]), 1e-13 * scale) << "w_Y on the clamped edge, m = " << exponent.m;
      }
      const double h = 1e-4;
      for (const double y : {0.3, 0.8}) ExpectFreeOnTheEdgeXZero(solution, exponent.m, nu, y, scale);
      // Inside: biharmonic.
      const double x = 0.5, y = 0.4;
      EXPECT_LT(std::abs(Bilaplacian(solution, x, y, h)), 1e-5 * scale) << "biharmonic, m = " << exponent.m;
      // First and second derivatives agree with differences of the value and slopes.
      solution.Evaluate(x + h, y, plus);
      solution.Evaluate(x - h, y, minus);
      solution.Evaluate(x, y, at);
      EXPECT_LT(std::abs((plus[0] - minus[0]) / (2 * h) - at[1]), 1e-7 * scale);
      EXPECT_LT(std::abs((plus[1] - minus[1]) / (2 * h) - at[3]), 1e-7 * scale);
      EXPECT_LT(std::abs((plus[2] - minus[2]) / (2 * h) - at[4]), 1e-7 * scale);
      solution.Evaluate(x, y + h, plus);
      solution.Evaluate(x, y - h, minus);
      EXPECT_LT(std::abs((plus[0] - minus[0]) / (2 * h) - at[2]), 1e-7 * scale);
      EXPECT_LT(std::abs((plus[2] - minus[2]) / (2 * h) - at[5]), 1e-7 * scale);
    }
  }
}

TEST(WilliamsCorner, ExponentsAreConjugateFreeSortedAndPolynomialFree) {
  const std::vector<WilliamsExponent> exponents = WilliamsExponents(0.3, 8.0);
  ASSERT_GE(exponents.size(), 3u);
  for (size_t k = 1; k < exponents.size(); ++k) {
    EXPECT_LE(exponents[k - 1].m.real(), exponents[k].m.real());
    EXPECT_GT(std::abs(exponents[k].m - exponents[k - 1].m), 1e-6) << "a root listed twice";
  }
  for (const WilliamsExponent& exponent : exponents) {
    const bool integer = exponent.m.imag() == 0.0 && std::abs(exponent.m.real() - std::round(exponent.m.real())) < 1e-9;
    EXPECT_FALSE(integer) << "polynomial solutions are left out, m = " << exponent.m;
  }
  EXPECT_THROW(WilliamsExponents(0.5, 4.0), std::invalid_argument);
  EXPECT_THROW(WilliamsExponents(0.3, 1.0), std::invalid_argument);
}

// Williams' free-free equation at the right angle (alpha = pi/2, lambda = m - 1):
// (3 + nu)^2 sin^2(lambda alpha) = (1 - nu)^2 lambda^2 sin^2(alpha), i.e.
// g(lambda) = (3 + nu) sin(lambda pi/2) -+ (1 - nu) lambda = 0; the real roots
// found independently by bisection on g. nu = 0.3: m = 2.7568831894,
// 3.3289451172, 4.4728073302 (real), 5.9152383733 + 0.2043004384 i; nu = 0:
// 2.6334512103, 3.7255875695, 5.8877721303 + 0.6937516413 i (and m = 4, an
// integer root, left out with the polynomials).
Complex FreeFreeClosedForm(Complex m, double nu, double sign) {
  const double kHalfPi = 1.57079632679489661923;
  return (3.0 + nu) * std::sin((m - 1.0) * kHalfPi) - sign * (1.0 - nu) * (m - 1.0);
}

std::vector<double> ClosedFormRealRoots(double nu, double max_m) {
  std::vector<double> roots;
  for (const double sign : {1.0, -1.0}) {
    const auto g = [&](double m) { return FreeFreeClosedForm(m, nu, sign).real(); };
    for (double a = 1.0 + 1e-3; a < max_m; a += 0.01) {
      double lo = a, hi = std::min(a + 0.01, max_m);
      if (g(lo) * g(hi) > 0.0) continue;
      for (int step = 0; step < 60; ++step) {
        const double mid = 0.5 * (lo + hi);
        (g(lo) * g(mid) <= 0.0 ? hi : lo) = mid;
      }
      const double root = 0.5 * (lo + hi);
      if (std::abs(root - std::round(root)) > 1e-9) roots.push_back(root);
    }
  }
  std::sort(roots.begin(), roots.end());
  return roots;
}

TEST(WilliamsCorner, FreeFreeExponentsAreTheRootsOfWilliamsEquation) {
  for (const double nu : {0.3, 0.0, -0.5, 0.45}) {
    const std::vector<WilliamsExponent> exponents = WilliamsExponents(nu, 6.0, WedgeEdges::kFreeFree);
    ASSERT_FALSE(exponents.empty()) << "nu = " << nu;
    std::vector<double> real_roots;
    for (const WilliamsExponent& exponent : exponents) {
      const double residual = std::min(std::abs(FreeFreeClosedForm(exponent.m, nu, 1.0)),
                                       std::abs(FreeFreeClosedForm(exponent.m, nu, -1.0)));
      EXPECT_LT(residual, 1e-11 * std::abs(exponent.m)) << "nu = " << nu << ", m = " << exponent.m;
      if (exponent.m.imag() == 0.0) real_roots.push_back(exponent.m.real());
    }
    const std::vector<double> expected = ClosedFormRealRoots(nu, 6.0);
    ASSERT_EQ(real_roots.size(), expected.size()) << "nu = " << nu;
    for (size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(real_roots[k], expected[k], 1e-10) << "nu = " << nu;
  }
  const std::vector<WilliamsExponent> at_03 = WilliamsExponents(0.3, 6.0, WedgeEdges::kFreeFree);
  ASSERT_EQ(at_03.size(), 4u);
  EXPECT_NEAR(at_03[0].m.real(), 2.7568831894, 1e-9);
  EXPECT_EQ(at_03[0].m.imag(), 0.0);
  EXPECT_NEAR(at_03[3].m.real(), 5.9152383733, 1e-9);
  EXPECT_NEAR(at_03[3].m.imag(), 0.2043004384, 1e-9);
  // m = 2 is a root of the edge conditions but not of Williams' equation:
  // w = X Y, free on both edges, carries the corner force 2 (1 - nu) w_XY.
  const Eigen::JacobiSVD<Eigen::Matrix4cd> svd(WilliamsConditionMatrix(2.0, 0.3, WedgeEdges::kFreeFree));
  EXPECT_LT(svd.singularValues()(3), 1e-12 * svd.singularValues()(0));
  EXPECT_GT(std::abs(FreeFreeClosedForm(2.0, 0.3, 1.0)), 1.0);
  EXPECT_GT(std::abs(FreeFreeClosedForm(2.0, 0.3, -1.0)), 1.0);
}

// As SolutionsSatisfyTheWedgeProblem, for the free-free wedge: Kirchhoff's
// M and V vanish on both edges Y = 0 and X = 0 (third derivatives by one-sided
// differences into the wedge), and the solution is biharmonic inside.
TEST(WilliamsCorner, FreeFreeSolutionsSatisfyTheWedgeProblem) {
  for (const double nu : {0.3, 0.0, 0.45}) {
    for (const WilliamsExponent& exponent : WilliamsExponents(nu, 6.0, WedgeEdges::kFreeFree)) {
      const WilliamsSolution solution(exponent);
      Complex at[6], at_h[6], at_2h[6];
      solution.Evaluate(0.4, 0.3, at);
      const double scale = std::abs(at[3]) + std::abs(at[5]) + std::abs(at[4]);
      const double h = 1e-4;
      for (const double t : {0.3, 0.8}) {
        // Edge Y = 0: M ~ w_YY + nu w_XX, V ~ w_YYY + (2 - nu) w_XXY.
        solution.Evaluate(t, 0.0, at);
        solution.Evaluate(t, h, at_h);
        solution.Evaluate(t, 2 * h, at_2h);
        EXPECT_LT(std::abs(at[5] + nu * at[3]), 1e-12 * scale) << "M on Y = 0, m = " << exponent.m;
        const Complex w_yyy = (-3.0 * at[5] + 4.0 * at_h[5] - at_2h[5]) / (2 * h);
        const Complex w_xxy = (-3.0 * at[3] + 4.0 * at_h[3] - at_2h[3]) / (2 * h);
        EXPECT_LT(std::abs(w_yyy + (2.0 - nu) * w_xxy), 1e-6 * scale) << "V on Y = 0, m = " << exponent.m;
        ExpectFreeOnTheEdgeXZero(solution, exponent.m, nu, t, scale);
      }
      EXPECT_LT(std::abs(Bilaplacian(solution, 0.5, 0.4, h)), 1e-5 * scale) << "biharmonic, m = " << exponent.m;
    }
  }
}

}  // namespace
}  // namespace platebif
