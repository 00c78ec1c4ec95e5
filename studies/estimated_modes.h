#ifndef PLATEBIF_STUDIES_ESTIMATED_MODES_H_
#define PLATEBIF_STUDIES_ESTIMATED_MODES_H_

#include <functional>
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

// The runs an estimate takes: the reported one and the three before it in
// its family (EstimateRefinementError).
inline constexpr int kRunsPerEstimate = 4;

// What a family adds to the first critical load of its finest run
// (RefinementFamily::correction): the amount taken off the run's value and
// the relative error the correction itself leaves, added to the
// refinement's estimate; success = false (message says why) when it cannot
// be made. Example: the small hub's graded runs less their xi mesh's error
// measured on the strip (studies/plate_root_layer.h).
struct CriticalLoadCorrection {
  bool success = false;
  bool interrupted = false;
  std::string message;
  double correction = 0.0;      // subtracted from the finest run's value
  double relative_error = 0.0;  // of the corrected value, from the correction
  std::string method;           // how it was made, for the estimate's method
  // Said in the reason when the refinement cannot certify the corrected value.
  std::string uncertified_note;
  int solves = 0;
};
// The correction of `finest`'s first critical load `value`.
using CriticalLoadCorrector =
    std::function<CriticalLoadCorrection(const RitzSettings& finest, double value, const InterruptPoll&)>;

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
  // N of one run in the refinement rule: ny when rate_in_ny, else nx.
  double RefinementSize(const RitzSettings& ritz) const { return rate_in_ny ? ritz.ny : ritz.nx; }
  // The eta-parity subspaces the family runs in; empty: the scene's.
  std::vector<ParitySubspace> parities;
  // The family resolves only the first critical load of its parities (the
  // small hub's graded root-layer runs, studies/plate_root_layer.h): after the
  // other families' choice, its value, estimated at the first of its steps
  // within the tolerance (else its last), takes that load's place.
  bool first_critical_load_only = false;
  // Applied to that value (first_critical_load_only); empty: none.
  CriticalLoadCorrector correction;
  // Why the family's runs do not resolve the scene's critical loads ("" when
  // they do): its critical loads are then not certified, and its runs are
  // chosen on the frequencies alone.
  std::string unresolved_critical_loads;
};

// The families a scene is refined in, fastest first: the strip's Legendre
// series (nx = 4, 6, ..., 48); the plate's corner-enriched Legendre
// (nx = ny = 6 .. 32 for 0.5 <= c <= 2, ny = nx sqrt(c) for wider plates,
// nx above ny for narrower ones), Legendre (nx = ny = 4 .. 32) and, not nested,
// the corner-graded splines; for a rotating plate on a small internal hub
// (HasPlateRootLayer) last the graded root-layer runs of its first critical
// speed (first_critical_load_only), the others' critical loads unresolved.
// Empty for the paper basis.
std::vector<RefinementFamily> RefinementFamilies(const SceneSetup& setup);

// A reported value with its estimated discretization error.
struct EstimatedValue {
  double value = 0.0;  // varpi^2, or a critical load lambda
  ModeSymmetry symmetry = ModeSymmetry::kMixed;
  int index_in_parity = 0;  // 1-based, within its eta-parity subspace
  RefinementError error;
};

// The first critical load of a first_critical_load_only family in one of its
// parities: found = false when a run failed, has none or the correction
// could not be made (message says why); interrupted when interrupt_requested
// said stop.
struct FamilyCriticalLoad {
  bool found = false;
  bool interrupted = false;
  std::string message;
  RitzSettings ritz;                                              // the run it comes from
  double uncorrected = std::numeric_limits<double>::quiet_NaN();  // that run's own value
  EstimatedValue value;                                           // corrected, with its estimate
  int solves = 0;
};
struct ModeEstimateScratch;
// Its runs in ascending order, estimated from the first four runs on, up
// to the first whose estimate is <= tolerance (or the last). scratch as for
// EstimateModesToTolerance.
FamilyCriticalLoad EstimateFamilyCriticalLoad(const SceneSetup& setup, const RefinementFamily& family,
                                              ParitySubspace parity, double tolerance,
                                              const InterruptPoll& interrupt_requested = {},
                                              ModeEstimateScratch* scratch = nullptr);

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
// estimate (status kNotReached). A first_critical_load_only family then puts
// its value in the place of that critical load (EstimateFamilyCriticalLoad),
// and the status is that of the merged values. Throws std::invalid_argument for a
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

// The scene's own family ending at its discretization. An enriched run of a
// wide (c > 2) or narrow (c < 0.5) plate that is one of its aspect's runs
// (EnrichedPlateSizes, from the fourth on) has the three runs before it in
// that family, refined in ny for a wide plate, as `modes` chose it; any
// other: nx and ny each 6, 4, 2, 0 smaller (ny stays 1 for the strip), fewer
// steps where the smaller runs are not valid.
RefinementFamily FamilyEndingAt(const SceneSetup& setup);

// The index of the scene's discretization among its aspect's enriched runs
// (EnrichedPlateSizes) when it is an enriched run of a wide or narrow plate
// there; -1 otherwise.
int AspectFamilyIndex(const SceneSetup& setup);

// EstimateModesToTolerance with `tolerance`, or kDefaultTolerance when the
// scene gives no ritz sizes, or EstimateModesAt otherwise (scratch as there).
EstimatedModes EstimateModes(const SceneSetup& setup, const std::optional<double>& tolerance,
                             const InterruptPoll& interrupt_requested = {}, ModeEstimateScratch* scratch = nullptr);

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_ESTIMATED_MODES_H_
