#include "continuation/segment_root.h"

#include "core/report_format.h"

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

}  // namespace

SegmentRoot FindRootOnSegment(ArclengthCorrector* corrector, const BranchPoint& before,
                              const BranchPoint& after, double g_before, double g_after,
                              const SegmentFunction& g, double tolerance, int max_iterations) {
  const int n = corrector->Dimension();
  const Eigen::VectorXd y_a = StackedState(before), y_b = StackedState(after);
  const Eigen::VectorXd& t_a = before.tangent;
  const double s_b = t_a.dot(y_b - y_a);
  SegmentRoot root;
  std::string last_failure;

  auto sample_at = [&](double s) {
    Sample sample;
    sample.s = s;
    // Guess on the chord, then the hyperplane t_a . (y - y_a) = s.
    sample.y = y_a + (s / s_b) * (y_b - y_a);
    const Eigen::VectorXd anchor = y_a + s * t_a;
    const KinsolNewton::Summary summary = corrector->Correct(t_a, anchor, &sample.y);
    ++root.evaluations;
    if (!summary.IsUsable()) {
      last_failure = "corrector: " + summary.message;
      return sample;
    }
    sample.ok = g(sample.y, &sample.g) && std::isfinite(sample.g);
    if (!sample.ok) last_failure = "test function not evaluable";
    return sample;
  };

  Sample a, b, c;
  a.s = c.s = 0.0;
  a.y = c.y = y_a;
  a.g = c.g = g_before;
  a.ok = c.ok = true;
  b.s = s_b;
  b.y = y_b;
  b.g = g_after;
  b.ok = true;
  double d = b.s - a.s, e = d;
  bool converged = false;
  std::string failure;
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
    const double slope = std::abs((b.y(n) - c.y(n)) / (b.s - c.s));
    const double s_tolerance = std::max(
        std::min(0.25 * tolerance * parameter_scale / std::max(slope, 1e-300),
                 0.25 * std::sqrt(tolerance) * std::abs(s_b)),
        4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(b.s), std::abs(s_b)));
    const double half = 0.5 * (c.s - b.s);
    if (std::abs(half) <= s_tolerance) {
      converged = std::abs(b.y(n) - c.y(n)) <= tolerance * parameter_scale;
      if (!converged) failure = "s bracket exhausted at width " + Report(std::abs(c.s - b.s));
      break;
    }
    if (std::abs(e) >= s_tolerance && std::abs(a.g) > std::abs(b.g)) {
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
      if (p > 0.0) q = -q; else p = -p;
      if (2.0 * p < std::min(3.0 * half * q - std::abs(s_tolerance * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = half;
        e = d;
      }
    } else {
      d = half;
      e = d;
    }
    a = b;
    const double s_next = b.s + (std::abs(d) > s_tolerance ? d : std::copysign(s_tolerance, half));
    b = sample_at(s_next);
    // A probe exactly on a branch point makes the bordered Jacobian singular
    // (secant steps land there on problems linear in s): nudge it into the bracket.
    for (int nudge = 1; !b.ok && nudge <= 3; ++nudge) {
      b = sample_at(s_next + std::pow(1e-3, 4 - nudge) * (c.s - s_next));
    }
    if (!b.ok) {
      failure = "no point at s = " + Report(s_next) + ": " + last_failure;
      b = a;
      break;
    }
  }
  if (!converged && failure.empty()) failure = "max_iterations = " + std::to_string(max_iterations) + " reached";
  root.converged = converged;
  root.status = converged ? "converged" : failure;
  root.best = b.y;
  root.other = c.y;
  root.g_best = b.g;
  return root;
}

}  // namespace platebif
