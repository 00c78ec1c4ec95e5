#include "continuation/bifurcation_locator.h"

#include "io/report_format.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "continuation/pseudo_arclength.h"
#include "continuation/segment_root.h"
#include "continuation/spectral_analysis.h"
#include "core/linalg/bunch_kaufman.h"
#include "core/run_status.h"

namespace platebif {
namespace {

std::string Report(double value) { return FormatForReport(value, 12); }

// The eigenpair of smallest |mu| of a symmetric J by inverse iteration with
// its Bunch-Kaufman factorization (one n^3 / 3 factorization, then 2 n^2 per
// iteration instead of a ~9 n^3 eigensolve). Near a crossing that eigenvalue
// is the crossing one and the iteration converges at the rate
// |mu_m| / |mu_next|, i.e. in one or two steps close to the root. The
// Rayleigh quotient uses J w = v (w = J^{-1} v): theta = w^T v / w^T w.
// `vector` is the start on entry (any non-zero vector) and the unit
// eigenvector on return.
double SmallestMagnitudeEigenvalue(const BunchKaufman& factorization, Eigen::VectorXd* vector) {
  Eigen::VectorXd v = vector->normalized();
  double theta = 0.0;
  // Far from the root a few digits steer the interpolation well enough (the
  // bracket is decided by the inertia); near it the rate is tiny and 1e-13
  // is reached in one or two steps.
  for (int iteration = 0; iteration < 12; ++iteration) {
    Eigen::VectorXd w = v;
    factorization.SolveInPlace(w);
    const double next = w.dot(v) / w.squaredNorm();
    v = w.normalized();
    const bool converged = iteration > 0 && std::abs(next - theta) <= 1e-13 * std::abs(next);
    theta = next;
    if (converged) break;
  }
  *vector = v;
  return theta;
}

}  // namespace

bool BifurcationLocator::Options::IsValid(std::string* error, std::string* field) const {
  auto fail = [&](const std::string& name, double value, const std::string& rule) {
    if (error) *error = "BifurcationLocator::Options::" + name + " = " + Report(value) + ". Violated: " + rule;
    if (field) *field = name;
    return false;
  };
  if (!IsLocationTolerance(tolerance)) return fail("tolerance", tolerance, LocationToleranceRange("tolerance"));
  if (max_iterations < 4) return fail("max_iterations", max_iterations, "max_iterations >= 4");
  if (!(derivative_step > 0.0 && std::isfinite(derivative_step))) {
    return fail("derivative_step", derivative_step, "derivative_step > 0");
  }
  if (!(pitchfork_a2_tolerance > 0.0)) {
    return fail("pitchfork_a2_tolerance", pitchfork_a2_tolerance, "pitchfork_a2_tolerance > 0");
  }
  return true;
}

// The test function of one location: g = mu_m, the m-th smallest eigenvalue
// of J along the segment (and the sign of mu_{m+1}, to see a double
// crossing), with the evaluations it spent.
//
// Symmetric J: mu_m's sign is the exact inertia (Bunch-Kaufman: mu_m < 0 iff
// more than m pivots are negative) and its magnitude comes from inverse
// iteration on the same factorization, warm started from the previous
// probe's vector. The bracket is therefore decided by the inertia alone; the
// magnitudes only steer the interpolation. The crossing eigenvalue is the
// smallest in magnitude once the bracket is small, so the magnitude is mu_m's
// where it matters.
class BifurcationLocator::CrossingProbe {
 public:
  CrossingProbe(const ParameterizedSystem& system, int m)
      : system_(system), n_(system.Dimension()), m_(m), jacobian_(n_, n_), vector_(Eigen::VectorXd::Ones(n_)) {
    for (int i = 0; i < n_; ++i) vector_(i) += 0.1 * std::sin(1.0 + i);  // generic, fixed
  }

  // g = mu_m at y and the sign (or value) of mu_{m+1}; false if no spectrum.
  bool EigenvaluesAt(const Eigen::VectorXd& y, double* g, double* g_next) {
    if (system_.IsJacobianSymmetric()) {
      int count = 0;
      if (!InertiaTest(y, g, &count)) return false;
      // Sign of mu_{m+1}: negative iff more than m + 1 pivots are negative.
      *g_next = count > m_ + 1 ? -1.0 : 1.0;
      return true;
    }
    const SpectralAnalysis spectrum = SpectrumAt(y, false);
    if (!spectrum.success || spectrum.eigenvalues.size() <= m_) return false;
    *g = spectrum.eigenvalues(m_);
    *g_next = m_ + 1 < spectrum.eigenvalues.size() ? spectrum.eigenvalues(m_ + 1) : 0.0;
    return true;
  }

  // All eigenvalues of J alone at y (better conditioned near zero, spectral_analysis.h).
  SpectralAnalysis SpectrumAt(const Eigen::VectorXd& y, bool vectors) {
    system_.Jacobian(y.head(n_), y(n_), jacobian_);
    ++evaluations_;
    return AnalyzeSpectrum(system_, jacobian_, vectors, /*use_mass=*/false);
  }

  // Symmetric J: the eigenvalue of smallest magnitude at y by inverse
  // iteration, warm from the last probe; its vector is vector(). NaN if J is
  // singular in floating point or the iteration fails.
  double SmallestEigenvalueAt(const Eigen::VectorXd& y) {
    system_.Jacobian(y.head(n_), y(n_), jacobian_);
    ++evaluations_;
    const BunchKaufman factorization(jacobian_);
    if (!(factorization.SmallestPivotMagnitude() > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return SmallestMagnitudeEigenvalue(factorization, &vector_);
  }

  const Eigen::VectorXd& vector() const { return vector_; }
  int evaluations() const { return evaluations_; }

 private:
  bool InertiaTest(const Eigen::VectorXd& y, double* g, int* count) {
    system_.Jacobian(y.head(n_), y(n_), jacobian_);
    ++evaluations_;
    const BunchKaufman factorization(jacobian_);
    *count = factorization.Negative();
    if (factorization.SmallestPivotMagnitude() == 0.0) {
      *g = 0.0;  // singular in floating point: a root to rounding
      return true;
    }
    const double theta = SmallestMagnitudeEigenvalue(factorization, &vector_);
    if (!std::isfinite(theta)) return false;
    *g = (*count > m_ ? -1.0 : 1.0) * std::abs(theta);
    return true;
  }

  const ParameterizedSystem& system_;
  const int n_;
  const int m_;
  Eigen::MatrixXd jacobian_;
  Eigen::VectorXd vector_;
  int evaluations_ = 0;
};

BifurcationLocator::BifurcationLocator(const ParameterizedSystem& system, const KinsolNewton::Options& newton,
                                       const Options& options)
    : system_(system), corrector_(system, newton), options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
}

SpecialPoint BifurcationLocator::Locate(const BranchPoint& before, const BranchPoint& after) {
  const int n = system_.Dimension();
  const int m = std::min(before.morse_index, after.morse_index);
  SpecialPoint point;
  point.morse_before = before.morse_index;
  point.morse_after = after.morse_index;
  CrossingProbe probe(system_, m);
  double g_lo = 0.0, g_hi = 0.0, next_lo = 0.0, next_hi = 0.0;
  const bool ends_ok = probe.EigenvaluesAt(StackedState(before), &g_lo, &next_lo) &&
                       probe.EigenvaluesAt(StackedState(after), &g_hi, &next_hi);
  if (!ends_ok || g_lo * g_hi > 0.0) {
    point.status = LocationStatus::kNoSignChange;
    point.message = "the bracket does not change sign in eigenvalue " + std::to_string(m);
    point.parameter = 0.5 * (before.parameter + after.parameter);
    point.state = 0.5 * (before.state + after.state);
    point.bracket_low = std::min(before.parameter, after.parameter);
    point.bracket_high = std::max(before.parameter, after.parameter);
    point.precision = std::abs(point.bracket_high - point.bracket_low) /
                      std::max(std::abs(point.parameter), std::numeric_limits<double>::min());
    point.type = SpecialPointType::kMultiple;
    point.evaluations = probe.evaluations();
    return point;
  }
  const auto interrupted = [this] { return options_.interrupt_requested && options_.interrupt_requested(); };
  const SegmentFunction crossing_eigenvalue = [&](const Eigen::VectorXd& y, double* g) {
    double unused = 0.0;
    return !interrupted() && probe.EigenvaluesAt(y, g, &unused);
  };
  const SegmentRoot root = FindRootOnSegment(&corrector_, before, after, g_lo, g_hi, crossing_eigenvalue,
                                             options_.tolerance, options_.max_iterations);
  if (interrupted()) {
    point.status = LocationStatus::kInterrupted;
    point.message = kInterruptedMessage;
    point.evaluations = probe.evaluations() + root.evaluations;
    return point;
  }
  point.parameter = root.best(n);
  point.state = root.best.head(n);
  point.bracket_low = std::min(root.best(n), root.other(n));
  point.bracket_high = std::max(root.best(n), root.other(n));
  point.precision = std::max((point.bracket_high - point.bracket_low) /
                                 std::max(std::abs(point.parameter), std::numeric_limits<double>::min()),
                             std::numeric_limits<double>::epsilon());
  point.converged = root.converged;
  point.status = root.status;
  point.message = root.message;
  const bool found = NullVector(root.best, m, &probe, &point);
  point.evaluations = probe.evaluations() + root.evaluations;
  if (!found) return point;
  const bool double_crossing = std::abs(point.morse_after - point.morse_before) > 1 || (next_lo * next_hi < 0.0);
  Classify(before, after, double_crossing, &point);
  return point;
}

bool BifurcationLocator::NullVector(const Eigen::VectorXd& y, int m, CrossingProbe* probe, SpecialPoint* point) const {
  const int n = system_.Dimension();
  // Inverse iteration (symmetric J, warm from the last probe) or the dense eigenvectors.
  Eigen::VectorXd v;
  if (system_.IsJacobianSymmetric()) {
    const double theta = probe->SmallestEigenvalueAt(y);
    point->crossing_eigenvalue = theta;
    if (std::isfinite(theta)) v = probe->vector();
  }
  if (v.size() == 0) {
    const SpectralAnalysis spectrum = probe->SpectrumAt(y, true);
    if (!spectrum.success || spectrum.eigenvectors.cols() <= m) {
      point->message += "; eigenvectors unavailable: " + spectrum.message;
      point->converged = false;
      return false;
    }
    point->crossing_eigenvalue = spectrum.eigenvalues(m);
    v = spectrum.eigenvectors.col(m);
  }
  v.normalize();
  // Sign convention: positive observable, else a positive largest entry.
  const double observable = system_.Observable(v);
  Eigen::Index largest = 0;
  v.cwiseAbs().maxCoeff(&largest);
  if (observable < 0.0 || (observable == 0.0 && v(largest) < 0.0)) v = -v;
  point->null_vector = v;
  Eigen::VectorXd derivative(n);
  system_.ParameterDerivative(point->state, point->parameter, derivative);
  const double derivative_norm = derivative.norm();
  point->parameter_derivative_projection = derivative_norm > 0.0 ? v.dot(derivative) / derivative_norm : 0.0;
  return true;
}

void BifurcationLocator::Classify(const BranchPoint& before, const BranchPoint& after, bool double_crossing,
                                  SpecialPoint* point) const {
  const int n = system_.Dimension();
  if (double_crossing) {
    point->type = SpecialPointType::kMultiple;
    return;
  }
  if (before.tangent(n) * after.tangent(n) < 0.0) {
    point->type = SpecialPointType::kFold;
    return;
  }
  const Eigen::VectorXd& v = point->null_vector;
  for (const Symmetry& symmetry : system_.Symmetries()) {
    const double state_scale = 1.0 + point->state.norm();
    const bool invariant = (symmetry.signs.cwiseProduct(point->state) - point->state).norm() <= 1e-9 * state_scale;
    const bool odd = (symmetry.signs.cwiseProduct(v) + v).norm() <= 1e-6;
    if (invariant && odd) {
      point->broken_symmetry = symmetry.name;
      point->null_vector_parity = -1;
      point->type = SpecialPointType::kPitchfork;
      return;
    }
  }
  const Eigen::VectorXd tangent = (before.tangent + after.tangent).normalized();
  const BranchPointNormalForm form = NormalFormAt(*point, tangent);
  point->type = (form.success && form.relative_a2 <= options_.pitchfork_a2_tolerance)
                    ? SpecialPointType::kPitchfork
                    : SpecialPointType::kTranscritical;
}

BranchPointNormalForm BifurcationLocator::NormalFormAt(const SpecialPoint& point,
                                                       const Eigen::VectorXd& tangent) const {
  const ParameterizedSystem& system = system_;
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
  return ComputeBranchPointNormalForm(system, y, point.null_vector, left, tangent, options_.derivative_step);
}

}  // namespace platebif
