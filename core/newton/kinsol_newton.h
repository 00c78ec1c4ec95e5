#ifndef PLATEBIF_CORE_NEWTON_KINSOL_NEWTON_H_
#define PLATEBIF_CORE_NEWTON_KINSOL_NEWTON_H_

#include <limits>
#include <memory>
#include <string>

#include <Eigen/Dense>

#include "core/newton/nonlinear_system.h"
#include "core/run_status.h"
#include "io/value_rule.h"

namespace platebif {

// Exact Newton's method for F(y) = 0 by SUNDIALS KINSOL 6.4 with a dense
// direct linear solver (Eigen's blocked partial-pivoting LU behind the
// SUNLinearSolver interface) and the system's own Jacobian, re-evaluated and
// re-factored at every iteration (KINSetMaxSetupCalls = 1), so the iteration
// count is that of textbook Newton and converges quadratically near a regular
// root. Unknowns and residuals are not scaled (uscale = fscale = 1): scale
// the system itself so that one tolerance fits all of its rows.
//
// Every SUNDIALS handle (context, vectors, matrix, linear solver, KINSOL
// memory) is created once in the constructor and reused by every Solve; the
// SUNDIALS API lives in kinsol_newton.cc only (it changed in SUNDIALS 7).
//
// Outcomes of the iteration are reported in the Summary, never thrown; an
// exception thrown by the system propagates out of Solve unchanged (it is
// caught inside KINSOL's callbacks and rethrown after KINSOL returns).
// Not thread-safe: one Solve at a time per object.
class KinsolNewton {
 public:
  struct Options {
    // Converged when ||F(y)||_inf <= residual_tolerance, in the units of F
    // (KINSOL fnormtol). Range: > 0, finite.
    double residual_tolerance = 1e-10;
    // Stall when a step is relatively tiny,
    // max_i |dy_i| / (1 + |y_i|) <= step_tolerance (KINSOL scsteptol).
    // Range: > 0, finite.
    double step_tolerance = 1e-15;
    // Newton iterations (Jacobian evaluations and linear solves) allowed.
    // Range: >= 1.
    int max_iterations = 10;
    // false: full Newton steps (KIN_NONE). true: backtracking line search on
    // 0.5 ||F||_2^2 with the alpha = 1e-4 / beta = 0.9 conditions of Dennis &
    // Schnabel (KIN_LINESEARCH), which globalizes Newton away from the root.
    bool line_search = false;
    // Bound on the Euclidean length ||dy||_2 of one step; a longer Newton
    // step is shortened to it, and five consecutive steps of this length stop
    // the solve as diverging. 0 selects KINSOL's default
    // max(1000 ||y0||_2, 1), which caps every step at length 1 when the
    // initial guess is y0 = 0: set it when starting from zero far from the
    // root. Range: >= 0, finite.
    double max_newton_step = 0.0;
    // Polled at every residual and Jacobian evaluation inside KINSOL (one
    // Newton step of an n = 784 basis takes seconds): when it says stop, the
    // callback returns KINSOL's unrecoverable code and Solve ends with
    // kInterrupted. Empty: never.
    InterruptPoll interrupt_requested;

    // True if every field is in range; otherwise false and, if error is not
    // null, *error names the first offending field, its value and the rule,
    // e.g. "KinsolNewton::Options::residual_tolerance = 0. Violated:
    // residual_tolerance > 0". If `field` is not null, *field is that field's
    // name ("residual_tolerance"), so a caller's message can name its own option.
    bool IsValid(std::string* error, std::string* field = nullptr) const;
    // The rules IsValid applies that the option layer states (io/value_rule.h).
    static constexpr ValueRule kToleranceRule = FiniteAbove(0.0);  // residual_tolerance, step_tolerance
    static constexpr ValueRule kMaxIterationsRule = AtLeast(1);
  };

  struct Summary {
    enum class Status {
      kNotRun,
      // ||F(y)||_inf <= residual_tolerance, checked by the wrapper itself.
      kConverged,
      // max_iterations Newton iterations without convergence.
      kMaxIterations,
      // The line search found no acceptable step (KIN_LINESEARCH_NONCONV,
      // KIN_LINESEARCH_BCFAIL).
      kLineSearchFailed,
      // KINSOL stopped on a step below step_tolerance while the residual is
      // still above residual_tolerance (KIN_STEP_LT_STPTOL is not success).
      kStalled,
      // The Jacobian could not be factored (singular) or solved with.
      kLinearSolverFailed,
      // The residual or Jacobian had non-finite entries.
      kCallbackFailed,
      // Anything else, e.g. five consecutive steps of length max_newton_step
      // (diverging, KIN_MXNEWT_5X_EXCEEDED).
      kFailed,
      // Options::interrupt_requested said stop inside the iteration: not a
      // failure of Newton's method (message kInterruptedMessage).
      kInterrupted,
    };

    Status status = Status::kNotRun;
    // What happened, including KINSOL's return flag name and its own message.
    std::string message = "not run";
    // Newton iterations KINSOL took (0 if the initial guess already solves).
    int iterations = 0;
    // Every call of system.Residual made by Solve. The wrapper checks the
    // initial guess and the returned y itself; KINSOL's evaluations at a
    // point already evaluated (its first, at the initial guess, and usually
    // the wrapper's final check) reuse that residual and are not calls.
    int residual_evaluations = 0;
    // Calls of system.Jacobian.
    int jacobian_evaluations = 0;
    // ||F(y)||_inf at the returned y, evaluated by the wrapper; NaN if not
    // finite or not run.
    double residual_norm = std::numeric_limits<double>::quiet_NaN();
    // F(y) at the returned y, the evaluation behind residual_norm (empty if
    // not run): a caller that needs the residual of the solution has it.
    Eigen::VectorXd residual;

    // Only a converged solve is usable.
    bool IsUsable() const { return status == Status::kConverged; }
    // One line: status, iterations, residual norm.
    std::string BriefReport() const;
    // Several lines: every field and the message.
    std::string FullReport() const;
  };

  // "converged", "max_iterations", ... (snake_case, stable: used in output).
  static std::string ToString(Summary::Status status);
  // Inverse of ToString; false (and *status untouched) for an unknown name.
  static bool FromString(const std::string& name, Summary::Status* status);

  // Builds all SUNDIALS objects for systems of `size` unknowns. Throws
  // std::invalid_argument if size < 1 or the options are invalid (with the
  // IsValid message), std::runtime_error if SUNDIALS cannot be set up.
  KinsolNewton(int size, const Options& options);
  ~KinsolNewton();

  KinsolNewton(const KinsolNewton&) = delete;
  KinsolNewton& operator=(const KinsolNewton&) = delete;
  // A moved-from object may only be destroyed or assigned to.
  KinsolNewton(KinsolNewton&&) noexcept;
  KinsolNewton& operator=(KinsolNewton&&) noexcept;

  int Size() const;
  const Options& options() const;

  // Solves system(y) = 0. *y is the initial guess on entry and the last
  // iterate on return, whatever the status (on an exception: unspecified).
  // If the initial guess already satisfies the tolerance, returns kConverged
  // with 0 iterations without calling KINSOL. Throws std::invalid_argument if
  // y is null or system.Size() or y->size() differs from Size(), and
  // std::logic_error on a moved-from object.
  Summary Solve(const NonlinearSystem& system, Eigen::VectorXd* y);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace platebif

#endif  // PLATEBIF_CORE_NEWTON_KINSOL_NEWTON_H_
