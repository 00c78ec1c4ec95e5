#ifndef PLATEBIF_CONTINUATION_PARAMETERIZED_SYSTEM_H_
#define PLATEBIF_CONTINUATION_PARAMETERIZED_SYSTEM_H_

#include <string>
#include <vector>

#include <Eigen/Dense>

namespace platebif {

// A linear involution S = diag(signs), signs_i in {-1, +1}, that the system
// commutes with: F(S x, lambda) = S F(x, lambda). Solutions come in S-pairs,
// and a branch point whose state is S-invariant (S x = x) with an S-odd null
// vector (S v = -v) is a symmetry-breaking pitchfork.
struct Symmetry {
  std::string name;
  Eigen::VectorXd signs;
};

// F(x, lambda) = 0 with x in R^n and one parameter lambda: what the
// continuation layer traces. It knows nothing of where F comes from.
// Evaluation is const and must be deterministic.
class ParameterizedSystem {
 public:
  virtual ~ParameterizedSystem() = default;

  // n >= 1.
  virtual int Dimension() const = 0;
  // residual = F(x, lambda).
  virtual void Residual(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda,
                        Eigen::Ref<Eigen::VectorXd> residual) const = 0;
  // jacobian = dF/dx (n x n).
  virtual void Jacobian(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda,
                        Eigen::Ref<Eigen::MatrixXd> jacobian) const = 0;
  // derivative = dF/dlambda.
  virtual void ParameterDerivative(const Eigen::Ref<const Eigen::VectorXd>& x, double lambda,
                                   Eigen::Ref<Eigen::VectorXd> derivative) const = 0;

  // True if dF/dx is symmetric (F is the gradient of an energy): then its
  // inertia is exact stability information (Morse index) and left and right
  // null vectors coincide.
  virtual bool IsJacobianSymmetric() const { return false; }
  // Symmetric positive definite M for the pencil J v = mu M v (mu = omega^2
  // for a mechanical system); nullptr if the system has none (then M = I).
  virtual const Eigen::MatrixXd* MassMatrix() const { return nullptr; }
  // The system's symmetries (possibly none).
  virtual std::vector<Symmetry> Symmetries() const { return {}; }
  // A scalar linear functional of the state plotted against lambda and used to
  // normalize null vectors (e.g. a tip deflection). Default: x_0.
  virtual double Observable(const Eigen::Ref<const Eigen::VectorXd>& x) const { return x(0); }
};

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_PARAMETERIZED_SYSTEM_H_
