#include "problems/trivial_state_modes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/linalg/generalized_eigen.h"
#include "core/linalg/symmetric_inertia.h"
#include "core/ritz/ritz_family.h"
#include "io/report_format.h"

namespace platebif {
namespace {

constexpr double kOffParityTolerance = 1e-8;

// At this lower bound of the scaled cond(M) (MassConditionLowerBound), 1 / eps,
// M is singular to rounding: its functions are dependent in double precision.
// Below it the reversed pencil (core/linalg/generalized_eigen.h) keeps the lowest
// eigenvalues (the corner-enriched 14 x 14 basis at nu = -0.9 shows 5e14 and
// still gives its critical loads to 1e-8). The bound is weak (the graded
// 36 x 60 degree-14 basis, which gave varpi_1^2 = -7.1e5 for a plate at rest,
// shows 29): the checks that catch such a basis are the zero-load and the
// inertia ones below.
constexpr double kMassConditionLimit = 1.0 / std::numeric_limits<double>::epsilon();

// The messages' numbers: three significant digits for condition numbers and
// c, six for the values checked against the strip bounds (io/report_format.h).
std::string Number(double value) { return FormatForReport(value, 3); }
std::string Precise(double value) { return FormatForReport(value, 6); }

// The discretization's own consistency (docs/model.md 3): M is positive
// definite, so the number of varpi^2 < 0 equals the number of negative
// eigenvalues of K_T alone (Sylvester's law of inertia), and at zero load,
// where K_T = K_b is positive definite for a clamped root, there are none.
// "" if consistent, else why not.
// A narrow plate (c below kNarrowAspectRatio) is named with its c: K_b's width
// terms grow as c^-4 (docs/model.md 3), so the plate's own c is the likely
// cause (measured: c = 1e-3 fails in every basis at the default sizes, c = 5e-3
// with 24 x 24 functions), the option the user set.
constexpr double kNarrowAspectRatio = 0.01;

// The ritz.basis value that made this basis.
std::string BasisName(const TensorProductBasis& basis) {
  if (basis.enrichment() != nullptr) return "enriched";
  const std::string family = basis.x_family().Name();
  return family.substr(0, family.find('-'));
}

// Why a discretization that contradicts itself failed, in the options the
// user set.
std::string Remedy(const PlateModel& model) {
  const TensorProductBasis& basis = model.basis();
  const std::string c = Number(model.parameters().aspect_ratio);
  const std::string narrow = model.parameters().aspect_ratio < kNarrowAspectRatio
                                 ? "; plate.c = " + c +
                                       " is narrow: K_b's width terms grow as c^-4 (docs/model.md 3), so a larger "
                                       "plate.c or fewer functions across (ritz.ny) may be needed"
                                 : "";
  // Only the options that apply: ritz.degree is the graded basis's, and the
  // Legendre basis is the remedy of the other two, not of itself.
  const std::string name = BasisName(basis);
  const std::string fewer = name == "graded" ? "(ritz.nx, ritz.ny, ritz.degree)" : "(ritz.nx, ritz.ny)";
  const std::string other = name == "legendre" ? "" : " or ritz.basis legendre";
  return "double precision cannot represent this plate with this basis (plate.c = " + c + ", ritz.basis " + name +
         ", ritz.nx = " + std::to_string(basis.x_size()) + ", ritz.ny = " + std::to_string(basis.y_family().Size()) +
         "); use fewer functions " + fewer + other + narrow;
}

// The factorizations are made in `workspace`'s storage.
std::string InconsistencyOf(const Eigen::Ref<const Eigen::MatrixXd>& tangent, const PlateModel& model, double load,
                            const Eigen::VectorXd& varpi_squared, GeneralizedEigenWorkspace* workspace) {
  const double condition = MassConditionLowerBound(model.MassMatrix(), workspace);
  // Infinite exactly when K_T's Cholesky factorization fails (or a pivot
  // underflows, which the inertia below then counts exactly).
  const double tangent_condition = MassConditionLowerBound(tangent, workspace);
  const std::string advice =
      ": the discretization has lost definiteness in floating point (scaled condition numbers: M >= " +
      Number(condition) + ", K_T >= " + Number(tangent_condition) + "): " + Remedy(model);
  const int negative = static_cast<int>((varpi_squared.array() < 0.0).count());
  if (load == 0.0 && negative > 0) {
    return "internal consistency failure: varpi_1^2 = " + Number(varpi_squared(0)) +
           " < 0 at zero load, where the straight plate is provably stable (docs/model.md 3)" + advice;
  }
  if (condition > kMassConditionLimit) {
    return "refused: scaled cond(M) >= " + Number(condition) + " > " + Number(kMassConditionLimit) +
           ", beyond double precision for the lowest frequencies" + advice;
  }
  const int expected = std::isfinite(tangent_condition) ? 0 : ComputeInertia(tangent).negative;
  if (negative != expected) {
    return "internal consistency failure: " + std::to_string(negative) + " varpi^2 < 0 but K_T has " +
           std::to_string(expected) + " negative eigenvalue(s)" + advice;
  }
  return "";
}

// The strip bounds of docs/model.md 7. With u = W_xixi, v = W_etaeta / c^2,
// s = W_xieta / c the bending integrand of docs/model.md 3 is
// u^2 + v^2 + 2 nu u v + 2 (1 - nu) s^2 >= (1 - nu^2) u^2, so every plate's
// Rayleigh quotient is at least (1 - nu^2) times the clamped-free beam's (each
// eta slice is a beam); a Ritz value lies above the plate's own. And W = f(xi)
// makes the plate a beam, so where the eta functions span the constant, the
// Ritz value lies below the strip's Ritz value on the same xi family.
// kBeamVarpiSquared = (beta L)^4, beta L = 1.8751040687119612 the first root
// of cos x cosh x = -1 (varpi_1 = 3.51602, docs/model.md 7); kGreenhillLoad is
// the heavy column's p_c (docs/model.md 7).
constexpr double kBeamVarpiSquared = 12.362363368326190;
constexpr double kGreenhillLoad = 7.837347438943;
// A basis that has lost definiteness misses these bounds by O(1) (measured:
// 21.6 and 3.1 for [11.25, 12.36]); the rounding of a lowest eigenvalue that
// holds is below 1e-10 relative at the documented sizes.
constexpr double kBoundSlack = 1e-6;

struct StripBounds {
  double varpi_squared_lower = 0.0, varpi_squared_upper = 0.0;  // upper: +inf without the strip in the span
  double load_lower = 0.0, load_upper = 0.0;                    // translation's p_c
};

// int f_i^(order) f_j^(order) weight(xi) over the family's exact rule.
Eigen::MatrixXd FamilyGram(const RitzFamily1D& family, int order, double (*weight)(double)) {
  const QuadratureRule rule = family.ExactRule(2, 1);
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(family.Size(), family.Size());
  Eigen::VectorXd values(family.Size());
  for (int p = 0; p < rule.points.size(); ++p) {
    family.Evaluate(rule.points(p), order, values);
    gram.noalias() += rule.weights(p) * weight(rule.points(p)) * values * values.transpose();
  }
  return gram;
}

double One(double) { return 1.0; }
double FromTip(double xi) { return 1.0 - xi; }  // -(xi - 1), the translation prestress (docs/model.md 3)

// The lowest lambda of A v = lambda B v, A positive definite, as 1 / the
// largest mu of B v = mu A v (A's Cholesky, not the ill-conditioned B's).
double LowestReversed(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(b, a, Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success) return std::numeric_limits<double>::quiet_NaN();
  return 1.0 / solver.eigenvalues().maxCoeff();
}

// Whether the selected eta functions span the constant: 1 - b^T M_y^-1 b,
// b_i = int g_i, is the squared L2 distance of 1 from their span.
bool SpansConstant(const TensorProductBasis& basis) {
  const Eigen::MatrixXd full = FamilyGram(basis.y_family(), 0, One);
  const std::vector<int>& selected = basis.y_indices();
  const int size = static_cast<int>(selected.size());
  Eigen::MatrixXd gram(size, size);
  Eigen::VectorXd integral(size);
  const QuadratureRule rule = basis.y_family().ExactRule(2, 0);
  Eigen::VectorXd values(basis.y_family().Size()), sums = Eigen::VectorXd::Zero(basis.y_family().Size());
  for (int p = 0; p < rule.points.size(); ++p) {
    basis.y_family().Evaluate(rule.points(p), 0, values);
    sums += rule.weights(p) * values;
  }
  for (int i = 0; i < size; ++i) {
    integral(i) = sums(selected[i]);
    for (int j = 0; j < size; ++j) gram(i, j) = full(selected[i], selected[j]);
  }
  return 1.0 - integral.dot(gram.ldlt().solve(integral)) < 1e-10;
}

StripBounds BoundsOf(const PlateModel& model) {
  const TensorProductBasis& basis = model.basis();
  const double nu = model.parameters().poisson_ratio;
  StripBounds bounds;
  bounds.varpi_squared_lower = (1.0 - nu * nu) * kBeamVarpiSquared;
  bounds.load_lower = (1.0 - nu * nu) * kGreenhillLoad;
  bounds.varpi_squared_upper = bounds.load_upper = std::numeric_limits<double>::infinity();
  if (!SpansConstant(basis)) return bounds;
  const Eigen::MatrixXd bending = FamilyGram(basis.x_family(), 2, One);
  bounds.varpi_squared_upper = LowestReversed(bending, FamilyGram(basis.x_family(), 0, One));
  bounds.load_upper = LowestReversed(bending, FamilyGram(basis.x_family(), 1, FromTip));
  return bounds;
}

bool Outside(double value, double lower, double upper) {
  return !(value >= lower * (1.0 - kBoundSlack) && value <= upper * (1.0 + kBoundSlack));
}

std::string OutsideMessage(const std::string& what, double value, double lower, double upper, const PlateModel& model) {
  return "internal consistency failure: " + what + " = " + Precise(value) + " lies outside [" + Precise(lower) + ", " +
         Precise(upper) +
         "], the clamped-free strip's bounds with D (1 - nu^2) and with D on this xi family (docs/model.md 7): " +
         Remedy(model);
}

// "" when the first frequency at zero load and the first critical load of a
// translation lie inside the strip bounds, else why not.
std::string StripBoundViolation(const PlateModel& model, double load, const TrivialStateModes& modes) {
  const StripBounds bounds = BoundsOf(model);
  if (load == 0.0 && !modes.frequencies.empty()) {
    const double first = modes.frequencies.front().varpi_squared;
    if (Outside(first, bounds.varpi_squared_lower, bounds.varpi_squared_upper)) {
      return OutsideMessage("varpi_1^2 at zero load", first, bounds.varpi_squared_lower, bounds.varpi_squared_upper,
                            model);
    }
  }
  if (model.parameters().kind == SceneKind::kTranslation && !modes.critical_loads.empty()) {
    const double first = modes.critical_loads.front().load;
    if (Outside(first, bounds.load_lower, bounds.load_upper)) {
      return OutsideMessage("the first critical load p_c", first, bounds.load_lower, bounds.load_upper, model);
    }
  }
  return "";
}

// The functions of a subspace give a Ritz value no lower than the whole
// basis's (the minimum of the Rayleigh quotient over fewer functions,
// docs/model.md 3): K_b, M and G restricted to the tensor functions with the
// first kNestedEtaFunctions selected eta functions (the constant and the
// anticlastic quadratic for the polynomial families) are such a subspace, and
// are well conditioned at every c (measured: Legendre 32 x 4 at c = 1e-3). A
// basis whose lowest value lies above its own subspace's has lost it to
// rounding, inside the strip bounds (measured: Legendre 24 x 24 at
// c = 0.007, varpi_1^2 = 11.73 against 11.276 for its 24 x 4 subspace and
// 11.2613 converged).
constexpr int kNestedEtaFunctions = 3;

Eigen::MatrixXd Restricted(const Eigen::MatrixXd& matrix, const std::vector<int>& indices) {
  Eigen::MatrixXd restricted(indices.size(), indices.size());
  for (size_t i = 0; i < indices.size(); ++i) {
    for (size_t j = 0; j < indices.size(); ++j) restricted(i, j) = matrix(indices[i], indices[j]);
  }
  return restricted;
}

// "" when the first frequency at zero load and the first critical load lie at
// or below their values on the basis's own subspace, else why not.
std::string SubspaceBoundViolation(const PlateModel& model, double load, const TrivialStateModes& modes) {
  const TensorProductBasis& basis = model.basis();
  const int across = basis.y_selected_size();
  if (across <= kNestedEtaFunctions) return "";
  std::vector<int> indices;
  for (int i = 0; i < basis.x_size(); ++i) {
    for (int j = 0; j < kNestedEtaFunctions; ++j) indices.push_back(i * across + j);
  }
  const Eigen::MatrixXd bending = Restricted(model.BendingMatrix(), indices);
  const std::string subspace = "the Ritz value of the same basis with only its first " +
                               std::to_string(kNestedEtaFunctions) +
                               " eta functions (fewer functions cannot give a lower value, docs/model.md 3): ";
  if (load == 0.0 && !modes.frequencies.empty()) {
    const double first = modes.frequencies.front().varpi_squared;
    const double bound = LowestReversed(bending, Restricted(model.MassMatrix(), indices));
    if (first > bound * (1.0 + kBoundSlack)) {
      return "internal consistency failure: varpi_1^2 at zero load = " + Precise(first) + " lies above " +
             Precise(bound) + ", " + subspace + Remedy(model);
    }
  }
  if (!modes.critical_loads.empty()) {
    const double first = modes.critical_loads.front().load;
    const double bound = LowestReversed(bending, -Restricted(model.LoadMatrix(), indices));
    if (bound > 0.0 && first > bound * (1.0 + kBoundSlack)) {
      return "internal consistency failure: the first critical load " + Precise(first) + " lies above " +
             Precise(bound) + ", " + subspace + Remedy(model);
    }
  }
  return "";
}

}  // namespace

std::string ToString(ModeSymmetry symmetry) {
  switch (symmetry) {
    case ModeSymmetry::kSymmetric: return "symmetric";
    case ModeSymmetry::kAntisymmetric: return "antisymmetric";
    case ModeSymmetry::kMixed: return "mixed";
  }
  return "unknown";
}

ModeSymmetry ClassifyEtaSymmetry(const TensorProductBasis& basis, const Eigen::VectorXd& coefficients) {
  if (coefficients.size() != basis.Size()) {
    throw std::invalid_argument("ClassifyEtaSymmetry: " + std::to_string(coefficients.size()) +
                                " coefficients for a basis of " + std::to_string(basis.Size()) +
                                ". Violated: equal sizes");
  }
  double largest = 0.0, largest_even = 0.0, largest_odd = 0.0;
  for (int k = 0; k < basis.Size(); ++k) {
    const double magnitude = std::abs(coefficients(k));
    largest = std::max(largest, magnitude);
    const int parity = basis.YParity(k);
    if (parity == 0 && magnitude > 0.0) return ModeSymmetry::kMixed;
    if (parity > 0) largest_even = std::max(largest_even, magnitude);
    if (parity < 0) largest_odd = std::max(largest_odd, magnitude);
  }
  if (largest_odd <= kOffParityTolerance * largest) return ModeSymmetry::kSymmetric;
  if (largest_even <= kOffParityTolerance * largest) return ModeSymmetry::kAntisymmetric;
  return ModeSymmetry::kMixed;
}

std::optional<double> NaturalFrequency::Varpi() const {
  if (Unstable()) return std::nullopt;
  return std::sqrt(varpi_squared);
}

TrivialStateModes ComputeTrivialStateModes(const PlateModel& model, double load, int count,
                                           const InterruptPoll& interrupt_requested,
                                           GeneralizedEigenWorkspace* solve_workspace) {
  if (count < 1) {
    throw std::invalid_argument("ComputeTrivialStateModes: count = " + std::to_string(count) +
                                ". Violated: count >= 1");
  }
  if (!std::isfinite(load)) throw std::invalid_argument("ComputeTrivialStateModes: load not finite");
  TrivialStateModes modes;
  // One scratch for both pencils and K_T (bench/RESULTS.md, "Heap settings"),
  // the caller's when given: its blocks keep the largest size of the caller's runs.
  GeneralizedEigenWorkspace own;
  GeneralizedEigenWorkspace& workspace = solve_workspace != nullptr ? *solve_workspace : own;
  const int n = model.Size();
  Eigen::Map<Eigen::MatrixXd> tangent = workspace.caller.Matrix(0, n, n);
  tangent = model.BendingMatrix() + load * model.LoadMatrix();
  const SymmetricEigenResult vibration = SolveGeneralizedSymmetric(
      tangent, model.MassMatrix(), true, std::numeric_limits<double>::quiet_NaN(), 0, interrupt_requested, &workspace);
  if (vibration.status == RunStatus::kInterrupted || StopRequested(interrupt_requested)) {
    modes.status = RunStatus::kInterrupted;
    modes.message = kInterruptedMessage;
    return modes;
  }
  if (!vibration.success) {
    modes.message = "natural frequencies: " + vibration.message;
    return modes;
  }
  const std::string inconsistency = InconsistencyOf(tangent, model, load, vibration.eigenvalues, &workspace);
  if (!inconsistency.empty()) {
    modes.message = inconsistency;
    return modes;
  }
  const int frequency_count = std::min<int>(count, static_cast<int>(vibration.eigenvalues.size()));
  for (int j = 0; j < frequency_count; ++j) {
    modes.frequencies.push_back({vibration.eigenvalues(j),
                                 ClassifyEtaSymmetry(model.basis(), vibration.eigenvectors.col(j)),
                                 vibration.eigenvectors.col(j)});
  }
  const SymmetricEigenResult buckling =
      SolveBucklingEigenproblem(model.BendingMatrix(), model.LoadMatrix(), true, interrupt_requested, &workspace);
  if (buckling.status == RunStatus::kInterrupted) {
    modes.frequencies.clear();
    modes.status = RunStatus::kInterrupted;
    modes.message = kInterruptedMessage;
    return modes;
  }
  if (!buckling.success) {
    modes.message = "critical loads: " + buckling.message;
    return modes;
  }
  for (int j = 0; j < buckling.eigenvalues.size() && static_cast<int>(modes.critical_loads.size()) < count; ++j) {
    if (buckling.eigenvalues(j) <= 0.0) continue;
    modes.critical_loads.push_back({buckling.eigenvalues(j),
                                    ClassifyEtaSymmetry(model.basis(), buckling.eigenvectors.col(j)),
                                    buckling.eigenvectors.col(j)});
  }
  std::string violation = StripBoundViolation(model, load, modes);
  if (violation.empty()) violation = SubspaceBoundViolation(model, load, modes);
  if (!violation.empty()) {
    modes.frequencies.clear();
    modes.critical_loads.clear();
    modes.message = violation;
    return modes;
  }
  modes.success = true;
  modes.status = RunStatus::kCompleted;
  modes.message = "ok";
  return modes;
}

}  // namespace platebif
