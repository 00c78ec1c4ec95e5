#ifndef PLATEBIF_CONTINUATION_ARCLENGTH_CORRECTOR_H_
#define PLATEBIF_CONTINUATION_ARCLENGTH_CORRECTOR_H_

#include <Eigen/Dense>

#include "continuation/parameterized_system.h"
#include "core/bunch_kaufman.h"
#include "core/kinsol_newton.h"

namespace platebif {

// Newton (KINSOL) on the bordered system in y = (x, lambda):
//   F(x, lambda) = 0,   c^T (y - y_anchor) = 0,
// with c the previous unit tangent (pseudo-arclength: the hyperplane through
// the predictor orthogonal to the tangent) or e_lambda (lambda fixed). The
// constraint row has unit length, so its residual is a distance in y and one
// max-norm tolerance fits it and F alike (STYLE.md: scale rows consistently).
class ArclengthCorrector {
 public:
  ArclengthCorrector(const ParameterizedSystem& system, const KinsolNewton::Options& newton_options);

  int Dimension() const { return system_.Dimension(); }
  const ParameterizedSystem& system() const { return system_; }

  // y: initial guess in (n + 1 entries), corrected point out.
  KinsolNewton::Summary Correct(const Eigen::VectorXd& constraint_row,
                                const Eigen::VectorXd& anchor, Eigen::VectorXd* y);
  // Solves F(x, lambda) = 0 with lambda held fixed.
  KinsolNewton::Summary CorrectAtParameter(double lambda, Eigen::VectorXd* y);

  // Unit tangent of the solution curve at y: [J, F_lambda; o^T] t = [0; 1],
  // normalized and oriented so that o^T t > 0. False if the bordered matrix is
  // singular (e.g. exactly at a branch point). If `jacobian` is not null it
  // receives J at y (evaluated here anyway), so that the per-point analysis
  // need not evaluate it again.
  //
  // If `factorization` is not null and the system is symmetric, J's
  // Bunch-Kaufman factorization is made here and returned in *factorization
  // whenever it certifies J regular (no pivot below eps^2 times the largest
  // entry, the LU test's threshold), so that the Morse index and the
  // shift-invert solves at this point reuse it; otherwise it is left empty
  // (Size() == 0). With it the tangent needs no (n + 1) LU:
  // - F_lambda = 0 exactly (a trivial branch of an odd problem): J dx =
  //   -F_lambda dlambda = 0 forces dx = 0, the tangent is the lambda axis
  //   exactly;
  // - otherwise, when the pivots are well separated (smallest above 1e-8 times
  //   the largest entry), t ~ (-J^{-1} F_lambda, 1), normalized and oriented.
  // Near a fold or a branch point, and for the graded basis (legitimately ill
  // conditioned), the bordered LU gives the tangent.
  bool Tangent(const Eigen::VectorXd& y, const Eigen::VectorXd& orientation,
               Eigen::VectorXd* tangent, Eigen::MatrixXd* jacobian = nullptr,
               BunchKaufman* factorization = nullptr) const;

  // ||F(x, lambda)||_inf at y.
  double ResidualNorm(const Eigen::VectorXd& y) const;

 private:
  const ParameterizedSystem& system_;
  KinsolNewton newton_;
};

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_ARCLENGTH_CORRECTOR_H_
