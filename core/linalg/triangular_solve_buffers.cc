#include "core/linalg/triangular_solve_buffers.h"

namespace platebif {

TriangularSolveBuffers::Blocking& TriangularSolveBuffers::For(Eigen::Index rows, Eigen::Index cols,
                                                              Eigen::Index depth) {
  if (!blocking_ || rows != rows_ || cols != cols_ || depth != depth_) {
    blocking_.reset();  // released before the new buffers are taken
    // (rows, cols, depth, one thread, no L3 blocking): SolveTriangular.h's.
    blocking_ = std::make_unique<Blocking>(rows, cols, depth, 1, false);
    blocking_->allocateAll();
    rows_ = rows;
    cols_ = cols;
    depth_ = depth;
  }
  return *blocking_;
}

}  // namespace platebif
