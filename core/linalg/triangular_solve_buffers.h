#ifndef PLATEBIF_CORE_LINALG_TRIANGULAR_SOLVE_BUFFERS_H_
#define PLATEBIF_CORE_LINALG_TRIANGULAR_SOLVE_BUFFERS_H_

#include <memory>

#include <Eigen/Dense>

namespace platebif {

// The packing buffers of a triangular solve with a block of right-hand sides
// (Eigen 3.4's triangular_solve_matrix, Eigen/src/Core/products/
// TriangularSolverMatrix.h), kept between calls. Eigen's solveInPlace makes
// them afresh on every call, from malloc above 128 KiB (an n x 10 block at
// n of about 800, an n x n one at n of about 128), and with the C library's
// default heap settings those are fresh pages, faulted in on every call: the
// subspace iteration of a branch's stability monitor made 0.9 MB of them per
// step at n = 784 (bench/RESULTS.md, "Heap settings"). The blocking is the
// one Eigen's triangular_solver_selector (Eigen/src/Core/SolveTriangular.h)
// makes for the same shapes, so the same kernel runs with the same blocking
// sizes: the same numbers bit for bit. One solve at a time.
class TriangularSolveBuffers {
 public:
  using Blocking = Eigen::internal::gemm_blocking_space<Eigen::ColMajor, double, double, Eigen::Dynamic, Eigen::Dynamic,
                                                        Eigen::Dynamic, 4>;

  // The blocking of a solve with a depth x depth triangle and a rows x cols
  // column-major right-hand side, its buffers allocated; the same object
  // (and buffers) while the three stay.
  Blocking& For(Eigen::Index rows, Eigen::Index cols, Eigen::Index depth);

 private:
  std::unique_ptr<Blocking> blocking_;
  Eigen::Index rows_ = -1, cols_ = -1, depth_ = -1;
};

}  // namespace platebif

#endif  // PLATEBIF_CORE_LINALG_TRIANGULAR_SOLVE_BUFFERS_H_
