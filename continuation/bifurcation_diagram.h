#ifndef PLATEBIF_CONTINUATION_BIFURCATION_DIAGRAM_H_
#define PLATEBIF_CONTINUATION_BIFURCATION_DIAGRAM_H_

#include <string>

#include <vector>
#include "core/run_status.h"

#include <Eigen/Dense>

#include "continuation/bifurcation_locator.h"
#include "continuation/branch.h"
#include "continuation/parameterized_system.h"
#include "continuation/pseudo_arclength.h"
#include "continuation/special_point.h"
#include "continuation/user_point.h"

namespace platebif {

// All branches and special points found from one start.
struct BifurcationDiagram {
  std::vector<Branch> branches;              // branches[0] is the primary branch
  std::vector<SpecialPoint> special_points;  // in order of discovery
  // States at parameter values the user named (continuation/user_point_locator.h),
  // filled after the build; in branch order, then by arclength.
  std::vector<UserPoint> user_points;
};

// The largest first step onto a bifurcating branch: |eps| = 1 with a unit
// null vector is a deflection of the order of the plate's thickness (the
// state is W/h, docs/model.md 3), where the normal form's predictor
// lambda_c + kappa eps^2 no longer follows the branch.
inline constexpr double kMaxSwitchAmplitude = 1.0;

// Traces the primary branch through a start point in both directions,
// locates every change of the Jacobian's negative eigenvalue count, classifies
// it, switches onto both halves of each pitchfork (recursively up to
// max_depth) and follows them to the end of the parameter range.
class BifurcationDiagramBuilder {
 public:
  struct Options {
    PseudoArclength::Options continuation;
    BifurcationLocator::Options location;
    // |eps| of the first predicted point x_c + eps v + eps^2 w on a bifurcating
    // branch, with ||v||_2 = 1. 0 < switch_amplitude <= kMaxSwitchAmplitude.
    // Halved (up to 5 times) if the corrector fails or its point lies
    // outside [parameter_min, parameter_max].
    double switch_amplitude = 0.05;
    // Pitchfork generations to switch onto: 0 primary only, 1 the primary's
    // pitchforks, 2 also pitchforks on those branches, ... >= 0.
    int max_depth = 1;
    // Produce the second half of a symmetry-breaking pitchfork as the mirror
    // image S x of the first, with every point's residual verified, instead of
    // tracing it (half the cost). A mirror that fails verification is traced.
    bool mirror_symmetric_halves = true;
    // *field (if not null) names the failing field as a path from here
    // ("continuation.ds_min", "location.tolerance", "max_depth").
    bool IsValid(std::string* error, std::string* field = nullptr) const;
    // The rules IsValid applies that the option layer states (io/value_rule.h).
    static constexpr ValueRule kSwitchAmplitudeRule = AboveUpTo(0.0, kMaxSwitchAmplitude);
    static constexpr ValueRule kMaxDepthRule = AtLeast(0);
  };

  struct Summary {
    using Status = RunStatus;  // core/run_status.h
    Status status = Status::kNotRun;
    std::string message = "not run";
    int branches = 0;
    int points = 0;
    int special_points = 0;
    int corrector_iterations = 0;
    int rejected_steps = 0;
    int location_eigensolves = 0;
    double seconds_total = 0.0;
    double seconds_continuation = 0.0;  // tracing (predictor, corrector, per-point analysis)
    double seconds_location = 0.0;      // refining events
    double seconds_switching = 0.0;     // normal forms, branch switching, mirroring
    // A diagram that exists is usable for plotting; only kCompleted is complete.
    bool IsUsable() const { return HasResult(status); }
    std::string BriefReport() const;
    std::string FullReport() const;
  };
  static std::string ToString(Summary::Status status);

  // Throws std::invalid_argument for invalid options.
  BifurcationDiagramBuilder(const ParameterizedSystem& system, const Options& options);

  Summary Build(const Eigen::VectorXd& x0, double lambda0, BifurcationDiagram* diagram);

 private:
  class PhaseClock;
  bool Interrupted() const;
  // The primary branch, both directions from the corrected start; false (with
  // the reason) if the start cannot be corrected.
  bool TracePrimary(const Eigen::VectorXd& x0, double lambda0, BifurcationDiagram* diagram, Summary* summary,
                    std::vector<std::string>* problems, std::string* message);
  // Locates the events of branches [begin, end), then switches at their pitchforks.
  void BuildGeneration(size_t begin, size_t end, BifurcationDiagram* diagram, Summary* summary,
                       std::vector<std::string>* problems);
  // Counts, status and message from the finished diagram.
  void Finish(const BifurcationDiagram& diagram, const std::vector<std::string>& problems, Summary* summary) const;
  void LocateEvents(int branch_index, BifurcationDiagram* diagram, Summary* summary,
                    std::vector<std::string>* problems);
  // Charges its tracing to summary->seconds_continuation and the rest, up
  // to the last lap of `clock`, to seconds_switching.
  void SwitchAt(int special_index, BifurcationDiagram* diagram, Summary* summary, std::vector<std::string>* problems,
                PhaseClock* clock);
  bool StartOnBifurcatingBranch(const SpecialPoint& point, const BranchPointNormalForm& form, double sign,
                                BranchPoint* start, std::string* message);
  // The half `half` (id and label set) as the verified mirror image of
  // branch traced_half under the point's broken symmetry; false if none verifies.
  bool AddMirrorHalf(int special_index, int traced_half, const Branch& half, BifurcationDiagram* diagram) const;
  // Id of a branch that connected into special point special_index along the
  // half of the given sign; -1 if none.
  int KnownHalf(const BifurcationDiagram& diagram, int special_index, double sign) const;
  bool Mirror(const Branch& source, const Symmetry& symmetry, Branch* mirror) const;
  // Index of a special point (other than `exclude`) that `point` coincides
  // with, directly or under a symmetry; -1 if none.
  int KnownSpecialPoint(const BifurcationDiagram& diagram, const SpecialPoint& point, int exclude) const;
  PseudoArclength::StopCondition ConnectionStop(const BifurcationDiagram& diagram, int origin);
  // Replaces the last point of a branch that connected with the special point it reached.
  void EndOnKnownPoint(const BifurcationDiagram& diagram, const PseudoArclength::StopDecision& stop, BranchPoint* last);

  const ParameterizedSystem& system_;
  Options options_;
  PseudoArclength continuation_;
  BifurcationLocator locator_;
  // Branch switching's and the connection test's own corrector.
  ArclengthCorrector corrector_;
};

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_BIFURCATION_DIAGRAM_H_
