#ifndef PLATEBIF_STUDIES_CONVERGENCE_STUDY_H_
#define PLATEBIF_STUDIES_CONVERGENCE_STUDY_H_

#include <functional>
#include <limits>
#include <string>

#include <vector>
#include "core/run_status.h"

#include "problems/plate_basis.h"
#include "problems/post_buckled_state.h"
#include "problems/trivial_state_modes.h"
#include "settings/scene_file.h"
#include "studies/discretization_choice.h"

namespace platebif {

// One quantity of one run, with its error estimates (all relative).
struct StudiedValue {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double value = kNaN;
  // |value - reference| / |reference|, the reference being the same quantity
  // of the study's reference run (see ConvergenceStudy); NaN for that run.
  double difference = kNaN;
  // The run's own estimate, as `platebif modes` makes it at this
  // discretization: from it and the three runs before it in its series
  // (EstimateRefinementError with the family's rate cap and noise floor,
  // studies/estimated_modes.h), unless the study's most accurate run of the
  // same parity subspace shows it more than twice too small; then, and for a
  // run without its own, |value - that run's| / |that run's| plus that run's
  // estimate. NaN: not certified (no such run, or the refinements show no
  // asymptotic regime).
  double estimate = kNaN;
  // An upper-bound quantity (critical load, varpi^2) of a nested series that
  // exceeds its predecessor's by more than kRoundingFloor relative: the Ritz
  // min-max property is violated, a sign of ill-conditioning.
  bool increased = false;
  // The error to quote: the difference to the reference, or for the
  // reference run itself its refinement estimate.
  double Error() const { return difference == difference ? difference : estimate; }
};

// One discretization of the study.
struct ConvergenceRun {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::string series;
  RitzSettings ritz;
  int size = 0;          // n, Ritz functions
  bool success = false;  // the direct eigen solves succeeded
  std::string message = "not run";
  // cond_2 of the mass and bending matrices M and K_b (both symmetric
  // positive definite: largest over smallest eigenvalue).
  double mass_condition = kNaN;
  double bending_condition = kNaN;
  // The first two positive critical loads of the trivial branch, lambda (p
  // or gamma^2); value NaN when there are fewer.
  StudiedValue critical_load;
  StudiedValue second_critical_load;
  ModeSymmetry critical_symmetry = ModeSymmetry::kMixed;
  // The lowest eigenvalue varpi^2 of K_T(0, lambda) phi = varpi^2 M phi at
  // the scene's load, and varpi (Leissa's form; NaN when varpi^2 < 0).
  StudiedValue varpi_squared;
  double varpi = kNaN;
  // The buckled state of the first pitchfork at the study's post-buckling
  // load (PostBuckledSolver): its tip deflection W(1, 1/2)/h.
  StudiedValue tip;
  PostBuckledSolver::Summary post_buckling;  // status kNotRun when skipped
  double seconds_direct = 0.0;               // model construction and the direct eigen solves
  double seconds_condition = 0.0;            // the two condition numbers
  double seconds_post = 0.0;                 // PostBuckledSolver
};

// `platebif converge`: the first critical loads, the lowest frequency at the
// scene's load and the post-buckled tip deflection over the discretization
// sequence of a scene (ConvergenceSequence), each with error estimates, the
// problem size and the time.
//
// References, one per quantity: the run with the smallest refinement
// estimate of that quantity (estimates from successive runs of a series);
// without any estimate, for the upper-bound quantities the lowest value.
// Each reference's own error is its refinement estimate.
class ConvergenceStudy {
 public:
  struct Options {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    // The tip deflection is computed at lambda_post = post_load_factor *
    // lambda_ref (lambda_ref: the reference run's first critical load), the
    // same load for every run. 0 skips it; otherwise > 1.
    double post_load_factor = 1.5;
    // If finite (1e-14 <= tolerance < 1): the run of least work among the
    // study's ToleranceSequence runs whose estimate (StudiedValue::estimate)
    // is <= tolerance; see Summary.
    double tolerance = kNaN;
    PostBuckledSolver::Options post_buckling;
    // Polled before every run and within it (after its assembly, inside its
    // eigensolves, problems/trivial_state_modes.h); may be empty. True ends the study at once with
    // status kInterrupted (its runs so far are kept, no reference is chosen).
    std::function<bool()> interrupt_requested;
    // Called before each run with its 1-based number, the total count, the
    // phase ("direct" or "post-buckled") and the discretization; may be empty.
    std::function<void(int number, int total, const char* phase, const RitzSettings& ritz)> on_run;
    // The post-buckled solve (the quartic Hessian per Newton step) is skipped
    // on runs whose work (DiscretizationWork) exceeds this: the
    // graded splines' corner quadrature makes their tip cost 30 s at 20 x 32
    // against 0.6 s for legendre 28 x 28 symmetric (the default: that run's work;
    // legendre 32 x 32 would double the peak memory to 226 MB).
    double post_work_budget = kNaN;
    bool IsValid(std::string* error) const;
  };

  struct SeriesReport {
    std::string name;
    // From the series' last three successful runs, per quantity.
    RefinementEstimate critical_load;
    RefinementEstimate varpi_squared;
    RefinementEstimate tip;
  };

  struct Summary {
    static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    using Status = RunStatus;  // core/run_status.h
    Status status = Status::kNotRun;
    std::string message = "not run";
    std::vector<ConvergenceRun> runs;  // series by series, each by increasing size
    std::vector<SeriesReport> series;
    // The reference of the first critical load (or, without one, of
    // varpi^2): the run whose own refinement estimate of it is smallest.
    int reference = -1;  // index into runs
    // Per quantity, the run with the smallest refinement estimate of that
    // quantity (the most accurate by its own evidence); -1 without one.
    int reference_critical_load = -1;
    int reference_second_critical_load = -1;
    int reference_varpi_squared = -1;
    int reference_tip = -1;
    bool has_critical_load = false;  // the reference run has a positive critical load
    double post_load = kNaN;         // lambda_post; NaN when skipped
    double post_load_factor = kNaN;
    // --tol (Options::tolerance finite): the pick, an index into runs (-1 if none).
    int tolerance_pick = -1;
    DiscretizationChoice choice;
    // Warnings that do not make the study unusable: an increase of an
    // upper-bound quantity, an antisymmetric first critical mode of the full basis.
    std::vector<std::string> warnings;
    double seconds_total = 0.0;
    bool IsUsable() const { return HasResult(status); }
    std::string BriefReport() const;
  };
  static std::string ToString(Summary::Status status);

  // Throws std::invalid_argument for invalid options.
  explicit ConvergenceStudy(const Options& options);

  Summary Run(const SceneSetup& setup) const;

 private:
  Options options_;
};

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_CONVERGENCE_STUDY_H_
