#include "core/linalg/symmetric_rank_update.h"

#include <stdexcept>
#include <string>

namespace platebif {

// The blocking object selfadjoint_product_selector (Eigen/src/Core/products/
// SelfadjointProduct.h) makes for rankUpdate(X^T) with X column-major, kept
// with its buffers while the sizes stay the same.
struct SymmetricRankUpdate::Buffers {
  using Blocking = Eigen::internal::gemm_blocking_space<Eigen::ColMajor, double, double, Eigen::Dynamic, Eigen::Dynamic,
                                                        Eigen::Dynamic>;
  Buffers(Eigen::Index new_size, Eigen::Index new_depth)
      : size(new_size), depth(new_depth), blocking(new_size, new_size, new_depth, 1, false) {
    blocking.allocateAll();
  }
  Eigen::Index size;
  Eigen::Index depth;
  Blocking blocking;
};

SymmetricRankUpdate::SymmetricRankUpdate() = default;
SymmetricRankUpdate::~SymmetricRankUpdate() = default;
SymmetricRankUpdate::SymmetricRankUpdate(SymmetricRankUpdate&&) noexcept = default;
SymmetricRankUpdate& SymmetricRankUpdate::operator=(SymmetricRankUpdate&&) noexcept = default;

void SymmetricRankUpdate::Apply(const Eigen::Ref<const Eigen::MatrixXd>& factor, Eigen::Ref<Eigen::MatrixXd> lower) {
  const Eigen::Index size = factor.cols();
  const Eigen::Index depth = factor.rows();
  if (lower.rows() != size || lower.cols() != size) {
    throw std::invalid_argument("SymmetricRankUpdate::Apply: factor has " + std::to_string(size) +
                                " columns, lower is " + std::to_string(lower.rows()) + " x " +
                                std::to_string(lower.cols()) + ". Violated: lower is square of factor.cols()");
  }
  if (size == 0 || depth == 0) return;
  if (!buffers_ || buffers_->size != size || buffers_->depth != depth) {
    buffers_ = std::make_unique<Buffers>(size, depth);
  }
  // X^T is row-major over X's storage: the template arguments rankUpdate picks for it.
  Eigen::internal::general_matrix_matrix_triangular_product<
      Eigen::Index, double, Eigen::RowMajor, false, double, Eigen::ColMajor, false, Eigen::ColMajor, 1,
      Eigen::Lower>::run(size, depth, factor.data(), factor.outerStride(), factor.data(), factor.outerStride(),
                         lower.data(), 1, lower.outerStride(), 1.0, buffers_->blocking);
}

}  // namespace platebif
