#ifndef PLATEBIF_PROBLEMS_TRIVIAL_STATE_MODES_H_
#define PLATEBIF_PROBLEMS_TRIVIAL_STATE_MODES_H_

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/linalg/generalized_eigen.h"
#include "core/ritz/tensor_product_basis.h"
#include "core/run_status.h"
#include "problems/plate_model.h"

namespace platebif {

// Parity of a mode shape about the plate's midline eta = 1/2.
enum class ModeSymmetry { kSymmetric, kAntisymmetric, kMixed };
std::string ToString(ModeSymmetry symmetry);  // "symmetric" / "antisymmetric" / "mixed"

// Symmetric (antisymmetric) when the coefficients of odd (even) eta functions
// are below 1e-8 of the vector's largest coefficient, mixed otherwise. The
// parity blocks of K_T and M decouple exactly, so a computed eigenvector's
// off-parity part is rounding, ~eps cond / gap; 1e-8 leaves room for close
// eigenvalues of opposite parity. Mixed means the basis has functions without
// parity or two modes of opposite parity share an eigenvalue.
ModeSymmetry ClassifyEtaSymmetry(const TensorProductBasis& basis, const Eigen::VectorXd& coefficients);

// One natural vibration of the trivial state W = 0.
struct NaturalFrequency {
  double varpi_squared = 0.0;  // eigenvalue of K_T(0, lambda) phi = varpi^2 M phi
  ModeSymmetry symmetry = ModeSymmetry::kMixed;
  Eigen::VectorXd shape;  // the mode phi's Ritz coefficients, phi^T M phi = 1
  // varpi^2 < 0: the trivial state is unstable in this mode (past a critical load).
  bool Unstable() const { return varpi_squared < 0.0; }
  // Leissa's varpi = omega a^2 sqrt(rho h / D) (docs/model.md 3); nullopt when unstable.
  std::optional<double> Varpi() const;
};

// One critical load of the trivial branch: (K_b + lambda G) v = 0.
struct CriticalLoad {
  double load = 0.0;  // lambda: p (translation) or gamma^2 (rotation), > 0
  ModeSymmetry symmetry = ModeSymmetry::kMixed;
  Eigen::VectorXd shape;  // the buckling mode v's Ritz coefficients, v^T K_b v = 1
};

// The direct (eigenvalue) route to frequencies and critical loads.
struct TrivialStateModes {
  bool success = false;  // usable only when true
  // kCompleted with success, kInterrupted when an InterruptPoll stopped it,
  // kFailed otherwise.
  RunStatus status = RunStatus::kFailed;
  std::string message = "not run";
  std::vector<NaturalFrequency> frequencies;  // ascending varpi^2
  std::vector<CriticalLoad> critical_loads;   // positive lambdas, ascending
};

// The lowest min(count, n) frequencies of K_T(0, load) = K_b + load G against
// M, and the first min(count, #positive) positive critical loads of the pencil
// (K_b, G) (none for the rest scene, G = 0, nor for a rotation that stiffens
// every mode). An eigensolver failure gives success = false with its reason.
// interrupt_requested is polled before and between the two eigensolves (and
// inside them, core/linalg/generalized_eigen.h): when it says stop, success =
// false with status RunStatus::kInterrupted.
// solve_workspace, if given, is the two eigensolves' scratch
// (core/linalg/generalized_eigen.h): a caller that solves models of the same
// size one after another (a refinement run's two parity subspaces) keeps one.
// Throws std::invalid_argument for count < 1 or a non-finite load.
TrivialStateModes ComputeTrivialStateModes(const PlateModel& model, double load, int count,
                                           const InterruptPoll& interrupt_requested = {},
                                           GeneralizedEigenWorkspace* solve_workspace = nullptr);

}  // namespace platebif

#endif  // PLATEBIF_PROBLEMS_TRIVIAL_STATE_MODES_H_
