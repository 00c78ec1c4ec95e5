#include "core/ritz/bspline_family.h"

#include "io/report_format.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace platebif {
namespace {

// Every digit: a rejected value must read back as itself.
std::string Describe(double value) { return FormatForReport(value, 17); }

constexpr int kMaxDegree = 20;
constexpr double kMirrorTolerance = 1e-14;

// The rules of IsValid in three groups, each the message of the first
// broken rule or empty.
std::string MeshProblem(const BSplineFamily::Options& options) {
  if (options.degree < 1 || options.degree > kMaxDegree) {
    return "BSplineFamily::Options::degree = " + std::to_string(options.degree) +
           ". Violated: 1 <= degree <= " + std::to_string(kMaxDegree);
  }
  if (options.breakpoints.size() < 2) {
    return "BSplineFamily::Options::breakpoints has " + std::to_string(options.breakpoints.size()) +
           " entries. Violated: at least 2 (one span)";
  }
  if (options.breakpoints.front() != 0.0 || options.breakpoints.back() != 1.0) {
    return "BSplineFamily::Options::breakpoints = [" + Describe(options.breakpoints.front()) + ", ..., " +
           Describe(options.breakpoints.back()) + "]. Violated: first 0 and last 1";
  }
  for (std::size_t k = 1; k < options.breakpoints.size(); ++k) {
    if (!(options.breakpoints[k] > options.breakpoints[k - 1])) {
      return "BSplineFamily::Options::breakpoints[" + std::to_string(k) + "] = " + Describe(options.breakpoints[k]) +
             ". Violated: strictly increasing";
    }
  }
  if (options.continuity < -1 || options.continuity > options.degree - 1) {
    return "BSplineFamily::Options::continuity = " + std::to_string(options.continuity) +
           ". Violated: continuity = -1 (maximal) or 0 <= continuity <= degree - 1";
  }
  const int max_clamp = std::min(2, options.degree);
  for (const auto& [field, order] : {std::pair<const char*, int>{"left_clamp_order", options.left_clamp_order},
                                     std::pair<const char*, int>{"right_clamp_order", options.right_clamp_order}}) {
    if (order < 0 || order > max_clamp) {
      return std::string("BSplineFamily::Options::") + field + " = " + std::to_string(order) +
             ". Violated: 0 <= clamp order <= min(2, degree)";
    }
  }
  return "";
}

// Refinement knots: only at a free end, inside its end span, distinct.
std::string RefinementProblem(const BSplineFamily::Options& options) {
  const double x1 = options.breakpoints[1], x_last_interior = options.breakpoints[options.breakpoints.size() - 2];
  for (const auto& [field, knots, low, high, clamp] :
       {std::tuple<const char*, const std::vector<double>*, double, double, int>{
            "left_refinement", &options.left_refinement, 0.0, x1, options.left_clamp_order},
        std::tuple<const char*, const std::vector<double>*, double, double, int>{
            "right_refinement", &options.right_refinement, x_last_interior, 1.0, options.right_clamp_order}}) {
    if (!knots->empty() && clamp != 0) {
      return std::string("BSplineFamily::Options::") + field + " has " + std::to_string(knots->size()) +
             " knots at an end with clamp order " + std::to_string(clamp) +
             ". Violated: refinement only at a free end (clamp order 0)";
    }
    for (std::size_t k = 0; k < knots->size(); ++k) {
      const double tau = (*knots)[k];
      if (!(tau > low && tau < high)) {
        return std::string("BSplineFamily::Options::") + field + "[" + std::to_string(k) + "] = " + Describe(tau) +
               ". Violated: " + Describe(low) + " < knot < " + Describe(high) + " (inside the end span)";
      }
      for (std::size_t l = 0; l < k; ++l) {
        if ((*knots)[l] == tau) {
          return std::string("BSplineFamily::Options::") + field + "[" + std::to_string(k) + "] = " + Describe(tau) +
                 ". Violated: distinct knots";
        }
      }
    }
  }
  return "";
}

// symmetrize: a mirror-symmetric mesh and refinement.
std::string SymmetryProblem(const BSplineFamily::Options& options) {
  if (!options.symmetrize) return "";
  if (options.left_clamp_order != options.right_clamp_order) {
    return "BSplineFamily::Options::symmetrize with left_clamp_order = " + std::to_string(options.left_clamp_order) +
           ", right_clamp_order = " + std::to_string(options.right_clamp_order) + ". Violated: equal clamp orders";
  }
  const std::size_t last = options.breakpoints.size() - 1;
  for (std::size_t k = 0; k <= last; ++k) {
    if (std::abs(options.breakpoints[k] + options.breakpoints[last - k] - 1.0) > kMirrorTolerance) {
      return "BSplineFamily::Options::symmetrize with breakpoints[" + std::to_string(k) +
             "] = " + Describe(options.breakpoints[k]) + ". Violated: mirror-symmetric mesh, x_k + x_{S-k} = 1";
    }
  }
  bool mirrored = options.left_refinement.size() == options.right_refinement.size();
  for (std::size_t k = 0; mirrored && k < options.left_refinement.size(); ++k) {
    mirrored = std::abs(options.left_refinement[k] + options.right_refinement[k] - 1.0) <= kMirrorTolerance;
  }
  if (!mirrored) {
    return "BSplineFamily::Options::symmetrize with " + std::to_string(options.left_refinement.size()) + " left and " +
           std::to_string(options.right_refinement.size()) +
           " right refinement knots. Violated: right_refinement[k] = 1 - left_refinement[k]";
  }
  return "";
}

}  // namespace

bool BSplineFamily::Options::IsValid(std::string* error) const {
  // In order: the refinement rules read the mesh the first group checks.
  std::string problem = MeshProblem(*this);
  if (problem.empty()) problem = RefinementProblem(*this);
  if (problem.empty()) problem = SymmetryProblem(*this);
  if (problem.empty()) return true;
  if (error) *error = problem;
  return false;
}

BSplineFamily::BSplineFamily(Options options) : options_(std::move(options)) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
  const int p = options_.degree;
  continuity_ = options_.continuity < 0 ? p - 1 : options_.continuity;
  const int multiplicity = p - continuity_;
  knots_.assign(p + 1, 0.0);
  for (int s = 1; s < SpanCount(); ++s) knots_.insert(knots_.end(), multiplicity, options_.breakpoints[s]);
  knots_.insert(knots_.end(), p + 1, 1.0);
  mesh_points_ = options_.breakpoints;
  mesh_points_.insert(mesh_points_.end(), options_.left_refinement.begin(), options_.left_refinement.end());
  mesh_points_.insert(mesh_points_.end(), options_.right_refinement.begin(), options_.right_refinement.end());
  std::sort(mesh_points_.begin(), mesh_points_.end());

  const int count = BSplineCount();
  const int left_count = static_cast<int>(options_.left_refinement.size());
  const int right_count = static_cast<int>(options_.right_refinement.size());
  const int raw_count = count + left_count + right_count;
  const int first = options_.left_clamp_order;
  const int last = count - 1 - options_.right_clamp_order;  // inclusive
  const int kept = last - first + 1;
  if (kept < 1) {
    throw std::invalid_argument("BSplineFamily: " + std::to_string(count) + " B-splines less " +
                                std::to_string(options_.left_clamp_order + options_.right_clamp_order) +
                                " removed by the boundary conditions leave none. Violated: B-spline count > "
                                "left_clamp_order + right_clamp_order");
  }
  const int dimension = SpaceDimension();
  if (options_.mode_count < 0 || options_.mode_count > dimension) {
    throw std::invalid_argument("BSplineFamily::Options::mode_count = " + std::to_string(options_.mode_count) +
                                ". Violated: 0 <= mode_count <= " + std::to_string(dimension) +
                                " (the dimension of the spline space)");
  }
  combination_ = Eigen::MatrixXd::Zero(dimension, raw_count);
  if (!options_.symmetrize) {
    int row = 0;
    for (int j = first; j <= last; ++j) combination_(row++, j) = 1.0;
    for (int k = 0; k < left_count + right_count; ++k) combination_(row++, count + k) = 1.0;
    parity_.assign(dimension, 0);
  } else {
    const double root_half = std::sqrt(0.5);
    int row = 0;
    const auto add_pair = [&](int column, int mirror) {
      combination_(row, column) = root_half;
      combination_(row, mirror) = root_half;
      parity_.push_back(+1);
      ++row;
      combination_(row, column) = root_half;
      combination_(row, mirror) = -root_half;
      parity_.push_back(-1);
      ++row;
    };
    // Truncated powers first, so that an odd middle B-spline comes last and
    // parities alternate throughout.
    for (int k = 0; k < left_count; ++k) add_pair(count + k, count + left_count + k);
    for (int j = first; j < count - 1 - j; ++j) add_pair(j, count - 1 - j);
    if (row < dimension) {  // odd count: the middle B-spline is its own mirror image
      combination_(row, (count - 1) / 2) = 1.0;
      parity_.push_back(+1);
    }
  }
  if (options_.representation == Options::Representation::kModal) MakeModal();
}

int BSplineFamily::SpaceDimension() const {
  return BSplineCount() - options_.left_clamp_order - options_.right_clamp_order +
         static_cast<int>(options_.left_refinement.size() + options_.right_refinement.size());
}

void BSplineFamily::MakeModal() {
  // Gram matrices of the current functions: M = int f f, K = int f'' f''.
  const int kept = Size();
  const QuadratureRule rule = ExactRule(2, 0);
  Eigen::MatrixXd values(kept, rule.points.size()), second(kept, rule.points.size());
  for (int q = 0; q < rule.points.size(); ++q) {
    Evaluate(rule.points(q), 0, values.col(q));
    Evaluate(rule.points(q), 2, second.col(q));
  }
  const Eigen::VectorXd root_weights = rule.weights.cwiseSqrt();
  values = values * root_weights.asDiagonal();
  second = second * root_weights.asDiagonal();
  const Eigen::MatrixXd mass = values * values.transpose();
  const Eigen::MatrixXd norm = mass + second * second.transpose();

  // One parity class at a time, so every mode keeps an exact parity. M v =
  // sigma (K + M) v keeps the definite matrix on the right; kappa = 1/sigma - 1
  // ascends as sigma descends. Even where rounding blurs sigma, the columns of
  // V are (K + M)-orthonormal to rounding: the new basis is well conditioned.
  std::vector<int> classes = options_.symmetrize ? std::vector<int>{+1, -1} : std::vector<int>{0};
  std::vector<Eigen::MatrixXd> modes;  // rows: new functions as combinations of the raw ones
  for (const int parity : classes) {
    std::vector<int> members;
    for (int k = 0; k < kept; ++k) {
      if (parity_[k] == parity) members.push_back(k);
    }
    const int m = static_cast<int>(members.size());
    Eigen::MatrixXd block_mass(m, m), block_norm(m, m), block_combination(m, combination_.cols());
    for (int a = 0; a < m; ++a) {
      block_combination.row(a) = combination_.row(members[a]);
      for (int b = 0; b < m; ++b) {
        block_mass(a, b) = mass(members[a], members[b]);
        block_norm(a, b) = norm(members[a], members[b]);
      }
    }
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(block_mass, block_norm,
                                                                           Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
    if (solver.info() != Eigen::Success) {
      throw std::runtime_error("BSplineFamily: the modal eigenproblem of '" + options_.name + "' did not converge");
    }
    Eigen::MatrixXd vectors = solver.eigenvectors().rowwise().reverse();  // ascending kappa
    for (int j = 0; j < m; ++j) {
      Eigen::Index largest = 0;
      vectors.col(j).cwiseAbs().maxCoeff(&largest);
      if (vectors(largest, j) < 0.0) vectors.col(j) *= -1.0;
    }
    modes.push_back(vectors.transpose() * block_combination);
  }
  int total = kept;
  if (options_.mode_count > 0) total = options_.mode_count;
  Eigen::MatrixXd combination(total, combination_.cols());
  std::vector<int> parity;
  if (!options_.symmetrize) {
    combination = modes[0].topRows(total);
    parity.assign(total, 0);
  } else {
    // Interleave: symmetric 0, antisymmetric 0, symmetric 1, ...
    for (int k = 0; k < total; ++k) {
      const int cls = k % 2, index = k / 2;
      combination.row(k) = modes[cls].row(index);
      parity.push_back(cls == 0 ? +1 : -1);
    }
  }
  combination_ = std::move(combination);
  parity_ = std::move(parity);
}

QuadratureRule BSplineFamily::ExactRule(int factor_count, int weight_degree) const {
  const QuadratureRule span_rule = GaussLegendreExactForDegree(factor_count * options_.degree + weight_degree);
  const int m = static_cast<int>(span_rule.points.size());
  const int spans = static_cast<int>(mesh_points_.size()) - 1;
  QuadratureRule rule;
  rule.points.resize(m * spans);
  rule.weights.resize(m * spans);
  for (int s = 0; s < spans; ++s) {
    const double a = mesh_points_[s], length = mesh_points_[s + 1] - a;
    for (int q = 0; q < m; ++q) {
      rule.points(s * m + q) = a + length * span_rule.points(q);
      rule.weights(s * m + q) = length * span_rule.weights(q);
    }
  }
  return rule;
}

int BSplineFamily::FindSpan(double x) const {
  const std::vector<double>& b = options_.breakpoints;
  if (x >= b.back()) return SpanCount() - 1;
  if (x <= b.front()) return 0;
  // First breakpoint > x, minus one: x_s <= x < x_{s+1}.
  return static_cast<int>(std::upper_bound(b.begin(), b.end(), x) - b.begin()) - 1;
}

void BSplineFamily::LocalDerivatives(double x, int span, int max_order, Eigen::MatrixXd* ders) const {
  // The NURBS Book (Piegl & Tiller), algorithm A2.3, with knot index i the
  // last copy of the span's left breakpoint: knots_[i] < knots_[i + 1].
  const int p = options_.degree;
  const int i = FirstBSpline(span) + p;
  const int n = std::min(max_order, p);
  double left[kMaxDegree + 1], right[kMaxDegree + 1];
  double ndu[kMaxDegree + 1][kMaxDegree + 1];
  double a[2][kMaxDegree + 1];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = x - knots_[i + 1 - j];
    right[j] = knots_[i + j] - x;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // knot differences
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  ders->setZero(max_order + 1, p + 1);
  for (int j = 0; j <= p; ++j) (*ders)(0, j) = ndu[j][p];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= n; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      (*ders)(k, r) = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int k = 1; k <= n; ++k) {
    ders->row(k) *= factor;
    factor *= (p - k);
  }
}

void BSplineFamily::EvaluateBSplines(double x, int derivative_order, Eigen::Ref<Eigen::VectorXd> out) const {
  if (derivative_order < 0 || derivative_order > options_.degree) {
    throw std::invalid_argument("BSplineFamily::EvaluateBSplines: derivative_order = " +
                                std::to_string(derivative_order) + ". Violated: 0 <= order <= degree");
  }
  if (out.size() != BSplineCount()) {
    throw std::invalid_argument("BSplineFamily::EvaluateBSplines: output has " + std::to_string(out.size()) +
                                " entries. Violated: BSplineCount() = " + std::to_string(BSplineCount()));
  }
  const int span = FindSpan(x);
  Eigen::MatrixXd ders;
  LocalDerivatives(x, span, derivative_order, &ders);
  out.setZero();
  out.segment(FirstBSpline(span), options_.degree + 1) = ders.row(derivative_order).transpose();
}

void BSplineFamily::EvaluateRaw(double x, int derivative_order, Eigen::Ref<Eigen::VectorXd> raw) const {
  const int p = options_.degree;
  const int count = BSplineCount();
  raw.setZero();
  const int span = FindSpan(x);
  Eigen::MatrixXd ders;
  LocalDerivatives(x, span, derivative_order, &ders);
  raw.segment(FirstBSpline(span), p + 1) = ders.row(derivative_order).transpose();
  // T(x) = (1 - u)_+^p with u = x / tau (left) or (1 - x) / (1 - tau) (right):
  // d^d T / dx^d = p!/(p-d)! (1 - u)_+^(p-d) (-du/dx)^d.
  const auto truncated_power = [&](double u, double du_dx) {
    if (u >= 1.0 || derivative_order > p) return 0.0;
    double value = std::pow(1.0 - u, p - derivative_order);
    for (int d = 0; d < derivative_order; ++d) value *= (p - d) * (-du_dx);
    return value;
  };
  int column = count;
  for (const double tau : options_.left_refinement) raw(column++) = truncated_power(x / tau, 1.0 / tau);
  for (const double tau : options_.right_refinement) {
    raw(column++) = truncated_power((1.0 - x) / (1.0 - tau), -1.0 / (1.0 - tau));
  }
}

void BSplineFamily::Evaluate(double x, int derivative_order, Eigen::Ref<Eigen::VectorXd> out) const {
  if (derivative_order < 0 || derivative_order > 2) {
    throw std::invalid_argument("BSplineFamily::Evaluate: derivative_order = " + std::to_string(derivative_order) +
                                ". Violated: 0 <= order <= 2");
  }
  if (out.size() != Size()) {
    throw std::invalid_argument("BSplineFamily::Evaluate: output has " + std::to_string(out.size()) +
                                " entries. Violated: Size() = " + std::to_string(Size()));
  }
  Eigen::VectorXd raw(combination_.cols());
  EvaluateRaw(x, derivative_order, raw);
  out.noalias() = combination_ * raw;
}

std::vector<double> GeometricLayers(double h, int layers, double ratio, GradedEnds ends) {
  const double h_max = ends == GradedEnds::kBoth ? 0.5 : 1.0;
  if (!(h > 0.0 && h <= h_max)) {
    throw std::invalid_argument("GeometricLayers: h = " + Describe(h) + ". Violated: 0 < h <= " + Describe(h_max));
  }
  if (layers < 0) {
    throw std::invalid_argument("GeometricLayers: layers = " + std::to_string(layers) + ". Violated: layers >= 0");
  }
  if (!(ratio > 0.0 && ratio < 1.0)) {
    throw std::invalid_argument("GeometricLayers: ratio = " + Describe(ratio) + ". Violated: 0 < ratio < 1");
  }
  std::vector<double> left;
  for (int k = layers; k >= 1; --k) left.push_back(h * std::pow(ratio, k));
  std::vector<double> right;
  for (const double x : left) right.push_back(1.0 - x);
  switch (ends) {
    case GradedEnds::kLeft: return left;
    case GradedEnds::kRight: return right;
    case GradedEnds::kBoth: left.insert(left.end(), right.begin(), right.end()); return left;
  }
  return left;
}

std::vector<double> GeometricBreakpoints(int uniform_spans, int layers, double ratio, GradedEnds ends) {
  const int min_spans = ends == GradedEnds::kBoth ? 2 : 1;
  if (uniform_spans < min_spans) {
    throw std::invalid_argument("GeometricBreakpoints: uniform_spans = " + std::to_string(uniform_spans) +
                                ". Violated: uniform_spans >= " + std::to_string(min_spans));
  }
  const double h = 1.0 / uniform_spans;
  std::vector<double> result = GeometricLayers(h, layers, ratio, ends);
  // Uniform points of the left half from k h, the right half as their mirror
  // images, so that a mesh graded at both ends is mirror-symmetric to the bit.
  for (int k = 0; k <= uniform_spans; ++k) {
    if (2 * k < uniform_spans) {
      result.push_back(k * h);
      result.push_back(1.0 - k * h);
    } else if (2 * k == uniform_spans) {
      result.push_back(0.5);
    }
  }
  std::sort(result.begin(), result.end());
  return result;
}

}  // namespace platebif
