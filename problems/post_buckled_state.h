#ifndef PLATEBIF_PROBLEMS_POST_BUCKLED_STATE_H_
#define PLATEBIF_PROBLEMS_POST_BUCKLED_STATE_H_

#include <limits>
#include <string>

#include <Eigen/Dense>

#include "core/newton/kinsol_newton.h"
#include "core/run_status.h"
#include "problems/plate_model.h"

namespace platebif {

// The buckled equilibrium of one pitchfork of the trivial branch (the first,
// or the one whose critical load is nearest Options::near_critical_load) at
// one load above it, by the engine's corrector (ArclengthCorrector at fixed
// lambda, exact Newton by KINSOL) started from Koiter's normal-form
// predictor, without tracing the whole diagram:
//
//   1. lambda_c, v: the first positive critical load and mode of
//      (K_b + lambda G) v = 0 (or the positive one nearest
//      near_critical_load), v scaled to ||v||_2 = 1 with tip W(1, 1/2) >= 0
//      (an eta-antisymmetric mode has tip 0: its largest coefficient > 0).
//   2. kappa = -D4 PiBar[v^4] / (6 v^T G v) = -6 Q[v] / G[v] (docs/model.md 3:
//      D4 PiBar[v^4] = 36 Q[v]), so lambda - lambda_c = kappa eps^2 along
//      q = eps v (Koiter; the paper's one-mode basis has kappa = 8 * 2592 / 91
//      = 227.87, i.e. Z^2 = (91/2592)(p/8 - 1) of docs/model.md 4). The plate
//      is odd in q, so the
//      quadratic term of the predictor vanishes. kappa <= 0 (a subcritical or
//      degenerate pitchfork) has no buckled state just above lambda_c: status
//      kSubcritical.
//   3. Load stepping in delta = lambda - lambda_c: delta_1 = min(delta_target,
//      lambda_c), delta_{k+1} = min(delta_target, growth delta_k), each solve
//      from q_k sqrt(delta_{k+1} / delta_k) (exact along the Koiter parabola
//      and along the large-load asymptote q ~ sqrt(lambda)); a failed solve is
//      retried with the step factor's square root, at most 8 times per step.
//      The residual tolerance of each solve is residual_tolerance *
//      max(1, ||lambda G q_pred||_inf): relative to the terms that balance at
//      large loads, where the residual grows like lambda^(3/2).
//   4. A converged state must point the predictor's way (q . q_pred > 0)
//      and keep at least a quarter of its norm (not the trivial state); its Morse
//      index (negative eigenvalues of K_T, Bunch-Kaufman inertia) is reported
//      unless Options::compute_morse_index is false.
class PostBuckledSolver {
 public:
  struct Options {
    // delta_{k+1} / delta_k at most, > 1.
    double growth = 4.0;
    // Load steps allowed (accepted and retried together), >= 1.
    int max_load_steps = 200;
    // Newton per solve: residual_tolerance is scaled as in step 3 above.
    KinsolNewton::Options newton;
    // NaN: the first positive critical load; otherwise the positive critical
    // load nearest this value (the pitchfork a traced branch leaves, located
    // on a finer discretization).
    double near_critical_load = std::numeric_limits<double>::quiet_NaN();
    // false: Summary::morse_index stays -1, saving one Hessian and one
    // Bunch-Kaufman factorization per state (a caller that solves the
    // frequencies of the state anyway reads the inertia from them).
    bool compute_morse_index = true;
    // Polled inside every assembly of K_T (the corrector's Jacobians, the
    // Morse index's; PlateModel::Hessian) and, unless newton has its own,
    // inside the corrector's iterations; may be empty. When it says stop the
    // solve ends with Summary::Status::kInterrupted.
    InterruptPoll interrupt_requested;
    bool IsValid(std::string* error) const;
  };

  struct Summary {
    enum class Status {
      kNotRun,
      kConverged,       // `state` is the buckled equilibrium at `load`
      kNoCriticalLoad,  // the pencil (K_b, G) has no positive eigenvalue (rest, stiffening rotation)
      kBelowCritical,   // the load is not above lambda_c: no buckled state of this pitchfork there
      kSubcritical,     // kappa <= 0
      kFailed,          // the corrector did not converge (message says where)
      kInterrupted,     // Options::interrupt_requested said stop
    };
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    Status status = Status::kNotRun;
    std::string message = "not run";
    double load = kNaN;           // the target lambda
    double critical_load = kNaN;  // lambda_c
    double kappa = kNaN;          // lambda - lambda_c = kappa eps^2, ||v||_2 = 1
    Eigen::VectorXd state;        // q at `load` (converged only)
    double tip = kNaN;            // W(1, 1/2) / h = tip functional . q, >= 0
    double predicted_tip = kNaN;  // the Koiter predictor's tip at `load`
    double residual_norm = kNaN;  // ||dPiBar/dq||_inf at the returned state
    int morse_index = -1;         // negative eigenvalues of K_T there (0: stable; -1: not computed)
    int load_steps = 0;           // solves that converged
    int rejected_steps = 0;       // solves retried with a smaller step
    int newton_iterations = 0;    // over all solves
    double seconds = 0.0;         // wall clock, the eigensolve included
    bool IsUsable() const { return status == Status::kConverged; }
    std::string BriefReport() const;
  };
  static std::string ToString(Summary::Status status);

  // Throws std::invalid_argument for invalid options.
  explicit PostBuckledSolver(const Options& options);

  // `load` finite. The model is not modified.
  Summary Solve(const PlateModel& model, double load) const;

  // The same branch at another `load` above its critical load, from a
  // converged `previous` state of it on the same model: one exact Newton
  // solve at fixed lambda from previous.state sqrt((load - lambda_c) /
  // (previous.load - lambda_c)) (the Koiter parabola's scaling), accepted
  // under step 4's test against previous.state; if that solve fails,
  // Solve(model, load) from the pitchfork (whose state must then also point
  // previous.state's way). Cheaper than Solve along a list of loads.
  Summary Continue(const PlateModel& model, const Summary& previous, double load) const;

 private:
  Options options_;
};

}  // namespace platebif

#endif  // PLATEBIF_PROBLEMS_POST_BUCKLED_STATE_H_
