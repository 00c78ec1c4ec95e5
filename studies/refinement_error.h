#ifndef PLATEBIF_STUDIES_REFINEMENT_ERROR_H_
#define PLATEBIF_STUDIES_REFINEMENT_ERROR_H_

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace platebif {

// The estimated discretization error of the finest run of a refinement
// series, from the last four runs (sizes N_0 < N_1 < N_2 < N_3, values
// Q_0 .. Q_3; differences d_k = Q_{k-1} - Q_k). Four runs, not three: three
// runs fit a rate exactly and so say nothing about whether the rate holds
// (docs/accuracy.md, "How the estimate is made"). The rule:
// The noise level is noise |Q_3|, or twice the largest rise of an
// upper bound when that is larger.
//   rounding: |d_2|, |d_3| <= the noise level: the series has stopped
//             changing; the error is twice the larger of them (at least the
//             noise level);
//   converged: |d_3| at noise level after a monotone d_1, d_2 with |d_2| <
//             |d_1|: twice the noise level plus the geometric tail of d_2;
//   regime:   d_1, d_2, d_3 of one sign (positive where the values are
//             upper bounds under nested refinement, `decreasing`), each
//             smaller than the last, and the algebraic rate of the last
//             triple at least half that of the first (a rate that collapses
//             is no regime): the error of Q_3 is the larger of the geometric
//             tail |d_3| rho / (1 - rho), rho the larger of d_3 / d_2 and
//             d_2 / d_1, and the algebraic tail |d_3| / ((N_3 / N_2)^alpha - 1)
//             with alpha the smaller of the two triples' rates, lowered by
//             its trend (alpha_23^2 / alpha_12 when the rate falls) and
//             capped by the family's max_rate;
//   oscillating (values that are no bounds, decreasing = false): changes of
//             alternating sign whose size shrinks, |d_1| > |d_2| > |d_3|,
//             envelope ratio rho below 0.9 (the slower of |d_3 / d_2| and
//             |d_2 / d_1|): the envelope's tail |d_3| rho / (1 - rho);
//   otherwise: not certified, with the reason.
// Errors are relative to |Q_3|.
struct RefinementError {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  enum class Status { kCertified, kNotCertified };
  Status status = Status::kNotCertified;
  double value = kNaN;           // Q_3, the value the estimate belongs to
  double relative_error = kNaN;  // NaN unless certified
  double rate = kNaN;            // the algebraic rate alpha used (regime), NaN otherwise
  std::string method;            // "refinement 8 -> 10 -> 12 -> 14: algebraic, rate 10.6"
  std::string reason;            // why not certified ("" when certified)
  bool Certified() const { return status == Status::kCertified; }
  // "3.1e-11" or "not certified (non-monotone refinements)".
  std::string Describe() const;
};

// A value without an estimate, and why; a value with one, and how it was made.
RefinementError NotCertified(double value, const std::string& reason);
RefinementError Certified(double value, double relative_error, const std::string& method);

// A family's finest run is the reported discretization itself, so it must
// reproduce the reported squared frequencies: "" if every |finest_k -
// reported_k| <= tolerance max_k |reported_k|, else "the family's
// frequencies<where> differ from the branch's (varpi_k^2 A against B)" for
// the first k that does not. `where` reads e.g. " at its buckled state".
std::string FrequencyMismatch(const Eigen::Ref<const Eigen::VectorXd>& finest,
                              const Eigen::Ref<const Eigen::VectorXd>& reported, double tolerance,
                              const std::string& where = "");

// Relative change below which two runs count as equal to rounding: about 45
// machine epsilons (the strip's converged p_c scatters by 2e-15 from nx = 10
// to 60; the plate bases with cond(M) ~ 1e8 by ~5e-15).
inline constexpr double kRefinementNoise = 1e-14;
// A rise of an upper bound above this relative size is not rounding: the
// basis has lost definiteness in floating point.
inline constexpr double kRefinementRiseLimit = 1e-10;

// `sizes` and `values` of one series, ascending sizes, at least four runs
// (the estimate uses the last four). `decreasing`: the values are
// Rayleigh-Ritz upper bounds of a nested series, so every d_k must be >= 0
// beyond noise. Throws std::invalid_argument for fewer than four runs or
// sizes that do not increase.
// The algebraic rate alpha > 0 with (a^-alpha - b^-alpha) / (b^-alpha - c^-alpha)
// = ratio, a < b < c (the ratio of successive differences of Q = Q_inf + C N^-alpha):
// NaN when ratio is at or below the alpha -> 0 limit log(b/a) / log(c/b), +inf
// above kMaxAlgebraicRate (geometric convergence).
inline constexpr double kMaxAlgebraicRate = 60.0;
double AlgebraicRate(double a, double b, double c, double ratio);

// `max_rate`: the largest algebraic rate the family can have, from the
// leading corner singularity its functions lack (docs/accuracy.md): a faster
// observed rate is pre-asymptotic and the estimate uses max_rate instead.
// +inf for a family without one (the strip converges geometrically).
// `noise`: the relative level below which two runs count as equal: at least
// kRefinementNoise, more for a family whose quadrature or conditioning
// floors its values above rounding (RefinementFamily::noise).
RefinementError EstimateRefinementError(const std::vector<double>& sizes, const std::vector<double>& values,
                                        bool decreasing, double max_rate = std::numeric_limits<double>::infinity(),
                                        double noise = kRefinementNoise);

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_REFINEMENT_ERROR_H_
