#ifndef PLATEBIF_CONTINUATION_SPECIAL_POINT_H_
#define PLATEBIF_CONTINUATION_SPECIAL_POINT_H_

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "continuation/location_status.h"

namespace platebif {

enum class SpecialPointType {
  kPitchfork,      // symmetric branch point: two new half-branches x_c +- eps v, lambda - lambda_c ~ kappa eps^2
  kTranscritical,  // asymmetric branch point: the crossing branch has lambda - lambda_c ~ eps
  kFold,           // limit point: the branch turns back in lambda
  kMultiple,       // two eigenvalues cross together (double zero eigenvalue)
};
std::string ToString(SpecialPointType type);
bool FromString(const std::string& name, SpecialPointType* type);
// AUTO-07p's type code for a b./fort.7 file: BP = 1, LP = 2.
int AutoTypeCode(SpecialPointType type);

// Which side of a pitchfork its new branches lie on.
enum class Criticality {
  kUnknown,        // not computed (not a pitchfork, or no normal form): written as ""
  kSupercritical,  // on the side where the parent branch has gained the negative eigenvalue
  kSubcritical,    // on the other side
  kDegenerate,     // kappa = 0: the quadratic normal form decides nothing
};
// "", "supercritical", "subcritical", "degenerate" (the text the output files hold).
std::string ToString(Criticality criticality);

// What the pitchfork coefficient kappa is measured against.
enum class KappaNormalization {
  kNone,        // kappa not computed: written as ""
  kObservable,  // x = x_c + eps v / Observable(v)
  kNorm,        // x = x_c + eps v, ||v||_2 = 1 (the observable of v vanishes)
};
// "", "observable", "norm".
std::string ToString(KappaNormalization normalization);

// A located special point on a branch: an event of the eigenvalue count,
// refined until the parameter bracket is below the location tolerance.
struct SpecialPoint {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  SpecialPointType type = SpecialPointType::kPitchfork;
  int branch = -1;            // branch it was found on
  int point_before = -1;      // index of the accepted point before it on that branch
  double parameter = kNaN;    // lambda_c
  Eigen::VectorXd state;      // x_c
  double bracket_low = kNaN;  // lambda at the two ends of the final bracket
  double bracket_high = kNaN;
  double precision = kNaN;  // |bracket_high - bracket_low| / max(|lambda_c|, tiny)
  bool converged = false;   // precision <= tolerance
  LocationStatus status = LocationStatus::kNotRun;
  std::string message;   // "converged" or why not
  int evaluations = 0;   // corrector + eigen solves spent locating it
  int morse_before = 0;  // eigenvalue count before / after along the branch
  int morse_after = 0;
  Eigen::VectorXd null_vector;                    // unit 2-norm; sign: Observable(v) >= 0
  double crossing_eigenvalue = kNaN;              // the eigenvalue that changes sign, at the located point
  double parameter_derivative_projection = kNaN;  // v^T dF/dlambda / ||dF/dlambda|| (0 at branch points)
  std::string broken_symmetry;                    // name of the symmetry S with S x_c = x_c, S v = -v; empty if none
  int null_vector_parity = 0;                     // -1 odd, +1 even under that symmetry, 0 none
  // Pitchfork normal form (Koiter): lambda - lambda_c = kappa eps^2 along
  // x = x_c + eps v_hat, with v_hat = v / Observable(v) when that is nonzero
  // (kappa_normalization "observable"), otherwise v ("norm").
  double kappa = kNaN;
  KappaNormalization kappa_normalization = KappaNormalization::kNone;
  Criticality criticality = Criticality::kUnknown;
  std::vector<int> child_branches;  // branches switched onto from here
  // Index of an earlier special point that is this one (possibly under a
  // symmetry): the branch connects to it, and it is not switched at again.
  int same_as = -1;
};

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_SPECIAL_POINT_H_
