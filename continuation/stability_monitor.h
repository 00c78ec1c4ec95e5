#ifndef PLATEBIF_CONTINUATION_STABILITY_MONITOR_H_
#define PLATEBIF_CONTINUATION_STABILITY_MONITOR_H_

#include <limits>

#include <Eigen/Dense>

#include "continuation/arclength_corrector.h"
#include "continuation/branch.h"
#include "continuation/parameterized_system.h"
#include "core/linalg/generalized_eigen.h"
#include "core/linalg/lowest_eigenpairs.h"
#include "core/run_status.h"

namespace platebif {

// Reads a point's linearization and fills its stability information: the
// negative eigenvalue count of the pencil (J, M) (the Morse index for a
// symmetric J) and its lowest eigenvalues. It keeps the
// previous point's Ritz basis and lowest eigenvalue as warm starts: a cache
// only, results do not depend on it beyond rounding.
class StabilityMonitor {
 public:
  // eigenvalue_count: eigenvalues kept per point (at least morse + 2 when any;
  // 0: only the count, by Bunch-Kaufman inertia). enabled = false: morse_index
  // 0 and no eigenvalues (extended systems whose spectrum means nothing).
  // interrupt_requested is polled inside the eigensolves: when it said stop,
  // the point's eigenvalues are not computed (Interrupted()).
  StabilityMonitor(const ParameterizedSystem& system, int eigenvalue_count, bool enabled,
                   InterruptPoll interrupt_requested = {});

  // Fills point->morse_index and point->eigenvalues; may_stop = false: the
  // eigensolves run unpolled (a point that must exist, a branch's start). at_point.jacobian is J at
  // the point; its factorization is used if has_factorization. The lowest
  // eigenvalues come from ComputeLowestEigenpairs (core/linalg/lowest_eigenpairs.h),
  // warm-started from the previous observed point's Ritz basis, where it
  // certifies its result, and from the dense solve otherwise.
  void Observe(const PointLinearization& at_point, BranchPoint* point, bool may_stop = true);

  bool enabled() const { return enabled_; }
  // The last Observe was stopped by the poll: its point is not to be kept.
  bool Interrupted() const { return stopped_; }

 private:
  // The count alone: from the factorization if there is one, else by inertia.
  int MorseIndex(const PointLinearization& at_point, bool factored) const;
  // Symmetric J with a mass matrix: Ritz values, else the dense pencil. False
  // if neither succeeded.
  bool ObserveSymmetricPencil(const PointLinearization& at_point, bool factored, BranchPoint* point);
  // Any J: the full spectrum (the last resort).
  void ObserveFullSpectrum(const PointLinearization& at_point, bool factored, BranchPoint* point) const;

  const ParameterizedSystem& system_;
  int eigenvalue_count_;
  bool enabled_;
  InterruptPoll interrupt_requested_;
  // Polled by the current Observe (empty with may_stop = false).
  InterruptPoll current_poll_;
  bool stopped_ = false;
  // Ritz basis of the last point observed by the iterative eigensolver (empty
  // after a dense solve).
  Eigen::MatrixXd warm_basis_;
  // Lowest eigenvalue of the last dense solve: its shift hint.
  double previous_lowest_ = std::numeric_limits<double>::quiet_NaN();
  // The eigensolvers' n x n scratch, reused from point to point (the same
  // numbers; no fresh blocks per point: bench/RESULTS.md, "Heap settings").
  LowestEigenpairsWorkspace lowest_workspace_;
  GeneralizedEigenWorkspace dense_workspace_;
};

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_STABILITY_MONITOR_H_
