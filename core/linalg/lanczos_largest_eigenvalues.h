#ifndef PLATEBIF_CORE_LINALG_LANCZOS_LARGEST_EIGENVALUES_H_
#define PLATEBIF_CORE_LINALG_LANCZOS_LARGEST_EIGENVALUES_H_

#include <limits>
#include <string>

#include <Eigen/Dense>

#include "core/run_status.h"

namespace platebif {

// The `count` largest eigenvalues of a small dense symmetric matrix A by the
// Lanczos process with full reorthogonalization (Golub & Van Loan, 4th ed.,
// 10.1 and 10.3; Parlett, The Symmetric Eigenvalue Problem, ch. 13),
// certified by Sylvester inertia.
//
// Meant for the reduced reversed frequency pencil C = L^{-1} M L^{-T}
// (core/linalg/generalized_eigen.h), whose wanted eigenvalues are its few largest and
// whose spectrum decays fast (sigma_j = 1 / (mu_j + s), mu_j growing like
// j^4 for a plate): a dozen Lanczos steps resolve five of them, where the full
// spectrum costs a Householder tridiagonalization and a QL iteration over all
// n (18 of the 28 us of a 32 x 32 frequency solve; bench/RESULTS.md).
//
// Stopping: for each wanted Ritz value theta_i the Lanczos residual
// r_i = beta_m |s_mi| (s_mi the last entry of the Ritz vector's coordinates,
// by inverse iteration on the tridiagonal T_m) bounds its distance to an
// eigenvalue, and Kato-Temple, |lambda_i - theta_i| <= r_i^2 / gap_i, gives
// the error; converged when every error is below `tolerance` times the largest
// Ritz value (the absolute accuracy of a dense solve is a few eps times it).
//
// Certification: with tau halfway between the count-th and the next Ritz
// value, the inertia of A - tau I (one Bunch-Kaufman factorization) must count
// exactly `count` eigenvalues above tau; then no eigenvalue was missed (a
// start vector deficient in some eigenvector, an exactly repeated eigenvalue,
// which one start vector cannot resolve) and gap_count >= theta_count - tau is
// a rigorous gap for the last one.
//
// success = false (the caller then computes the whole spectrum) when the
// process cannot certify: count outside [1, n - 1], non-finite entries, no
// convergence before the Krylov space is exhausted, or the inertia
// disagreeing. Only the lower triangle of A is read.
//
// Kept rather than Spectra's SymEigsSolver (bench/library_comparison.cc,
// BM_LargestFive: the five largest of the strip's reduced pencil, Spectra 1.0.1
// with ncv = 11, tol 1e-13, agreeing to 1e-13 relative; bench/RESULTS.md,
// "Hand-written kernels against the libraries"): Spectra takes 1.2-2.2x the
// time at n = 16..64, where this is the per-point frequency solve of a trace;
// it is faster from n = 96 (1.3x there, 3.0x at 200) but certifies nothing,
// and with the inertia check above added (BM_Inertia: 19 us at n = 96) it is
// still 1.25x slower at n = 96 and 1.05-1.24x faster at n = 128..200. From
// n = 48 on a trace's frequencies come from core/linalg/lowest_eigenpairs.h and this
// serves only as its fallback: not worth a dependency of core/ on Spectra.
struct LargestEigenvalues {
  bool success = false;
  // kCompleted with success, kInterrupted when interrupt_requested stopped it, kFailed otherwise.
  RunStatus status = RunStatus::kFailed;
  std::string message = "not run";
  Eigen::VectorXd eigenvalues;  // the count largest, ascending
  int steps = 0;                // Lanczos steps taken
};

// `start`: the Lanczos start vector; empty (the default) selects a fixed
// generic one (Weyl's sequence), which is what callers want; tests pass
// deficient ones to exercise the certification. interrupt_requested is
// polled before every Lanczos step and the certifying factorization: when it
// says stop, success = false with status RunStatus::kInterrupted.
LargestEigenvalues ComputeLargestEigenvalues(const Eigen::Ref<const Eigen::MatrixXd>& symmetric, int count,
                                             double tolerance = 4.0 * std::numeric_limits<double>::epsilon(),
                                             const Eigen::VectorXd& start = Eigen::VectorXd(),
                                             const InterruptPoll& interrupt_requested = {});

}  // namespace platebif

#endif  // PLATEBIF_CORE_LINALG_LANCZOS_LARGEST_EIGENVALUES_H_
