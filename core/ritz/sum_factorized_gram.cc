#include "core/ritz/sum_factorized_gram.h"

#include <algorithm>
#include <numeric>

namespace platebif {
namespace {

// Groups per product: a depth of 4 x 32 = 128 keeps the product near the
// matrix kernel's speed and the scratch small (128 (nx^2 + ny^2) / 2 entries).
constexpr int kGroupsPerBlock = 32;

// Index of the pair (i, k), i <= k, in the order (0,0), (0,1), (1,1), (0,2), ...
inline int PairIndex(int i, int k) { return k * (k + 1) / 2 + i; }

}  // namespace

SumFactorizedGram::SumFactorizedGram(const TensorProductBasis& basis, const TensorGridTables& grid)
    : nx_(basis.x_size()),
      ny_(basis.y_selected_size()),
      tensor_size_(basis.TensorSize()),
      enrichment_size_(basis.EnrichmentSize()) {
  const int nq = static_cast<int>(grid.weights.size());
  order_.resize(nq);
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return grid.x(a) < grid.x(b); });
  for (int r = 0; r < nq; ++r) {
    if (r == 0 || grid.x(order_[r]) != grid.x(order_[r - 1])) group_start_.push_back(r);
  }
  group_start_.push_back(nq);
  const int groups = GroupCount();
  f_.resize(nx_, groups);
  df_.resize(nx_, groups);
  for (int g = 0; g < groups; ++g) {
    const double x = grid.x(order_[group_start_[g]]);
    basis.x_family().Evaluate(x, 0, f_.col(g));
    basis.x_family().Evaluate(x, 1, df_.col(g));
    max_group_size_ = std::max(max_group_size_, group_start_[g + 1] - group_start_[g]);
  }
  g_.resize(nq, ny_);
  dg_.resize(nq, ny_);
  Eigen::VectorXd values(basis.y_family().Size()), slopes(basis.y_family().Size());
  for (int r = 0; r < nq; ++r) {
    basis.y_family().Evaluate(grid.y(order_[r]), 0, values);
    basis.y_family().Evaluate(grid.y(order_[r]), 1, slopes);
    for (int j = 0; j < ny_; ++j) {
      g_(r, j) = values(basis.y_indices()[j]);
      dg_(r, j) = slopes(basis.y_indices()[j]);
    }
  }
}

void SumFactorizedGram::FillBlock(int begin, int end, const Eigen::Ref<const Eigen::VectorXd>& s_xx,
                                  const Eigen::Ref<const Eigen::VectorXd>& s_xy,
                                  const Eigen::Ref<const Eigen::VectorXd>& s_yy, Workspace* workspace) const {
  const int depth = 4 * (end - begin);
  Eigen::MatrixXd& pairs = workspace->pairs;
  Eigen::MatrixXd& products = workspace->products;
  pairs.resize(nx_ * (nx_ + 1) / 2, depth);
  products.resize(ny_ * ny_, depth);
  for (int g = begin; g < end; ++g) {
    const int column = 4 * (g - begin), start = group_start_[g], size = group_start_[g + 1] - start;
    for (int t = 0; t < size; ++t) {
      const int row = order_[start + t];
      workspace->s_xx(t) = s_xx(row);
      workspace->s_xy(t) = s_xy(row);
      workspace->s_yy(t) = s_yy(row);
    }
    const auto values = g_.middleRows(start, size);
    const auto slopes = dg_.middleRows(start, size);
    auto scaled = workspace->scaled.topRows(size);
    using Square = Eigen::Map<Eigen::MatrixXd>;
    // T^(xx)(j, l) = sum s_xx g_j g_l; T^(xy) = sum s_xy g_j g_l'; T^(yx) its
    // transpose; T^(yy) = sum s_yy g_j' g_l', each stored as j + l ny.
    scaled.noalias() = workspace->s_xx.head(size).asDiagonal() * values;
    Square(products.col(column).data(), ny_, ny_).noalias() = values.transpose() * scaled;
    scaled.noalias() = workspace->s_xy.head(size).asDiagonal() * slopes;
    Square xy(products.col(column + 1).data(), ny_, ny_);
    xy.noalias() = values.transpose() * scaled;
    Square(products.col(column + 2).data(), ny_, ny_) = xy.transpose();
    scaled.noalias() = workspace->s_yy.head(size).asDiagonal() * slopes;
    Square(products.col(column + 3).data(), ny_, ny_).noalias() = slopes.transpose() * scaled;
    // Their x factors D_a f_i D_b f_k in the same order (ab = xx, xy, yx, yy).
    for (int k = 0; k < nx_; ++k) {
      for (int i = 0; i <= k; ++i) {
        const int pair = PairIndex(i, k);
        pairs(pair, column) = df_(i, g) * df_(k, g);
        pairs(pair, column + 1) = df_(i, g) * f_(k, g);
        pairs(pair, column + 2) = f_(i, g) * df_(k, g);
        pairs(pair, column + 3) = f_(i, g) * f_(k, g);
      }
    }
  }
}

void SumFactorizedGram::ScatterTensorBlock(const Eigen::MatrixXd& tensor_block,
                                           Eigen::Ref<Eigen::MatrixXd> lower) const {
  for (int k = 0; k < nx_; ++k) {
    for (int i = 0; i <= k; ++i) {
      const int pair = PairIndex(i, k);
      for (int l = 0; l < ny_; ++l) {
        // H_(ij),(kl) sits at row k ny + l, column i ny + j: below the
        // diagonal for i < k; for i = k the entries with l >= j.
        for (int j = 0; j < (i < k ? ny_ : l + 1); ++j) {
          lower(k * ny_ + l, i * ny_ + j) += tensor_block(pair, j + l * ny_);
        }
      }
    }
  }
}

void SumFactorizedGram::AddEnrichmentRows(const Eigen::Ref<const Eigen::VectorXd>& s_xx,
                                          const Eigen::Ref<const Eigen::VectorXd>& s_xy,
                                          const Eigen::Ref<const Eigen::VectorXd>& s_yy, const TensorGridTables& grid,
                                          Eigen::Ref<Eigen::MatrixXd> lower, Workspace* workspace) const {
  const int ne = enrichment_size_, nt = tensor_size_, nq = PointCount();
  const auto e_x = grid.d_x.rightCols(ne);
  const auto e_y = grid.d_y.rightCols(ne);
  // Y1 = s_xx E_x + s_xy E_y and Y2 = s_xy E_x + s_yy E_y: H's enrichment
  // columns are N_x^T Y1 + N_y^T Y2.
  Eigen::MatrixXd& y1 = workspace->y1;
  Eigen::MatrixXd& y2 = workspace->y2;
  y1.noalias() = s_xx.asDiagonal() * e_x;
  y1.noalias() += s_xy.asDiagonal() * e_y;
  y2.noalias() = s_xy.asDiagonal() * e_x;
  y2.noalias() += s_yy.asDiagonal() * e_y;
  Eigen::MatrixXd& corner = workspace->corner;
  corner.noalias() = e_x.transpose() * y1;
  corner.noalias() += e_y.transpose() * y2;
  lower.bottomRightCorner(ne, ne).triangularView<Eigen::Lower>() += corner;
  // The tensor rows through the groups: sums1 column g is the ny x ne matrix
  // sum_{p in g} g_j(y_p) Y1(p, e), sums2 the same of g_j' and Y2.
  Eigen::MatrixXd& grouped1 = workspace->grouped1;
  Eigen::MatrixXd& grouped2 = workspace->grouped2;
  grouped1.resize(nq, ne);
  grouped2.resize(nq, ne);
  for (int r = 0; r < nq; ++r) {
    grouped1.row(r) = y1.row(order_[r]);
    grouped2.row(r) = y2.row(order_[r]);
  }
  const int groups = GroupCount();
  Eigen::MatrixXd& sums1 = workspace->sums1;
  Eigen::MatrixXd& sums2 = workspace->sums2;
  sums1.resize(ny_ * ne, groups);
  sums2.resize(ny_ * ne, groups);
  for (int g = 0; g < groups; ++g) {
    const int start = group_start_[g], size = group_start_[g + 1] - start;
    Eigen::Map<Eigen::MatrixXd>(sums1.col(g).data(), ny_, ne).noalias() =
        g_.middleRows(start, size).transpose() * grouped1.middleRows(start, size);
    Eigen::Map<Eigen::MatrixXd>(sums2.col(g).data(), ny_, ne).noalias() =
        dg_.middleRows(start, size).transpose() * grouped2.middleRows(start, size);
  }
  // H_(ij),e = sum_g f_i'(x_g) sums1_g(j, e) + f_i(x_g) sums2_g(j, e).
  Eigen::MatrixXd& mixed = workspace->mixed_block;
  mixed.noalias() = df_ * sums1.transpose();
  mixed.noalias() += f_ * sums2.transpose();
  for (int e = 0; e < ne; ++e) {
    for (int i = 0; i < nx_; ++i) {
      for (int j = 0; j < ny_; ++j) lower(nt + e, i * ny_ + j) += mixed(i, j + e * ny_);
    }
  }
}

void SumFactorizedGram::Fields(const Eigen::Ref<const Eigen::VectorXd>& q, const TensorGridTables& grid,
                               Eigen::VectorXd* w_x, Eigen::VectorXd* w_y) const {
  const int nq = PointCount(), ne = enrichment_size_;
  // q's tensor part as the ny x nx matrix Q(j, i) = q_(i ny + j): column g of
  // Q f'(x_g) holds sum_i q_ij f_i'(x_g) for every j.
  const Eigen::Map<const Eigen::MatrixXd> coefficients(q.data(), ny_, nx_);
  const Eigen::MatrixXd x_sums = coefficients * df_, y_sums = coefficients * f_;
  w_x->resize(nq);
  w_y->resize(nq);
  Eigen::VectorXd values(max_group_size_), slopes(max_group_size_);
  for (int g = 0; g < GroupCount(); ++g) {
    const int start = group_start_[g], size = group_start_[g + 1] - start;
    values.head(size).noalias() = g_.middleRows(start, size) * x_sums.col(g);
    slopes.head(size).noalias() = dg_.middleRows(start, size) * y_sums.col(g);
    for (int t = 0; t < size; ++t) {
      (*w_x)(order_[start + t]) = values(t);
      (*w_y)(order_[start + t]) = slopes(t);
    }
  }
  if (ne == 0) return;
  w_x->noalias() += grid.d_x.rightCols(ne) * q.tail(ne);
  w_y->noalias() += grid.d_y.rightCols(ne) * q.tail(ne);
}

void SumFactorizedGram::AddTransposed(const Eigen::Ref<const Eigen::VectorXd>& v_x,
                                      const Eigen::Ref<const Eigen::VectorXd>& v_y, const TensorGridTables& grid,
                                      Eigen::Ref<Eigen::VectorXd> gradient) const {
  const int ne = enrichment_size_, groups = GroupCount();
  // Column g: sum_{p in g} g_j(y_p) v_x(p) and sum g_j'(y_p) v_y(p).
  Eigen::MatrixXd x_sums(ny_, groups), y_sums(ny_, groups);
  Eigen::VectorXd grouped_x(max_group_size_), grouped_y(max_group_size_);
  for (int g = 0; g < groups; ++g) {
    const int start = group_start_[g], size = group_start_[g + 1] - start;
    for (int t = 0; t < size; ++t) {
      grouped_x(t) = v_x(order_[start + t]);
      grouped_y(t) = v_y(order_[start + t]);
    }
    x_sums.col(g).noalias() = g_.middleRows(start, size).transpose() * grouped_x.head(size);
    y_sums.col(g).noalias() = dg_.middleRows(start, size).transpose() * grouped_y.head(size);
  }
  Eigen::Map<Eigen::MatrixXd> tensor(gradient.data(), ny_, nx_);
  tensor.noalias() += x_sums * df_.transpose();
  tensor.noalias() += y_sums * f_.transpose();
  if (ne == 0) return;
  gradient.tail(ne).noalias() += grid.d_x.rightCols(ne).transpose() * v_x;
  gradient.tail(ne).noalias() += grid.d_y.rightCols(ne).transpose() * v_y;
}

bool SumFactorizedGram::AddLower(const Eigen::Ref<const Eigen::VectorXd>& s_xx,
                                 const Eigen::Ref<const Eigen::VectorXd>& s_xy,
                                 const Eigen::Ref<const Eigen::VectorXd>& s_yy, const TensorGridTables& grid,
                                 Eigen::Ref<Eigen::MatrixXd> lower, Workspace* workspace,
                                 const InterruptPoll& interrupt_requested) const {
  workspace->s_xx.resize(max_group_size_);
  workspace->s_xy.resize(max_group_size_);
  workspace->s_yy.resize(max_group_size_);
  workspace->scaled.resize(max_group_size_, ny_);
  Eigen::MatrixXd& tensor_block = workspace->tensor_block;
  tensor_block.setZero(nx_ * (nx_ + 1) / 2, ny_ * ny_);
  for (int begin = 0; begin < GroupCount(); begin += kGroupsPerBlock) {
    if (StopRequested(interrupt_requested)) return false;
    const int end = std::min(GroupCount(), begin + kGroupsPerBlock);
    FillBlock(begin, end, s_xx, s_xy, s_yy, workspace);
    tensor_block.noalias() += workspace->pairs * workspace->products.transpose();
  }
  ScatterTensorBlock(tensor_block, lower);
  if (enrichment_size_ > 0) AddEnrichmentRows(s_xx, s_xy, s_yy, grid, lower, workspace);
  return true;
}

}  // namespace platebif
