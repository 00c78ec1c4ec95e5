#ifndef PLATEBIF_CONTINUATION_PSEUDO_ARCLENGTH_H_
#define PLATEBIF_CONTINUATION_PSEUDO_ARCLENGTH_H_

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "continuation/arclength_corrector.h"
#include "continuation/branch.h"
#include "continuation/parameterized_system.h"
#include "continuation/stability_monitor.h"
#include "core/newton/kinsol_newton.h"
#include "core/run_status.h"
#include "io/value_rule.h"

namespace platebif {

// What a progress observer sees after every accepted or rejected step.
struct StepReport {
  bool accepted = false;
  int points = 0;          // accepted points so far in this direction
  double parameter = 0.0;  // lambda of the (tried) point
  double ds = 0.0;         // the step tried
  int iterations = 0;      // corrector iterations of the try
  double residual_norm = 0.0;
  int morse_index = 0;  // of an accepted point
  std::string note;     // why a step was rejected, empty otherwise
};

// Tangent-predictor / KINSOL-corrector pseudo-arclength continuation of one
// branch in one direction, with step control and monitoring of the Jacobian's
// negative eigenvalue count at every accepted point.
class PseudoArclength {
 public:
  struct Options {
    static constexpr double kInfinity = std::numeric_limits<double>::infinity();
    // Steps ds in the arclength of y = (x, lambda), ||dy||_2.
    double ds_initial = 0.1;  // first step; ds_min <= ds_initial <= ds_max
    double ds_min = 1e-8;     // > 0; a step that fails at ds_min ends the branch
    double ds_max = 1.0;      // >= ds_initial
    // ds *= step_growth after a step with <= easy_iterations corrector
    // iterations, ds /= step_growth after one with >= hard_iterations. > 1.
    double step_growth = 1.5;
    int easy_iterations = 3;  // >= 0
    int hard_iterations = 6;  // > easy_iterations
    // Largest angle between successive unit tangents [rad]; a larger one halves
    // the step (curvature control). In (0, pi/2].
    double max_tangent_angle = 0.3;
    int max_points = 5000;  // accepted points per traced direction, >= 2
    // Steps tried per traced direction, accepted and rejected together, >=
    // max_points: a hard bound on the work of one Trace whatever the step
    // control does (each rejection halves ds, so ~27 rejections separate
    // ds_max = 1 from ds_min = 1e-8; 20 per accepted point is generous).
    int max_steps = 100000;
    double max_state_norm = kInfinity;  // stop once ||x||_2 exceeds it, > 0
    double parameter_min = -kInfinity;  // the branch ends exactly on these bounds
    double parameter_max = kInfinity;   // parameter_min < parameter_max
    // Eigenvalues of (J, M) stored per point (the lowest ones; at least
    // morse + 2 are kept so events can be refined). 0: only the count, by
    // Bunch-Kaufman inertia (n^3/3 flops instead of an eigensolve).
    int eigenvalue_count = 5;  // >= 0
    // false: no stability monitoring at all (morse_index 0, no eigenvalues),
    // for extended systems whose Jacobian's spectrum means nothing.
    bool monitor_eigenvalues = true;
    KinsolNewton::Options newton;  // corrector (defaults: residual 1e-10, 10 iterations)
    // Called after every step (accepted or rejected); may be empty. Must not throw.
    std::function<void(const StepReport&)> on_step;
    // Polled before every step and inside each point's eigensolves (the
    // subspace iteration, the dense fallback's Lanczos; StabilityMonitor);
    // may be empty. When it returns true the trace ends at once with
    // BranchEnd::kInterrupted, keeping its accepted points (not the point
    // whose eigensolve it stopped): a user's Ctrl-C, the caller sets a flag
    // from its signal handler. Must be cheap and must not throw.
    std::function<bool()> interrupt_requested;
    bool InterruptRequested() const { return interrupt_requested && interrupt_requested(); }
    // Messages name the field, the value and the rule; *field (if not null)
    // the field alone ("ds_min", "newton.max_iterations").
    bool IsValid(std::string* error, std::string* field = nullptr) const;
    // The rules IsValid applies that the option layer states (io/value_rule.h).
    static constexpr ValueRule kDsMinRule = FiniteAbove(0.0);
    static constexpr ValueRule kDsMaxRule = AtLeastField("ds_min", true);
    static constexpr ValueRule kDsInitialRule = BetweenFields("ds_min", "ds_max");
    static constexpr ValueRule kMaxPointsRule = AtLeast(2);
    static constexpr ValueRule kMaxStepsRule = AtLeastField("max_points");
  };

  // What a stop condition decides after an accepted point: stop (with a
  // reason) or go on. A condition that recognizes a known special point names
  // it, so the caller learns what was reached from the Summary, not from state
  // kept inside the condition.
  struct StopDecision {
    std::string reason;      // empty: go on
    int special_point = -1;  // the special point reached, if the condition knows one
    int image = 0;           // which image of it (0 itself, k > 0 under the system's k-th symmetry)
    bool Stops() const { return !reason.empty(); }
  };

  // What one Trace call did (the Options/Summary convention of the other
  // layers, core/run_status.h); the points themselves go to Trace's output.
  struct Summary {
    using Status = RunStatus;
    // From `end`: kCompleted at a parameter bound, the state norm bound or a
    // connection; kIncomplete at max_points, max_steps or ds_min (the branch
    // ended early for a numerical reason); kInterrupted; kNotRun before Trace.
    Status status = Status::kNotRun;
    BranchEnd end = BranchEnd::kNotRun;  // how the branch ended, in detail
    std::string message = "not run";
    int points = 0;  // accepted points, the start included
    // Indices i >= 1 of the traced points with a Morse index other than at i - 1.
    std::vector<int> events;
    int rejected_steps = 0;
    int corrector_iterations = 0;
    double seconds = 0.0;
    StopDecision stop;  // for end kConnected: the stop condition's decision
    // One line: how the branch ended, points, rejections, iterations, message.
    std::string BriefReport() const;
  };
  static Summary::Status StatusOf(BranchEnd end);

  // Throws std::invalid_argument for invalid options.
  PseudoArclength(const ParameterizedSystem& system, const Options& options);

  // Solves F(x, lambda0) = 0 from x0 and orients the tangent towards
  // increasing (direction > 0) or decreasing lambda. False (with the reason)
  // if the corrector fails.
  bool MakeStartPoint(const Eigen::VectorXd& x0, double lambda0, double direction, BranchPoint* start,
                      std::string* message);

  // Ends a branch (BranchEnd::kConnected) after `current` when it decides so.
  using StopCondition = std::function<StopDecision(const BranchPoint& previous, const BranchPoint& current)>;

  // Continues from a corrected start point along its tangent until an end
  // condition, into *points (replaced; the start is copied as (*points)[0]).
  // Each step is Predict,
  // Correct, Linearize (tangent), the stability monitor, then Accept and
  // AdaptStep, or a rejection that shortens the step.
  Summary Trace(const BranchPoint& start, std::vector<BranchPoint>* points, const StopCondition& stop = nullptr);

  // Fills morse_index, eigenvalues and residual_norm of a point at y,
  // evaluating J there (StabilityMonitor::Observe).
  void Analyze(const Eigen::VectorXd& y, BranchPoint* point);

  const Options& options() const { return options_; }

 private:
  struct TraceState;
  // What one tried step came to.
  enum class StepOutcome { kAccepted, kRejected, kEnded };
  // The corrected point of one step, before it is accepted.
  struct Correction {
    KinsolNewton::Summary summary;
    bool at_bound = false;  // clipped onto parameter_min or parameter_max
    double bound = 0.0;     // that bound, if at_bound
    std::string failure;    // why the step failed; empty if it did not
  };

  // An end that holds before the next step (interrupt, max_steps,
  // max_points, a parameter bound in the tangent's direction).
  bool EndsBeforeStep(int steps, TraceState* state) const;
  StepOutcome Step(const StopCondition& stop, TraceState* state);
  // y = y_current + ds t (the tangent predictor), anchored there.
  void Predict(const BranchPoint& current, double ds);
  // Newton on the bordered system from the prediction, clipped onto a
  // parameter bound it overshot.
  Correction Correct(const BranchPoint& current, TraceState* state);
  // Re-solves at lambda = bound from the chord's interpolant.
  bool CorrectOntoBound(const BranchPoint& current, double bound, Correction* correction, TraceState* state);
  // The candidate point from the workspace: y, its tangent, its linearization.
  BranchPoint MakePoint(const BranchPoint& current, const Correction& correction);
  // Residual norm (the corrector's last F when known) and stability.
  // may_stop as for StabilityMonitor::Observe.
  void Monitor(const Eigen::VectorXd& y, BranchPoint* point, bool may_stop = true);
  // Appends the point, records an event, applies the end conditions, then AdaptStep.
  StepOutcome Accept(BranchPoint point, const Correction& correction, const StopCondition& stop,
                     TraceState* state) const;
  // A failed step: ds halved; the branch ends below ds_min.
  StepOutcome Reject(const std::string& why, TraceState* state) const;
  // A corrected point refused by curvature or count control: a shorter step
  // (never below ds_min; it does not end the branch).
  StepOutcome Refine(double chord, double tried_lambda, int morse_index, const Correction& correction,
                     const std::string& why, TraceState* state) const;
  // ds from the corrector's iteration count.
  void AdaptStep(int iterations, double* ds) const;
  void ReportStep(const TraceState& state, bool accepted, double tried_lambda, int iterations, double residual,
                  int morse_index, const std::string& note) const;

  // Reused from step to step so that no step allocates its big vectors and
  // matrices afresh (the speed then does not depend on the allocator).
  struct Workspace {
    Eigen::VectorXd y_current;         // the last accepted point, stacked
    Eigen::VectorXd y;                 // the predicted, then corrected point
    Eigen::VectorXd anchor;            // the predictor, through which the constraint hyperplane passes
    Eigen::VectorXd tangent;           // the corrected point's unit tangent
    PointLinearization linearization;  // at the corrected point
  };

  const ParameterizedSystem& system_;
  Options options_;
  ArclengthCorrector corrector_;
  StabilityMonitor monitor_;
  Workspace workspace_;
};

// y = (x, lambda) of a point.
Eigen::VectorXd StackedState(const BranchPoint& point);

// One branch from the two directions traced from a common start: the backward
// points reversed (tangents flipped), then the forward ones; arclength and
// step recomputed along the joined branch.
std::vector<BranchPoint> JoinDirections(const std::vector<BranchPoint>& backward,
                                        const std::vector<BranchPoint>& forward);

// Recomputes arclength (cumulative chord length) and step of every point.
void RecomputeArclength(std::vector<BranchPoint>* points);

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_PSEUDO_ARCLENGTH_H_
