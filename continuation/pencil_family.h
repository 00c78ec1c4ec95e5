#ifndef PLATEBIF_CONTINUATION_PENCIL_FAMILY_H_
#define PLATEBIF_CONTINUATION_PENCIL_FAMILY_H_

#include <Eigen/Dense>

namespace platebif {

// A one-parameter family of symmetric pencils K(lambda; mu) = A(mu) + lambda B(mu)
// with A(mu) positive definite: the tangent stiffness of a trivial branch that
// is known exactly (K_T(0, lambda) = K_b + lambda G) in a second parameter mu.
// Its critical loads lambda_k(mu) solve (A + lambda B) v = 0.
class PencilFamily {
 public:
  virtual ~PencilFamily() = default;
  virtual int Dimension() const = 0;
  virtual void Evaluate(double mu, Eigen::MatrixXd* a, Eigen::MatrixXd* b) const = 0;
  // dA/dmu and dB/dmu. Default: central differences with h = 1e-5 (1 + |mu|),
  // exact for A, B at most quadratic in mu and otherwise O(h^2) accurate, which
  // only slows the corrector's Newton iteration, never its converged point.
  virtual void Derivatives(double mu, Eigen::MatrixXd* da, Eigen::MatrixXd* db) const;
};

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_PENCIL_FAMILY_H_
