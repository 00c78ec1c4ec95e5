#include "studies/refinement_error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "io/report_format.h"

namespace platebif {
namespace {

std::string Scientific(double value) { return FormatScientific(value, 1); }

std::string SizeList(const std::vector<double>& sizes) {
  std::string list;
  for (size_t k = sizes.size() - 4; k < sizes.size(); ++k) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%s%g", list.empty() ? "" : " -> ", sizes[k]);
    list += buffer;
  }
  return list;
}

// An oscillating envelope that shrinks more slowly than this per step is
// no regime: its tail estimate would exceed nine times the last change.
constexpr double kMaxEnvelopeRatio = 0.9;

}  // namespace

double AlgebraicRate(double a, double b, double c, double ratio) {
  const auto f = [&](double alpha) {
    const double pa = std::pow(a, -alpha), pb = std::pow(b, -alpha), pc = std::pow(c, -alpha);
    return (pa - pb) / (pb - pc);
  };
  if (!(ratio > std::log(b / a) / std::log(c / b))) return std::nan("");
  if (f(kMaxAlgebraicRate) < ratio) return std::numeric_limits<double>::infinity();
  double low = 0.0, high = kMaxAlgebraicRate;
  for (int iteration = 0; iteration < 200 && high - low > 1e-12 * high; ++iteration) {
    const double middle = 0.5 * (low + high);
    if (middle == 0.0 || f(middle) < ratio) {
      low = middle;
    } else {
      high = middle;
    }
  }
  return 0.5 * (low + high);
}

std::string RefinementError::Describe() const {
  if (!Certified()) return "not certified (" + reason + ")";
  return Scientific(relative_error);
}

namespace {

// Monotone refinements in their asymptotic regime (docs/accuracy.md): the
// tail beyond the last run from the slower of the observed algebraic rates
// and geometric ratios. n: the four sizes; d: the three successive changes.
RefinementError AsymptoticError(const std::array<double, 4>& n, const std::array<double, 3>& d, double q3, double noise,
                                double max_rate, const std::string& runs) {
  const double n0 = n[0], n1 = n[1], n2 = n[2], n3 = n[3];
  const double d1 = d[0], d2 = d[1], d3 = d[2];
  const double scale = std::abs(q3);
  const double alpha12 = AlgebraicRate(n0, n1, n2, d1 / d2);
  const double alpha23 = AlgebraicRate(n1, n2, n3, d2 / d3);
  if (std::isnan(alpha23)) {
    return NotCertified(q3, "no asymptotic regime: the refinements slow down (" + runs + ")");
  }
  // The slower of the two observed rates: a rate that jumps up between the
  // triples is often one small difference, not a faster regime (measured on
  // the rotating strip's third critical load: 12.6 then 27.8 underestimated
  // the error by 14 when the second was used).
  double alpha = std::min({alpha23, std::isnan(alpha12) ? alpha23 : alpha12, max_rate});
  if (std::isfinite(alpha12) && alpha23 < alpha12) {
    if (alpha23 < 0.5 * alpha12) {
      return NotCertified(q3, "no asymptotic regime: the observed rate falls from " + Scientific(alpha12) + " to " +
                                  Scientific(alpha23) + " (" + runs + ")");
    }
    alpha = std::min(alpha, alpha23 * alpha23 / alpha12);  // expect the fall to continue
  }
  // Likewise the slower of the two ratios per step.
  const double rho = std::max(d3 / d2, d2 / d1);
  const double geometric_tail = rho < 1.0 ? std::abs(d3) * rho / (1.0 - rho) : std::numeric_limits<double>::infinity();
  const double algebraic_tail = std::isfinite(alpha) ? std::abs(d3) / (std::pow(n3 / n2, alpha) - 1.0) : 0.0;
  const double error = (std::max(geometric_tail, algebraic_tail) + noise) / scale;
  RefinementError result = Certified(q3, error, "");
  char buffer[96];
  if (std::isfinite(alpha)) {
    std::snprintf(buffer, sizeof(buffer), ": algebraic, rate %.3g", alpha);
    result.rate = alpha;
  } else {
    std::snprintf(buffer, sizeof(buffer), ": geometric, ratio %.2g per step", rho);
  }
  result.method = runs + buffer;
  return result;
}

}  // namespace

RefinementError EstimateRefinementError(const std::vector<double>& sizes, const std::vector<double>& values,
                                        bool decreasing, double max_rate, double noise_level) {
  if (sizes.size() != values.size() || sizes.size() < 4) {
    throw std::invalid_argument("EstimateRefinementError: " + std::to_string(sizes.size()) + " sizes, " +
                                std::to_string(values.size()) + " values. Violated: equal counts, at least 4");
  }
  const size_t last = sizes.size() - 1;
  for (size_t k = last - 3; k < last; ++k) {
    if (!(sizes[k] > 0.0 && sizes[k] < sizes[k + 1])) {
      throw std::invalid_argument("EstimateRefinementError: sizes not increasing. Violated: 0 < N_0 < ... < N_3");
    }
  }
  const double n0 = sizes[last - 3], n1 = sizes[last - 2], n2 = sizes[last - 1], n3 = sizes[last];
  const double q0 = values[last - 3], q1 = values[last - 2], q2 = values[last - 1], q3 = values[last];
  if (!(std::isfinite(q0) && std::isfinite(q1) && std::isfinite(q2) && std::isfinite(q3))) {
    return NotCertified(q3, "a run of the series failed");
  }
  const double scale = std::abs(q3);
  if (scale == 0.0) return NotCertified(q3, "the value is zero: no relative error");
  const double d1 = q0 - q1, d2 = q1 - q2, d3 = q2 - q3;
  const std::string runs = "refinement " + SizeList(sizes);
  double noise = std::max(noise_level, kRefinementNoise) * scale;
  if (decreasing) {
    // Rayleigh-Ritz upper bounds under nested refinement never increase in
    // exact arithmetic. A small rise is the eigensolver's rounding, which
    // grows with the pencil's largest eigenvalue (higher modes of large
    // bases): it sets the noise level. A large one is a basis that lost
    // definiteness.
    const double rise = std::max({0.0, -d1, -d2, -d3});
    if (rise > kRefinementRiseLimit * scale) {
      return NotCertified(q3, "an upper bound rose by " + Scientific(rise / scale) + " under nested refinement (" +
                                  runs + "): the discretization is ill-conditioned");
    }
    noise = std::max(noise, 2.0 * rise);
  }
  if (std::abs(d2) <= noise && std::abs(d3) <= noise) {
    const double error = std::max(2.0 * std::max(std::abs(d2), std::abs(d3)), noise) / scale;
    return Certified(q3, error, runs + ": at rounding level");
  }
  const bool monotone12 = d1 * d2 > 0.0 && std::abs(d2) < std::abs(d1);
  if (std::abs(d3) <= noise) {
    if (!monotone12) return NotCertified(q3, "non-monotone refinements (" + runs + ")");
    const double rho = d2 / d1;
    const double error = (2.0 * noise + std::abs(d2) * rho * rho / (1.0 - rho)) / scale;
    return Certified(q3, error, runs + ": converged to rounding");
  }
  if (!(monotone12 && d2 * d3 > 0.0 && std::abs(d3) < std::abs(d2))) {
    // A value that is no bound (a buckled tip) may converge with changing
    // sign: certified only when the changes shrink geometrically, by the
    // tail of that envelope (the slower of its two ratios).
    const double envelope = std::max(std::abs(d3 / d2), std::abs(d2 / d1));
    if (!decreasing && std::abs(d1) > std::abs(d2) && std::abs(d2) > std::abs(d3) && envelope < kMaxEnvelopeRatio) {
      char buffer[96];
      std::snprintf(buffer, sizeof(buffer), ": oscillating, envelope ratio %.2g per step", envelope);
      return Certified(q3, (std::abs(d3) * envelope / (1.0 - envelope) + noise) / scale, runs + buffer);
    }
    return NotCertified(q3, "no asymptotic regime: non-monotone refinements (" + runs + ")");
  }
  return AsymptoticError({n0, n1, n2, n3}, {d1, d2, d3}, q3, noise, max_rate, runs);
}

RefinementError NotCertified(double value, const std::string& reason) {
  RefinementError error;
  error.value = value;
  error.reason = reason;
  return error;
}

RefinementError Certified(double value, double relative_error, const std::string& method) {
  RefinementError error;
  error.status = RefinementError::Status::kCertified;
  error.value = value;
  error.relative_error = relative_error;
  error.method = method;
  return error;
}

std::string FrequencyMismatch(const Eigen::Ref<const Eigen::VectorXd>& finest,
                              const Eigen::Ref<const Eigen::VectorXd>& reported, double tolerance,
                              const std::string& where) {
  const double scale = reported.size() > 0 ? reported.cwiseAbs().maxCoeff() : 0.0;
  for (Eigen::Index k = 0; k < reported.size(); ++k) {
    if (std::abs(finest(k) - reported(k)) > tolerance * scale) {
      return "the family's frequencies" + where + " differ from the branch's (varpi_" + std::to_string(k + 1) + "^2 " +
             FormatForReport(finest(k), 10) + " against " + FormatForReport(reported(k), 10) + ")";
    }
  }
  return "";
}

}  // namespace platebif
