#ifndef PLATEBIF_PROBLEMS_WILLIAMS_CORNER_H_
#define PLATEBIF_PROBLEMS_WILLIAMS_CORNER_H_

#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace platebif {

// The corner singularity of a Kirchhoff plate where a clamped edge meets a
// free edge at a right angle (Williams 1952): the homogeneous solutions
// w = rho^m F(theta) of the biharmonic equation in the wedge 0 < theta < pi/2,
// clamped at theta = 0 (w = w_theta = 0) and free at theta = pi/2
// (M_theta = 0, Kirchhoff's V_theta = 0, with Poisson's ratio nu):
//   F(theta) = a_0 cos(m theta) + a_1 sin(m theta) + a_2 cos((m - 2) theta)
//              + a_3 sin((m - 2) theta) / (m - 2),
//   clamped:  F(0) = 0, F'(0) = 0,
//   free:     F'' + m F + nu m (m - 1) F = 0,
//             F''' + [m^2 + (1 - nu)(m - 1)(m - 2)] F' = 0   at theta = pi/2
// (M_theta ~ nu w_rr + w_r / rho + w_thetatheta / rho^2 and
// V_theta ~ (1/rho) d_theta(Laplacian w) + (1 - nu) d_rho(w_rhotheta / rho - w_theta / rho^2)).
// The 4 x 4 matrix of these conditions is singular exactly at the exponents m;
// (sin((m - 2) theta) / (m - 2) keeps the family complete at m = 2.)
// Re m > 1 makes w an H^2 function (finite bending energy). The plate's
// bending solution near the corner is a sum of such terms, so the one of
// least Re m limits how fast a polynomial basis converges. For nu = 0.3 it is
// m = 2.07 + 0.44 i (s = m - 1 = 1.07 + 0.44 i, docs/graded_basis.md).
// Which conditions hold on the wedge's two edges theta = 0 and theta = pi/2.
//  kClampedFree: the root corners xi = 0, eta = 0/1 (above).
//  kFreeFree: the tip corners xi = 1, eta = 0/1, free on both edges
//    (M_theta = V_theta = 0 at theta = 0 and at pi/2, the same operators as
//    above). The roots are those of Williams' free-free equation at the
//    right angle, (3 + nu) sin((m - 1) pi/2) = +-(1 - nu)(m - 1), and m = 2,
//    the twist X Y, whose corner force 2 (1 - nu) w_XY does not vanish (it is a
//    polynomial and left out with the others). For nu = 0.3 the leading one is
//    real, m = 2.7569 (then 3.3289, 4.4728, 5.9152 + 0.2043 i): C^2 but
//    not C^3 at the tip, so a polynomial basis converges to it algebraically
//    (eigenvalues ~ N^(-4 (m - 1)) ~ N^-7).
enum class WedgeEdges { kClampedFree, kFreeFree };

struct WilliamsExponent {
  std::complex<double> m;         // exponent of rho, Re m > 1, Im m >= 0
  Eigen::Vector4cd coefficients;  // a_0..a_3 of F, normalized to unit length
};

// The condition matrix of the wedge at exponent m (rows: F(0), F'(0), M, V at
// pi/2 for kClampedFree; M, V at 0, then M, V at pi/2 for kFreeFree).
Eigen::Matrix4cd WilliamsConditionMatrix(std::complex<double> m, double nu,
                                         WedgeEdges edges = WedgeEdges::kClampedFree);

// The exponents with 1 < Re m <= max_real_part, one of each complex
// conjugate pair (Im m >= 0), ascending in Re m, found by secant iterations
// on det from a grid of starts (Re m = 1.25, 1.75, ... up to
// max_real_part + 0.5, Im m = 0, 0.5, ..., 2.5), converged to a relative step
// of 1e-12. Integer real roots are left out: their solutions are homogeneous
// polynomials, already in any polynomial basis. Throws std::invalid_argument
// unless -1 < nu < 1/2 and 1 < max_real_part <= 12.
std::vector<WilliamsExponent> WilliamsExponents(double nu, double max_real_part,
                                                WedgeEdges edges = WedgeEdges::kClampedFree);

// One singular solution u(X, Y) = rho^m F(theta) in the wedge's own
// Cartesian frame: X along the edge theta = 0 (the clamped one of
// kClampedFree), Y along the edge theta = pi/2 (into the plate), rho = |(X, Y)|, theta = atan2(Y, X) in [0, pi/2].
// Complex valued; its real and imaginary parts are both real solutions.
class WilliamsSolution {
 public:
  explicit WilliamsSolution(const WilliamsExponent& exponent);
  // u, u_X, u_Y, u_XX, u_XY, u_YY at (X, Y) with X >= 0, Y >= 0, (X, Y) != 0.
  void Evaluate(double x, double y, std::complex<double> out[6]) const;

 private:
  std::complex<double> m_;
  // u = sum_k c_k z^p_k zbar^q_k, z = X + i Y.
  std::complex<double> c_[4], p_[4], q_[4];
};

}  // namespace platebif

#endif  // PLATEBIF_PROBLEMS_WILLIAMS_CORNER_H_
