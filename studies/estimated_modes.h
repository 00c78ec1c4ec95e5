#ifndef PLATEBIF_STUDIES_ESTIMATED_MODES_H_
#define PLATEBIF_STUDIES_ESTIMATED_MODES_H_

#include <limits>
#include <string>
#include <vector>

#include "core/linalg/generalized_eigen.h"
#include "core/linalg/matrix_arena.h"
#include "core/run_status.h"
#include "problems/trivial_state_modes.h"
#include "settings/accuracy_target.h"
#include "settings/scene_file.h"
#include "studies/refinement_error.h"

namespace platebif {

// One run of a refinement family: its discretization in the scene's own
// eta-parity subspace.
struct RefinementFamily {
  std::string name;                 // "enriched", "legendre", "graded", "legendre strip"
  std::vector<RitzSettings> steps;  // ascending size, symmetry = kAll
  bool nested = true;               // each space contains the previous one
  // The algebraic rate of the leading corner singularity the family lacks
  // (docs/accuracy.md): eigenvalue errors of a basis missing rho^m fall like
  // nx^-4 (Re m - 1); +inf for the strip (no corner: geometric).
  double max_rate = std::numeric_limits<double>::infinity();
  // The relative accuracy floor of its values beyond rounding
  // (EstimateRefinementError's noise): the plate families' corner
  // quadrature and conditioning hold their converged values within about
  // 2e-13 of the exact ones (measured: nu = 0, where the plate's first
  // critical load is Greenhill's, docs/model.md 7).
  double noise = kRefinementNoise;
  // No estimate from runs smaller than this nx: the plate's first runs are
  // pre-asymptotic (measured: the estimate from nx = 4, 6, 8, 10 of a
  // c = 0.25 plate is 3.2 times too small; from 6 .. 12 within 1.5).
  int min_estimating_size = 1;
  // The size N of the refinement rule is ny, not nx: a wide plate's family,
  // refined mainly across the width (EnrichedWidePlateSizes).
  bool rate_in_ny = false;
};

// The families a scene is refined in, fastest first: the strip's Legendre
// series (nx = 4, 6, ..., 48); the plate's corner-enriched Legendre
// (nx = ny = 6 .. 32 for 0.5 <= c <= 2, ny = nx sqrt(c) for wider plates,
// nx above ny for narrower ones), Legendre (nx = ny = 4 .. 32) and, not nested,
// the corner-graded splines. Empty for the paper basis.
std::vector<RefinementFamily> RefinementFamilies(const SceneSetup& setup);

// A reported value with its estimated discretization error.
struct EstimatedValue {
  double value = 0.0;  // varpi^2, or a critical load lambda
  ModeSymmetry symmetry = ModeSymmetry::kMixed;
  int index_in_parity = 0;  // 1-based, within its eta-parity subspace
  RefinementError error;
};

// Frequencies and critical loads of the trivial state, each with its own
// error estimate from a refinement family run in each eta-parity subspace
// separately (the parity blocks of K_b, G and M decouple exactly, so the
// scene's `all` subspace is the union of the two and a mode keeps its index
// within its parity under refinement).
struct EstimatedModes {
  enum class Status {
    kReached,     // every reported value certified within the tolerance
    kNotReached,  // the best run found; some value above the tolerance or not certified
    kExplicit,    // the scene's own ritz sizes, with their estimates
    kFailed,      // no run succeeded
    // interrupt_requested said stop before the last run: no values.
    kInterrupted,
  };
  Status status = Status::kFailed;
  std::string message = "not run";
  double tolerance = std::numeric_limits<double>::quiet_NaN();  // NaN for kExplicit
  std::string family;                                           // the family the values come from
  RitzSettings ritz;                                            // the finest run, in the scene's subspace
  int basis_size = 0;                                           // n of `ritz`
  TrivialStateModes modes;                                      // the reported values (merged over the parities)
  std::vector<EstimatedValue> frequencies;                      // parallel to modes.frequencies
  std::vector<EstimatedValue> critical_loads;                   // parallel to modes.critical_loads
  int solves = 0;                                               // direct eigen solves spent (one per run and parity)
  double seconds = 0.0;

  // The largest relative error estimate of a reported value; +inf when one
  // is not certified.
  double WorstError() const;
  // "legendre 24x1 all (n = 24): every value within 1e-08 (worst estimate 3.1e-12; 40 solves, 0.01 s)".
  std::string Describe() const;
};
std::string ToString(EstimatedModes::Status status);

// The construction scratch and the eigensolves' workspace of an estimate's
// runs (core/linalg/matrix_arena.h): the runs are built one after another,
// growing, and every family shares one, so a run writes into blocks an
// earlier run left at its size. A caller that solves again after the
// estimate (`platebif modes`' full solve at the chosen discretization) hands
// one in and solves in it too, instead of allocating (and, with the C
// library's default heap settings, page-faulting in) its blocks anew
// (bench/RESULTS.md, "Heap settings"). The numbers are the same either way.
struct ModeEstimateScratch {
  MatrixArena arena;                    // the bases' and models' construction scratch
  GeneralizedEigenWorkspace workspace;  // the eigensolves' (problems/trivial_state_modes.h)
};

// The cheapest run of the families whose every reported value (the lowest
// setup.mode_count frequencies at the scene's load and critical loads) has a
// certified estimate <= tolerance; if none, the run with the smallest worst
// estimate (status kNotReached). Throws std::invalid_argument for a
// tolerance outside [kMinTolerance, kMaxTolerance] or the paper basis.
// interrupt_requested is polled before every run, between its assembly and
// its solves and inside them (problems/trivial_state_modes.h): when it says
// stop, the result has status kInterrupted and no values. scratch, if not
// null, holds the runs' scratch (else the call makes its own).
EstimatedModes EstimateModesToTolerance(const SceneSetup& setup, double tolerance,
                                        const InterruptPoll& interrupt_requested = {},
                                        ModeEstimateScratch* scratch = nullptr);

// The scene's own discretization, its error estimated from the three
// smaller runs of its family (nx, ny - 2, - 4, - 6); values that cannot be
// estimated (too small a basis, the paper basis) are not certified.
// interrupt_requested and scratch as for EstimateModesToTolerance.
EstimatedModes EstimateModesAt(const SceneSetup& setup, const InterruptPoll& interrupt_requested = {},
                               ModeEstimateScratch* scratch = nullptr);

// The scene's own family shifted down to end at its discretization: nx and ny
// each 6, 4, 2, 0 smaller (ny stays 1 for the strip); fewer steps where the
// smaller runs are not valid.
RefinementFamily FamilyEndingAt(const SceneSetup& setup);

// EstimateModesToTolerance with `tolerance`, or kDefaultTolerance when the
// scene gives no ritz sizes, or EstimateModesAt otherwise (scratch as there).
EstimatedModes EstimateModes(const SceneSetup& setup, const std::optional<double>& tolerance,
                             const InterruptPoll& interrupt_requested = {}, ModeEstimateScratch* scratch = nullptr);

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_ESTIMATED_MODES_H_
