#include "problems/williams_corner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/SVD>

namespace platebif {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;
const Complex kI(0.0, 1.0);

// sin(n theta) / n and its first three theta-derivatives, continuous through n = 0.
void SincTerms(Complex n, double theta, Complex out[4]) {
  const Complex s = std::sin(n * theta), c = std::cos(n * theta);
  out[0] = std::abs(n) < 1e-12 ? Complex(theta) : s / n;
  out[1] = c;
  out[2] = -n * s;
  out[3] = -n * n * c;
}

// The four functions of F and their derivatives 0..3 at theta: terms[k][d].
void FamilyDerivatives(Complex m, double theta, Complex terms[4][4]) {
  const Complex n = m - 2.0;
  const Complex cm = std::cos(m * theta), sm = std::sin(m * theta);
  const Complex cn = std::cos(n * theta), sn = std::sin(n * theta);
  terms[0][0] = cm, terms[0][1] = -m * sm, terms[0][2] = -m * m * cm, terms[0][3] = m * m * m * sm;
  terms[1][0] = sm, terms[1][1] = m * cm, terms[1][2] = -m * m * sm, terms[1][3] = -m * m * m * cm;
  terms[2][0] = cn, terms[2][1] = -n * sn, terms[2][2] = -n * n * cn, terms[2][3] = n * n * n * sn;
  SincTerms(n, theta, terms[3]);
}

Complex Determinant(Complex m, double nu, WedgeEdges edges) {
  return WilliamsConditionMatrix(m, nu, edges).determinant();
}

// Kirchhoff's free edge (M_theta = 0, V_theta = 0) at theta for the family's
// function `terms` (derivatives 0..3): the rows of the condition matrix.
void FreeEdgeRows(Complex m, double nu, const Complex terms[4], Complex* moment, Complex* shear) {
  const Complex shear_factor = m * m + (1.0 - nu) * (m - 1.0) * (m - 2.0);
  *moment = terms[2] + m * terms[0] + nu * m * (m - 1.0) * terms[0];
  *shear = terms[3] + shear_factor * terms[1];
}

// A root of the characteristic determinant is a polynomial solution when m is
// an integer with real eigenfunction: every F of the family is then a
// homogeneous polynomial of degree m in (X, Y), already in a polynomial basis.
bool IsPolynomialExponent(Complex m) {
  return std::abs(m.imag()) < 1e-9 && std::abs(m.real() - std::round(m.real())) < 1e-9;
}

}  // namespace

Eigen::Matrix4cd WilliamsConditionMatrix(std::complex<double> m, double nu, WedgeEdges edges) {
  Complex at_zero[4][4], at_edge[4][4];
  FamilyDerivatives(m, 0.0, at_zero);
  FamilyDerivatives(m, 0.5 * kPi, at_edge);
  Eigen::Matrix4cd matrix;
  for (int k = 0; k < 4; ++k) {
    if (edges == WedgeEdges::kClampedFree) {
      matrix(0, k) = at_zero[k][0];
      matrix(1, k) = at_zero[k][1];
    } else {
      FreeEdgeRows(m, nu, at_zero[k], &matrix(0, k), &matrix(1, k));
    }
    FreeEdgeRows(m, nu, at_edge[k], &matrix(2, k), &matrix(3, k));
  }
  return matrix;
}

std::vector<WilliamsExponent> WilliamsExponents(double nu, double max_real_part, WedgeEdges edges) {
  if (!(nu > -1.0 && nu < 0.5)) {
    throw std::invalid_argument("WilliamsExponents: nu = " + std::to_string(nu) + ". Violated: -1 < nu < 0.5");
  }
  if (!(max_real_part > 1.0 && max_real_part <= 12.0)) {
    throw std::invalid_argument("WilliamsExponents: max_real_part = " + std::to_string(max_real_part) +
                                ". Violated: 1 < max_real_part <= 12");
  }
  std::vector<Complex> roots;
  // Secant iterations (one determinant per step; det is analytic in m) from
  // a grid of starts; real starts stay real and find the real roots.
  for (double re = 1.25; re <= max_real_part + 0.5; re += 0.5) {
    for (const double im : {0.0, 0.5, 1.0, 1.5, 2.0, 2.5}) {
      Complex previous(re, im), m(re + 0.1, im);
      Complex f_previous = Determinant(previous, nu, edges);
      bool converged = false;
      for (int iteration = 0; iteration < 50; ++iteration) {
        const Complex f = Determinant(m, nu, edges);
        if (f == f_previous) break;
        const Complex step = f * (m - previous) / (f - f_previous);
        previous = m;
        f_previous = f;
        m -= step;
        if (!(std::isfinite(m.real()) && std::isfinite(m.imag())) || std::abs(m) > 100.0) break;
        if (std::abs(step) < 1e-12 * std::abs(m)) {
          converged = true;
          break;
        }
      }
      if (!converged) continue;
      if (m.imag() < 0.0) m = std::conj(m);
      if (std::abs(m.imag()) < 1e-10) m.imag(0.0);
      if (!(m.real() > 1.0 + 1e-9 && m.real() <= max_real_part) || IsPolynomialExponent(m)) continue;
      const bool known =
          std::any_of(roots.begin(), roots.end(), [&](Complex r) { return std::abs(r - m) < 1e-8 * std::abs(m); });
      if (!known) roots.push_back(m);
    }
  }
  std::sort(roots.begin(), roots.end(), [](Complex a, Complex b) { return a.real() < b.real(); });
  std::vector<WilliamsExponent> exponents;
  for (const Complex m : roots) {
    WilliamsExponent exponent;
    exponent.m = m;
    const Eigen::JacobiSVD<Eigen::Matrix4cd> svd(WilliamsConditionMatrix(m, nu, edges), Eigen::ComputeFullV);
    exponent.coefficients = svd.matrixV().col(3).normalized();
    exponents.push_back(exponent);
  }
  return exponents;
}

WilliamsSolution::WilliamsSolution(const WilliamsExponent& exponent) : m_(exponent.m) {
  const Complex n = m_ - 2.0;
  if (std::abs(n) < 1e-6) throw std::invalid_argument("WilliamsSolution: m = 2 has a logarithmic solution");
  const Eigen::Vector4cd& a = exponent.coefficients;
  // rho^m cos(m theta) = (z^m + zbar^m) / 2, rho^m sin(m theta) = (z^m - zbar^m) / 2i,
  // rho^m cos(n theta) = (zbar z^(m-1) + z zbar^(m-1)) / 2, sin likewise.
  c_[0] = 0.5 * a(0) + a(1) / (2.0 * kI);
  c_[1] = 0.5 * a(0) - a(1) / (2.0 * kI);
  c_[2] = 0.5 * a(2) + a(3) / (2.0 * kI * n);
  c_[3] = 0.5 * a(2) - a(3) / (2.0 * kI * n);
  p_[0] = m_, q_[0] = 0.0;
  p_[1] = 0.0, q_[1] = m_;
  p_[2] = m_ - 1.0, q_[2] = 1.0;
  p_[3] = 1.0, q_[3] = m_ - 1.0;
}

void WilliamsSolution::Evaluate(double x, double y, std::complex<double> out[6]) const {
  const Complex z(x, y), zbar(x, -y);
  const Complex log_z = std::log(z);
  const Complex inverse_z = 1.0 / z, inverse_zbar = std::conj(inverse_z);
  // z^m and zbar^m; the other two monomials are zbar z^(m-1) = z^m zbar / z and z zbar^(m-1).
  const Complex z_m = std::exp(m_ * log_z), zbar_m = std::exp(m_ * std::conj(log_z));
  const Complex values[4] = {c_[0] * z_m, c_[1] * zbar_m, c_[2] * z_m * zbar * inverse_z,
                             c_[3] * zbar_m * z * inverse_zbar};
  for (int d = 0; d < 6; ++d) out[d] = 0.0;
  for (int k = 0; k < 4; ++k) {
    const Complex value = values[k];
    const Complex dz = p_[k] * value * inverse_z, dzbar = q_[k] * value * inverse_zbar;
    const Complex dzz = (p_[k] - 1.0) * dz * inverse_z;
    const Complex dzzbar = q_[k] * dz * inverse_zbar;
    const Complex dzbarzbar = (q_[k] - 1.0) * dzbar * inverse_zbar;
    out[0] += value;
    out[1] += dz + dzbar;
    out[2] += kI * (dz - dzbar);
    out[3] += dzz + 2.0 * dzzbar + dzbarzbar;
    out[4] += kI * (dzz - dzbarzbar);
    out[5] += -(dzz - 2.0 * dzzbar + dzbarzbar);
  }
}

}  // namespace platebif
