#include "continuation/eigenvalue_locus.h"

#include "io/report_format.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "continuation/segment_root.h"
#include "core/linalg/generalized_eigen.h"
#include "core/linalg/symmetric_inertia.h"

namespace platebif {
namespace {

std::string Report(double value) { return FormatForReport(value, 12); }

using Clock = ReportClock;

// F(v, sigma; mu) = [(sigma A + B) v; (v^T v - 1) / 2].
class LocusSystem final : public ParameterizedSystem {
 public:
  explicit LocusSystem(const PencilFamily& family) : family_(family), n_(family.Dimension()) {}
  int Dimension() const override { return n_ + 1; }
  void Residual(const Eigen::Ref<const Eigen::VectorXd>& x, double mu,
                Eigen::Ref<Eigen::VectorXd> residual) const override {
    Eigen::MatrixXd a, b;
    family_.Evaluate(mu, &a, &b);
    const auto v = x.head(n_);
    residual.head(n_) = x(n_) * (a * v) + b * v;
    residual(n_) = 0.5 * (v.squaredNorm() - 1.0);
  }
  void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, double mu,
                Eigen::Ref<Eigen::MatrixXd> jacobian) const override {
    Eigen::MatrixXd a, b;
    family_.Evaluate(mu, &a, &b);
    const auto v = x.head(n_);
    jacobian.topLeftCorner(n_, n_) = x(n_) * a + b;
    jacobian.col(n_).head(n_) = a * v;
    jacobian.row(n_).head(n_) = v.transpose();
    jacobian(n_, n_) = 0.0;
  }
  void ParameterDerivative(const Eigen::Ref<const Eigen::VectorXd>& x, double mu,
                           Eigen::Ref<Eigen::VectorXd> derivative) const override {
    Eigen::MatrixXd da, db;
    family_.Derivatives(mu, &da, &db);
    const auto v = x.head(n_);
    derivative.head(n_) = x(n_) * (da * v) + db * v;
    derivative(n_) = 0.0;
  }

 private:
  const PencilFamily& family_;
  const int n_;
};

// Positive critical loads of the pencil at mu, ascending.
std::vector<double> PositiveCriticalLoads(const PencilFamily& family, double mu) {
  Eigen::MatrixXd a, b;
  family.Evaluate(mu, &a, &b);
  const SymmetricEigenResult result = SolveBucklingEigenproblem(a, b, false);
  std::vector<double> loads;
  if (!result.success) return loads;
  for (int i = 0; i < result.eigenvalues.size(); ++i) {
    if (result.eigenvalues(i) > 0.0) loads.push_back(result.eigenvalues(i));
  }
  return loads;
}

}  // namespace

std::string ToString(LocusEventType type) {
  switch (type) {
    case LocusEventType::kModeInteraction: return "mode_interaction";
    case LocusEventType::kThreshold: return "threshold";
    case LocusEventType::kKappaSignChange: return "kappa_sign_change";
  }
  return "unknown";
}

std::string EigenvalueLocus::ToString(Summary::Status status) { return platebif::ToString(status); }

std::string EigenvalueLocus::Summary::BriefReport() const {
  return EigenvalueLocus::ToString(status) + ": " + std::to_string(points) + " locus points in " +
         Report(seconds_total) + " s";
}

bool EigenvalueLocus::Options::IsValid(std::string* error, std::string* field) const {
  if (!kModeRule.Holds(mode)) {
    if (error) {
      *error =
          "EigenvalueLocus::Options::mode = " + std::to_string(mode) + ". Violated: " + kModeRule.Statement("mode");
    }
    if (field) *field = "mode";
    return false;
  }
  if (!IsLocationTolerance(tolerance)) {
    if (error) {
      *error = "EigenvalueLocus::Options::tolerance = " + Report(tolerance) +
               ". Violated: " + LocationToleranceRange("tolerance");
    }
    if (field) *field = "tolerance";
    return false;
  }
  if (continuation.IsValid(error, field)) return true;
  if (field) *field = "continuation." + *field;
  return false;
}

EigenvalueLocus::EigenvalueLocus(const PencilFamily& family, const Options& options)
    : family_(family), options_(options) {
  options_.continuation.monitor_eigenvalues = false;
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
}

EigenvalueLocus::Result EigenvalueLocus::Trace(double mu0) {
  const Clock::time_point start_time = Clock::now();
  Result result;
  const LocusSystem system(family_);
  PseudoArclength continuation(system, options_.continuation);
  Eigen::VectorXd x0;
  if (!StartVector(mu0, &x0, &result.summary)) return result;

  BranchPoint start;
  std::string message;
  Clock::time_point phase = Clock::now();
  if (!continuation.MakeStartPoint(x0, mu0, +1.0, &start, &message)) {
    result.summary.status = Summary::Status::kFailed;
    result.summary.message = message;
    return result;
  }
  std::vector<BranchPoint> forward_points, backward_points;
  const PseudoArclength::Summary forward = continuation.Trace(start, &forward_points);
  BranchPoint backward_start = start;
  backward_start.tangent = -start.tangent;
  // After an interrupt this returns at once (kInterrupted, the start only).
  const PseudoArclength::Summary backward = continuation.Trace(backward_start, &backward_points);
  const std::vector<BranchPoint> branch = JoinDirections(backward_points, forward_points);
  result.summary.seconds_trace = SecondsSince(phase);
  result.summary.corrector_iterations = forward.corrector_iterations + backward.corrector_iterations;
  std::vector<std::string> problems;
  for (const PseudoArclength::Summary* direction : {&forward, &backward}) {
    if (direction->end != BranchEnd::kParameterBound && direction->end != BranchEnd::kInterrupted) {
      problems.push_back(direction->message);
    }
  }

  phase = Clock::now();
  for (const BranchPoint& traced : branch) {
    LocusPoint point;
    Describe(traced.state, traced.parameter, &point);
    point.iterations = traced.iterations;
    point.arclength = traced.arclength;
    result.points.push_back(point);
  }
  LocateEvents(system, branch, &result, &problems);
  result.summary.seconds_events = SecondsSince(phase);
  const bool interrupted = forward.end == BranchEnd::kInterrupted || backward.end == BranchEnd::kInterrupted;
  Finish(problems, interrupted, &result);
  result.summary.seconds_total = SecondsSince(start_time);
  return result;
}

bool EigenvalueLocus::StartVector(double mu0, Eigen::VectorXd* x0, Summary* summary) const {
  const int n = family_.Dimension();
  // The start: the mode-th positive critical load at mu0 and its mode.
  Eigen::MatrixXd a, b;
  family_.Evaluate(mu0, &a, &b);
  const SymmetricEigenResult buckling = SolveBucklingEigenproblem(a, b, true);
  std::vector<int> positive;
  for (int i = 0; buckling.success && i < buckling.eigenvalues.size(); ++i) {
    if (buckling.eigenvalues(i) > 0.0) positive.push_back(i);
  }
  if (static_cast<int>(positive.size()) < options_.mode) {
    summary->status = Summary::Status::kFailed;
    summary->message = "at the start mu = " + Report(mu0) + " the pencil has " + std::to_string(positive.size()) +
                       " positive critical load(s); mode " + std::to_string(options_.mode) + " was asked for";
    return false;
  }
  const int index = positive[options_.mode - 1];
  x0->resize(n + 1);
  *x0 << buckling.eigenvectors.col(index).normalized(), 1.0 / buckling.eigenvalues(index);

  return true;
}

void EigenvalueLocus::Describe(const Eigen::VectorXd& x, double mu, LocusPoint* point) const {
  const int n = family_.Dimension();
  point->mu = mu;
  point->sigma = x(n);
  point->mode = x.head(n);
  point->lambda = point->sigma > 0.0 ? 1.0 / point->sigma : LocusPoint::kNaN;
  point->rank = 0;
  if (point->sigma > 0.0) {
    Eigen::MatrixXd am, bm;
    family_.Evaluate(mu, &am, &bm);
    // Loads below lambda (1 - 1e-9): the others' count, so the tracked one is the next.
    point->rank = ComputeInertia(am + point->lambda * (1.0 - 1e-9) * bm).negative + 1;
    if (options_.kappa) point->kappa = options_.kappa(point->mode, point->lambda, mu);
  }
}

void EigenvalueLocus::LocateEvents(const ParameterizedSystem& system, const std::vector<BranchPoint>& branch,
                                   Result* out, std::vector<std::string>* problems_out) const {
  const int n = family_.Dimension();
  Result& result = *out;
  std::vector<std::string>& problems = *problems_out;
  // The events' own corrector: it brings probes back onto the traced branch.
  ArclengthCorrector corrector(system, options_.continuation.newton);
  for (size_t i = 1; i < branch.size(); ++i) {
    const LocusPoint& p0 = result.points[i - 1];
    const LocusPoint& p1 = result.points[i];
    auto locate = [&](LocusEventType type, double g0, double g1, const SegmentFunction& g) {
      const SegmentRoot root = FindRootOnSegment(&corrector, branch[i - 1], branch[i], g0, g1, g, options_.tolerance,
                                                 options_.max_location_iterations);
      LocusEvent event;
      event.type = type;
      event.mu = root.best(n + 1);
      event.sigma = root.best(n);
      event.lambda = event.sigma > 0.0 ? 1.0 / event.sigma : LocusEvent::kNaN;
      event.bracket_low = std::min(root.best(n + 1), root.other(n + 1));
      event.bracket_high = std::max(root.best(n + 1), root.other(n + 1));
      event.precision = (event.bracket_high - event.bracket_low) / std::max(std::abs(event.mu), 1e-300);
      event.converged = root.converged;
      event.status = root.status;
      event.message = root.message;
      event.point_before = static_cast<int>(i - 1);
      // A rounding-limited event is located, to its bracket (its precision says
      // how well); the locus itself is complete.
      if (!root.converged && root.status != LocationStatus::kRoundingLimited)
        problems.push_back(platebif::ToString(type) + " near mu = " + Report(event.mu) + ": " + root.message);
      result.events.push_back(event);
    };
    if ((p0.sigma > 0.0) != (p1.sigma > 0.0)) {
      locate(LocusEventType::kThreshold, p0.sigma, p1.sigma, [n](const Eigen::VectorXd& y, double* g) {
        *g = y(n);
        return true;
      });
    }
    if (p0.sigma > 0.0 && p1.sigma > 0.0 && p0.rank != p1.rank) {
      const int low = std::min(p0.rank, p1.rank), high = std::max(p0.rank, p1.rank);
      // 2 lambda - L_low - L_high: negative while the tracked load is L_low, positive once it is L_high.
      const SegmentFunction gap = [&, low, high](const Eigen::VectorXd& y, double* g) {
        const std::vector<double> loads = PositiveCriticalLoads(family_, y(n + 1));
        if (static_cast<int>(loads.size()) < high || !(y(n) > 0.0)) return false;
        *g = 2.0 / y(n) - loads[low - 1] - loads[high - 1];
        return true;
      };
      double g0 = 0.0, g1 = 0.0;
      Eigen::VectorXd y0(n + 2), y1(n + 2);
      y0 << branch[i - 1].state, branch[i - 1].parameter;
      y1 << branch[i].state, branch[i].parameter;
      if (gap(y0, &g0) && gap(y1, &g1) && g0 * g1 < 0.0) locate(LocusEventType::kModeInteraction, g0, g1, gap);
    }
    if (options_.kappa && std::isfinite(p0.kappa) && std::isfinite(p1.kappa) && p0.kappa * p1.kappa < 0.0) {
      locate(LocusEventType::kKappaSignChange, p0.kappa, p1.kappa, [&](const Eigen::VectorXd& y, double* g) {
        if (!(y(n) > 0.0)) return false;
        *g = options_.kappa(y.head(n), 1.0 / y(n), y(n + 1));
        return std::isfinite(*g);
      });
    }
  }
}

void EigenvalueLocus::Finish(const std::vector<std::string>& problems, bool interrupted, Result* result) const {
  Summary* summary = &result->summary;
  summary->points = static_cast<int>(result->points.size());
  summary->status = problems.empty() ? Summary::Status::kCompleted : Summary::Status::kIncomplete;
  summary->message.clear();
  for (const std::string& problem : problems) {
    summary->message += (summary->message.empty() ? "" : "; ") + problem;
  }
  if (problems.empty()) summary->message = "the locus reached both ends of the mu range";
  if (interrupted) {
    summary->status = Summary::Status::kInterrupted;
    summary->message = "interrupted: the locus holds the points traced until then" +
                       (problems.empty() ? std::string() : "; " + summary->message);
  }
}

}  // namespace platebif
