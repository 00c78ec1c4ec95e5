#include "continuation/bifurcation_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "continuation/pseudo_arclength.h"
#include "continuation/spectral_analysis.h"

namespace platebif {
namespace {

struct Sample {
  double s = 0.0;
  Eigen::VectorXd y;
  double g = 0.0;          // the m-th eigenvalue
  double g_next = 0.0;     // the (m+1)-th, to see a double crossing
  bool ok = false;
};

std::string Text(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

}  // namespace

bool BifurcationLocator::Options::IsValid(std::string* error) const {
  auto fail = [&](const std::string& field, double value, const std::string& rule) {
    if (error) *error = "BifurcationLocator::Options::" + field + " = " + Text(value) + ". Violated: " + rule;
    return false;
  };
  if (!(tolerance > 0.0 && tolerance <= 1e-2)) return fail("tolerance", tolerance, "0 < tolerance <= 1e-2");
  if (max_iterations < 4) return fail("max_iterations", max_iterations, "max_iterations >= 4");
  if (!(derivative_step > 0.0 && std::isfinite(derivative_step))) {
    return fail("derivative_step", derivative_step, "derivative_step > 0");
  }
  if (!(pitchfork_a2_tolerance > 0.0)) {
    return fail("pitchfork_a2_tolerance", pitchfork_a2_tolerance, "pitchfork_a2_tolerance > 0");
  }
  return true;
}

BifurcationLocator::BifurcationLocator(ArclengthCorrector* corrector, const Options& options)
    : corrector_(corrector), options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
}

SpecialPoint BifurcationLocator::Locate(const BranchPoint& before, const BranchPoint& after) {
  const ParameterizedSystem& system = corrector_->system();
  const int n = system.Dimension();
  const int m = std::min(before.morse_index, after.morse_index);
  const Eigen::VectorXd y_a = StackedState(before), y_b = StackedState(after);
  const Eigen::VectorXd& t_a = before.tangent;
  const double s_b = t_a.dot(y_b - y_a);

  SpecialPoint point;
  point.morse_before = before.morse_index;
  point.morse_after = after.morse_index;
  int evaluations = 0;
  std::string last_corrector_message;

  Eigen::MatrixXd jacobian(n, n);
  auto spectrum_at = [&](const Eigen::VectorXd& y, bool vectors) {
    system.Jacobian(y.head(n), y(n), jacobian);
    ++evaluations;
    return AnalyzeSpectrum(system, jacobian, vectors, /*use_mass=*/false);
  };
  auto fill = [&](Sample* sample) {
    const SpectralAnalysis spectrum = spectrum_at(sample->y, false);
    sample->ok = spectrum.success && spectrum.eigenvalues.size() > m;
    if (!sample->ok) return;
    sample->g = spectrum.eigenvalues(m);
    sample->g_next = m + 1 < spectrum.eigenvalues.size() ? spectrum.eigenvalues(m + 1) : 0.0;
  };
  auto sample_at = [&](double s) {
    Sample sample;
    sample.s = s;
    // Guess on the chord, then the hyperplane t_a . (y - y_a) = s.
    sample.y = y_a + (s / s_b) * (y_b - y_a);
    const Eigen::VectorXd anchor = y_a + s * t_a;
    const KinsolNewton::Summary summary = corrector_->Correct(t_a, anchor, &sample.y);
    if (!summary.IsUsable()) {
      last_corrector_message = summary.message;
      return sample;
    }
    fill(&sample);
    return sample;
  };

  Sample lo, hi;
  lo.s = 0.0;
  lo.y = y_a;
  fill(&lo);
  hi.s = s_b;
  hi.y = y_b;
  fill(&hi);
  const double next_lo = lo.g_next, next_hi = hi.g_next;
  if (!lo.ok || !hi.ok || lo.g * hi.g > 0.0) {
    point.status = "the bracket does not change sign in eigenvalue " + std::to_string(m);
    point.parameter = 0.5 * (before.parameter + after.parameter);
    point.state = 0.5 * (before.state + after.state);
    point.bracket_low = std::min(before.parameter, after.parameter);
    point.bracket_high = std::max(before.parameter, after.parameter);
    point.precision = std::abs(point.bracket_high - point.bracket_low) /
                      std::max(std::abs(point.parameter), std::numeric_limits<double>::min());
    point.type = SpecialPointType::kMultiple;
    return point;
  }

  // Brent's zeroin in s (Brent 1973, ch. 4), with the stop test in lambda.
  Sample a = lo, b = hi, c = lo;
  double d = b.s - a.s, e = d;
  bool converged = false;
  std::string failure;
  for (int iteration = 0; iteration < options_.max_iterations; ++iteration) {
    if ((b.g > 0.0) == (c.g > 0.0)) {
      c = a;
      d = e = b.s - a.s;
    }
    if (std::abs(c.g) < std::abs(b.g)) {
      a = b;
      b = c;
      c = a;
    }
    const double lambda_scale = std::max(std::abs(b.y(n)), 1e-300);
    if (b.g == 0.0) {
      // An exactly zero eigenvalue: the root is b to rounding.
      c = b;
      converged = true;
      break;
    }
    if (std::abs(b.y(n) - c.y(n)) <= options_.tolerance * lambda_scale) {
      // At a fold lambda is stationary in s: also demand a small s bracket.
      if (std::abs(b.s - c.s) <= std::sqrt(options_.tolerance) * std::max(std::abs(s_b), 1e-300)) {
        converged = true;
        break;
      }
    }
    const double slope = std::abs((b.y(n) - c.y(n)) / (b.s - c.s));
    const double s_tolerance = std::max(
        std::min(0.25 * options_.tolerance * lambda_scale / std::max(slope, 1e-300),
                 0.25 * std::sqrt(options_.tolerance) * std::abs(s_b)),
        4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(b.s), std::abs(s_b)));
    const double half = 0.5 * (c.s - b.s);
    if (std::abs(half) <= s_tolerance) {
      // Brent cannot shrink the s bracket further in floating point.
      converged = std::abs(b.y(n) - c.y(n)) <= options_.tolerance * lambda_scale;
      if (!converged) failure = "s bracket exhausted at width " + Text(std::abs(c.s - b.s));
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
    // A probe exactly on the branch point makes the bordered Jacobian singular
    // (secant steps land there on problems linear in s): nudge it into the bracket.
    for (int nudge = 1; !b.ok && nudge <= 3; ++nudge) {
      b = sample_at(s_next + std::pow(1e-3, 4 - nudge) * (c.s - s_next));
    }
    if (!b.ok) {
      failure = "corrector or eigensolver failed at s = " + Text(s_next) + ": " + last_corrector_message;
      b = a;
      break;
    }
  }
  if (!converged && failure.empty()) failure = "max_iterations = " + std::to_string(options_.max_iterations) + " reached";

  point.parameter = b.y(n);
  point.state = b.y.head(n);
  point.bracket_low = std::min(b.y(n), c.y(n));
  point.bracket_high = std::max(b.y(n), c.y(n));
  point.precision = std::max((point.bracket_high - point.bracket_low) /
                                  std::max(std::abs(point.parameter), std::numeric_limits<double>::min()),
                              std::numeric_limits<double>::epsilon());
  point.converged = converged;
  point.status = converged ? "converged" : failure;

  // Null vector and classification at the best point.
  const SpectralAnalysis spectrum = spectrum_at(b.y, true);
  point.evaluations = evaluations;
  if (!spectrum.success || spectrum.eigenvectors.cols() <= m) {
    point.status += "; eigenvectors unavailable: " + spectrum.message;
    point.converged = false;
    return point;
  }
  point.crossing_eigenvalue = spectrum.eigenvalues(m);
  Eigen::VectorXd v = spectrum.eigenvectors.col(m);
  v.normalize();
  // Sign convention: positive observable, else a positive largest entry.
  const double observable = system.Observable(v);
  Eigen::Index largest = 0;
  v.cwiseAbs().maxCoeff(&largest);
  if (observable < 0.0 || (observable == 0.0 && v(largest) < 0.0)) v = -v;
  point.null_vector = v;

  Eigen::VectorXd derivative(n);
  system.ParameterDerivative(point.state, point.parameter, derivative);
  const double derivative_norm = derivative.norm();
  point.parameter_derivative_projection = derivative_norm > 0.0 ? v.dot(derivative) / derivative_norm : 0.0;

  const bool double_crossing = std::abs(point.morse_after - point.morse_before) > 1 ||
                               (next_lo * next_hi < 0.0);
  if (double_crossing) {
    point.type = SpecialPointType::kMultiple;
    return point;
  }
  if (before.tangent(n) * after.tangent(n) < 0.0) {
    point.type = SpecialPointType::kFold;
    return point;
  }
  for (const Symmetry& symmetry : system.Symmetries()) {
    const double state_scale = 1.0 + point.state.norm();
    const bool invariant = (symmetry.signs.cwiseProduct(point.state) - point.state).norm() <= 1e-9 * state_scale;
    const bool odd = (symmetry.signs.cwiseProduct(v) + v).norm() <= 1e-6;
    if (invariant && odd) {
      point.broken_symmetry = symmetry.name;
      point.null_vector_parity = -1;
      point.type = SpecialPointType::kPitchfork;
      return point;
    }
  }
  const Eigen::VectorXd tangent = (before.tangent + after.tangent).normalized();
  const BranchPointNormalForm form = NormalFormAt(point, tangent);
  point.type = (form.success && form.relative_a2 <= options_.pitchfork_a2_tolerance)
                   ? SpecialPointType::kPitchfork
                   : SpecialPointType::kTranscritical;
  return point;
}

BranchPointNormalForm BifurcationLocator::NormalFormAt(const SpecialPoint& point,
                                                       const Eigen::VectorXd& tangent) const {
  const ParameterizedSystem& system = corrector_->system();
  const int n = system.Dimension();
  Eigen::VectorXd y(n + 1);
  y << point.state, point.parameter;
  Eigen::VectorXd left = point.null_vector;
  if (!system.IsJacobianSymmetric()) {
    Eigen::MatrixXd jacobian(n, n);
    system.Jacobian(point.state, point.parameter, jacobian);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullU);
    left = svd.matrixU().col(n - 1);
  }
  return ComputeBranchPointNormalForm(system, y, point.null_vector, left, tangent,
                                      options_.derivative_step);
}

}  // namespace platebif
