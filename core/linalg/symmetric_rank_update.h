#ifndef PLATEBIF_CORE_LINALG_SYMMETRIC_RANK_UPDATE_H_
#define PLATEBIF_CORE_LINALG_SYMMETRIC_RANK_UPDATE_H_

#include <memory>

#include <Eigen/Dense>

#include "core/run_status.h"

namespace platebif {

// lower += X^T X on the lower triangle (diagonal included) of a square
// matrix, X of depth x size: what lower.selfadjointView<Eigen::Lower>()
// .rankUpdate(X.transpose()) computes, bit for bit (the same Eigen kernel with
// the same blocking sizes), but with Eigen's packing buffers kept between
// calls. Eigen allocates them afresh on every product; above its 128 KiB stack
// limit (the plate's Jacobian from n = 32 on: 2 nq x n with nq ~ 9 n) they
// come from malloc, and with the C library's default heap settings the heap top
// is trimmed and page-faulted back on every call: the n = 32 plate step took
// 13x longer than with the buffers kept (bench/RESULTS.md, "Heap settings").
// Uses Eigen 3.4's internal product kernel (Eigen/src/Core/products/
// GeneralMatrixMatrixTriangular.h), the one rankUpdate calls.
// One update at a time per object; not copyable (it owns the buffers).
class SymmetricRankUpdate {
 public:
  SymmetricRankUpdate();
  ~SymmetricRankUpdate();
  SymmetricRankUpdate(const SymmetricRankUpdate&) = delete;
  SymmetricRankUpdate& operator=(const SymmetricRankUpdate&) = delete;
  SymmetricRankUpdate(SymmetricRankUpdate&&) noexcept;
  SymmetricRankUpdate& operator=(SymmetricRankUpdate&&) noexcept;

  // Throws std::invalid_argument unless lower is size x size with size = factor.cols().
  // interrupt_requested, if given, is polled before each of the kernel's
  // depth blocks (its own loop, so the sum is the same bit for bit; ~0.03 s
  // each at n = 784): false when it said stop, lower then partial.
  bool Apply(const Eigen::Ref<const Eigen::MatrixXd>& factor, Eigen::Ref<Eigen::MatrixXd> lower,
             const InterruptPoll& interrupt_requested = {});

 private:
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;
};

}  // namespace platebif

#endif  // PLATEBIF_CORE_LINALG_SYMMETRIC_RANK_UPDATE_H_
