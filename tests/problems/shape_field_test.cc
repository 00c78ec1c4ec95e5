#include "problems/shape_field.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/linalg/generalized_eigen.h"
#include "core/ritz/gauss_legendre.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/plate_observables.h"
#include "problems/trivial_state_modes.h"

namespace platebif {
namespace {

PlateModelParameters Plate(SceneKind kind, double c) {
  PlateModelParameters plate;
  plate.kind = kind;
  plate.aspect_ratio = c;
  return plate;
}

// docs/model.md 4: the paper's basis is the single function
// phi = xi^4 - 4 xi^3 + 6 xi^2, so W = q phi(xi) for every eta.
TEST(EvaluateShape, OneModeBasisIsTheAssumedModeScaled) {
  const TensorProductBasis basis = MakePlateBasis(MakeRitzSettings(RitzBasisKind::kPaper, 1, 1, ParitySubspace::kAll));
  Eigen::VectorXd q(1);
  q << 0.0625;
  ShapeGrid grid;
  grid.nx = 11;
  grid.ny = 3;
  const Eigen::MatrixXd values = EvaluateShape(basis, q, grid);
  for (int i = 0; i < grid.nx; ++i) {
    const double xi = i / 10.0;
    const double expected = q(0) * (std::pow(xi, 4) - 4 * std::pow(xi, 3) + 6 * xi * xi);
    for (int j = 0; j < grid.ny; ++j) EXPECT_NEAR(values(i, j), expected, 1e-15) << "xi = " << xi;
  }
  EXPECT_NEAR(values(grid.nx - 1, 1), 3.0 * q(0), 1e-15) << "tip W(1) = 3 Z (docs/model.md 4)";
}

// The field's own L2 norm, integrated by a tensor Gauss rule on W(xi, eta)
// sampled through EvaluateShapeAt, against q^T M q from the model's mass
// matrix (its own quadrature: exact Kronecker products of 1D Gram matrices
// for the tensor part, the corner-graded rule for the corner functions).
// Tolerances: exact to rounding for polynomials (64 points integrate degree
// 127); 1e-7 for splines on graded meshes (Gauss across their knots is
// accurate to ~h^p, measured 1e-9) and corner functions (W ~ rho^2.07 near
// the corner, W^2 smooth enough for 1e-9 with 64 points).
double GaussL2Squared(const TensorProductBasis& basis, const Eigen::VectorXd& q) {
  const QuadratureRule rule = GaussLegendre(64);
  double sum = 0.0;
  for (int i = 0; i < rule.points.size(); ++i) {
    for (int j = 0; j < rule.points.size(); ++j) {
      const double w = EvaluateShapeAt(basis, q, rule.points(i), rule.points(j));
      sum += rule.weights(i) * rule.weights(j) * w * w;
    }
  }
  return sum;
}

TEST(EvaluateShape, FieldNormMatchesTheMassMatrixForEveryBasisKind) {
  struct Case {
    RitzSettings ritz;
    double tolerance;
  };
  const Case cases[] = {
      {MakeRitzSettings(RitzBasisKind::kLegendre, 6, 4, ParitySubspace::kAll), 1e-12},
      {MakeRitzSettings(RitzBasisKind::kLegendre, 12, 1, ParitySubspace::kAll), 1e-12},
      {MakeRitzSettings(RitzBasisKind::kPaper, 1, 1, ParitySubspace::kAll), 1e-12},
      {MakeRitzSettings(RitzBasisKind::kGraded, 9, 10, ParitySubspace::kSymmetric), 1e-7},
      {MakeRitzSettings(RitzBasisKind::kEnriched, 6, 6, ParitySubspace::kAll), 1e-7},
  };
  for (const Case& c : cases) {
    const PlateModel model(Plate(SceneKind::kRest, 1.0), MakePlateBasis(c.ritz, Plate(SceneKind::kRest, 1.0)));
    Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(model.Size(), 1.0, -0.5);
    for (int k = 0; k < q.size(); ++k) q(k) += 0.3 * std::sin(3.0 * k);
    const double expected = q.dot(model.MassMatrix() * q);
    EXPECT_NEAR(GaussL2Squared(model.basis(), q), expected, c.tolerance * expected) << c.ritz.Describe();
  }
}

TEST(EvaluateShape, ClampedRootIsZeroAndTipMatchesTheTipFunctional) {
  const PlateModelParameters plate = Plate(SceneKind::kRest, 1.0);
  const PlateModel model(plate,
                         MakePlateBasis(MakeRitzSettings(RitzBasisKind::kEnriched, 6, 6, ParitySubspace::kAll), plate));
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(model.Size(), 0.2, 1.0);
  ShapeGrid grid;
  grid.nx = 5;
  grid.ny = 5;
  const Eigen::MatrixXd values = EvaluateShape(model.basis(), q, grid);
  EXPECT_EQ(values.row(0).cwiseAbs().maxCoeff(), 0.0);
  // W(1, 1/2) = the model's tip functional (docs/model.md 3), grid point (4, 2).
  EXPECT_NEAR(values(4, 2), model.TipDeflection(q), 1e-13 * std::abs(model.TipDeflection(q)));
  EXPECT_THROW(EvaluateShape(model.basis(), Eigen::VectorXd::Zero(3), grid), std::invalid_argument);
}

TEST(ShapeGrid, ParsesAndRefusesWithTheOptionNamed) {
  ShapeGrid grid;
  std::string error;
  ASSERT_TRUE(ParseShapeGrid("61, 31", &grid, &error)) << error;
  EXPECT_EQ(grid.nx, 61);
  EXPECT_EQ(grid.ny, 31);
  ASSERT_TRUE(ParseShapeGrid("5 7", &grid, &error)) << error;
  EXPECT_EQ(grid.ny, 7);
  EXPECT_FALSE(ParseShapeGrid("1, 5", &grid, &error));
  EXPECT_EQ(error, "output.grid = 1, 5: NX and NY must be integers with 2 <= NX, NY <= 1001");
  EXPECT_FALSE(ParseShapeGrid("41", &grid, &error));
  EXPECT_EQ(error, "output.grid = 41: give two integers NX, NY (points along xi and eta), e.g. 41, 21");
  EXPECT_FALSE(ParseShapeGrid("41, 2.5", &grid, &error));
  EXPECT_EQ(DefaultShapeGrid(0.5).ny, 21);
  EXPECT_EQ(DefaultShapeGrid(1.0).ny, 41);
  EXPECT_EQ(DefaultShapeGrid(10.0).ny, 161);
}

// The cantilever square plate at rest (c = 1, nu = 0.3): docs/model.md 7's
// converged varpi = 3.4710, 8.5062, 21.284, 27.199, 30.954. Their shapes:
// 1st bending, 1st torsion, 2nd bending (near the clamped-free beam's
// 22.03), then chordwise bending (symmetric, two nodal lines along the
// plate, none across) below the 2nd torsion (one line each way); the same
// characters come from the Legendre 12 x 12 basis of the shipped scene
// (tests/cli/shapes_cli_test.cc), a second family. Counted on the enriched 10 x 10 basis (p_c
// converged to 8e-9, docs/graded_basis.md); the frequencies are checked
// to 2e-4 so that the characters belong to the converged modes.
TEST(CharacterizeMode, SquareCantileverPlateFirstFiveModes) {
  const PlateModelParameters plate = Plate(SceneKind::kRest, 1.0);
  const PlateModel model(
      plate, MakePlateBasis(MakeRitzSettings(RitzBasisKind::kEnriched, 10, 10, ParitySubspace::kAll), plate));
  const TrivialStateModes modes = ComputeTrivialStateModes(model, 0.0, 5);
  ASSERT_TRUE(modes.success) << modes.message;
  const double converged[5] = {3.4710, 8.5062, 21.284, 27.199, 30.954};
  struct Expected {
    const char* name;
    int across, along;
  };
  const Expected expected[5] = {{"1st bending", 0, 0},
                                {"1st torsion", 0, 1},
                                {"2nd bending", 1, 0},
                                {"symmetric (0, 2)", 0, 2},
                                {"2nd torsion", 1, 1}};
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(*modes.frequencies[k].Varpi(), converged[k], 2e-4 * converged[k]) << "mode " << k + 1;
    const ModeCharacter character = CharacterizeMode(model.basis(), modes.frequencies[k].shape);
    EXPECT_EQ(character.Name(), expected[k].name) << "mode " << k + 1;
    EXPECT_EQ(character.nodal_across, expected[k].across) << "mode " << k + 1;
    EXPECT_EQ(character.nodal_along, expected[k].along) << "mode " << k + 1;
  }
}

// The strip's first critical mode (Greenhill's heavy column) has no nodal
// line: it bends one way along the whole length.
TEST(CharacterizeMode, StripBucklingModeIsFirstBending) {
  const PlateModelParameters plate = Plate(SceneKind::kTranslation, 0.5);
  const PlateModel model(plate,
                         MakePlateBasis(MakeRitzSettings(RitzBasisKind::kLegendre, 12, 1, ParitySubspace::kAll)));
  const TrivialStateModes modes = ComputeTrivialStateModes(model, 0.0, 2);
  ASSERT_TRUE(modes.success) << modes.message;
  EXPECT_EQ(CharacterizeMode(model.basis(), modes.critical_loads[0].shape).Name(), "1st bending");
  EXPECT_EQ(CharacterizeMode(model.basis(), modes.critical_loads[1].shape).Name(), "2nd bending");
}

// The mode-character columns of a trace's CSVs (parity_k, across_k, along_k):
// from n = 48 the per-row subspace iteration, warm-started from the previous
// row. Checked (1) on the square plate at rest against the converged modes'
// characters of SquareCantileverPlateFirstFiveModes (Legendre 10 x 10, n = 100:
// the subspace route), and (2) on the translation plate's trivial state below
// and above its first critical load (an indefinite Hessian there) against a
// dense solve with every eigenvector, a different method, row after row as a
// branch visits them.
int SymmetryCode(ModeSymmetry symmetry) {
  return symmetry == ModeSymmetry::kSymmetric ? 1 : symmetry == ModeSymmetry::kAntisymmetric ? -1 : 0;
}

TEST(PlateModeCharacterColumns, SquarePlateAtRestHasTheConvergedModesCharacters) {
  const PlateModelParameters plate = Plate(SceneKind::kRest, 1.0);
  const PlateModel model(
      plate, MakePlateBasis(MakeRitzSettings(RitzBasisKind::kLegendre, 10, 10, ParitySubspace::kAll), plate));
  ASSERT_GE(model.Size(), 48) << "the subspace route";
  const std::vector<ExtraColumn> columns = PlateModeCharacterColumns(model, 5);
  ASSERT_EQ(columns.size(), 15u);
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(model.Size());
  const int parity[5] = {1, -1, 1, 1, -1}, across[5] = {0, 0, 1, 0, 1}, along[5] = {0, 1, 0, 2, 1};
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(columns[3 * k].value(rest, 0.0), parity[k]) << columns[3 * k].name;
    EXPECT_EQ(columns[3 * k + 1].value(rest, 0.0), across[k]) << columns[3 * k + 1].name;
    EXPECT_EQ(columns[3 * k + 2].value(rest, 0.0), along[k]) << columns[3 * k + 2].name;
  }
}

// The square plate's five lowest modes at rest as Leissa's tables name them
// (the converged characters of the test above): CharacterizeModes, all at
// once, gives each mode the character ModeCharacterizer gives it alone.
TEST(CharacterizeModes, AllAtOnceTheyAreTheSquarePlatesConvergedCharacters) {
  const PlateModelParameters plate = Plate(SceneKind::kRest, 1.0);
  const PlateModel model(
      plate, MakePlateBasis(MakeRitzSettings(RitzBasisKind::kLegendre, 10, 10, ParitySubspace::kAll), plate));
  const SymmetricEigenResult dense = SolveGeneralizedSymmetric(model.BendingMatrix(), model.MassMatrix(), true);
  ASSERT_TRUE(dense.success) << dense.message;
  const std::vector<ModeCharacter> characters = CharacterizeModes(model.basis(), dense.eigenvectors.leftCols(5));
  ASSERT_EQ(characters.size(), 5u);
  const ModeCharacterizer characterizer(model.basis());
  const int parity[5] = {1, -1, 1, 1, -1}, across[5] = {0, 0, 1, 0, 1}, along[5] = {0, 1, 0, 2, 1};
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(SymmetryCode(characters[k].symmetry), parity[k]) << "mode " << k + 1;
    EXPECT_EQ(characters[k].nodal_across, across[k]) << "mode " << k + 1;
    EXPECT_EQ(characters[k].nodal_along, along[k]) << "mode " << k + 1;
    EXPECT_EQ(characters[k].Name(), characterizer.Characterize(dense.eigenvectors.col(k)).Name()) << "mode " << k + 1;
  }
  EXPECT_THROW(CharacterizeModes(model.basis(), dense.eigenvectors.topRows(5)), std::invalid_argument);
}

TEST(PlateModeCharacterColumns, RowAfterRowTheyAreTheDenseSolvesCharacters) {
  const PlateModelParameters plate = Plate(SceneKind::kTranslation, 0.5);
  const PlateModel model(plate,
                         MakePlateBasis(MakeRitzSettings(RitzBasisKind::kLegendre, 8, 8, ParitySubspace::kAll), plate));
  ASSERT_GE(model.Size(), 48);
  const int count = 4;
  const std::vector<ExtraColumn> columns = PlateModeCharacterColumns(model, count);
  const ModeCharacterizer characterizer(model.basis());
  const Eigen::VectorXd trivial = Eigen::VectorXd::Zero(model.Size());
  // p_c = 7.47 for c = 0.5 (docs/model.md 7): rows up to twice it, as a primary branch visits them.
  for (const double load : {0.0, 2.0, 4.0, 6.0, 7.0, 8.0, 10.0, 12.0, 15.0}) {
    const SymmetricEigenResult dense =
        SolveGeneralizedSymmetric(model.Hessian(trivial, load), model.MassMatrix(), true);
    ASSERT_TRUE(dense.success) << dense.message;
    for (int k = 0; k < count; ++k) {
      const ModeCharacter expected = characterizer.Characterize(dense.eigenvectors.col(k));
      EXPECT_EQ(columns[3 * k].value(trivial, load), SymmetryCode(expected.symmetry)) << "p = " << load;
      EXPECT_EQ(columns[3 * k + 1].value(trivial, load), expected.nodal_across) << "p = " << load;
      EXPECT_EQ(columns[3 * k + 2].value(trivial, load), expected.nodal_along) << "p = " << load;
    }
  }
}

}  // namespace
}  // namespace platebif

namespace platebif {
namespace {

// Greenhill's heavy column (docs/model.md 7) by shooting: the strip's
// buckling equation, from stationarity of 1/2 int W''^2 + 1/2 p int (xi - 1) W'^2
// (docs/model.md 3), is (W'' )'' - p ((xi - 1) W')' = 0; with theta = W' and
// the free end's W''(1) = 0 and shear W'''(1) = 0 it integrates to
// theta'' = p (xi - 1) theta, theta(0) = 0, theta'(1) = 0. RK4 from
// theta(0) = 0, theta'(0) = 1 at the Ritz p_c (exact to 6e-14 at nx = 12),
// W = int theta by the same steps. The Ritz mode, evaluated as a field,
// must be that shape (both scaled to W(1) = 1): 1e-9 covers RK4 with 4000
// steps (h^4 ~ 4e-15) and the Ritz mode's error (its p_c is within 6e-14,
// the mode's error ~ sqrt of that in energy, far smaller pointwise at nx = 12;
// measured 3e-11).
TEST(EvaluateShape, StripCriticalModeIsTheHeavyColumnBucklingMode) {
  PlateModelParameters plate;
  plate.kind = SceneKind::kTranslation;
  plate.aspect_ratio = 0.5;
  const PlateModel model(plate,
                         MakePlateBasis(MakeRitzSettings(RitzBasisKind::kLegendre, 12, 1, ParitySubspace::kAll)));
  const TrivialStateModes modes = ComputeTrivialStateModes(model, 0.0, 1);
  ASSERT_TRUE(modes.success) << modes.message;
  const double p = modes.critical_loads[0].load;
  ASSERT_NEAR(p, 7.837347438943, 1e-11);
  const int steps = 4000;
  const double h = 1.0 / steps;
  // y = (theta, theta', W).
  auto rhs = [p](double xi, const Eigen::Vector3d& y) { return Eigen::Vector3d(y(1), p * (xi - 1.0) * y(0), y(0)); };
  Eigen::Vector3d y(0.0, 1.0, 0.0);
  std::vector<double> shooting(steps + 1, 0.0);
  for (int k = 0; k < steps; ++k) {
    const double xi = k * h;
    const Eigen::Vector3d k1 = rhs(xi, y), k2 = rhs(xi + h / 2, y + h / 2 * k1), k3 = rhs(xi + h / 2, y + h / 2 * k2),
                          k4 = rhs(xi + h, y + h * k3);
    y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    shooting[k + 1] = y(2);
  }
  EXPECT_NEAR(y(1), 0.0, 1e-9) << "theta'(1) = 0: p is the column's critical load";
  const Eigen::VectorXd& q = modes.critical_loads[0].shape;
  const double ritz_tip = EvaluateShapeAt(model.basis(), q, 1.0, 0.5);
  for (int k = 0; k <= steps; k += 100) {
    const double xi = k * h;
    EXPECT_NEAR(EvaluateShapeAt(model.basis(), q, xi, 0.5) / ritz_tip, shooting[k] / shooting[steps], 1e-9)
        << "xi = " << xi;
  }
}

}  // namespace
}  // namespace platebif
