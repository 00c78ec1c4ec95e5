#ifndef PLATEBIF_STUDIES_STATE_ROUNDING_FLOOR_H_
#define PLATEBIF_STUDIES_STATE_ROUNDING_FLOOR_H_

#include <limits>

#include <Eigen/Dense>

#include "problems/plate_model.h"
#include "studies/refinement_error.h"

namespace platebif {

// The rounding floor of a buckled state near its pitchfork (docs/accuracy.md,
// "Nearest the pitchfork"). At delta = lambda - lambda_c above the pitchfork
// the Jacobian K_T(q) has an eigenvalue that vanishes like delta along the
// critical mode, and the state's amplitude grows like sqrt(delta)
// (docs/model.md 3: Koiter), so whatever rounding does to the equations is
// amplified by about lambda_c / delta in the state. Both of its sources act
// on the state as a shift of the load along the branch (the state at
// lambda is the state at lambda_c + delta):
//   - the discretization's own pitchfork is known to its rounding only,
//     kRefinementNoise |lambda_c| (the scatter of converged critical loads:
//     the portable and the native builds' assembled matrices differ by that
//     much, and move every state near the pitchfork with it);
//   - the Newton solve stops at a residual r: its state differs from the
//     floating-point system's own by dq = K_T^-1 r, which near the pitchfork
//     points along the critical mode, i.e. along the branch, where
//     dq / dlambda = q / (2 delta): a shift of 2 delta ||dq|| / ||q||.
// A value Q of the state is then uncertain by |dQ / dlambda| times that
// shift, dQ / dlambda measured by a central difference on the same
// discretization (RoundingSlope).
struct StateRoundingFloor {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double delta = kNaN;       // lambda - lambda_c of the discretization's own pitchfork
  double load_shift = kNaN;  // the equivalent load uncertainty e, absolute
  // The first order of the shift bounds its effect only while it is small
  // against delta (the tip ~ sqrt(delta) changes by 1.3 % more than its first
  // order at e = 0.05 delta): nearer, the state is rounding-dominated.
  bool Resolved() const { return load_shift <= kResolvedFraction * delta; }
  static constexpr double kResolvedFraction = 0.05;
};

// ||K_T(q)^-1 grad PiBar(q)||_2 / ||q||_2 at a converged buckled state: the
// relative perturbation of q left by the Newton residual (measured, not a
// bound on what rounding could do; the critical load's share covers that).
// K_T is `hessian`, assembled at (q, load). 0 for q = 0.
double ResidualPerturbation(const PlateModel& model, const Eigen::Ref<const Eigen::VectorXd>& state, double load,
                            const Eigen::Ref<const Eigen::MatrixXd>& hessian);

// The floor of a state at `load` on a discretization whose own pitchfork is
// `critical_load`, with the Newton solve's ResidualPerturbation `perturbation`.
StateRoundingFloor RoundingFloorAt(double critical_load, double load, double perturbation);

// The step of the central difference for dQ / dlambda about a state at
// delta above its pitchfork: lambda -+ delta / 8, both above the pitchfork;
// for the tip ~ sqrt(delta) the difference is within 0.3 % of the derivative.
inline constexpr double kRoundingSlopeStepFraction = 0.125;

// dQ / dlambda from the values at lambda -+ step.
inline double RoundingSlope(double lower, double upper, double step) { return std::abs(upper - lower) / (2.0 * step); }

// `error` (relative to |value|) with the floor's share |slope| e / |value|
// added, the method saying so. Not certified where the floor is not
// Resolved (the reason says how near the pitchfork the state is) or where
// the share exceeds `tolerance` (rounding, which no refinement reduces,
// keeps the value from the tolerance). An uncertified error is returned as
// it is.
RefinementError WithRoundingFloor(RefinementError error, double value, double slope, const StateRoundingFloor& floor,
                                  double tolerance = std::numeric_limits<double>::infinity());

// The frequencies carry the rounding of their dense eigensolve as well
// (core/linalg/generalized_eigen.h): the reversed pencil M v = sigma K_T v
// gives sigma to eps sigma_max, i.e. varpi_k^2 to about eps |varpi_k^2| /
// |varpi_min^2| relative, which near the pitchfork (varpi_1^2 ~ delta)
// reaches the higher frequencies: measured 0.44 times that on the strip at
// nx = 14 (varpi_3^2 off by 1.1e-4 at delta = 1e-9, in either build);
// kEigenRoundingFactor allows for larger bases. `varpi2` are a state's lowest
// squared frequencies, ascending; k indexes them. The smallest |varpi^2|
// among them stands for varpi_min^2 (on an unstable branch the solve's
// shift only enlarges the denominator).
inline constexpr double kEigenRoundingFactor = 4.0;
double EigenRoundingFloor(const Eigen::Ref<const Eigen::VectorXd>& varpi2, Eigen::Index k);

// `error` of varpi_k^2 with EigenRoundingFloor added; not certified where
// that floor exceeds `tolerance`, or where |varpi_k^2| is within
// kEigenRoundingFactor eps |varpi^2|_max of zero (`largest`, the largest of
// the solve's |varpi^2|): the plain reduction that picks the solve's shift
// is that far off, so the value is rounding (measured: the strip at
// nx = 14, 1e-10 above its pitchfork, varpi_1^2 = 3.2e-10 off by 13 %,
// eps |varpi^2|_max = 7e-8). An uncertified error is returned as it is.
RefinementError WithEigenRoundingFloor(RefinementError error, const Eigen::Ref<const Eigen::VectorXd>& varpi2,
                                       Eigen::Index k, double largest,
                                       double tolerance = std::numeric_limits<double>::infinity());

// Newton at fixed `load` from *state with the exact K_T while each step at
// least halves the residual (at most kPolishSteps): the state converged to
// rounding (a step driven by the residual's rounding is not taken). On
// return *hessian is K_T at the final state. false: interrupted.
inline constexpr int kPolishSteps = 4;
bool PolishToRounding(const PlateModel& model, double load, Eigen::VectorXd* state, Eigen::MatrixXd* hessian,
                      PlateModel::Workspace* workspace, const InterruptPoll& interrupt_requested);

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_STATE_ROUNDING_FLOOR_H_
