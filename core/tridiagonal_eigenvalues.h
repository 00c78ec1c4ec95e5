#ifndef PLATEBIF_CORE_TRIDIAGONAL_EIGENVALUES_H_
#define PLATEBIF_CORE_TRIDIAGONAL_EIGENVALUES_H_

#include <Eigen/Dense>

namespace platebif {

// All eigenvalues of the symmetric tridiagonal matrix with diagonal `diagonal`
// (n entries) and sub-diagonal `sub_diagonal` (n - 1), ascending, by the
// rational (square-root-free) QL iteration of Reinsch (EISPACK TQLRAT; Wilkinson
// & Reinsch, Handbook for Automatic Computation II, contribution II/6). It
// works on the squared off-diagonal, so one QL sweep costs three divisions per
// row instead of the plane rotation's hypot: measured 3-4x faster than
// Eigen's SelfAdjointEigenSolver::computeFromTridiagonal at n = 16-72, which
// was the largest single cost of the per-point frequencies of small systems.
// Accuracy: absolute errors of a few eps * max(|d_i| + |e_i|), as the QR
// iteration (the largest-magnitude eigenvalues are accurate to a few eps
// relative; the callers want exactly those).
// Returns false if some eigenvalue needed more than 30 iterations (never seen
// in practice); *eigenvalues is then unspecified. Non-finite input gives
// non-finite output or false.
//
// With 0 < largest_wanted < n, only the largest_wanted largest eigenvalues
// are returned (ascending). QL deflates from the top of the matrix, and on a
// matrix graded large-to-small down the diagonal (the reversed frequency
// pencil) the large eigenvalues come first: the iteration stops once the
// converged ones are certified to be the largest by a Sturm count on the
// original matrix (exactly as many eigenvalues above the smallest converged
// one, less a rounding margin), and otherwise goes on to the full spectrum.
bool ComputeTridiagonalEigenvalues(const Eigen::Ref<const Eigen::VectorXd>& diagonal,
                                   const Eigen::Ref<const Eigen::VectorXd>& sub_diagonal,
                                   Eigen::VectorXd* eigenvalues, int largest_wanted = 0);

}  // namespace platebif

#endif  // PLATEBIF_CORE_TRIDIAGONAL_EIGENVALUES_H_
