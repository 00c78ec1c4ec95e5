#ifndef PLATEBIF_CORE_LINALG_LOWEST_EIGENPAIRS_H_
#define PLATEBIF_CORE_LINALG_LOWEST_EIGENPAIRS_H_

#include <string>

#include <Eigen/Dense>

#include "core/linalg/bunch_kaufman.h"
#include "core/run_status.h"

namespace platebif {

// The lowest eigenvalues of K v = mu M v (K symmetric, possibly indefinite; M
// symmetric positive definite) by warm-started block shift-invert subspace
// iteration with Rayleigh-Ritz (Bathe & Wilson's subspace iteration; Parlett,
// The Symmetric Eigenvalue Problem, ch. 14), certified by Sylvester inertia.
//
// Cost: one Bunch-Kaufman factorization K = P^T L D L^T P (n^3 / 3), which
// also gives the exact count of negative mu (Sylvester: the pencil has the
// inertia of K), a few block iterations of O(b n^2) (b = count + guard
// vectors), and a second factorization at a shift tau between the wanted and
// the next Ritz value whose inertia certifies that no eigenvalue below tau
// was missed. A dense generalized eigensolve costs ~10 n^3.
//
// Each iteration W = K^{-1} M X, then Rayleigh-Ritz with A = W^T K W =
// W^T M X (K W = M X: no product with K, and the form is that of the
// reversed pencil, accurate for the lowest |mu|) and B = W^T M W. The
// iteration converges to the b eigenvalues of smallest |mu|; mode j at the
// rate |mu_j| / |mu_{b+1}| per iteration, squared for the Ritz value.
//
// success = false (and the caller should use the dense solver) when the
// method cannot certify its result: K singular in floating point, a
// negative mu outside the block (a count mismatch), no convergence within
// max_iterations, or the inertia at tau disagreeing with the Ritz values.
struct LowestEigenpairsOptions {
  // Block columns beyond the wanted ones, >= 1. 5 measured fastest on the
  // plate (n = 72: 4 iterations against 6-7 with 3; bench/RESULTS.md).
  int guard_vectors = 5;
  // Converged when every wanted Ritz value changes by at most
  // tolerance * max_j |theta_j| (j over the wanted ones) in one iteration.
  // The change overestimates the remaining error by 1 / r^2 - 1 at the
  // convergence rate r, so the values are good to about this, relative to the
  // largest wanted one: 1e-12 relative for values of comparable size.
  double tolerance = 1e-13;
  int max_iterations = 30;  // >= 2
  // Below this n the dense solve is as fast or faster (measured: 3x faster at
  // n = 16, equal at n = 32, 1.5-3x slower at n = 72), so success = false.
  int min_size = 48;
  // Polled before every iteration (~0.01 s each at n = 784) and the
  // certifying factorization: when it says stop, success = false with status
  // RunStatus::kInterrupted. Empty: never.
  InterruptPoll interrupt_requested;
};

struct LowestEigenpairs {
  bool success = false;
  // kCompleted with success, kInterrupted when the options' poll stopped it, kFailed otherwise.
  RunStatus status = RunStatus::kFailed;
  std::string message = "not run";
  int negative_count = 0;       // exact: negative pivots of K's factorization
  Eigen::VectorXd eigenvalues;  // the lowest max(count, negative_count + 2) (at most n), ascending
  Eigen::MatrixXd basis;        // n x b Ritz vectors, M-orthonormal, ascending: the next call's start
  int iterations = 0;
};

// The n x n matrices ComputeLowestEigenpairs makes at each call: the
// factorization of K (when the caller has none) and the shifted matrix
// K - tau M with its factorization, which certify the result. A caller that
// solves one size again and again (a branch's points, a CSV's rows) keeps one
// and hands it in: the memory is reused instead of being allocated and, with
// the C library's default heap settings, page-faulted in anew on every call
// (bench/RESULTS.md, "Heap settings"). The numbers are the same either way.
// The subspace iteration's shift-invert solves keep their triangular solves'
// packing buffers here (core/linalg/triangular_solve_buffers.h).
struct LowestEigenpairsWorkspace {
  BunchKaufman factorization;
  Eigen::MatrixXd shifted;
  BunchKaufman at_shift;
  TriangularSolveBuffers solve_buffers;
};

// `start` may be empty (0 columns) or an n x b basis from the previous call
// (any other shape is ignored). count >= 1. Needs n >= min_size and
// 2 b <= n (else success = false: the dense solve is then cheaper anyway).
// `factored`, if not null, is the Bunch-Kaufman factorization of `stiffness`
// (Use::kInertiaAndSolves), made by the caller anyway: it replaces the first
// factorization. `workspace`, if not null, holds the call's n x n scratch
// (the result's own vectors and values are returned as before).
LowestEigenpairs ComputeLowestEigenpairs(const Eigen::Ref<const Eigen::MatrixXd>& stiffness,
                                         const Eigen::Ref<const Eigen::MatrixXd>& mass, int count,
                                         const Eigen::MatrixXd& start, const LowestEigenpairsOptions& options = {},
                                         const BunchKaufman* factored = nullptr,
                                         LowestEigenpairsWorkspace* workspace = nullptr);

}  // namespace platebif

#endif  // PLATEBIF_CORE_LINALG_LOWEST_EIGENPAIRS_H_
