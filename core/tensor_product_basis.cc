#include "core/tensor_product_basis.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace platebif {

std::string ToString(ParitySubspace subspace) {
  switch (subspace) {
    case ParitySubspace::kAll: return "all";
    case ParitySubspace::kSymmetric: return "symmetric";
    case ParitySubspace::kAntisymmetric: return "antisymmetric";
  }
  return "unknown";
}

bool FromString(const std::string& name, ParitySubspace* subspace) {
  for (const ParitySubspace candidate :
       {ParitySubspace::kAll, ParitySubspace::kSymmetric, ParitySubspace::kAntisymmetric}) {
    if (name == ToString(candidate)) {
      *subspace = candidate;
      return true;
    }
  }
  return false;
}

Eigen::MatrixXd GramMatrix(const RitzFamily1D& family, int derivative_a, int derivative_b,
                           const std::function<double(double)>& weight, int weight_degree) {
  const int n = family.Size();
  const QuadratureRule rule = family.ExactRule(2, weight_degree);
  Eigen::MatrixXd values_a(n, rule.points.size()), values_b(n, rule.points.size());
  for (int p = 0; p < rule.points.size(); ++p) {
    family.Evaluate(rule.points(p), derivative_a, values_a.col(p));
    family.Evaluate(rule.points(p), derivative_b, values_b.col(p));
    values_a.col(p) *= rule.weights(p) * weight(rule.points(p));
  }
  return values_a * values_b.transpose();
}

TensorProductBasis::TensorProductBasis(std::shared_ptr<const RitzFamily1D> x_family,
                                       std::shared_ptr<const RitzFamily1D> y_family,
                                       ParitySubspace subspace)
    : x_family_(std::move(x_family)), y_family_(std::move(y_family)), subspace_(subspace) {
  if (!x_family_ || !y_family_) throw std::invalid_argument("TensorProductBasis: null family");
  for (int j = 0; j < y_family_->Size(); ++j) {
    const int parity = y_family_->Parity(j);
    if (subspace_ == ParitySubspace::kAll ||
        (subspace_ == ParitySubspace::kSymmetric && parity == +1) ||
        (subspace_ == ParitySubspace::kAntisymmetric && parity == -1)) {
      y_indices_.push_back(j);
    }
  }
  if (y_indices_.empty()) {
    throw std::invalid_argument("TensorProductBasis: the " + ToString(subspace_) +
                                " subspace of the " + std::to_string(y_family_->Size()) +
                                "-function y family '" + y_family_->Name() + "' is empty");
  }
}

Eigen::MatrixXd TensorProductBasis::Kronecker(const Eigen::MatrixXd& x_matrix,
                                              const Eigen::MatrixXd& y_matrix) const {
  const int nx = x_size(), ny = y_selected_size();
  Eigen::MatrixXd result(Size(), Size());
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < nx; ++k) {
      for (int j = 0; j < ny; ++j) {
        for (int l = 0; l < ny; ++l) {
          result(i * ny + j, k * ny + l) = x_matrix(i, k) * y_matrix(y_indices_[j], y_indices_[l]);
        }
      }
    }
  }
  return result;
}

Eigen::VectorXd TensorProductBasis::PointFunctional(double x, double y, int x_order,
                                                    int y_order) const {
  Eigen::VectorXd fx(x_size()), gy(y_family_->Size());
  x_family_->Evaluate(x, x_order, fx);
  y_family_->Evaluate(y, y_order, gy);
  const int ny = y_selected_size();
  Eigen::VectorXd result(Size());
  for (int i = 0; i < x_size(); ++i) {
    for (int j = 0; j < ny; ++j) result(i * ny + j) = fx(i) * gy(y_indices_[j]);
  }
  return result;
}

int TensorProductBasis::YParity(int k) const {
  return y_family_->Parity(y_indices_[k % y_selected_size()]);
}

TensorGridTables TensorProductBasis::Tabulate(const QuadratureRule& x_rule,
                                              const QuadratureRule& y_rule) const {
  const int nqx = static_cast<int>(x_rule.points.size());
  const int nqy = static_cast<int>(y_rule.points.size());
  const int nx = x_size(), ny = y_selected_size();
  Eigen::MatrixXd fx(nx, nqx), dfx(nx, nqx), gy(y_family_->Size(), nqy), dgy(y_family_->Size(), nqy);
  for (int p = 0; p < nqx; ++p) {
    x_family_->Evaluate(x_rule.points(p), 0, fx.col(p));
    x_family_->Evaluate(x_rule.points(p), 1, dfx.col(p));
  }
  for (int q = 0; q < nqy; ++q) {
    y_family_->Evaluate(y_rule.points(q), 0, gy.col(q));
    y_family_->Evaluate(y_rule.points(q), 1, dgy.col(q));
  }
  TensorGridTables tables;
  tables.weights.resize(nqx * nqy);
  tables.d_x.resize(nqx * nqy, Size());
  tables.d_y.resize(nqx * nqy, Size());
  for (int p = 0; p < nqx; ++p) {
    for (int q = 0; q < nqy; ++q) {
      const int row = p * nqy + q;
      tables.weights(row) = x_rule.weights(p) * y_rule.weights(q);
      for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < ny; ++j) {
          const int jy = y_indices_[j];
          tables.d_x(row, i * ny + j) = dfx(i, p) * gy(jy, q);
          tables.d_y(row, i * ny + j) = fx(i, p) * dgy(jy, q);
        }
      }
    }
  }
  return tables;
}

}  // namespace platebif
