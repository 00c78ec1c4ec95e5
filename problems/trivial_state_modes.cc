#include "problems/trivial_state_modes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/linalg/generalized_eigen.h"
#include "core/linalg/symmetric_inertia.h"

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

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", value);
  return text;
}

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

std::string InconsistencyOf(const Eigen::MatrixXd& tangent, const Eigen::MatrixXd& mass, double load,
                            const Eigen::VectorXd& varpi_squared, double aspect_ratio) {
  const double condition = MassConditionLowerBound(mass);
  const std::string narrow = aspect_ratio < kNarrowAspectRatio
                                 ? "; plate.c = " + Number(aspect_ratio) +
                                       " is narrow: K_b's width terms grow as c^-4 (docs/model.md 3), so a larger "
                                       "plate.c or fewer functions across (ritz.ny) may be needed"
                                 : "";
  const std::string advice =
      ": the discretization has lost definiteness in floating point (scaled condition numbers: M >= " +
      Number(condition) + ", K_T >= " + Number(MassConditionLowerBound(tangent)) +
      "); use fewer functions (ritz.nx, ritz.ny, ritz.degree) or ritz.basis legendre" + narrow;
  const int negative = static_cast<int>((varpi_squared.array() < 0.0).count());
  if (load == 0.0 && negative > 0) {
    return "internal consistency failure: varpi_1^2 = " + Number(varpi_squared(0)) +
           " < 0 at zero load, where the straight plate is provably stable (docs/model.md 3)" + advice;
  }
  if (condition > kMassConditionLimit) {
    return "refused: scaled cond(M) >= " + Number(condition) + " > " + Number(kMassConditionLimit) +
           ", beyond double precision for the lowest frequencies" + advice;
  }
  const Eigen::LLT<Eigen::MatrixXd> definite(tangent);
  const int expected = definite.info() == Eigen::Success ? 0 : ComputeInertia(tangent).negative;
  if (negative != expected) {
    return "internal consistency failure: " + std::to_string(negative) + " varpi^2 < 0 but K_T has " +
           std::to_string(expected) + " negative eigenvalue(s)" + advice;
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
                                           const InterruptPoll& interrupt_requested) {
  if (count < 1) {
    throw std::invalid_argument("ComputeTrivialStateModes: count = " + std::to_string(count) +
                                ". Violated: count >= 1");
  }
  if (!std::isfinite(load)) throw std::invalid_argument("ComputeTrivialStateModes: load not finite");
  TrivialStateModes modes;
  const Eigen::MatrixXd tangent = model.BendingMatrix() + load * model.LoadMatrix();
  // One scratch for both pencils of this size (bench/RESULTS.md, "Heap settings").
  GeneralizedEigenWorkspace workspace;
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
  const std::string inconsistency =
      InconsistencyOf(tangent, model.MassMatrix(), load, vibration.eigenvalues, model.parameters().aspect_ratio);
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
  modes.success = true;
  modes.status = RunStatus::kCompleted;
  modes.message = "ok";
  return modes;
}

}  // namespace platebif
