#include "continuation/pseudo_arclength.h"

#include "io/report_format.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace platebif {
namespace {

std::string Report(double value) { return FormatForReport(value, 12); }

}  // namespace

Eigen::VectorXd StackedState(const BranchPoint& point) {
  Eigen::VectorXd y(point.state.size() + 1);
  y << point.state, point.parameter;
  return y;
}

std::vector<BranchPoint> JoinDirections(const std::vector<BranchPoint>& backward,
                                        const std::vector<BranchPoint>& forward) {
  std::vector<BranchPoint> points(backward.rbegin(), backward.rend() - 1);
  for (BranchPoint& point : points) point.tangent = -point.tangent;
  points.insert(points.end(), forward.begin(), forward.end());
  RecomputeArclength(&points);
  return points;
}

void RecomputeArclength(std::vector<BranchPoint>* points) {
  double s = 0.0;
  for (size_t i = 0; i < points->size(); ++i) {
    if (i > 0) {
      const double chord = (StackedState((*points)[i]) - StackedState((*points)[i - 1])).norm();
      s += chord;
      (*points)[i].step = chord;
    }
    (*points)[i].arclength = s;
  }
}

std::string PseudoArclength::Summary::BriefReport() const {
  return ToString(end) + ": " + std::to_string(points) + " points, " + std::to_string(rejected_steps) +
         " rejected steps, " + std::to_string(corrector_iterations) + " corrector iterations: " + message;
}

bool PseudoArclength::Options::IsValid(std::string* error, std::string* field) const {
  auto fail = [&](const std::string& name, double value, const std::string& rule) {
    if (error) *error = "PseudoArclength::Options::" + name + " = " + Report(value) + ". Violated: " + rule;
    if (field) *field = name;
    return false;
  };
  if (!kDsMinRule.Holds(ds_min)) return fail("ds_min", ds_min, kDsMinRule.Statement("ds_min"));
  if (!kDsMaxRule.Holds(ds_max, ds_min)) return fail("ds_max", ds_max, kDsMaxRule.Statement("ds_max"));
  if (!kDsInitialRule.Holds(ds_initial, ds_min, ds_max)) {
    return fail("ds_initial", ds_initial, kDsInitialRule.Statement("ds_initial"));
  }
  if (!(step_growth > 1.0 && std::isfinite(step_growth))) return fail("step_growth", step_growth, "step_growth > 1");
  if (easy_iterations < 0) return fail("easy_iterations", easy_iterations, "easy_iterations >= 0");
  if (hard_iterations <= easy_iterations) {
    return fail("hard_iterations", hard_iterations, "hard_iterations > easy_iterations");
  }
  if (!(max_tangent_angle > 0.0 && max_tangent_angle <= M_PI / 2)) {
    return fail("max_tangent_angle", max_tangent_angle, "0 < max_tangent_angle <= pi/2");
  }
  if (!kMaxPointsRule.Holds(max_points)) return fail("max_points", max_points, kMaxPointsRule.Statement("max_points"));
  if (!kMaxStepsRule.Holds(max_steps, max_points)) {
    return fail("max_steps", max_steps, kMaxStepsRule.Statement("max_steps"));
  }
  if (!(max_state_norm > 0.0)) return fail("max_state_norm", max_state_norm, "max_state_norm > 0");
  if (!(parameter_min < parameter_max)) {
    return fail("parameter_max", parameter_max, "parameter_min < parameter_max");
  }
  if (eigenvalue_count < 0) return fail("eigenvalue_count", eigenvalue_count, "eigenvalue_count >= 0");
  if (newton.IsValid(error, field)) return true;
  if (field) *field = "newton." + *field;
  return false;
}

namespace {

// The corrector polls inside KINSOL's iterations too (one Newton step of a
// large basis takes seconds): its own poll if given, else the trace's.
KinsolNewton::Options CorrectorOptions(const PseudoArclength::Options& options) {
  KinsolNewton::Options newton = options.newton;
  if (!newton.interrupt_requested) newton.interrupt_requested = options.interrupt_requested;
  return newton;
}

}  // namespace

PseudoArclength::PseudoArclength(const ParameterizedSystem& system, const Options& options)
    : system_(system),
      options_(options),
      corrector_(system, CorrectorOptions(options)),
      monitor_(system, options.eigenvalue_count, options.monitor_eigenvalues, options.interrupt_requested) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
}

// The iterator state of one traced direction (BifurcationKit's separation of
// the problem, its options and the state of the run).
PseudoArclength::Summary::Status PseudoArclength::StatusOf(BranchEnd end) {
  switch (end) {
    case BranchEnd::kNotRun: return Summary::Status::kNotRun;
    case BranchEnd::kParameterBound:
    case BranchEnd::kStateNormBound:
    case BranchEnd::kConnected: return Summary::Status::kCompleted;
    case BranchEnd::kMaxPoints:
    case BranchEnd::kMaxSteps:
    case BranchEnd::kStepTooSmall: return Summary::Status::kIncomplete;
    case BranchEnd::kStartFailed: return Summary::Status::kFailed;
    case BranchEnd::kInterrupted: return Summary::Status::kInterrupted;
  }
  return Summary::Status::kFailed;
}

struct PseudoArclength::TraceState {
  Summary result;
  std::vector<BranchPoint>* points = nullptr;
  double ds = 0.0;
};

void PseudoArclength::Analyze(const Eigen::VectorXd& y, BranchPoint* point) {
  const int n = system_.Dimension();
  PointLinearization at_y;
  if (monitor_.enabled()) {
    at_y.jacobian.resize(n, n);
    system_.Jacobian(y.head(n), y(n), at_y.jacobian);
  }
  point->residual_norm = corrector_.ResidualNorm(y);
  // Points the diagram needs (a branch's start, end, origin): unpolled.
  monitor_.Observe(at_y, point, /*may_stop=*/false);
}

void PseudoArclength::Monitor(const Eigen::VectorXd& y, BranchPoint* point, bool may_stop) {
  const int n = system_.Dimension();
  const PointLinearization& at_y = workspace_.linearization;
  // The bordered residual's first n entries are F at y (the corrector's last evaluation).
  point->residual_norm =
      at_y.residual.size() >= n ? at_y.residual.head(n).cwiseAbs().maxCoeff() : corrector_.ResidualNorm(y);
  monitor_.Observe(at_y, point, may_stop);
}

bool PseudoArclength::MakeStartPoint(const Eigen::VectorXd& x0, double lambda0, double direction, BranchPoint* start,
                                     std::string* message) {
  const int n = system_.Dimension();
  if (x0.size() != n) throw std::invalid_argument("PseudoArclength::MakeStartPoint: x0 has the wrong size");
  Eigen::VectorXd y(n + 1);
  y << x0, lambda0;
  const KinsolNewton::Summary summary = corrector_.CorrectAtParameter(lambda0, &y);
  if (!summary.IsUsable()) {
    if (message) *message = "no solution at lambda = " + Report(lambda0) + " from the given start: " + summary.message;
    return false;
  }
  Eigen::VectorXd orientation = Eigen::VectorXd::Zero(n + 1);
  orientation(n) = direction >= 0.0 ? 1.0 : -1.0;
  Eigen::VectorXd tangent;
  if (!corrector_.Tangent(y, orientation, &tangent)) {
    if (message) *message = "the start point at lambda = " + Report(lambda0) + " is singular (no unique tangent)";
    return false;
  }
  start->state = y.head(n);
  start->parameter = y(n);
  start->tangent = tangent;
  start->arclength = 0.0;
  start->iterations = summary.iterations;
  start->step = 0.0;
  // J at the start, without its factorization; F from the corrector's final evaluation.
  PointLinearization& at_start = workspace_.linearization;
  at_start.has_factorization = false;
  at_start.residual = summary.residual;
  if (monitor_.enabled()) {
    at_start.jacobian.resize(n, n);
    system_.Jacobian(y.head(n), y(n), at_start.jacobian);
  }
  Monitor(y, start, /*may_stop=*/false);
  return true;
}

PseudoArclength::Summary PseudoArclength::Trace(const BranchPoint& start, std::vector<BranchPoint>* points,
                                                const StopCondition& stop) {
  const auto begin = std::chrono::steady_clock::now();
  TraceState state;
  state.points = points;
  points->assign(1, start);
  state.ds = options_.ds_initial;
  for (int steps = 0; !EndsBeforeStep(steps, &state); ++steps) {
    if (Step(stop, &state) == StepOutcome::kEnded) break;
  }
  Summary& summary = state.result;
  summary.points = static_cast<int>(points->size());
  summary.status = StatusOf(summary.end);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return std::move(summary);
}

bool PseudoArclength::EndsBeforeStep(int steps, TraceState* state) const {
  Summary& result = state->result;
  std::vector<BranchPoint>& points = *state->points;
  const BranchPoint& current = points.back();
  if (options_.InterruptRequested()) {
    result.end = BranchEnd::kInterrupted;
    result.message = "interrupted at lambda = " + Report(current.parameter);
  } else if (steps >= options_.max_steps) {
    result.end = BranchEnd::kMaxSteps;
    result.message = "reached max_steps = " + std::to_string(options_.max_steps) + " (" +
                     std::to_string(result.rejected_steps) + " rejected) at lambda = " + Report(current.parameter);
  } else if (static_cast<int>(points.size()) >= options_.max_points) {
    result.end = BranchEnd::kMaxPoints;
    result.message = "reached max_points = " + std::to_string(options_.max_points);
  } else {
    const double lambda = current.parameter;
    const double heading = current.tangent(system_.Dimension());
    if (!((lambda >= options_.parameter_max && heading > 0.0) || (lambda <= options_.parameter_min && heading < 0.0))) {
      return false;
    }
    result.end = BranchEnd::kParameterBound;
    result.message = "reached lambda = " + Report(lambda);
  }
  return true;
}

PseudoArclength::StepOutcome PseudoArclength::Step(const StopCondition& stop, TraceState* state) {
  const BranchPoint& current = state->points->back();
  Predict(current, state->ds);
  const Correction correction = Correct(current, state);
  if (correction.summary.status == KinsolNewton::Summary::Status::kInterrupted) {
    // Stopped inside the corrector: the accepted points stand, nothing was rejected.
    state->result.end = BranchEnd::kInterrupted;
    state->result.message = "interrupted in the corrector after lambda = " + Report(current.parameter);
    return StepOutcome::kEnded;
  }
  if (!correction.failure.empty()) return Reject(correction.failure, state);
  Workspace& work = workspace_;
  const Eigen::VectorXd& t = current.tangent;
  if (!corrector_.Linearize(work.y, t, &work.linearization, &work.tangent)) {
    return Reject("singular tangent system", state);
  }
  const int n = system_.Dimension();
  const double angle = std::acos(std::clamp(work.tangent.dot(t), -1.0, 1.0));
  const double chord = (work.y - work.y_current).norm();
  if (angle > options_.max_tangent_angle && state->ds > 2.0 * options_.ds_min) {
    return Refine(chord, work.y(n), current.morse_index, correction, "tangent turned by " + Report(angle) + " rad",
                  state);
  }
  BranchPoint point = MakePoint(current, correction);
  Monitor(work.y, &point);
  if (monitor_.Interrupted()) {
    // Stopped in the point's eigensolve: it is not kept.
    state->result.end = BranchEnd::kInterrupted;
    state->result.message = "interrupted in the stability analysis after lambda = " + Report(current.parameter);
    return StepOutcome::kEnded;
  }
  // Never step over two crossings at once: refine until one, or ds_min.
  if (std::abs(point.morse_index - current.morse_index) > 1 && chord > 2.0 * options_.ds_min) {
    return Refine(chord, work.y(n), point.morse_index, correction, "eigenvalue count jumped by more than one", state);
  }
  return Accept(std::move(point), correction, stop, state);
}

void PseudoArclength::Predict(const BranchPoint& current, double ds) {
  Workspace& work = workspace_;
  const int n = system_.Dimension();
  work.y_current.resize(n + 1);
  work.y_current << current.state, current.parameter;
  work.y = work.y_current + ds * current.tangent;
  work.anchor = work.y;
}

PseudoArclength::Correction PseudoArclength::Correct(const BranchPoint& current, TraceState* state) {
  Workspace& work = workspace_;
  const int n = system_.Dimension();
  Correction correction;
  correction.summary = corrector_.Correct(current.tangent, work.anchor, &work.y);
  state->result.corrector_iterations += correction.summary.iterations;
  if (!correction.summary.IsUsable()) {
    correction.failure = "corrector: " + correction.summary.message;
    return correction;
  }
  // A system that returns NaN or inf somewhere KINSOL's norms do not look
  // (a NaN that cancels, an overflowed parameter) must not become a point.
  if (!work.y.allFinite()) {
    correction.failure = "corrector returned a non-finite state or parameter";
    return correction;
  }
  const double lambda = work.y(n);
  const double bound = lambda > options_.parameter_max   ? options_.parameter_max
                       : lambda < options_.parameter_min ? options_.parameter_min
                                                         : lambda;
  if (bound != lambda) CorrectOntoBound(current, bound, &correction, state);
  return correction;
}

bool PseudoArclength::CorrectOntoBound(const BranchPoint& current, double bound, Correction* correction,
                                       TraceState* state) {
  Workspace& work = workspace_;
  const int n = system_.Dimension();
  // End exactly on the bound: lambda fixed, from the chord's interpolant.
  const double fraction = (bound - current.parameter) / (work.y(n) - current.parameter);
  Eigen::VectorXd y_bound = work.y_current + fraction * (work.y - work.y_current);
  KinsolNewton::Summary bound_summary = corrector_.CorrectAtParameter(bound, &y_bound);
  state->result.corrector_iterations += bound_summary.iterations;
  if (!bound_summary.IsUsable()) {
    if (bound_summary.status == KinsolNewton::Summary::Status::kInterrupted) correction->summary = bound_summary;
    correction->failure = "corrector at the parameter bound: " + bound_summary.message;
    return false;
  }
  work.y = y_bound;
  correction->summary = std::move(bound_summary);
  correction->at_bound = true;
  correction->bound = bound;
  return true;
}

BranchPoint PseudoArclength::MakePoint(const BranchPoint& current, const Correction& correction) {
  Workspace& work = workspace_;
  const int n = system_.Dimension();
  const double chord = (work.y - work.y_current).norm();
  BranchPoint point;
  point.state = work.y.head(n);
  point.parameter = work.y(n);
  point.tangent = work.tangent;
  point.iterations = correction.summary.iterations;
  point.step = chord;
  point.arclength = current.arclength + chord;
  work.linearization.residual = correction.summary.residual;
  return point;
}

PseudoArclength::StepOutcome PseudoArclength::Accept(BranchPoint point, const Correction& correction,
                                                     const StopCondition& stop, TraceState* state) const {
  Summary& result = state->result;
  std::vector<BranchPoint>& points = *state->points;
  points.push_back(std::move(point));
  const BranchPoint& accepted = points.back();
  ReportStep(*state, true, accepted.parameter, accepted.iterations, accepted.residual_norm, accepted.morse_index, "");
  const int index = static_cast<int>(points.size()) - 1;
  if (accepted.morse_index != points[index - 1].morse_index) result.events.push_back(index);
  if (stop) {
    StopDecision decision = stop(points[index - 1], accepted);
    if (decision.Stops()) {
      result.end = BranchEnd::kConnected;
      result.message = decision.reason;
      result.stop = std::move(decision);
      return StepOutcome::kEnded;
    }
  }
  if (correction.at_bound) {
    result.end = BranchEnd::kParameterBound;
    result.message = "reached lambda = " + Report(correction.bound);
    return StepOutcome::kEnded;
  }
  if (accepted.state.norm() > options_.max_state_norm) {
    result.end = BranchEnd::kStateNormBound;
    result.message =
        "||x|| = " + Report(accepted.state.norm()) + " exceeds max_state_norm = " + Report(options_.max_state_norm);
    return StepOutcome::kEnded;
  }
  AdaptStep(correction.summary.iterations, &state->ds);
  return StepOutcome::kAccepted;
}

PseudoArclength::StepOutcome PseudoArclength::Reject(const std::string& why, TraceState* state) const {
  const BranchPoint& current = state->points->back();
  ReportStep(*state, false, current.parameter, 0, std::numeric_limits<double>::quiet_NaN(), current.morse_index, why);
  ++state->result.rejected_steps;
  state->ds *= 0.5;
  if (state->ds >= options_.ds_min) return StepOutcome::kRejected;
  state->result.end = BranchEnd::kStepTooSmall;
  state->result.message =
      "step below ds_min = " + Report(options_.ds_min) + " at lambda = " + Report(current.parameter) + ": " + why;
  return StepOutcome::kEnded;
}

PseudoArclength::StepOutcome PseudoArclength::Refine(double chord, double tried_lambda, int morse_index,
                                                     const Correction& correction, const std::string& why,
                                                     TraceState* state) const {
  ReportStep(*state, false, tried_lambda, correction.summary.iterations, correction.summary.residual_norm, morse_index,
             why);
  ++state->result.rejected_steps;
  state->ds = std::max(0.5 * std::min(state->ds, chord), options_.ds_min);
  return StepOutcome::kRejected;
}

void PseudoArclength::AdaptStep(int iterations, double* ds) const {
  if (iterations <= options_.easy_iterations) {
    *ds = std::min(*ds * options_.step_growth, options_.ds_max);
  } else if (iterations >= options_.hard_iterations) {
    *ds = std::max(*ds / options_.step_growth, options_.ds_min);
  }
}

void PseudoArclength::ReportStep(const TraceState& state, bool accepted, double tried_lambda, int iterations,
                                 double residual, int morse_index, const std::string& note) const {
  if (!options_.on_step) return;
  StepReport step;
  step.accepted = accepted;
  step.points = static_cast<int>(state.points->size());
  step.parameter = tried_lambda;
  step.ds = state.ds;
  step.iterations = iterations;
  step.residual_norm = residual;
  step.morse_index = morse_index;
  step.note = note;
  options_.on_step(step);
}

}  // namespace platebif
