#include "problems/plate_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "core/linalg/generalized_eigen.h"
#include "problems/plate_basis.h"
#include "problems/trivial_state_modes.h"
#include "tests/problems/converged_plate_reference.h"

namespace platebif {
namespace {

// Greenhill's heavy column (docs/model.md 7): p_c = (9/4) j^2, j the first zero of J_{-1/3}.
constexpr double kGreenhill = 7.837347438943;

PlateModel MakeModel(SceneKind kind, double c, double nu, double r, RitzBasisKind basis, int nx, int ny,
                     ParitySubspace symmetry = ParitySubspace::kAll) {
  PlateModelParameters parameters;
  parameters.kind = kind;
  parameters.aspect_ratio = c;
  parameters.poisson_ratio = nu;
  parameters.hub_radius_ratio = r;
  return PlateModel(parameters, MakePlateBasis(MakeRitzSettings(basis, nx, ny, symmetry)));
}

PlateModel OneModeModel(SceneKind kind, double r = 0.0) {
  return MakeModel(kind, 1.0, 0.3, r, RitzBasisKind::kPaper, 1, 1);
}

PlateModel Strip(SceneKind kind, int nx) { return MakeModel(kind, 1.0, 0.3, 0.0, RitzBasisKind::kLegendre, nx, 1); }

// varpi^2 of K_T(0, lambda) phi = varpi^2 M phi, ascending.
Eigen::VectorXd FrequenciesSquared(const PlateModel& model, double lambda) {
  const SymmetricEigenResult result =
      SolveGeneralizedSymmetric(model.BendingMatrix() + lambda * model.LoadMatrix(), model.MassMatrix(), false);
  EXPECT_TRUE(result.success) << "expected the frequency eigensolve to succeed, got: " << result.message;
  return result.eigenvalues;
}

// Positive critical loads of (K_b + lambda G) v = 0, ascending.
std::vector<double> CriticalLoads(const PlateModel& model) {
  const SymmetricEigenResult result = SolveBucklingEigenproblem(model.BendingMatrix(), model.LoadMatrix(), false);
  EXPECT_TRUE(result.success) << "expected the buckling eigensolve to succeed, got: " << result.message;
  std::vector<double> positive;
  for (int j = 0; j < result.eigenvalues.size(); ++j) {
    if (result.eigenvalues(j) > 0.0) positive.push_back(result.eigenvalues(j));
  }
  return positive;
}

double FirstCriticalLoad(const PlateModel& model) {
  const std::vector<double> loads = CriticalLoads(model);
  EXPECT_FALSE(loads.empty()) << "expected a positive critical load, got none";
  return loads.empty() ? std::nan("") : loads.front();
}

double RelativeError(double actual, double expected) { return std::abs(actual - expected) / std::abs(expected); }

// The one-mode integrals and closed forms are exact rationals; the model
// integrates polynomials exactly by Gauss-Legendre, so only rounding remains:
// a few ulps per operation over a handful of operations, far below 1e-12.
constexpr double kOneModeTolerance = 1e-12;

TEST(PlateModel, OneModeIntegralsMatchModelSection4) {
  const PlateModel translation = OneModeModel(SceneKind::kTranslation);
  ASSERT_EQ(translation.Size(), 1) << "expected the single assumed mode";
  EXPECT_LT(RelativeError(translation.BendingMatrix()(0, 0), 144.0 / 5.0), kOneModeTolerance)
      << "int phi''^2: expected 144/5, got " << translation.BendingMatrix()(0, 0);
  EXPECT_LT(RelativeError(translation.MassMatrix()(0, 0), 104.0 / 45.0), kOneModeTolerance)
      << "int phi^2: expected 104/45, got " << translation.MassMatrix()(0, 0);
  EXPECT_LT(RelativeError(translation.LoadMatrix()(0, 0), -18.0 / 5.0), kOneModeTolerance)
      << "int (xi - 1) phi'^2: expected -18/5, got " << translation.LoadMatrix()(0, 0);
  // Rotation: G = int (1 - xi^2)/2 phi'^2 + r int (1 - xi) phi'^2 - int phi^2.
  for (const double r : {-2.0, -0.5, 0.0, 0.5}) {
    const PlateModel rotation = OneModeModel(SceneKind::kRotation, r);
    const double expected = 122.0 / 45.0 + r * 18.0 / 5.0 - 104.0 / 45.0;
    EXPECT_LT(RelativeError(rotation.LoadMatrix()(0, 0), expected), kOneModeTolerance)
        << "rotation G at r = " << r << ": expected 122/45 + r 18/5 - 104/45 = " << expected << ", got "
        << rotation.LoadMatrix()(0, 0);
  }
  // r = 0 and the r-derivative isolate the two prestress integrals.
  const double g0 = OneModeModel(SceneKind::kRotation, 0.0).LoadMatrix()(0, 0);
  const double g1 = OneModeModel(SceneKind::kRotation, 1.0).LoadMatrix()(0, 0);
  EXPECT_LT(RelativeError(g0 + 104.0 / 45.0, 122.0 / 45.0), kOneModeTolerance)
      << "int (1 - xi^2)/2 phi'^2: expected 122/45, got " << g0 + 104.0 / 45.0;
  EXPECT_LT(RelativeError(g1 - g0, 18.0 / 5.0), kOneModeTolerance)
      << "int (1 - xi) phi'^2: expected 18/5, got " << g1 - g0;
}

TEST(PlateModel, OneModeQuarticTermMatchesModelSection4) {
  // PiBar(Z) = 1/2 (144/5) Z^2 + 1/2 lambda G Z^2 + 3/2 (62208/455) Z^4 for W = Z phi.
  const PlateModel model = OneModeModel(SceneKind::kTranslation);
  for (const double z : {0.5, 1.0, 2.0}) {
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, z);
    const double quartic = (model.Energy(q, 0.0) - 0.5 * 144.0 / 5.0 * z * z) / (1.5 * std::pow(z, 4));
    EXPECT_LT(RelativeError(quartic, 62208.0 / 455.0), kOneModeTolerance)
        << "int phi'^4 from Energy at Z = " << z << ": expected 62208/455, got " << quartic;
  }
}

TEST(PlateModel, OneModeTranslationCriticalLoadIsEight) {
  const double p_c = FirstCriticalLoad(OneModeModel(SceneKind::kTranslation));
  EXPECT_LT(RelativeError(p_c, 8.0), kOneModeTolerance) << "expected p_c = 8, got " << p_c;
}

TEST(PlateModel, OneModeTranslationFrequencyFollowsModelSection4) {
  const PlateModel model = OneModeModel(SceneKind::kTranslation);
  for (const double p : {-4.0, 0.0, 3.0, 8.0, 12.0}) {
    const double expected = 162.0 / 13.0 - 81.0 / 52.0 * p;
    const double actual = FrequenciesSquared(model, p)(0);
    // Relative to 162/13, the size of the terms: at p = 8 they cancel to 0.
    EXPECT_LT(std::abs(actual - expected) / (162.0 / 13.0), kOneModeTolerance)
        << "varpi_1^2 at p = " << p << ": expected 162/13 - (81/52) p = " << expected << ", got " << actual;
  }
}

TEST(PlateModel, OneModeRotationCriticalLoadFollowsModelSection4) {
  for (const double r : {-2.0, -0.5}) {
    const double expected = -72.0 / (1.0 + 9.0 * r);
    const double actual = FirstCriticalLoad(OneModeModel(SceneKind::kRotation, r));
    EXPECT_LT(RelativeError(actual, expected), kOneModeTolerance)
        << "gamma_c^2 at r = " << r << ": expected -72/(1 + 9r) = " << expected << ", got " << actual;
  }
}

TEST(PlateModel, OneModeRotationFrequencyFollowsModelSection4) {
  for (const double r : {-2.0, -0.5, 0.5}) {
    const PlateModel model = OneModeModel(SceneKind::kRotation, r);
    for (const double gamma2 : {0.0, 2.0, 10.0}) {
      const double expected = 162.0 / 13.0 + 9.0 / 52.0 * (1.0 + 9.0 * r) * gamma2;
      const double actual = FrequenciesSquared(model, gamma2)(0);
      // Relative to the larger term: near gamma_c^2 the sum cancels.
      const double scale = std::max(162.0 / 13.0, std::abs(9.0 / 52.0 * (1.0 + 9.0 * r) * gamma2));
      EXPECT_LT(std::abs(actual - expected) / scale, kOneModeTolerance)
          << "varpi_1^2 at r = " << r << ", gamma^2 = " << gamma2 << ": expected " << expected << ", got " << actual;
    }
  }
}

TEST(PlateModel, StripCriticalLoadIsGreenhills) {
  // Measured: 1e-11 relative at nx = 8, 6e-14 at nx >= 12 (the Legendre
  // family converges spectrally); 1e-12 leaves a decade for rounding.
  for (const int nx : {12, 16}) {
    const double p_c = FirstCriticalLoad(Strip(SceneKind::kTranslation, nx));
    EXPECT_LT(RelativeError(p_c, kGreenhill), 1e-12)
        << "strip nx = " << nx << ": expected Greenhill's " << kGreenhill << ", got " << p_c;
  }
}

TEST(PlateModel, StripFrequenciesAtRestAreTheClampedFreeBeams) {
  // Clamped-free beam: varpi = (beta L)^2 = 3.516015, 22.03449, 61.69721 (docs/model.md 7),
  // checked to half a unit of the last digit shown.
  const Eigen::VectorXd varpi2 = FrequenciesSquared(Strip(SceneKind::kRest, 12), 0.0);
  const double expected[] = {3.516015, 22.03449, 61.69721};
  const double half_unit[] = {5e-7, 5e-6, 5e-6};
  for (int k = 0; k < 3; ++k) {
    const double varpi = std::sqrt(varpi2(k));
    EXPECT_NEAR(varpi, expected[k], half_unit[k])
        << "beam mode " << k + 1 << ": expected " << expected[k] << ", got " << varpi;
  }
}

// The lowest five varpi of the c = 1, nu = 0.3 plate at rest, from the two
// eta-parity subspaces (exact invariant subspaces, each an eighth of the
// full eigensolve's cost).
std::vector<double> SquarePlateFrequencies(int nx, int ny) {
  std::vector<double> varpi;
  for (const ParitySubspace subspace : {ParitySubspace::kSymmetric, ParitySubspace::kAntisymmetric}) {
    const PlateModel model = MakeModel(SceneKind::kRest, 1.0, 0.3, 0.0, RitzBasisKind::kLegendre, nx, ny, subspace);
    const Eigen::VectorXd varpi2 = FrequenciesSquared(model, 0.0);
    for (int k = 0; k < 5; ++k) varpi.push_back(std::sqrt(varpi2(k)));
  }
  std::sort(varpi.begin(), varpi.end());
  varpi.resize(5);
  return varpi;
}

TEST(PlateModel, SquarePlateFrequenciesConvergeToModelSection7) {
  // The free corners make convergence algebraic, not spectral: nx = 28,
  // ny = 24 is the smallest measured pair that rounds all five to the digits
  // shown (mode 2 needs varpi < 8.50625; nx = ny = 24 gives 8.506257).
  const std::vector<double> varpi = SquarePlateFrequencies(28, 24);
  const auto& expected = testing_plate::kSquarePlateVarpi;
  const auto& half_unit = testing_plate::kSquarePlateVarpiHalfUnit;
  // Leissa (1973): upper bounds from a short Ritz series, about 0.5% high.
  const double leissa[] = {3.492, 8.525, 21.43, 27.33, 31.11};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(varpi[k], expected[k], half_unit[k])
        << "square plate mode " << k + 1 << ": expected " << expected[k] << ", got " << varpi[k];
    EXPECT_LT(varpi[k], leissa[k]) << "square plate mode " << k + 1 << ": expected below Leissa's " << leissa[k]
                                   << ", got " << varpi[k];
  }
}

TEST(PlateModel, SquarePlateFrequenciesDecreaseAsFunctionsAreAdded) {
  // Nested Ritz spaces give upper bounds that decrease. The smallest step
  // measured here is 2.5e-6 relative (mode 4, nx = ny = 16 -> 20), an order
  // above the ~1e-7 rounding of the eigensolves (n = 200 per parity subspace), so the comparison
  // is strict. Every value stays above the converged one, which lies within
  // half a unit of the last digit of docs/model.md 7's value.
  const auto& converged = testing_plate::kSquarePlateVarpi;
  const auto& half_unit = testing_plate::kSquarePlateVarpiHalfUnit;
  std::vector<double> previous(5, std::numeric_limits<double>::infinity());
  for (const int n : {8, 12, 16, 20}) {
    const std::vector<double> varpi = SquarePlateFrequencies(n, n);
    for (int k = 0; k < 5; ++k) {
      EXPECT_LT(varpi[k], previous[k]) << "mode " << k + 1 << " at nx = ny = " << n << ": expected below "
                                       << previous[k] << ", got " << varpi[k];
      EXPECT_GT(varpi[k], converged[k] - half_unit[k])
          << "mode " << k + 1 << " at nx = ny = " << n << ": expected above the converged "
          << converged[k] - half_unit[k] << ", got " << varpi[k];
    }
    previous = varpi;
  }
}

TEST(PlateModel, ZeroPoissonPlateBucklesLikeTheStrip) {
  // With nu = 0 the eta-constant functions decouple exactly (docs/model.md 7), so
  // the plate's first critical load is the strip's: nx = 12 gives Greenhill to
  // 6e-14, and 1e-10 leaves room for the larger basis's rounding.
  for (const double c : {0.25, 1.0, 4.0}) {
    const double p_c =
        FirstCriticalLoad(MakeModel(SceneKind::kTranslation, c, 0.0, 0.0, RitzBasisKind::kLegendre, 12, 6));
    EXPECT_LT(RelativeError(p_c, kGreenhill), 1e-10)
        << "nu = 0, c = " << c << ": expected " << kGreenhill << ", got " << p_c;
  }
}

TEST(PlateModel, PlateCriticalLoadLiesBetweenTheNarrowAndWideLimits) {
  // docs/model.md 7: with nu > 0, 7.837347 (1 - nu^2) < p_c < 7.837347.
  const double nu = 0.3;
  for (const double c : {0.25, 1.0, 4.0}) {
    const double p_c =
        FirstCriticalLoad(MakeModel(SceneKind::kTranslation, c, nu, 0.0, RitzBasisKind::kLegendre, 12, 6));
    EXPECT_GT(p_c, kGreenhill * (1.0 - nu * nu))
        << "c = " << c << ": expected above the narrow-strip limit, got " << p_c;
    EXPECT_LT(p_c, kGreenhill) << "c = " << c << ": expected below the wide-plate limit, got " << p_c;
  }
}

struct FiniteDifferenceCase {
  std::string name;
  SceneKind kind;
  double r;
  double lambda;
};

std::vector<FiniteDifferenceCase> EveryScene() {
  return {{"rest", SceneKind::kRest, 0.0, 0.0},
          {"translation", SceneKind::kTranslation, 0.0, 3.0},
          {"rotation r = -2", SceneKind::kRotation, -2.0, 2.0}};
}

Eigen::VectorXd SeededRandomState(int size) {
  std::mt19937 generator(20240601);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);
  Eigen::VectorXd q(size);
  for (int k = 0; k < size; ++k) q(k) = uniform(generator);
  return q;
}

// Step and tolerance of the central differences below. PiBar is a quartic
// polynomial in q, so the central difference's error is exactly its h^2 / 6
// third-derivative term plus rounding ~eps |f| / h (2e-11 relative here). The
// truncation term dominates: measured 2.7e-6, 2.7e-8, 2.7e-10 relative at
// h = 1e-3, 1e-4, 1e-5 for the gradient (5e-10 for the Hessian), scaling as
// h^2. With h = 1e-5, 1e-7 relative leaves two decades and still catches any
// wrong term, which would be O(1e-2) relative or worse.
constexpr double kStep = 1e-5;
constexpr double kFiniteDifferenceTolerance = 1e-7;

TEST(PlateModel, GradientIsTheCentralDifferenceOfEnergy) {
  for (const FiniteDifferenceCase& scene : EveryScene()) {
    const PlateModel model = MakeModel(scene.kind, 0.7, 0.3, scene.r, RitzBasisKind::kLegendre, 6, 3);
    const Eigen::VectorXd q = SeededRandomState(model.Size());
    const Eigen::VectorXd gradient = model.Gradient(q, scene.lambda);
    Eigen::VectorXd difference(model.Size());
    for (int k = 0; k < model.Size(); ++k) {
      Eigen::VectorXd plus = q, minus = q;
      plus(k) += kStep;
      minus(k) -= kStep;
      difference(k) = (model.Energy(plus, scene.lambda) - model.Energy(minus, scene.lambda)) / (2.0 * kStep);
    }
    const double error = (gradient - difference).cwiseAbs().maxCoeff() / gradient.cwiseAbs().maxCoeff();
    EXPECT_LT(error, kFiniteDifferenceTolerance)
        << scene.name << ": expected Gradient = central difference of Energy, relative max error " << error;
  }
}

TEST(PlateModel, HessianIsTheCentralDifferenceOfGradient) {
  // ny = 3: the plate's three stacked blocks; ny = 1: the strip's merged one.
  for (const int ny : {3, 1})
    for (const FiniteDifferenceCase& scene : EveryScene()) {
      const PlateModel model = MakeModel(scene.kind, 0.7, 0.3, scene.r, RitzBasisKind::kLegendre, 6, ny);
      const Eigen::VectorXd q = SeededRandomState(model.Size());
      const Eigen::MatrixXd hessian = model.Hessian(q, scene.lambda);
      Eigen::MatrixXd difference(model.Size(), model.Size());
      for (int k = 0; k < model.Size(); ++k) {
        Eigen::VectorXd plus = q, minus = q;
        plus(k) += kStep;
        minus(k) -= kStep;
        difference.col(k) = (model.Gradient(plus, scene.lambda) - model.Gradient(minus, scene.lambda)) / (2.0 * kStep);
      }
      const double error = (hessian - difference).cwiseAbs().maxCoeff() / hessian.cwiseAbs().maxCoeff();
      EXPECT_LT(error, kFiniteDifferenceTolerance)
          << scene.name << ", ny = " << ny << ": expected Hessian = central difference of Gradient, relative max error "
          << error;
    }
}

TEST(PlateModel, LoadDerivativeIsTheCentralDifferenceInLambda) {
  for (const FiniteDifferenceCase& scene : EveryScene()) {
    const PlateModel model = MakeModel(scene.kind, 0.7, 0.3, scene.r, RitzBasisKind::kLegendre, 6, 3);
    const Eigen::VectorXd q = SeededRandomState(model.Size());
    // F is affine in lambda: the central difference is exact up to rounding.
    const Eigen::VectorXd difference =
        (model.Gradient(q, scene.lambda + kStep) - model.Gradient(q, scene.lambda - kStep)) / (2.0 * kStep);
    const Eigen::VectorXd derivative = model.LoadDerivative(q);
    const double scale = std::max(1.0, model.Gradient(q, scene.lambda).cwiseAbs().maxCoeff());
    const double error = (derivative - difference).cwiseAbs().maxCoeff() / scale;
    EXPECT_LT(error, kFiniteDifferenceTolerance)
        << scene.name << ": expected dF/dlambda = central difference, relative max error " << error;
  }
}

TEST(PlateModel, TangentStiffnessAndMassAreSymmetric) {
  for (const FiniteDifferenceCase& scene : EveryScene()) {
    const PlateModel model = MakeModel(scene.kind, 0.7, 0.3, scene.r, RitzBasisKind::kLegendre, 6, 3);
    const Eigen::VectorXd q = SeededRandomState(model.Size());
    const Eigen::MatrixXd tangent = model.Hessian(q, scene.lambda);
    // The quartic part is a sum of products A^T A, symmetric up to the
    // summation order of the matrix product: a few ulps of the largest entry.
    const double asymmetry = (tangent - tangent.transpose()).cwiseAbs().maxCoeff() / tangent.cwiseAbs().maxCoeff();
    EXPECT_LT(asymmetry, 1e-14) << scene.name << ": expected K_T symmetric, relative asymmetry " << asymmetry;
    // The constant matrices are symmetrized at construction: exactly symmetric.
    EXPECT_EQ(model.MassMatrix(), model.MassMatrix().transpose()) << scene.name << ": expected M symmetric";
    EXPECT_EQ(model.BendingMatrix(), model.BendingMatrix().transpose()) << scene.name << ": expected K_b symmetric";
    EXPECT_EQ(model.LoadMatrix(), model.LoadMatrix().transpose()) << scene.name << ": expected G symmetric";
  }
}

TEST(PlateModel, CriticalLoadsDecreaseAsFunctionsAreAdded) {
  // Nested Ritz spaces: each critical load is an upper bound that can only
  // fall. Past nx ~ 8 the strip has converged to rounding, so a rise of up to
  // 1e-13 relative (a few hundred ulps of the eigensolve) is allowed.
  const auto check = [](const std::string& name, const std::vector<double>& loads) {
    for (std::size_t i = 1; i < loads.size(); ++i) {
      EXPECT_LE(loads[i], loads[i - 1] * (1.0 + 1e-13))
          << name << ", step " << i << ": expected p_c not to rise, got " << loads[i - 1] << " then " << loads[i];
    }
  };
  std::vector<double> strip, plate;
  for (int nx = 2; nx <= 12; ++nx) {
    strip.push_back(FirstCriticalLoad(Strip(SceneKind::kTranslation, nx)));
    plate.push_back(
        FirstCriticalLoad(MakeModel(SceneKind::kTranslation, 1.0, 0.3, 0.0, RitzBasisKind::kLegendre, nx, 4)));
  }
  check("strip", strip);
  check("plate c = 1, ny = 4", plate);
  std::vector<double> plate_in_ny;
  for (int ny = 1; ny <= 8; ++ny) {
    plate_in_ny.push_back(
        FirstCriticalLoad(MakeModel(SceneKind::kTranslation, 1.0, 0.3, 0.0, RitzBasisKind::kLegendre, 10, ny)));
  }
  check("plate c = 1, nx = 10, growing ny", plate_in_ny);
}

// The first five varpi^2 of a c = 1, nu = 0.3 plate (8 x 8 functions).
Eigen::VectorXd SquarePlateFrequenciesAt(SceneKind kind, double r, double lambda) {
  const PlateModel model = MakeModel(kind, 1.0, 0.3, r, RitzBasisKind::kLegendre, 8, 8);
  return FrequenciesSquared(model, lambda).head(5);
}

TEST(PlateModel, TranslationSoftensForPositiveAndStiffensForNegativeAcceleration) {
  // Theorem 1. G is negative semidefinite, so every ordered eigenvalue moves
  // (Courant-Fischer); the shifts are O(1) against rounding of 1e-12.
  const Eigen::VectorXd at_rest = SquarePlateFrequenciesAt(SceneKind::kTranslation, 0.0, 0.0);
  const Eigen::VectorXd softened = SquarePlateFrequenciesAt(SceneKind::kTranslation, 0.0, 2.0);
  const Eigen::VectorXd stiffened = SquarePlateFrequenciesAt(SceneKind::kTranslation, 0.0, -2.0);
  for (int k = 0; k < 5; ++k) {
    EXPECT_LT(softened(k), at_rest(k)) << "mode " << k + 1 << ": expected p = 2 to lower varpi^2 " << at_rest(k)
                                       << ", got " << softened(k);
    EXPECT_GT(stiffened(k), at_rest(k)) << "mode " << k + 1 << ": expected p = -2 to raise varpi^2 " << at_rest(k)
                                        << ", got " << stiffened(k);
  }
}

TEST(PlateModel, ExternalRotationStiffensEveryMode) {
  // Theorem 2, R > 0: with r = 0.5 all five rise with gamma^2.
  Eigen::VectorXd previous = SquarePlateFrequenciesAt(SceneKind::kRotation, 0.5, 0.0);
  for (const double gamma2 : {5.0, 10.0, 20.0}) {
    const Eigen::VectorXd current = SquarePlateFrequenciesAt(SceneKind::kRotation, 0.5, gamma2);
    for (int k = 0; k < 5; ++k) {
      EXPECT_GT(current(k), previous(k)) << "mode " << k + 1 << " at gamma^2 = " << gamma2 << ": expected above "
                                         << previous(k) << ", got " << current(k);
    }
    previous = current;
  }
  EXPECT_TRUE(CriticalLoads(MakeModel(SceneKind::kRotation, 1.0, 0.3, 0.5, RitzBasisKind::kLegendre, 8, 8)).empty())
      << "expected no positive critical gamma^2 for r = 0.5";
}

TEST(PlateModel, InternalRotationSoftensTheFundamental) {
  // Theorem 2, R < -a: with r = -2 the first frequency falls with gamma^2.
  const double at_rest = SquarePlateFrequenciesAt(SceneKind::kRotation, -2.0, 0.0)(0);
  const double spinning = SquarePlateFrequenciesAt(SceneKind::kRotation, -2.0, 2.0)(0);
  EXPECT_LT(spinning, at_rest) << "expected gamma^2 = 2 to lower varpi_1^2 = " << at_rest << ", got " << spinning;
}

TEST(PlateModel, SymmetricSubspaceGivesTheFirstCriticalLoadAtLowerSize) {
  const PlateModel full = MakeModel(SceneKind::kTranslation, 1.0, 0.3, 0.0, RitzBasisKind::kLegendre, 10, 6);
  const PlateModel symmetric =
      MakeModel(SceneKind::kTranslation, 1.0, 0.3, 0.0, RitzBasisKind::kLegendre, 10, 6, ParitySubspace::kSymmetric);
  EXPECT_EQ(symmetric.Size(), full.Size() / 2) << "expected half the functions";
  // The parity blocks decouple exactly, so both solves see the same block up
  // to rounding of the larger solve: 1e-12 relative.
  const double p_full = FirstCriticalLoad(full), p_symmetric = FirstCriticalLoad(symmetric);
  EXPECT_LT(RelativeError(p_symmetric, p_full), 1e-12)
      << "expected the full basis's p_c = " << p_full << ", got " << p_symmetric;
  const TrivialStateModes modes = ComputeTrivialStateModes(full, 0.0, 1);
  ASSERT_TRUE(modes.success) << modes.message;
  ASSERT_FALSE(modes.critical_loads.empty()) << "expected a critical load";
  EXPECT_EQ(modes.critical_loads.front().symmetry, ModeSymmetry::kSymmetric)
      << "expected the first buckling mode symmetric about eta = 1/2, got "
      << ToString(modes.critical_loads.front().symmetry);
}

// The assembly polls between the quartic's blocks (the sum factorization's
// groups of xi on a plate, core/ritz/sum_factorized_gram.h): at n = 788
// (enriched 28 x 28, the largest plate size a trace uses) a poll that never
// says stop leaves the Hessian the same bit for bit and is asked at least four
// times, so a stop waits for a quarter of an assembly at most; a poll that
// says stop ends the assembly at once (no further poll) and the Hessian
// reports it. Counted, not timed: a clock in a test measures the machine's load.
TEST(PlateModel, TheHessiansAssemblyStopsSoonAfterAStopRequest) {
  PlateModelParameters parameters;
  parameters.kind = SceneKind::kTranslation;
  parameters.aspect_ratio = 1.0;
  parameters.poisson_ratio = 0.3;
  const PlateModel model(
      parameters, MakePlateBasis(MakeRitzSettings(RitzBasisKind::kEnriched, 28, 28, ParitySubspace::kAll), parameters));
  ASSERT_EQ(model.Size(), 788);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-0.1, 0.1);
  Eigen::VectorXd q(model.Size());
  for (int k = 0; k < q.size(); ++k) q(k) = uniform(random);
  PlateModel::Workspace workspace;
  Eigen::MatrixXd plain(model.Size(), model.Size()), polled(model.Size(), model.Size());
  ASSERT_TRUE(model.Hessian(q, 2.0, plain, &workspace));
  int polls = 0;
  ASSERT_TRUE(model.Hessian(q, 2.0, polled, &workspace, [&polls] { return ++polls < 0; }));
  EXPECT_EQ((plain - polled).cwiseAbs().maxCoeff(), 0.0) << "the polled sum is the same bit for bit";
  EXPECT_GE(polls, 4) << "a poll per block: at least four, so a stop waits for a quarter at most";
  int polls_until_stop = 0;
  EXPECT_FALSE(model.Hessian(q, 2.0, polled, &workspace, [&polls_until_stop] { return ++polls_until_stop == 2; }));
  EXPECT_EQ(polls_until_stop, 2) << "expected the assembly to end at the poll that said stop";
}

// The model keeps only K_b, G and M, built term by term into the arena's
// scratch and summed (PlateModel::PlateModel); the full set of linear terms,
// assembled on its own (linear_terms()) and combined by
// PlateLinearTerms::Bending and Load, is the same bit for bit: the same sums
// in the same order. So is a model built with an arena that a larger model
// (and its enriched basis's projection) used first: the arena's stale values
// are overwritten, never read.
TEST(PlateModel, KeptMatricesAreTheLinearTermsCombinedWithOrWithoutAnArena) {
  for (const SceneKind kind : {SceneKind::kRest, SceneKind::kTranslation, SceneKind::kRotation}) {
    PlateModelParameters parameters;
    parameters.kind = kind;
    parameters.aspect_ratio = 0.7;
    parameters.poisson_ratio = 0.25;
    parameters.hub_radius_ratio = kind == SceneKind::kRotation ? 0.4 : 0.0;
    const RitzSettings large = MakeRitzSettings(RitzBasisKind::kEnriched, 10, 10, ParitySubspace::kAll);
    const RitzSettings small = MakeRitzSettings(RitzBasisKind::kEnriched, 8, 6, ParitySubspace::kSymmetric);
    MatrixArena arena;
    const PlateModel first(parameters, MakePlateBasis(large, parameters, &arena), &arena);
    const PlateModel reused(parameters, MakePlateBasis(small, parameters, &arena), &arena);
    const PlateModel own(parameters, MakePlateBasis(small, parameters));
    ASSERT_GT(own.basis().EnrichmentSize(), 0);
    ASSERT_EQ(reused.Size(), own.Size());
    const auto same = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
      return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
    };
    const PlateLinearTerms& terms = own.linear_terms();
    const std::string name = ToString(kind);
    EXPECT_TRUE(same(own.BendingMatrix(), terms.Bending(0.7, 0.25))) << name;
    EXPECT_TRUE(same(own.LoadMatrix(), terms.Load(kind, parameters.hub_radius_ratio))) << name;
    EXPECT_TRUE(same(own.MassMatrix(), terms.mass)) << name;
    EXPECT_TRUE(same(reused.BendingMatrix(), own.BendingMatrix())) << name;
    EXPECT_TRUE(same(reused.LoadMatrix(), own.LoadMatrix())) << name;
    EXPECT_TRUE(same(reused.MassMatrix(), own.MassMatrix())) << name;
    EXPECT_GE(arena.Capacity(), static_cast<std::size_t>(first.Size()) * first.Size());
  }
}

}  // namespace
}  // namespace platebif
