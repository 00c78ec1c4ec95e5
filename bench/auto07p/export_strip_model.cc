// Writes the matrices of platebif's strip model (translation, ny = 1) for the
// AUTO-07p comparison (bench/auto07p/plate_strip.c reads them):
//   n nq
//   K_b (n x n, row by row)      bending matrix, Hessian of 1/2 B
//   G   (n x n, row by row)      load matrix, Hessian of 1/2 G
//   D   (nq x n, row by row)     dN_k/dxi at the quadrature points
//   w   (nq)                     quadrature weights
// so that F(q, p) = K_b q + p G q + 6 D^T (w .* (D q)^3), exactly the
// platebif residual for a strip (W_eta = 0). The program checks that identity
// against PlateModel::Gradient at a seeded random q and fails if it does not hold.
//
// Not a benchmark: bench/auto07p/run_auto.sh compiles it against the library.
// Usage: export_strip_model NX FILE

#include <cstdio>
#include <cstdlib>
#include <random>

#include <Eigen/Dense>

#include "problems/plate_basis.h"
#include "problems/plate_model.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: export_strip_model NX FILE\n");
    return 2;
  }
  platebif::RitzSettings ritz;
  ritz.nx = std::atoi(argv[1]);
  ritz.ny = 1;
  platebif::PlateModelParameters parameters;
  parameters.kind = platebif::SceneKind::kTranslation;
  const platebif::PlateModel model(parameters, platebif::MakePlateBasis(ritz));
  const platebif::TensorProductBasis& basis = model.basis();
  // The rule PlateModel evaluates its quartic on (plate_model.cc).
  const platebif::TensorGridTables grid =
      basis.Tabulate(basis.x_family().ExactRule(4, 0), basis.y_family().ExactRule(4, 0));
  const int n = model.Size(), nq = static_cast<int>(grid.weights.size());

  std::mt19937 generator(7);
  std::uniform_real_distribution<double> uniform(-0.5, 0.5);
  Eigen::VectorXd q(n);
  for (int k = 0; k < n; ++k) q(k) = uniform(generator);
  const double p = 3.0;
  const Eigen::VectorXd w_xi = grid.d_x * q;
  const Eigen::VectorXd cubic = 6.0 * grid.weights.cwiseProduct(w_xi.array().cube().matrix());
  const Eigen::VectorXd exported =
      model.BendingMatrix() * q + p * (model.LoadMatrix() * q) + grid.d_x.transpose() * cubic;
  const Eigen::VectorXd reference = model.Gradient(q, p);
  const double error = (exported - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
  if (!(error < 1e-12)) {
    std::fprintf(stderr, "export_strip_model: exported residual differs from PlateModel::Gradient by %.3g\n", error);
    return 1;
  }

  std::FILE* out = std::fopen(argv[2], "w");
  if (!out) {
    std::fprintf(stderr, "export_strip_model: cannot write %s\n", argv[2]);
    return 1;
  }
  std::fprintf(out, "%d %d\n", n, nq);
  const auto write = [out](const Eigen::MatrixXd& m) {
    for (int i = 0; i < m.rows(); ++i) {
      for (int j = 0; j < m.cols(); ++j) std::fprintf(out, "%.17g ", m(i, j));
      std::fprintf(out, "\n");
    }
  };
  write(model.BendingMatrix());
  write(model.LoadMatrix());
  write(grid.d_x);
  write(grid.weights.transpose());
  std::fclose(out);
  return 0;
}
