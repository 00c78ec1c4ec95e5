// The quartic's Hessian by sum factorization (core/ritz/sum_factorized_gram.h)
// against its reference, the rank update over every grid point
// (PlateModel::QuarticAssembly::kDirect): the same sum of the same products
// in another order.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "core/linalg/generalized_eigen.h"
#include "core/ritz/sum_factorized_gram.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"

namespace platebif {
namespace {

// Both assemblies add the same nq (2 x 2 per point) products, differently
// grouped. S is positive semidefinite, so the products hardly cancel and each
// entry's rounding is a few eps times its size, times the log of the number
// of terms for the pairwise parts of the matrix kernels: observed ~1e-15 in
// Frobenius norm relative to the quartic part; 1e-13 leaves a factor 100.
constexpr double kAssemblyTolerance = 1e-13;

struct Case {
  std::string name;
  RitzBasisKind basis;
  int nx, ny;
  ParitySubspace symmetry;
  double c;
};

std::vector<Case> PlateCases() {
  std::vector<Case> cases;
  for (const ParitySubspace symmetry :
       {ParitySubspace::kAll, ParitySubspace::kSymmetric, ParitySubspace::kAntisymmetric}) {
    cases.push_back({"legendre 10x8 " + ToString(symmetry), RitzBasisKind::kLegendre, 10, 8, symmetry, 0.5});
    cases.push_back({"enriched 10x10 " + ToString(symmetry), RitzBasisKind::kEnriched, 10, 10, symmetry, 0.5});
    cases.push_back({"enriched 8x12 c = 2 " + ToString(symmetry), RitzBasisKind::kEnriched, 8, 12, symmetry, 2.0});
  }
  cases.push_back({"graded 9x12 all", RitzBasisKind::kGraded, 9, 12, ParitySubspace::kAll, 1.0});
  return cases;
}

PlateModel MakeModel(const Case& plate, SceneKind kind = SceneKind::kTranslation) {
  PlateModelParameters parameters;
  parameters.kind = kind;
  parameters.aspect_ratio = plate.c;
  parameters.poisson_ratio = 0.3;
  return PlateModel(parameters,
                    MakePlateBasis(MakeRitzSettings(plate.basis, plate.nx, plate.ny, plate.symmetry), parameters));
}

// The quartic's grid as PlateModel tabulates it: the enrichment's graded
// blocks, or the tensor rule exact for degree 4.
TensorGridTables QuarticGridOf(const TensorProductBasis& basis,
                               TensorProductBasis::TableColumns columns = TensorProductBasis::TableColumns::kAll) {
  return basis.enrichment()
             ? basis.TabulateBlocks(basis.enrichment()->QuarticRule(), columns)
             : basis.Tabulate(basis.x_family().ExactRule(4, 0), basis.y_family().ExactRule(4, 0), columns);
}

Eigen::VectorXd SeededState(int size) {
  std::mt19937 generator(20261218);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);
  Eigen::VectorXd q(size);
  for (int k = 0; k < size; ++k) q(k) = uniform(generator);
  return q;
}

Eigen::MatrixXd QuarticHessian(const PlateModel& model, const Eigen::VectorXd& q, double lambda,
                               PlateModel::QuarticAssembly assembly) {
  Eigen::MatrixXd hessian(model.Size(), model.Size());
  PlateModel::Workspace workspace;
  model.Hessian(q, lambda, hessian, &workspace, {}, assembly);
  return hessian - (model.BendingMatrix() + lambda * model.LoadMatrix());
}

TEST(SumFactorizedQuartic, PlateHessianEqualsTheRankUpdateOverThePoints) {
  for (const Case& plate : PlateCases()) {
    const PlateModel model = MakeModel(plate);
    const Eigen::VectorXd q = SeededState(model.Size());
    const Eigen::MatrixXd direct = QuarticHessian(model, q, 3.0, PlateModel::QuarticAssembly::kDirect);
    const Eigen::MatrixXd factorized = QuarticHessian(model, q, 3.0, PlateModel::QuarticAssembly::kAuto);
    const double difference = (factorized - direct).norm() / direct.norm();
    EXPECT_LT(difference, kAssemblyTolerance)
        << plate.name << ": expected the sum-factorized quartic Hessian to equal the direct one, relative "
        << "Frobenius difference " << difference;
    // Both are made symmetric by copying the lower triangle.
    EXPECT_EQ(factorized, factorized.transpose()) << plate.name << ": expected an exactly symmetric Hessian";
  }
}

// Every plate's grid is a tensor grid or a union of tensor blocks: far fewer
// distinct xi than points, so PlateModel takes the sum factorization; a
// strip's grid has one point per xi and keeps the rank update.
TEST(SumFactorizedQuartic, PaysOnPlatesAndNotOnTheStrip) {
  for (const Case& plate : PlateCases()) {
    const TensorProductBasis basis = MakeModel(plate).basis();
    const TensorGridTables grid = QuarticGridOf(basis);
    const SumFactorizedGram gram(basis, grid);
    EXPECT_TRUE(gram.Pays()) << plate.name << ": " << gram.GroupCount() << " groups for " << gram.PointCount()
                             << " points";
  }
  const TensorProductBasis strip =
      MakePlateBasis(MakeRitzSettings(RitzBasisKind::kLegendre, 16, 1, ParitySubspace::kAll));
  const TensorGridTables grid = strip.Tabulate(strip.x_family().ExactRule(4, 0), strip.y_family().ExactRule(4, 0));
  const SumFactorizedGram gram(strip, grid);
  EXPECT_EQ(gram.GroupCount(), gram.PointCount()) << "expected one strip grid point per xi";
  EXPECT_FALSE(gram.Pays());
}

// The residual's two grid products (PlateModel::Gradient, docs/model.md 3),
// W_xi = N_xi q, W_eta = N_eta q and N_xi^T v + N_eta^T v', by groups against
// the tabulated N_xi, N_eta: sums of the same signed products in another
// order, so relative to the norm of the result (with seeded random q and v,
// whose sums cancel mildly) a few eps times the number of terms per entry.
TEST(SumFactorizedQuartic, GridFieldsAndTheirTransposeEqualTheTabulatedProducts) {
  for (const Case& plate : PlateCases()) {
    const TensorProductBasis basis = MakeModel(plate).basis();
    const TensorGridTables grid = QuarticGridOf(basis);
    const SumFactorizedGram gram(basis, grid);
    const Eigen::VectorXd q = SeededState(basis.Size());
    Eigen::VectorXd w_x, w_y;
    gram.Fields(q, grid, &w_x, &w_y);
    const Eigen::VectorXd expected_x = grid.d_x * q, expected_y = grid.d_y * q;
    EXPECT_LT((w_x - expected_x).norm() / expected_x.norm(), kAssemblyTolerance) << plate.name << ": W_xi";
    EXPECT_LT((w_y - expected_y).norm() / expected_y.norm(), kAssemblyTolerance) << plate.name << ": W_eta";
    const Eigen::VectorXd v_x = SeededState(gram.PointCount()), v_y = SeededState(gram.PointCount()).reverse();
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(basis.Size());
    gram.AddTransposed(v_x, v_y, grid, gradient);
    const Eigen::VectorXd expected = grid.d_x.transpose() * v_x + grid.d_y.transpose() * v_y;
    EXPECT_LT((gradient - expected).norm() / expected.norm(), kAssemblyTolerance) << plate.name << ": N^T v";
  }
}

// What PlateModel tabulates where the sum factorization pays: only the
// enrichment's columns, which are the full tables' last columns to the bit
// (the same evaluations), so the grid products read from them are the full
// tables' bit for bit.
TEST(SumFactorizedQuartic, EnrichmentColumnsAloneGiveTheSameGridProducts) {
  for (const Case& plate : PlateCases()) {
    const TensorProductBasis basis = MakeModel(plate).basis();
    const TensorGridTables full = QuarticGridOf(basis);
    const TensorGridTables light = QuarticGridOf(basis, TensorProductBasis::TableColumns::kEnrichment);
    const int ne = basis.EnrichmentSize();
    ASSERT_EQ(light.d_x.cols(), ne) << plate.name;
    EXPECT_TRUE((light.d_x.array() == full.d_x.rightCols(ne).array()).all()) << plate.name;
    EXPECT_TRUE((light.d_y.array() == full.d_y.rightCols(ne).array()).all()) << plate.name;
    EXPECT_TRUE((light.weights.array() == full.weights.array()).all()) << plate.name;
    const SumFactorizedGram gram(basis, light);
    const Eigen::VectorXd q = SeededState(basis.Size());
    Eigen::VectorXd w_x, w_y, full_x, full_y;
    gram.Fields(q, light, &w_x, &w_y);
    SumFactorizedGram(basis, full).Fields(q, full, &full_x, &full_y);
    EXPECT_TRUE((w_x.array() == full_x.array()).all() && (w_y.array() == full_y.array()).all()) << plate.name;
  }
}

// The strip keeps the rank update; the sum factorization applied to its grid
// (groups of one point, S = diag(18 w W_xi^2, 0) as PlateModel::Hessian has
// it, docs/model.md 3) must still give the same matrix.
TEST(SumFactorizedQuartic, StripHessianEqualsTheRankUpdateOverThePoints) {
  const Case strip{"strip 16", RitzBasisKind::kLegendre, 16, 1, ParitySubspace::kAll, 1.0};
  const PlateModel model = MakeModel(strip);
  const Eigen::VectorXd q = SeededState(model.Size());
  const Eigen::MatrixXd direct = QuarticHessian(model, q, 3.0, PlateModel::QuarticAssembly::kDirect);
  const TensorProductBasis& basis = model.basis();
  const TensorGridTables grid = basis.Tabulate(basis.x_family().ExactRule(4, 0), basis.y_family().ExactRule(4, 0));
  const Eigen::VectorXd w_xi = grid.d_x * q;
  const Eigen::VectorXd s_xx = 18.0 * grid.weights.cwiseProduct(w_xi.cwiseAbs2());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s_xx.size());
  Eigen::MatrixXd factorized = Eigen::MatrixXd::Zero(model.Size(), model.Size());
  SumFactorizedGram::Workspace workspace;
  ASSERT_TRUE(SumFactorizedGram(basis, grid).AddLower(s_xx, zero, zero, grid, factorized, &workspace));
  factorized.triangularView<Eigen::StrictlyUpper>() = factorized.transpose();
  const double difference = (factorized - direct).norm() / direct.norm();
  EXPECT_LT(difference, kAssemblyTolerance) << "expected the strip's sum-factorized quartic Hessian to equal the "
                                            << "direct one, relative Frobenius difference " << difference;
}

TEST(SumFactorizedQuartic, InterruptLeavesTheMatrixUnchanged) {
  const PlateModel model = MakeModel(PlateCases().front());
  const TensorProductBasis& basis = model.basis();
  const TensorGridTables grid = basis.Tabulate(basis.x_family().ExactRule(4, 0), basis.y_family().ExactRule(4, 0));
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(grid.weights.size());
  Eigen::MatrixXd lower = Eigen::MatrixXd::Zero(model.Size(), model.Size());
  SumFactorizedGram::Workspace workspace;
  EXPECT_FALSE(SumFactorizedGram(basis, grid).AddLower(ones, ones, ones, grid, lower, &workspace, [] { return true; }));
  EXPECT_EQ(lower.norm(), 0.0);
}

// Newton on the buckled plate at p = 1.5 p_c (docs/model.md 3) from the
// one-mode amplitude along the critical mode, once per assembly: the same
// iterations to a residual of 1e-12, the same state to rounding (the
// Hessians differ by ~1e-15, so the iterates by ~1e-15 times the condition).
TEST(SumFactorizedQuartic, NewtonOnTheBuckledPlateIsUnaffected) {
  const Case plate{"enriched 10x10 symmetric", RitzBasisKind::kEnriched, 10, 10, ParitySubspace::kSymmetric, 0.5};
  const PlateModel model = MakeModel(plate);
  const SymmetricEigenResult buckling = SolveBucklingEigenproblem(model.BendingMatrix(), model.LoadMatrix(), true);
  ASSERT_TRUE(buckling.success) << buckling.message;
  int first = 0;
  while (buckling.eigenvalues(first) <= 0.0) ++first;
  const double p_c = buckling.eigenvalues(first), lambda = 1.5 * p_c;
  const Eigen::VectorXd mode = buckling.eigenvectors.col(first);  // mode^T K_b mode = 1
  // One mode: PiBar(alpha v) = alpha^2 (1 - lambda / p_c) / 2 + 3/2 alpha^4 Q(v), least at
  // alpha^2 = (lambda / p_c - 1) / (6 Q(v)).
  const double quartic = (model.Energy(mode, 0.0) - 0.5) / 1.5;
  const Eigen::VectorXd start = std::sqrt((lambda / p_c - 1.0) / (6.0 * quartic)) * mode;
  std::vector<Eigen::VectorXd> solutions;
  std::vector<int> iterations;
  for (const PlateModel::QuarticAssembly assembly :
       {PlateModel::QuarticAssembly::kDirect, PlateModel::QuarticAssembly::kAuto}) {
    Eigen::VectorXd q = start;
    PlateModel::Workspace workspace;
    Eigen::MatrixXd hessian(model.Size(), model.Size());
    Eigen::VectorXd residual(model.Size());
    int k = 0;
    for (; k < 30; ++k) {
      model.Gradient(q, lambda, residual, &workspace);
      if (residual.norm() <= 1e-12 * model.BendingMatrix().norm() * q.norm()) break;
      model.Hessian(q, lambda, hessian, &workspace, {}, assembly);
      q -= hessian.ldlt().solve(residual);
    }
    solutions.push_back(q);
    iterations.push_back(k);
  }
  EXPECT_LT(iterations[0], 30) << "expected the direct-assembly Newton to converge";
  EXPECT_EQ(iterations[1], iterations[0]) << "expected the same Newton iterations with both assemblies";
  const double difference = (solutions[1] - solutions[0]).norm() / solutions[0].norm();
  EXPECT_LT(difference, 1e-12) << "expected the same buckled state, relative difference " << difference;
  // A buckled state, not the trivial one the iteration could also fall into.
  EXPECT_GT(std::abs(model.TipDeflection(solutions[0])), 0.1);
}

}  // namespace
}  // namespace platebif
