#include "problems/post_buckled_state.h"

#include "io/report_format.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "continuation/arclength_corrector.h"
#include "core/linalg/generalized_eigen.h"
#include "core/linalg/symmetric_inertia.h"
#include "problems/plate_system.h"

namespace platebif {
namespace {

std::string Report(double value) { return FormatForReport(value, 10); }

constexpr int kMaxRetriesPerStep = 8;

}  // namespace

bool PostBuckledSolver::Options::IsValid(std::string* error) const {
  if (!(growth > 1.0 && std::isfinite(growth))) {
    if (error) *error = "PostBuckledSolver::Options::growth = " + Report(growth) + ". Violated: growth > 1";
    return false;
  }
  if (max_load_steps < 1) {
    if (error) {
      *error = "PostBuckledSolver::Options::max_load_steps = " + std::to_string(max_load_steps) +
               ". Violated: max_load_steps >= 1";
    }
    return false;
  }
  return newton.IsValid(error);
}

std::string PostBuckledSolver::ToString(Summary::Status status) {
  switch (status) {
    case Summary::Status::kNotRun: return "not_run";
    case Summary::Status::kConverged: return "converged";
    case Summary::Status::kNoCriticalLoad: return "no_critical_load";
    case Summary::Status::kBelowCritical: return "below_critical";
    case Summary::Status::kSubcritical: return "subcritical";
    case Summary::Status::kFailed: return "failed";
    case Summary::Status::kInterrupted: return "interrupted";
  }
  return "unknown";
}

std::string PostBuckledSolver::Summary::BriefReport() const {
  std::ostringstream out;
  out << PostBuckledSolver::ToString(status) << ": " << message;
  if (status == Status::kConverged) {
    out << " (tip W/h = " << Report(tip) << " at lambda = " << Report(load) << ", " << load_steps << " load steps, "
        << newton_iterations << " Newton iterations, Morse index " << morse_index << ")";
  }
  return out.str();
}

PostBuckledSolver::PostBuckledSolver(const Options& options) : options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
  // One poll: the corrector's iterations stop with the assemblies it polls.
  if (!options_.newton.interrupt_requested) options_.newton.interrupt_requested = options_.interrupt_requested;
}

namespace {

// The Morse index of K_T(q, load), Bunch-Kaufman inertia; false when the
// poll stopped its assembly.
bool MorseIndex(const PlateModel& model, const Eigen::VectorXd& q, double load, const InterruptPoll& poll, int* index) {
  Eigen::MatrixXd hessian(model.Size(), model.Size());
  PlateModel::Workspace workspace;
  if (!model.Hessian(q, load, hessian, &workspace, poll)) return false;
  *index = ComputeInertia(hessian).negative;
  return true;
}

// What Continue returns when the poll stopped it: no state.
PostBuckledSolver::Summary Interrupted(const PostBuckledSolver::Summary& previous, double load) {
  PostBuckledSolver::Summary summary = previous;
  summary.status = PostBuckledSolver::Summary::Status::kInterrupted;
  summary.message = kInterruptedMessage;
  summary.state.resize(0);
  summary.load = load;
  return summary;
}

}  // namespace

PostBuckledSolver::Summary PostBuckledSolver::Solve(const PlateModel& model, double load) const {
  if (!std::isfinite(load)) throw std::invalid_argument("PostBuckledSolver::Solve: load not finite");
  const auto start_time = std::chrono::steady_clock::now();
  Summary summary;
  summary.load = load;
  const auto finish = [&](Summary::Status status, const std::string& message) {
    summary.status = status;
    summary.message = message;
    summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    return summary;
  };

  const SymmetricEigenResult buckling = SolveBucklingEigenproblem(model.BendingMatrix(), model.LoadMatrix(), true);
  if (!buckling.success) return finish(Summary::Status::kFailed, "critical loads: " + buckling.message);
  int first = -1;
  for (int j = 0; j < buckling.eigenvalues.size(); ++j) {
    if (!(buckling.eigenvalues(j) > 0.0)) continue;
    if (first < 0) {
      first = j;
      if (std::isnan(options_.near_critical_load)) break;
    } else if (std::abs(buckling.eigenvalues(j) - options_.near_critical_load) <
               std::abs(buckling.eigenvalues(first) - options_.near_critical_load)) {
      first = j;
    }
  }
  if (first < 0) return finish(Summary::Status::kNoCriticalLoad, "the trivial branch has no positive critical load");
  const double critical = buckling.eigenvalues(first);
  summary.critical_load = critical;
  if (!(load > critical)) {
    return finish(Summary::Status::kBelowCritical,
                  "lambda = " + Report(load) + " is not above the critical load " + Report(critical));
  }
  Eigen::VectorXd mode = buckling.eigenvectors.col(first).normalized();
  // An eta-antisymmetric mode has no tip deflection (W(1, 1/2) = 0 by its
  // parity): its largest coefficient fixes the sign instead.
  Eigen::Index largest = 0;
  mode.cwiseAbs().maxCoeff(&largest);
  const double tip_scale = 1e-12 * mode.lpNorm<Eigen::Infinity>();
  const double orientation =
      std::abs(model.TipDeflection(mode)) > tip_scale ? model.TipDeflection(mode) : mode(largest);
  if (orientation < 0.0) mode = -mode;

  // 3/2 Q[v] = PiBar(v, 0) - 1/2 v^T K_b v; G[v] = v^T G v (docs/model.md 3).
  const double quartic = (model.Energy(mode, 0.0) - 0.5 * mode.dot(model.BendingMatrix() * mode)) / 1.5;
  const double load_form = mode.dot(model.LoadMatrix() * mode);
  summary.kappa = -6.0 * quartic / load_form;
  if (!(summary.kappa > 0.0) || !std::isfinite(summary.kappa)) {
    return finish(Summary::Status::kSubcritical,
                  "Koiter's coefficient kappa = " + Report(summary.kappa) + " <= 0: no buckled state above lambda_c");
  }
  const double target_offset = load - critical;
  summary.predicted_tip = std::sqrt(target_offset / summary.kappa) * model.TipDeflection(mode);

  const PlateSystem system(model, options_.interrupt_requested);
  const int n = model.Size();
  double offset = std::min(target_offset, critical);
  Eigen::VectorXd guess = std::sqrt(offset / summary.kappa) * mode;
  Eigen::VectorXd accepted;
  double accepted_offset = 0.0;
  int retries = 0;
  for (int step = 0; step < options_.max_load_steps; ++step) {
    const double lambda = critical + offset;
    KinsolNewton::Options newton = options_.newton;
    const double balance = (lambda * (model.LoadMatrix() * guess)).lpNorm<Eigen::Infinity>();
    newton.residual_tolerance *= std::max(1.0, balance);
    ArclengthCorrector corrector(system, newton);
    Eigen::VectorXd y(n + 1);
    y.head(n) = guess;
    y(n) = lambda;
    const KinsolNewton::Summary solve = corrector.CorrectAtParameter(lambda, &y);
    summary.newton_iterations += solve.iterations;
    if (StopRequested(options_.interrupt_requested)) return finish(Summary::Status::kInterrupted, kInterruptedMessage);
    const Eigen::VectorXd state = y.head(n);
    const bool on_branch = solve.IsUsable() && state.dot(guess) > 0.0 && state.norm() >= 0.25 * guess.norm();
    if (on_branch) {
      ++summary.load_steps;
      retries = 0;
      accepted = state;
      accepted_offset = offset;
      summary.residual_norm = solve.residual_norm;
      if (offset >= target_offset) break;
      const double next = std::min(target_offset, options_.growth * offset);
      guess = accepted * std::sqrt(next / offset);
      offset = next;
      continue;
    }
    ++summary.rejected_steps;
    if (++retries > kMaxRetriesPerStep) {
      return finish(Summary::Status::kFailed, "the corrector did not converge on the buckled branch near lambda = " +
                                                  Report(lambda) + " (" + solve.BriefReport() + ")");
    }
    // Retry with the square root of the step factor; a first step that fails
    // from the Koiter predictor starts closer to lambda_c instead.
    if (accepted.size() == 0) {
      offset *= 0.25;
      guess = std::sqrt(offset / summary.kappa) * mode;
    } else {
      offset = std::sqrt(offset * accepted_offset);
      guess = accepted * std::sqrt(offset / accepted_offset);
    }
  }
  if (accepted.size() == 0 || accepted_offset < target_offset) {
    return finish(Summary::Status::kFailed, "the load " + Report(load) + " was not reached in " +
                                                std::to_string(options_.max_load_steps) + " load steps");
  }
  summary.state = accepted;
  summary.tip = model.TipDeflection(accepted);
  if (options_.compute_morse_index &&
      !MorseIndex(model, accepted, load, options_.interrupt_requested, &summary.morse_index)) {
    summary.state.resize(0);
    return finish(Summary::Status::kInterrupted, kInterruptedMessage);
  }
  return finish(Summary::Status::kConverged, "buckled state of the pitchfork at lambda_c = " + Report(critical));
}

PostBuckledSolver::Summary PostBuckledSolver::Continue(const PlateModel& model, const Summary& previous,
                                                       double load) const {
  if (!std::isfinite(load)) throw std::invalid_argument("PostBuckledSolver::Continue: load not finite");
  if (!previous.IsUsable()) throw std::invalid_argument("PostBuckledSolver::Continue: previous state not converged");
  const auto start_time = std::chrono::steady_clock::now();
  const double critical = previous.critical_load;
  if (!(load > critical)) {
    Summary summary = previous;
    summary.status = Summary::Status::kBelowCritical;
    summary.message = "lambda = " + Report(load) + " is not above the critical load " + Report(critical);
    summary.state.resize(0);
    summary.load = load;
    return summary;
  }
  const Eigen::VectorXd guess = previous.state * std::sqrt((load - critical) / (previous.load - critical));
  KinsolNewton::Options newton = options_.newton;
  newton.residual_tolerance *= std::max(1.0, (load * (model.LoadMatrix() * guess)).lpNorm<Eigen::Infinity>());
  const PlateSystem system(model, options_.interrupt_requested);
  ArclengthCorrector corrector(system, newton);
  const int n = model.Size();
  Eigen::VectorXd y(n + 1);
  y.head(n) = guess;
  y(n) = load;
  const KinsolNewton::Summary solve = corrector.CorrectAtParameter(load, &y);
  if (StopRequested(options_.interrupt_requested)) return Interrupted(previous, load);
  const Eigen::VectorXd state = y.head(n);
  if (!solve.IsUsable() || !(state.dot(guess) > 0.0) || state.norm() < 0.25 * guess.norm()) {
    Summary fresh = Solve(model, load);
    if (fresh.IsUsable() && !(fresh.state.dot(previous.state) > 0.0)) fresh.state = -fresh.state;
    if (fresh.IsUsable()) fresh.tip = model.TipDeflection(fresh.state);
    return fresh;
  }
  Summary summary = previous;
  summary.load = load;
  summary.state = state;
  summary.tip = model.TipDeflection(state);
  summary.predicted_tip = previous.predicted_tip * std::sqrt((load - critical) / (previous.load - critical));
  summary.residual_norm = solve.residual_norm;
  summary.morse_index = -1;
  if (options_.compute_morse_index &&
      !MorseIndex(model, state, load, options_.interrupt_requested, &summary.morse_index)) {
    return Interrupted(previous, load);
  }
  summary.load_steps = 1;
  summary.rejected_steps = 0;
  summary.newton_iterations = solve.iterations;
  summary.message = "buckled state of the pitchfork at lambda_c = " + Report(critical) + ", continued";
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return summary;
}

}  // namespace platebif
