#ifndef PLATEBIF_STUDIES_CAMPBELL_CROSSING_H_
#define PLATEBIF_STUDIES_CAMPBELL_CROSSING_H_

#include <limits>
#include <string>

#include "core/run_status.h"
#include "problems/plate_model.h"

namespace platebif {

// A resonance of the trivial (unbuckled) state of a rotation scene: where the
// k-th natural frequency meets the excitation line n x Omega. In the
// dimensionless form (docs/model.md 3) f = n Omega / (2 pi) is varpi = n gamma,
// with gamma = sqrt(gamma^2) and varpi_k = sign(mu_k) sqrt(|mu_k|), mu_k the
// k-th lowest eigenvalue of K_T(0, gamma^2) phi = mu M phi.
struct CampbellBracket {
  int mode = 1;             // k >= 1
  int order = 1;            // n >= 1
  double gamma_low = 0.0;   // 0 <= gamma_low < gamma_high; varpi_k - n gamma
  double gamma_high = 0.0;  // changes sign between them
  // false: the trivial state W = 0; true: the buckled state of a pitchfork
  // of the trivial branch (problems/post_buckled_state.h, solved to a
  // residual of 1e-12 at each trial speed), mu_k then of K_T(q, gamma^2).
  bool buckled = false;
  // The buckled state's pitchfork: the first one (NaN) or the one whose
  // critical gamma^2 is nearest this value (PostBuckledSolver::Options).
  // Its two halves q and -q have one spectrum (the energy is even in q,
  // docs/model.md 3), so either half's frequencies are these.
  double near_critical_load = std::numeric_limits<double>::quiet_NaN();
};

struct LocatedCampbellCrossing {
  enum class Status { kLocated, kNoSignChange, kEigenFailure, kNotConverged };
  Status status = Status::kNotConverged;
  std::string message;  // "located" or why not
  double gamma = 0.0;   // the crossing (kLocated): |bracket| <= tolerance * gamma
  double varpi = 0.0;   // varpi_k there = n gamma
  int evaluations = 0;  // eigenproblems solved
};

// varpi_k = sign(mu_k) sqrt(|mu_k|) at gamma on the bracket's state (its
// mode and buckled fields); false if the state or the eigensolve fails, or
// interrupt_requested (polled inside a buckled state's solve and the
// assembly of its K_T, PlateModel::Hessian) said stop.
bool CampbellFrequency(const PlateModel& model, const CampbellBracket& bracket, double gamma, double* varpi,
                       const InterruptPoll& interrupt_requested = {});

// Re-solves the eigenproblem at trial speeds (the Illinois variant of regula
// falsi on g(gamma) = varpi_k(gamma) - n gamma, which keeps a bracket and
// converges superlinearly; Dowell and Jarratt 1971) until the bracket is
// below relative_tolerance * gamma. The k-th ordered eigenvalue is continuous
// in gamma^2, so a sign change of g over the bracket holds a root. Throws
// std::invalid_argument for a bracket or options outside the rules above.
// interrupt_requested as for CampbellFrequency: a stop is kEigenFailure (the
// caller that polls knows why).
inline constexpr double kCampbellRelativeTolerance = 1e-10;
inline constexpr int kCampbellMaxEvaluations = 100;
LocatedCampbellCrossing LocateCampbellCrossing(const PlateModel& model, const CampbellBracket& bracket,
                                               double relative_tolerance = kCampbellRelativeTolerance,
                                               int max_evaluations = kCampbellMaxEvaluations,
                                               const InterruptPoll& interrupt_requested = {});

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_CAMPBELL_CROSSING_H_
