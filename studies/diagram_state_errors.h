#ifndef PLATEBIF_STUDIES_DIAGRAM_STATE_ERRORS_H_
#define PLATEBIF_STUDIES_DIAGRAM_STATE_ERRORS_H_

#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "continuation/bifurcation_diagram.h"
#include "core/run_status.h"
#include "problems/plate_model.h"
#include "settings/scene_file.h"
#include "studies/buckled_state_estimate.h"

namespace platebif {

// The discretization error of every written state of one buckled branch
// (docs/accuracy.md, "Along the branches"): its tip and its reported varpi^2.
struct BranchStateErrors {
  int branch = -1;
  std::string label;
  bool trivial = false;                    // the trivial branch (W = 0 at every point)
  double critical_load = 0.0;              // the pitchfork it leaves; -inf for the trivial branch
  std::vector<StateErrorEstimate> points;  // parallel to the branch's points
  int CertifiedPoints() const;             // points whose tip and every varpi^2 are certified
  // The largest certified estimate over the branch's points (NaN when none).
  double WorstTipError() const;
  double WorstVarpi2Error() const;
  // "tip <= 3.1e-11, varpi^2 <= 2.0e-10 at 40 of 41 points" or why none is certified.
  std::string Describe() const;
};

struct DiagramStateErrors {
  // The trivial branch, then the branches leaving its pitchforks.
  std::vector<BranchStateErrors> branches;
  // Index in the diagram's user points -> the estimate of that state, made
  // with its branch's points, for each converged user point on an estimated
  // branch (above the pitchfork of a buckled one).
  std::map<int, StateErrorEstimate> user_points;
  const BranchStateErrors* ForBranch(int id) const;
  // The estimate of the diagram's user point `index`, or nullptr (not
  // converged, on a branch of depth 2 and more, or at a buckled branch's
  // pitchfork).
  const StateErrorEstimate* ForUserPoint(int index) const;
  // The estimate of a written state (lambda and |tip| as the branch file has
  // them, mirror images and user points included), or nullptr: special
  // points, deeper branches.
  const StateErrorEstimate* ForState(double lambda, double abs_tip) const;
  // The largest certified estimate over all branches and user points (NaN
  // when none), and whether some written buckled state is not certified.
  double WorstError() const;
  bool AllCertified() const;

  // (lambda, |tip|) of each estimated state -> its estimate in `branches`
  // (branch index, point index), and of each estimated user point -> its
  // index in the diagram's user points.
  std::map<std::pair<double, double>, std::pair<int, int>> by_state;
  std::map<std::pair<double, double>, int> user_by_state;
};

// The primary branch when it is the trivial state (every point q = 0):
// EstimateTrivialStates at its points. Every branch of depth 1 that leaves a
// pitchfork of it: EstimateBuckledBranch over its points above the
// pitchfork (the point at the pitchfork itself is the trivial state, whose
// critical load carries its own estimate), with the branch's user points
// walked in their place by arclength. A verified mirror image shares its
// source's estimates (the symmetry maps tip, ||q|| and the spectrum onto
// themselves; its user points those of the source at the same load). Branches
// of depth 2 and more are not estimated (their ForBranch is nullptr).
// `tolerance`: a buckled state whose rounding floor exceeds it is not
// certified (EstimateBuckledBranch).
DiagramStateErrors EstimateDiagramStates(const SceneSetup& setup, const PlateModel& model,
                                         const BifurcationDiagram& diagram,
                                         const InterruptPoll& interrupt_requested = {},
                                         double tolerance = std::numeric_limits<double>::infinity());

}  // namespace platebif

#endif  // PLATEBIF_STUDIES_DIAGRAM_STATE_ERRORS_H_
