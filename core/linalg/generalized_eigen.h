#ifndef PLATEBIF_CORE_LINALG_GENERALIZED_EIGEN_H_
#define PLATEBIF_CORE_LINALG_GENERALIZED_EIGEN_H_

#include <limits>
#include <memory>
#include <string>

#include <Eigen/Dense>

#include "core/linalg/matrix_arena.h"
#include "core/linalg/triangular_solve_buffers.h"
#include "core/run_status.h"

namespace platebif {

// Result of a dense symmetric (generalized) eigenproblem. A failure (a mass
// matrix that is not positive definite, non-finite input, no convergence of
// the QR iteration) is reported here, not thrown: it is a numerical outcome.
struct SymmetricEigenResult {
  // Ascending.
  Eigen::VectorXd eigenvalues;
  // Column j belongs to eigenvalues(j). Empty (0 x 0) when vectors were not
  // requested or on failure. Each column's sign is fixed so that its entry of
  // largest magnitude is positive, so repeated solves agree.
  Eigen::MatrixXd eigenvectors;
  bool success = false;
  // kCompleted with success, kInterrupted when an InterruptPoll stopped the
  // solve, kFailed otherwise.
  RunStatus status = RunStatus::kFailed;
  // Names the problem on failure; "ok" on success.
  std::string message;
};

// The n x n scratch of one SolveGeneralizedSymmetric or
// SolveBucklingEigenproblem call: the Cholesky factors (made in place), the
// shifted matrix, the reduced matrix (tridiagonalized in place, and with
// vectors turned into them in place) and the tridiagonal's vectors. A caller
// that solves pencils again and again (a branch's points, the loads of a state
// estimate, the growing runs of a mode estimate) keeps one and hands it in:
// each block is kept at the largest size asked (core/linalg/matrix_arena.h),
// so its memory is reused instead of being allocated and, with the C
// library's default heap settings, page-faulted in anew on every call
// (bench/RESULTS.md, "Heap settings"). The numbers are the same either way.
// One call at a time per workspace; not copyable (it owns Eigen's packing
// buffers of the reduction's triangular solves).
struct GeneralizedEigenWorkspace {
  MatrixArena matrices;  // the n x n blocks, one slot each (generalized_eigen.cc)
  // The caller's own n x n blocks, kept with the solver's (e.g. the pencil's
  // K it forms before the solve); never touched by the solves.
  MatrixArena caller;
  Eigen::VectorXd sub_diagonal, householder;  // the tridiagonalization's, n - 1
  // The packing buffers of the reduction's and the back substitution's
  // triangular solves (n x n), kept while n stays.
  TriangularSolveBuffers solve_buffers;
};

// K v = mu M v with K symmetric and M symmetric positive definite.
// Accuracy for the lowest modes: the textbook reduction L^{-1} K L^{-T} with
// M = L L^T has absolute eigenvalue errors ~ eps mu_max, which for a Ritz
// mass matrix (cond(M) grows like nx^7.6, measured: 8.8e6 at 12, 1.4e12 at 60)
// costs the lowest frequencies digits. So the
// reversed pencil M v = sigma (K + s M) v, sigma = 1 / (mu + s), is solved
// instead, with s = 0 when K is positive definite and otherwise the smallest
// of s = 3 |mu_min|, 12 |mu_min|, ... (4x per try, each try one Cholesky
// factorization) for which K + s M is positive definite, mu_min taken from
// lowest_estimate (e.g. mu_min at a nearby point) when it is given and
// negative, else from the plain reduction (one extra eigensolve): the reversed
// pencil's absolute error in mu is about eps (|mu| + s), so a small s keeps the
// digits of a small mu_min. The lowest mu are
// the largest sigma, accurate to a few eps relative. Higher modes lose
// relative accuracy instead, about eps mu_k / |mu_min + s| (measured: 1.5e-12
// in mu_3 of the n = 128 strip at p = 7.8, where mu_1 = 0.06): near a critical
// load the upper stored frequencies of a dense per-point solve keep fewer
// digits than the lowest. The per-point iteration used from n = 48
// (core/linalg/lowest_eigenpairs.h) has no such loss (3e-14 there).
// Eigenvectors are M-orthonormal: V^T M V = I, V^T K V = diag(mu).
// Only the lower triangles of K and M are read.
// If M is not positive definite in floating point, success = false and the
// message says so.
// lowest_count > 0 (eigenvalues only) asks for the lowest lowest_count alone:
// on the reversed pencil they are then computed by certified Lanczos
// (core/linalg/lanczos_largest_eigenvalues.h) where that pays (n >= 4 lowest_count
// + 4), and `eigenvalues` may hold just those; otherwise, and whenever
// Lanczos cannot certify them, all n, as with 0.
// interrupt_requested is polled between the factorizations, the reduction
// and the QR iteration (each of which runs whole): when it says stop,
// success = false with status RunStatus::kInterrupted.
// `workspace`, if not null, holds the call's scratch (see above).
// Throws std::invalid_argument if the matrices are not square of equal size.
SymmetricEigenResult SolveGeneralizedSymmetric(const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                                               const Eigen::Ref<const Eigen::MatrixXd>& mass, bool compute_vectors,
                                               double lowest_estimate = std::numeric_limits<double>::quiet_NaN(),
                                               int lowest_count = 0, const InterruptPoll& interrupt_requested = {},
                                               GeneralizedEigenWorkspace* workspace = nullptr);

// A lower bound of the condition number of the diagonally scaled matrix
// S = D^-1/2 M D^-1/2, D = diag(M), of a symmetric positive definite M: the
// ratio of the largest to the smallest Cholesky pivot of S, L_ii^2 / M_ii
// (every pivot lies in [lambda_min(S), lambda_max(S)]). Scaled, because a
// basis of functions of very different sizes (graded splines) has a huge
// cond(M) that costs nothing (Demmel and Veselic, SIAM J. Matrix Anal. Appl.
// 13, 1992: Cholesky's accuracy is governed by cond(S)); a large cond(S) means
// nearly dependent functions. +infinity if the Cholesky factorization fails
// (not positive definite in floating point). Cost: one Cholesky factorization
// (n^3 / 3 flops). Only the lower triangle is read.
double MassConditionLowerBound(const Eigen::Ref<const Eigen::MatrixXd>& mass);
// The same, with the factorization made in `workspace`'s storage (the
// workspace's factor is overwritten; not null).
double MassConditionLowerBound(const Eigen::Ref<const Eigen::MatrixXd>& mass, GeneralizedEigenWorkspace* workspace);

// Linear buckling (A + lambda B) v = 0 with A symmetric positive definite (the
// stiffness at the reference state) and B symmetric, possibly indefinite (the
// load-geometric matrix per unit load). Solved as B v = mu A v, which needs
// only A to be definite; then lambda = -1 / mu. Eigenvalues with
// |mu| <= 1e-13 * max_j |mu_j| belong to lambda = infinity (directions the
// load does not destabilize) and are dropped, so the result may have fewer
// than n entries (none if B = 0).
// Returns the finite lambdas ascending (negative ones are buckling under the
// reversed load) with eigenvectors normalized v^T A v = 1.
// A not positive definite -> success = false. Only lower triangles are read.
// interrupt_requested and workspace as for SolveGeneralizedSymmetric.
// Throws std::invalid_argument if the matrices are not square of equal size.
SymmetricEigenResult SolveBucklingEigenproblem(const Eigen::Ref<const Eigen::MatrixXd>& positive_definite,
                                               const Eigen::Ref<const Eigen::MatrixXd>& load_matrix,
                                               bool compute_vectors, const InterruptPoll& interrupt_requested = {},
                                               GeneralizedEigenWorkspace* workspace = nullptr);

}  // namespace platebif

#endif  // PLATEBIF_CORE_LINALG_GENERALIZED_EIGEN_H_
