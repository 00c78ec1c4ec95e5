#include "core/linalg/symmetric_rank_update.h"

#include <algorithm>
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

bool SymmetricRankUpdate::Apply(const Eigen::Ref<const Eigen::MatrixXd>& factor, Eigen::Ref<Eigen::MatrixXd> lower,
                                const InterruptPoll& interrupt_requested) {
  const Eigen::Index size = factor.cols();
  const Eigen::Index depth = factor.rows();
  if (lower.rows() != size || lower.cols() != size) {
    throw std::invalid_argument("SymmetricRankUpdate::Apply: factor has " + std::to_string(size) +
                                " columns, lower is " + std::to_string(lower.rows()) + " x " +
                                std::to_string(lower.cols()) + ". Violated: lower is square of factor.cols()");
  }
  if (size == 0 || depth == 0) return true;
  if (!buffers_ || buffers_->size != size || buffers_->depth != depth) {
    buffers_ = std::make_unique<Buffers>(size, depth);
  }
  // X^T is row-major over X's storage: the template arguments rankUpdate picks for it.
  using Kernel = Eigen::internal::general_matrix_matrix_triangular_product<
      Eigen::Index, double, Eigen::RowMajor, false, double, Eigen::ColMajor, false, Eigen::ColMajor, 1, Eigen::Lower>;
  // The kernel's outer loop runs over depth blocks of kc rows of X, adding
  // each to lower in turn; one call per block does the same additions.
  const Eigen::Index block = interrupt_requested ? buffers_->blocking.kc() : depth;
  for (Eigen::Index k = 0; k < depth; k += block) {
    if (StopRequested(interrupt_requested)) return false;
    Kernel::run(size, std::min(block, depth - k), factor.data() + k, factor.outerStride(), factor.data() + k,
                factor.outerStride(), lower.data(), 1, lower.outerStride(), 1.0, buffers_->blocking);
  }
  return true;
}

}  // namespace platebif
