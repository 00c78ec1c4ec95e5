#ifndef PLATEBIF_STUDIES_BUCKLED_STATE_ESTIMATE_H_
#define PLATEBIF_STUDIES_BUCKLED_STATE_ESTIMATE_H_

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/run_status.h"
#include "settings/scene_file.h"
#include "studies/refinement_error.h"

namespace platebif {

// No buckled-state estimate from runs smaller than this nx: the higher
// frequencies about a buckled state are pre-asymptotic there (measured: the
// Legendre strip's runs 6 .. 12 underestimate the error of varpi_3^2 at
// 2 p_c by a factor 3.2 against nx = 40). A discretization needs nx >=
// kBuckledStateMinimumRun + 6 for its buckled states to be estimated.
inline constexpr int kBuckledStateMinimumRun = 8;

// The level below which two runs' values of a state along a branch count as
// equal: a buckled state is a Newton solution at a residual tolerance of
// 1e-10 of the balancing terms (PostBuckledSolver), so its values scatter
// above rounding (measured: the converged Legendre strip's buckled tip by
// 1e-13 relative between nx = 34 and 40, where the critical load scatters by
// 2e-15); the strip's higher frequencies along the trivial branch by up to
// 4e-13 (nx = 22 .. 28). No estimate of such a value is below twice this.
inline constexpr double kStateEstimateNoise = 1e-12;

// One buckled equilibrium of a traced diagram, as the trace found it on the
// scene's own discretization (setup.ritz): a state of a branch that leaves a
// pitchfork of the trivial branch.
struct BuckledStateTarget {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double critical_load = kNaN;  // lambda_c of the pitchfork the branch leaves, as located
  double load = kNaN;           // lambda of the state, above lambda_c
  double tip = kNaN;            // the trace's W(1, 1/2) / h there
  double state_norm = kNaN;     // ||q||_2 there (invariant under the plate's symmetries)
  Eigen::VectorXd varpi2;       // the trace's lowest varpi^2 there, ascending (what it reports)
};

// The discretization error of what the trace reports of one state: its tip
// deflection and its lowest frequencies (varpi^2 of K_T(q) phi = varpi^2 M
// phi, docs/model.md 3), each a RefinementError relative to its own value.
struct StateErrorEstimate {
  double load = std::numeric_limits<double>::quiet_NaN();
  RefinementError tip;
  std::vector<RefinementError> varpi2;  // parallel to BuckledStateTarget::varpi2
  // The largest relative estimate; +inf when a value is not certified.
  double WorstError() const;
  // "tip 3.1e-11, varpi^2 <= 2.0e-10" or "tip not certified (...)".
  std::string Describe() const;
};

// The family of the scene's own discretization (FamilyEndingAt: nx, ny 6, 4,
// 2, 0 smaller, in the scene's subspace), each run walked along the loads of
// `targets` (one branch, in its order, all from the pitchfork nearest
// targets' critical_load): PostBuckledSolver::Solve at the first load above
// that run's own critical load, PostBuckledSolver::Continue from there on;
// then EstimateRefinementError over the four runs for the tip and each
// varpi^2 of every target. One estimate per target.
//
// The finest run is the trace's own discretization, so it must reproduce
// the trace's state (|tip| and ||q|| to 1e-6 relative, and the varpi^2 to
// 1e-6 of the largest |varpi^2|): otherwise the family followed another
// equilibrium (a fold or a secondary bifurcation on the way) and that
// target is not certified, with the reason. A tip that is zero by the
// state's eta-antisymmetry is reported as such (certified, error 0). Not
// certified either: a basis too small for three smaller runs, runs below the
// family's asymptotic range, the paper basis, or a failed solve (the reason
// says which).
//
// A target below a smaller run's own critical load (the states nearest the
// pitchfork: that run has no buckled state at the load) is estimated at the
// same distance delta = lambda - lambda_c above each run's own pitchfork
// (lambda_run = lambda_c(run) + delta), by the same four-run rule, plus the
// propagated error of the critical load: |dQ/dlambda| e, e the four-run
// estimate of the runs' critical loads and dQ/dlambda the finest run's
// central difference at delta -+ delta / 8 (the tip ~ sqrt(delta), so that
// term is about tip e / (2 delta); the critical mode's varpi^2 ~ delta).
// Nearer the pitchfork than 2 e (nested families, whose critical loads are
// upper bounds) or 20 e (others), that first order does not bound the
// change: not certified.
//
// Every estimate within reach of rounding carries the rounding floor of the
// finest run's state (studies/state_rounding_floor.h): where its load shift
// e reaches kStateEstimateNoise delta, the finest run is also solved at
// delta -+ delta / 8 and |dQ/dlambda| e is added. Not certified: a state
// within 20 e of its pitchfork (rounding-dominated), or whose floor exceeds
// `tolerance` (no refinement reaches it there).
// interrupt_requested is polled before every solve: when it says stop, the
// targets not reached are not certified (reason kInterruptedMessage).
std::vector<StateErrorEstimate> EstimateBuckledBranch(const SceneSetup& setup,
                                                      const std::vector<BuckledStateTarget>& targets,
                                                      const InterruptPoll& interrupt_requested = {},
                                                      double tolerance = std::numeric_limits<double>::infinity());

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_BUCKLED_STATE_ESTIMATE_H_
