#ifndef PLATEBIF_CONTINUATION_BIFURCATION_LOCATOR_H_
#define PLATEBIF_CONTINUATION_BIFURCATION_LOCATOR_H_

#include <functional>
#include <string>

#include "continuation/arclength_corrector.h"
#include "continuation/branch.h"
#include "continuation/normal_form.h"
#include "continuation/special_point.h"

namespace platebif {

// Locates the point between two accepted branch points where the negative
// eigenvalue count changes, and classifies it.
//
// Location: Brent's method (inverse quadratic interpolation safeguarded by
// bisection, superlinear on a simple root) on g(s) = mu_m(s), the m-th
// smallest eigenvalue of (J, M) at the branch point a pseudo-arclength s
// past `before` along its tangent, m = the smaller of the two counts. The
// ordered eigenvalue is continuous and changes sign across the bracket. It
// stops when the lambda bracket is below tolerance * |lambda|.
//
// Classification: a fold if the tangent's lambda component changes sign
// across the bracket; otherwise a branch point: a pitchfork if the state is
// invariant under a system symmetry whose null vector is odd, or if the
// quadratic normal-form coefficient a2 vanishes; else transcritical; and
// `multiple` if two eigenvalues change sign in the bracket.
class BifurcationLocator {
 public:
  struct Options {
    // Relative bracket in lambda, in [1e-14, 1e-2]: below 1e-14 the bracket is
    // within a few rounding units of lambda and cannot shrink further.
    double tolerance = 1e-12;
    int max_iterations = 60;       // eigen solves per event, >= 4
    double derivative_step = 0.1;  // h of the normal-form differences (||v|| = 1), > 0
    // |a2| relative to the normal form's scale below which a branch point
    // without a symmetry is a pitchfork.
    double pitchfork_a2_tolerance = 1e-7;
    // Polled before every eigen solve of the location; may be empty. True
    // ends Locate at once: its point is then not converged, status
    // LocationStatus::kInterrupted, and should be dropped.
    std::function<bool()> interrupt_requested;
    // *field (if not null) names the failing field ("tolerance").
    bool IsValid(std::string* error, std::string* field = nullptr) const;
  };

  // The locator's own corrector (`newton` its options) brings probes back
  // onto the branch. Throws std::invalid_argument for invalid options.
  BifurcationLocator(const ParameterizedSystem& system, const KinsolNewton::Options& newton, const Options& options);

  // `before` and `after` are consecutive points of one branch with different
  // counts. The result has branch = -1 and point_before = -1; the caller fills them.
  SpecialPoint Locate(const BranchPoint& before, const BranchPoint& after);

  // Normal form at a located branch point (recomputed from its null vector).
  BranchPointNormalForm NormalFormAt(const SpecialPoint& point, const Eigen::VectorXd& tangent) const;

 private:
  class CrossingProbe;
  // The crossing eigenvalue's unit eigenvector at the located point, signed
  // by the observable; false (status noted) if none could be computed.
  bool NullVector(const Eigen::VectorXd& y, int m, CrossingProbe* probe, SpecialPoint* point) const;
  // Fold, multiple, pitchfork or transcritical (the class comment's rules).
  void Classify(const BranchPoint& before, const BranchPoint& after, bool double_crossing, SpecialPoint* point) const;

  const ParameterizedSystem& system_;
  ArclengthCorrector corrector_;
  Options options_;
};

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_BIFURCATION_LOCATOR_H_
