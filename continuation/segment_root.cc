#include "continuation/segment_root.h"

#include "io/report_format.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "continuation/pseudo_arclength.h"

namespace platebif {
namespace {

std::string Report(double value) { return FormatForReport(value, 12); }

struct Sample {
  double s = 0.0;
  Eigen::VectorXd y;
  double g = 0.0;
  bool ok = false;
};

// The branch's points on the hyperplanes t_a . (y - y_a) = s, each with g there.
class SegmentSampler {
 public:
  SegmentSampler(ArclengthCorrector* corrector, const BranchPoint& before, const BranchPoint& after,
                 const SegmentFunction& g)
      : corrector_(corrector),
        y_a_(StackedState(before)),
        y_b_(StackedState(after)),
        t_a_(before.tangent),
        g_(g),
        s_b_(t_a_.dot(y_b_ - y_a_)) {}

  Sample At(double s) {
    Sample sample;
    sample.s = s;
    // Guess on the chord, then the hyperplane t_a . (y - y_a) = s.
    sample.y = y_a_ + (s / s_b_) * (y_b_ - y_a_);
    const Eigen::VectorXd anchor = y_a_ + s * t_a_;
    const KinsolNewton::Summary summary = corrector_->Correct(t_a_, anchor, &sample.y);
    ++evaluations_;
    if (!summary.IsUsable()) {
      last_failure_ = "corrector: " + summary.message;
      return sample;
    }
    sample.ok = g_(sample.y, &sample.g) && std::isfinite(sample.g);
    if (!sample.ok) last_failure_ = "test function not evaluable";
    return sample;
  }

  // A given end of the segment (s = 0 or s_b) with its known g.
  Sample End(bool at_b, double g) const {
    Sample sample;
    sample.s = at_b ? s_b_ : 0.0;
    sample.y = at_b ? y_b_ : y_a_;
    sample.g = g;
    sample.ok = true;
    return sample;
  }

  double s_b() const { return s_b_; }
  int evaluations() const { return evaluations_; }
  const std::string& last_failure() const { return last_failure_; }

 private:
  ArclengthCorrector* corrector_;
  const Eigen::VectorXd y_a_, y_b_;
  const Eigen::VectorXd& t_a_;
  const SegmentFunction& g_;
  const double s_b_;
  int evaluations_ = 0;
  std::string last_failure_;
};

// Brent's choice of the next step d from b (Brent 1973, ch. 4): inverse
// quadratic interpolation (secant when a = c) if it lands well inside the
// bracket and the steps shrink fast enough, else bisection. e is the step
// before last.
void BrentStep(const Sample& a, const Sample& b, const Sample& c, double half, double s_tolerance, double* d,
               double* e) {
  if (!(std::abs(*e) >= s_tolerance && std::abs(a.g) > std::abs(b.g))) {
    *d = half;
    *e = *d;
    return;
  }
  const double ratio = b.g / a.g;
  double p, q;
  if (a.s == c.s) {
    p = 2.0 * half * ratio;
    q = 1.0 - ratio;
  } else {
    const double qa = a.g / c.g, rb = b.g / c.g;
    p = ratio * (2.0 * half * qa * (qa - rb) - (b.s - a.s) * (rb - 1.0));
    q = (qa - 1.0) * (rb - 1.0) * (ratio - 1.0);
  }
  if (p > 0.0)
    q = -q;
  else
    p = -p;
  if (2.0 * p < std::min(3.0 * half * q - std::abs(s_tolerance * q), std::abs(*e * q))) {
    *e = *d;
    *d = p / q;
  } else {
    *d = half;
    *e = *d;
  }
}

// The smallest s step double precision resolves near b.
double RoundingStep(const Sample& b, double s_b) {
  return 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(b.s), std::abs(s_b));
}

// The s resolution that keeps the parameter's error below a quarter of its
// tolerance (slope dlambda/ds of the bracket), but never below rounding.
double StepTolerance(const Sample& b, const Sample& c, int n, double s_b, double tolerance, double parameter_scale) {
  const double slope = std::abs((b.y(n) - c.y(n)) / (b.s - c.s));
  return std::max(std::min(0.25 * tolerance * parameter_scale / std::max(slope, 1e-300),
                           0.25 * std::sqrt(tolerance) * std::abs(s_b)),
                  RoundingStep(b, s_b));
}

}  // namespace

SegmentRoot FindRootOnSegment(ArclengthCorrector* corrector, const BranchPoint& before, const BranchPoint& after,
                              double g_before, double g_after, const SegmentFunction& g, double tolerance,
                              int max_iterations) {
  const int n = corrector->Dimension();
  SegmentSampler sampler(corrector, before, after, g);
  const double s_b = sampler.s_b();
  Sample a = sampler.End(false, g_before), b = sampler.End(true, g_after), c = a;
  double d = b.s - a.s, e = d;
  bool converged = false;
  std::string failure;
  LocationStatus failure_status = LocationStatus::kMaxIterations;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    if ((b.g > 0.0) == (c.g > 0.0)) {
      c = a;
      d = e = b.s - a.s;
    }
    if (std::abs(c.g) < std::abs(b.g)) {
      a = b;
      b = c;
      c = a;
    }
    const double parameter_scale = std::max(std::abs(b.y(n)), 1e-300);
    if (b.g == 0.0) {
      // An exactly zero test function: the root is b to rounding.
      c = b;
      converged = true;
      break;
    }
    if (std::abs(b.y(n) - c.y(n)) <= tolerance * parameter_scale &&
        std::abs(b.s - c.s) <= std::sqrt(tolerance) * std::max(std::abs(s_b), 1e-300)) {
      converged = true;
      break;
    }
    const double s_tolerance = StepTolerance(b, c, n, s_b, tolerance, parameter_scale);
    const double half = 0.5 * (c.s - b.s);
    if (std::abs(half) <= s_tolerance) {
      converged = std::abs(b.y(n) - c.y(n)) <= tolerance * parameter_scale;
      if (!converged && s_tolerance <= RoundingStep(b, s_b)) {
        failure = "located to the rounding limit: the s bracket is at double precision's resolution (width " +
                  Report(std::abs(c.s - b.s)) + ") with the parameter bracketed to a relative " +
                  FormatForReport(std::abs(b.y(n) - c.y(n)) / parameter_scale, 2) + ", above the tolerance " +
                  FormatForReport(tolerance, 2);
        failure_status = LocationStatus::kRoundingLimited;
      } else if (!converged) {
        failure = "s bracket exhausted at width " + Report(std::abs(c.s - b.s));
        failure_status = LocationStatus::kBracketExhausted;
      }
      break;
    }
    BrentStep(a, b, c, half, s_tolerance, &d, &e);
    a = b;
    const double s_next = b.s + (std::abs(d) > s_tolerance ? d : std::copysign(s_tolerance, half));
    b = sampler.At(s_next);
    // A probe exactly on a branch point makes the bordered Jacobian singular
    // (secant steps land there on problems linear in s): nudge it into the bracket.
    for (int nudge = 1; !b.ok && nudge <= 3; ++nudge) {
      b = sampler.At(s_next + std::pow(1e-3, 4 - nudge) * (c.s - s_next));
    }
    if (!b.ok) {
      failure = "no point at s = " + Report(s_next) + ": " + sampler.last_failure();
      failure_status = LocationStatus::kNoPoint;
      b = a;
      break;
    }
  }
  if (!converged && failure.empty()) failure = "max_iterations = " + std::to_string(max_iterations) + " reached";
  SegmentRoot root;
  root.evaluations = sampler.evaluations();
  root.converged = converged;
  root.status = converged ? LocationStatus::kConverged : failure_status;
  root.message = converged ? "converged" : failure;
  root.best = b.y;
  root.other = c.y;
  root.g_best = b.g;
  return root;
}

}  // namespace platebif
