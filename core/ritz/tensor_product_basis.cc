#include "core/ritz/tensor_product_basis.h"

#include <algorithm>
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
                                       std::shared_ptr<const RitzFamily1D> y_family, ParitySubspace subspace,
                                       std::shared_ptr<const EnrichmentFunctions> enrichment)
    : x_family_(std::move(x_family)),
      y_family_(std::move(y_family)),
      subspace_(subspace),
      enrichment_(std::move(enrichment)) {
  if (!x_family_ || !y_family_) throw std::invalid_argument("TensorProductBasis: null family");
  for (int j = 0; j < y_family_->Size(); ++j) {
    const int parity = y_family_->Parity(j);
    if (subspace_ == ParitySubspace::kAll || (subspace_ == ParitySubspace::kSymmetric && parity == +1) ||
        (subspace_ == ParitySubspace::kAntisymmetric && parity == -1)) {
      y_indices_.push_back(j);
    }
  }
  if (y_indices_.empty()) {
    throw std::invalid_argument("TensorProductBasis: the " + ToString(subspace_) + " subspace of the " +
                                std::to_string(y_family_->Size()) + "-function y family '" + y_family_->Name() +
                                "' is empty");
  }
  if (!enrichment_) return;
  for (int k = 0; k < enrichment_->Size(); ++k) {
    const int parity = enrichment_->Parity(k);
    if (subspace_ != ParitySubspace::kAll && parity == 0) {
      throw std::invalid_argument("TensorProductBasis: enrichment '" + enrichment_->Name() + "' function " +
                                  std::to_string(k) + " has no parity; the " + ToString(subspace_) +
                                  " subspace needs one");
    }
    if (subspace_ == ParitySubspace::kAll || (subspace_ == ParitySubspace::kSymmetric && parity == +1) ||
        (subspace_ == ParitySubspace::kAntisymmetric && parity == -1)) {
      enrichment_indices_.push_back(k);
    }
  }
}

Eigen::MatrixXd TensorProductBasis::Kronecker(const Eigen::MatrixXd& x_matrix, const Eigen::MatrixXd& y_matrix) const {
  Eigen::MatrixXd result(TensorSize(), TensorSize());
  Kronecker(x_matrix, y_matrix, result);
  return result;
}

void TensorProductBasis::Kronecker(const Eigen::MatrixXd& x_matrix, const Eigen::MatrixXd& y_matrix,
                                   Eigen::Ref<Eigen::MatrixXd> result) const {
  const int nx = x_size(), ny = y_selected_size();
  for (int i = 0; i < nx; ++i) {
    for (int k = 0; k < nx; ++k) {
      for (int j = 0; j < ny; ++j) {
        for (int l = 0; l < ny; ++l) {
          result(i * ny + j, k * ny + l) = x_matrix(i, k) * y_matrix(y_indices_[j], y_indices_[l]);
        }
      }
    }
  }
}

Eigen::VectorXd TensorProductBasis::PointFunctional(double x, double y, int x_order, int y_order) const {
  Eigen::VectorXd fx(x_size()), gy(y_family_->Size());
  x_family_->Evaluate(x, x_order, fx);
  y_family_->Evaluate(y, y_order, gy);
  const int ny = y_selected_size();
  Eigen::VectorXd result(Size());
  for (int i = 0; i < x_size(); ++i) {
    for (int j = 0; j < ny; ++j) result(i * ny + j) = fx(i) * gy(y_indices_[j]);
  }
  if (EnrichmentSize() > 0) {
    static constexpr int kRow[3][3] = {{0, 2, 5}, {1, 4, -1}, {3, -1, -1}};  // Derivative2D by (x, y) order
    const int row = x_order + y_order <= 2 ? kRow[x_order][y_order] : -1;
    if (row < 0) throw std::invalid_argument("PointFunctional: enrichment derivatives go to order 2");
    Eigen::MatrixXd values(6, enrichment_->Size());
    enrichment_->Evaluate(x, y, values);
    for (int k = 0; k < EnrichmentSize(); ++k) result(TensorSize() + k) = values(row, enrichment_indices_[k]);
  }
  return result;
}

int TensorProductBasis::YParity(int k) const {
  if (k >= TensorSize()) return enrichment_->Parity(enrichment_indices_[k - TensorSize()]);
  return y_family_->Parity(y_indices_[k % y_selected_size()]);
}

std::vector<Eigen::MatrixXd> TensorProductBasis::EnrichmentGram(const std::vector<GramTerm>& terms) const {
  const int n = Size(), ne = EnrichmentSize(), nt = TensorSize(), nx = x_size(), ny = y_selected_size();
  std::vector<Eigen::MatrixXd> results(terms.size(), Eigen::MatrixXd::Zero(n, ne));
  if (ne == 0) return results;
  const BlockQuadrature2D rule = enrichment_->Rule();
  // Parity factor 1 + s p_i p_k of a lower-half rule (s = (-1)^(y-derivatives)).
  std::vector<int> parity(n);
  for (int k = 0; k < n; ++k) parity[k] = YParity(k);
  if (rule.lower_half && std::find(parity.begin(), parity.end(), 0) != parity.end()) {
    throw std::invalid_argument("EnrichmentGram: a lower-half rule needs every basis function to have a parity");
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  for (const BlockQuadrature2D::Block& block : rule.blocks) {
    const int qx = static_cast<int>(block.x.size()), qy = static_cast<int>(block.y.size());
    // 1D tables: fx[d] is nx x qx, gy[d] ny x qy (selected y functions).
    Eigen::MatrixXd fx[3], gy[3];
    Eigen::VectorXd column_y(y_family_->Size());
    for (int d = 0; d < 3; ++d) {
      fx[d].resize(nx, qx);
      gy[d].resize(ny, qy);
      for (int p = 0; p < qx; ++p) x_family_->Evaluate(block.x(p), d, fx[d].col(p));
      for (int q = 0; q < qy; ++q) {
        y_family_->Evaluate(block.y(q), d, column_y);
        for (int j = 0; j < ny; ++j) gy[d](j, q) = column_y(y_indices_[j]);
      }
    }
    // Enrichment tables: enriched[d] is (qx qy) x ne, row p * qy + q.
    Eigen::MatrixXd enriched[6];
    for (int d = 0; d < 6; ++d) enriched[d].resize(qx * qy, ne);
    Eigen::MatrixXd values(6, enrichment_->Size());
    for (int p = 0; p < qx; ++p) {
      for (int q = 0; q < qy; ++q) {
        enrichment_->Evaluate(block.x(p), block.y(q), values);
        for (int d = 0; d < 6; ++d) {
          for (int k = 0; k < ne; ++k) enriched[d](p * qy + q, k) = values(d, enrichment_indices_[k]);
        }
      }
    }
    for (size_t t = 0; t < terms.size(); ++t) {
      const int a = static_cast<int>(terms[t].a), b = static_cast<int>(terms[t].b);
      const double sign = (YOrder(terms[t].a) + YOrder(terms[t].b)) % 2 == 0 ? 1.0 : -1.0;
      Eigen::VectorXd wx(qx);
      for (int p = 0; p < qx; ++p) wx(p) = block.x_weights(p) * terms[t].x_weight(block.x(p));
      const Eigen::MatrixXd& ax = fx[XOrder(terms[t].a)];
      const Eigen::MatrixXd& ay = gy[YOrder(terms[t].a)];
      Eigen::VectorXd point_weights(qx * qy);
      for (int p = 0; p < qx; ++p) point_weights.segment(p * qy, qy) = wx(p) * block.y_weights;
      for (int k = 0; k < ne; ++k) {
        const Eigen::Map<const RowMajor> column(enriched[b].col(k).data(), qx, qy);
        // sum_{p,q} wx_p wy_q f_i^(a_x)(x_p) g_j^(a_y)(y_q) D_b E_k(x_p, y_q).
        const Eigen::MatrixXd contracted =
            (ax * wx.asDiagonal()) * column * (block.y_weights.asDiagonal() * ay.transpose());
        for (int i = 0; i < nx; ++i) {
          for (int j = 0; j < ny; ++j) {
            const int row = i * ny + j;
            const double factor = rule.lower_half ? 1.0 + sign * parity[row] * parity[nt + k] : 1.0;
            results[t](row, k) += factor * contracted(i, j);
          }
        }
        const Eigen::VectorXd products = enriched[a].transpose() * point_weights.cwiseProduct(enriched[b].col(k));
        for (int i = 0; i < ne; ++i) {
          const double factor = rule.lower_half ? 1.0 + sign * parity[nt + i] * parity[nt + k] : 1.0;
          results[t](nt + i, k) += factor * products(i);
        }
      }
    }
  }
  return results;
}

TensorGridTables TensorProductBasis::Tabulate(const QuadratureRule& x_rule, const QuadratureRule& y_rule,
                                              TableColumns columns) const {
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
  const bool tensor = columns == TableColumns::kAll;
  const int first_enrichment = tensor ? TensorSize() : 0;
  TensorGridTables tables;
  tables.weights.resize(nqx * nqy);
  tables.d_x.resize(nqx * nqy, first_enrichment + EnrichmentSize());
  tables.d_y.resize(nqx * nqy, first_enrichment + EnrichmentSize());
  tables.x.resize(nqx * nqy);
  tables.y.resize(nqx * nqy);
  Eigen::MatrixXd values(6, enrichment_ ? enrichment_->Size() : 0);
  for (int p = 0; p < nqx; ++p) {
    for (int q = 0; q < nqy; ++q) {
      const int row = p * nqy + q;
      tables.weights(row) = x_rule.weights(p) * y_rule.weights(q);
      tables.x(row) = x_rule.points(p);
      tables.y(row) = y_rule.points(q);
      for (int i = 0; tensor && i < nx; ++i) {
        for (int j = 0; j < ny; ++j) {
          const int jy = y_indices_[j];
          tables.d_x(row, i * ny + j) = dfx(i, p) * gy(jy, q);
          tables.d_y(row, i * ny + j) = fx(i, p) * dgy(jy, q);
        }
      }
      if (EnrichmentSize() == 0) continue;
      enrichment_->Evaluate(x_rule.points(p), y_rule.points(q), values);
      for (int k = 0; k < EnrichmentSize(); ++k) {
        tables.d_x(row, first_enrichment + k) = values(1, enrichment_indices_[k]);
        tables.d_y(row, first_enrichment + k) = values(2, enrichment_indices_[k]);
      }
    }
  }
  return tables;
}

TensorGridTables TensorProductBasis::TabulateBlocks(const BlockQuadrature2D& rule, TableColumns columns) const {
  const bool mirror = rule.lower_half && subspace_ == ParitySubspace::kAll;
  const double weight_factor = rule.lower_half && !mirror ? 2.0 : 1.0;
  const int copies = mirror ? 2 : 1;
  const int nq = copies * rule.PointCount();
  const int nx = x_size(), ny = y_selected_size();
  const bool tensor = columns == TableColumns::kAll;
  const int first_enrichment = tensor ? TensorSize() : 0;
  TensorGridTables tables;
  tables.weights.resize(nq);
  tables.d_x.resize(nq, first_enrichment + EnrichmentSize());
  tables.d_y.resize(nq, first_enrichment + EnrichmentSize());
  tables.x.resize(nq);
  tables.y.resize(nq);
  Eigen::VectorXd fx(nx), dfx(nx), gy(y_family_->Size()), dgy(y_family_->Size());
  Eigen::MatrixXd values(6, enrichment_ ? enrichment_->Size() : 0);
  int row = 0;
  for (const BlockQuadrature2D::Block& block : rule.blocks) {
    for (int copy = 0; copy < copies; ++copy) {
      for (int q = 0; q < block.y.size(); ++q) {
        const double y = copy == 0 ? block.y(q) : 1.0 - block.y(q);
        y_family_->Evaluate(y, 0, gy);
        y_family_->Evaluate(y, 1, dgy);
        for (int p = 0; p < block.x.size(); ++p, ++row) {
          const double x = block.x(p);
          x_family_->Evaluate(x, 0, fx);
          x_family_->Evaluate(x, 1, dfx);
          tables.weights(row) = weight_factor * block.x_weights(p) * block.y_weights(q);
          tables.x(row) = x;
          tables.y(row) = y;
          for (int i = 0; tensor && i < nx; ++i) {
            for (int j = 0; j < ny; ++j) {
              tables.d_x(row, i * ny + j) = dfx(i) * gy(y_indices_[j]);
              tables.d_y(row, i * ny + j) = fx(i) * dgy(y_indices_[j]);
            }
          }
          if (EnrichmentSize() == 0) continue;
          enrichment_->Evaluate(x, y, values);
          for (int k = 0; k < EnrichmentSize(); ++k) {
            tables.d_x(row, first_enrichment + k) = values(1, enrichment_indices_[k]);
            tables.d_y(row, first_enrichment + k) = values(2, enrichment_indices_[k]);
          }
        }
      }
    }
  }
  return tables;
}

}  // namespace platebif
