#include "core/ritz/projected_enrichment.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace platebif {
namespace {

using MatrixXl = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;

double One(double) { return 1.0; }

}  // namespace

ProjectedEnrichment::ProjectedEnrichment(std::shared_ptr<const RitzFamily1D> x_family,
                                         std::shared_ptr<const RitzFamily1D> y_family,
                                         std::shared_ptr<const EnrichmentFunctions> base, const Options& options,
                                         MatrixArena* arena)
    : x_family_(std::move(x_family)), y_family_(std::move(y_family)), base_(std::move(base)) {
  if (!x_family_ || !y_family_ || !base_) throw std::invalid_argument("ProjectedEnrichment: null argument");
  if (!(options.drop_tolerance >= 0.0 && options.drop_tolerance < 1.0) || options.inner_product.empty()) {
    throw std::invalid_argument("ProjectedEnrichment: drop_tolerance = " + std::to_string(options.drop_tolerance) +
                                ". Violated: 0 <= drop_tolerance < 1 and a nonempty inner product");
  }
  mixing_.resize(base_->Size(), 0);
  coefficients_.resize(x_family_->Size() * y_family_->Size(), 0);
  MatrixArena own;
  AddParityClass(ParitySubspace::kSymmetric, options, arena != nullptr ? arena : &own);
  AddParityClass(ParitySubspace::kAntisymmetric, options, arena != nullptr ? arena : &own);
}

void ProjectedEnrichment::AddParityClass(ParitySubspace subspace, const Options& options, MatrixArena* arena) {
  const TensorProductBasis basis(x_family_, y_family_, subspace, base_);
  const int nt = basis.TensorSize(), ne = basis.EnrichmentSize();
  if (ne == 0) return;
  std::vector<GramTerm> terms;
  for (const InnerProductTerm& term : options.inner_product) terms.push_back({term.derivative, term.derivative, One});
  const std::vector<Eigen::MatrixXd> columns = basis.EnrichmentGram(terms);
  // A_tt and each term's Kronecker product in the arena's storage (nt x nt).
  Eigen::Map<Eigen::MatrixXd> a_tt = arena->Matrix(0, nt, nt), product = arena->Matrix(1, nt, nt);
  a_tt.setZero();
  Eigen::MatrixXd a_te = Eigen::MatrixXd::Zero(nt, ne), a_ee = Eigen::MatrixXd::Zero(ne, ne);
  for (size_t t = 0; t < terms.size(); ++t) {
    const double w = options.inner_product[t].coefficient;
    const int ox = XOrder(terms[t].a), oy = YOrder(terms[t].a);
    basis.Kronecker(GramMatrix(*x_family_, ox, ox, One, 0), GramMatrix(*y_family_, oy, oy, One, 0), product);
    a_tt += w * product;
    a_te += w * columns[t].topRows(nt);
    a_ee += w * columns[t].bottomRows(ne);
  }
  // C = A_tt^-1 A_te and S = A_ee - A_te^T C in long double: S is a
  // difference of nearly equal numbers, and its size decides what is kept.
  // Factored in place in the arena (slot 2, nt x nt long doubles in the space
  // of 2 nt x nt doubles: its blocks are aligned as Eigen aligns its own).
  static_assert(sizeof(long double) <= 2 * sizeof(double), "a long double takes at most two doubles' space");
  Eigen::Map<MatrixXl> a_tt_long(reinterpret_cast<long double*>(arena->Matrix(2, 2 * nt, nt).data()), nt, nt);
  a_tt_long = a_tt.cast<long double>();
  const Eigen::LLT<Eigen::Ref<MatrixXl>> cholesky(a_tt_long);
  if (cholesky.info() != Eigen::Success) {
    throw std::invalid_argument("ProjectedEnrichment: the tensor Gram matrix of the inner product is not definite");
  }
  const MatrixXl c = cholesky.solve(a_te.cast<long double>());
  MatrixXl s = a_ee.cast<long double>() - a_te.cast<long double>().transpose() * c;
  s = 0.5L * (s + s.transpose()).eval();
  Eigen::VectorXd scale(ne);
  for (int k = 0; k < ne; ++k) scale(k) = 1.0 / std::sqrt(a_ee(k, k));
  const Eigen::MatrixXd scaled = scale.asDiagonal() * s.cast<double>() * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled);
  for (int d = 0; d < ne; ++d) {
    const double lambda = eigen.eigenvalues()(d);
    if (!(lambda > options.drop_tolerance)) {
      ++dropped_;
      continue;
    }
    // V column: unit A-norm residual.
    const Eigen::VectorXd v = scale.cwiseProduct(eigen.eigenvectors().col(d)) / std::sqrt(lambda);
    const int k = Size();
    mixing_.conservativeResize(Eigen::NoChange, k + 1);
    coefficients_.conservativeResize(Eigen::NoChange, k + 1);
    mixing_.col(k).setZero();
    coefficients_.col(k).setZero();
    const Eigen::VectorXd cv = (c * v.cast<long double>()).cast<double>();
    for (int e = 0; e < ne; ++e) {
      // The basis's enrichment function e is base function enrichment_index(e).
      mixing_(basis.EnrichmentIndex(e), k) = v(e);
    }
    const int ny = y_family_->Size(), ny_selected = basis.y_selected_size();
    for (int i = 0; i < basis.x_size(); ++i) {
      for (int j = 0; j < ny_selected; ++j) coefficients_(i * ny + basis.y_indices()[j], k) = cv(i * ny_selected + j);
    }
    parity_.push_back(subspace == ParitySubspace::kSymmetric ? +1 : -1);
    residuals_.push_back(lambda);
  }
}

void ProjectedEnrichment::Evaluate(double x, double y, Eigen::Ref<Eigen::MatrixXd> out) const {
  Eigen::MatrixXd base_values(6, base_->Size());
  base_->Evaluate(x, y, base_values);
  out = base_values * mixing_;
  const int nx = x_family_->Size(), ny = y_family_->Size();
  Eigen::VectorXd fx[3], gy[3];
  for (int d = 0; d < 3; ++d) {
    fx[d].resize(nx);
    gy[d].resize(ny);
    x_family_->Evaluate(x, d, fx[d]);
    y_family_->Evaluate(y, d, gy[d]);
  }
  Eigen::VectorXd tensor(nx * ny);
  for (int d = 0; d < 6; ++d) {
    const Eigen::VectorXd& f = fx[XOrder(static_cast<Derivative2D>(d))];
    const Eigen::VectorXd& g = gy[YOrder(static_cast<Derivative2D>(d))];
    for (int i = 0; i < nx; ++i) tensor.segment(i * ny, ny) = f(i) * g;
    out.row(d).noalias() -= tensor.transpose() * coefficients_;
  }
}

}  // namespace platebif
