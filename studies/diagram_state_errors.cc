#include "studies/diagram_state_errors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/report_format.h"
#include "studies/trivial_branch_estimate.h"

namespace platebif {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool PointCertified(const StateErrorEstimate& point) {
  if (!point.tip.Certified()) return false;
  return std::all_of(point.varpi2.begin(), point.varpi2.end(),
                     [](const RefinementError& error) { return error.Certified(); });
}

// The largest certified value of `select` over the points (NaN when none).
template <typename Select>
double WorstCertified(const std::vector<StateErrorEstimate>& points, Select select) {
  double worst = kNaN;
  for (const StateErrorEstimate& point : points) {
    const double error = select(point);
    if (std::isfinite(error)) worst = std::isnan(worst) ? error : std::max(worst, error);
  }
  return worst;
}

bool LeavesPrimaryPitchfork(const BifurcationDiagram& diagram, const Branch& branch) {
  if (branch.depth != 1 || branch.origin_special_point < 0 || branch.parent_branch < 0) return false;
  if (diagram.branches[branch.parent_branch].depth != 0) return false;
  return diagram.special_points[branch.origin_special_point].type == SpecialPointType::kPitchfork;
}

BranchStateErrors EstimateBranch(const SceneSetup& setup, const PlateModel& model, const BifurcationDiagram& diagram,
                                 const Branch& branch, const InterruptPoll& interrupt_requested) {
  BranchStateErrors errors;
  errors.branch = branch.id;
  errors.label = branch.label;
  errors.critical_load = diagram.special_points[branch.origin_special_point].parameter;
  std::vector<BuckledStateTarget> targets;
  std::vector<int> target_point;
  for (size_t i = 0; i < branch.points.size(); ++i) {
    const BranchPoint& point = branch.points[i];
    if (!(point.parameter > errors.critical_load)) continue;
    BuckledStateTarget target;
    target.critical_load = errors.critical_load;
    target.load = point.parameter;
    target.tip = model.TipDeflection(point.state);
    target.state_norm = point.state.norm();
    target.varpi2 = point.eigenvalues;
    targets.push_back(target);
    target_point.push_back(static_cast<int>(i));
  }
  errors.points.resize(branch.points.size());
  for (size_t i = 0; i < branch.points.size(); ++i) {
    StateErrorEstimate& point = errors.points[i];
    point.load = branch.points[i].parameter;
    point.tip.reason = "at or below the pitchfork (the trivial state: see its critical load's estimate)";
    point.varpi2.assign(branch.points[i].eigenvalues.size(), point.tip);
  }
  const std::vector<StateErrorEstimate> estimates = EstimateBuckledBranch(setup, targets, interrupt_requested);
  for (size_t k = 0; k < estimates.size(); ++k) errors.points[target_point[k]] = estimates[k];
  return errors;
}

bool IsTrivialBranch(const Branch& branch) {
  if (branch.depth != 0 || branch.points.empty()) return false;
  return std::all_of(branch.points.begin(), branch.points.end(),
                     [](const BranchPoint& point) { return point.state.lpNorm<Eigen::Infinity>() == 0.0; });
}

BranchStateErrors EstimateTrivialBranch(const SceneSetup& setup, const Branch& branch,
                                        const InterruptPoll& interrupt_requested) {
  BranchStateErrors errors;
  errors.branch = branch.id;
  errors.label = branch.label;
  errors.trivial = true;
  errors.critical_load = -std::numeric_limits<double>::infinity();
  std::vector<double> loads;
  std::vector<Eigen::VectorXd> varpi2;
  for (const BranchPoint& point : branch.points) {
    loads.push_back(point.parameter);
    varpi2.push_back(point.eigenvalues);
  }
  errors.points = EstimateTrivialStates(setup, loads, varpi2, interrupt_requested);
  return errors;
}

}  // namespace

int BranchStateErrors::CertifiedPoints() const {
  return static_cast<int>(std::count_if(points.begin(), points.end(), PointCertified));
}

double BranchStateErrors::WorstTipError() const {
  return WorstCertified(
      points, [](const StateErrorEstimate& point) { return point.tip.Certified() ? point.tip.relative_error : kNaN; });
}

double BranchStateErrors::WorstVarpi2Error() const {
  return WorstCertified(points, [](const StateErrorEstimate& point) {
    double worst = kNaN;
    for (const RefinementError& error : point.varpi2) {
      if (error.Certified()) worst = std::isnan(worst) ? error.relative_error : std::max(worst, error.relative_error);
    }
    return worst;
  });
}

std::string BranchStateErrors::Describe() const {
  const int certified = CertifiedPoints();
  if (certified == 0) {
    for (const StateErrorEstimate& point : points) {
      if (!(point.load > critical_load)) continue;
      if (!point.tip.Certified()) return "not certified (" + point.tip.reason + ")";
      for (const RefinementError& error : point.varpi2) {
        if (!error.Certified()) return "not certified (" + error.reason + ")";
      }
    }
    return "not certified";
  }
  std::string text = trivial ? "tip 0 exactly" : "tip <= " + FormatScientific(WorstTipError(), 1);
  if (!std::isnan(WorstVarpi2Error())) text += ", varpi^2 <= " + FormatScientific(WorstVarpi2Error(), 1);
  return text + " at " + std::to_string(certified) + " of " + std::to_string(points.size()) + " points";
}

const BranchStateErrors* DiagramStateErrors::ForBranch(int id) const {
  for (const BranchStateErrors& errors : branches) {
    if (errors.branch == id) return &errors;
  }
  return nullptr;
}

const StateErrorEstimate* DiagramStateErrors::ForState(double lambda, double abs_tip) const {
  const auto found = by_state.find({lambda, abs_tip});
  if (found == by_state.end()) return nullptr;
  return &branches[found->second.first].points[found->second.second];
}

double DiagramStateErrors::WorstError() const {
  double worst = kNaN;
  for (const BranchStateErrors& errors : branches) {
    for (const double error : {errors.WorstTipError(), errors.WorstVarpi2Error()}) {
      if (std::isfinite(error)) worst = std::isnan(worst) ? error : std::max(worst, error);
    }
  }
  return worst;
}

bool DiagramStateErrors::AllCertified() const {
  for (const BranchStateErrors& errors : branches) {
    for (const StateErrorEstimate& point : errors.points) {
      if (point.load > errors.critical_load && !PointCertified(point)) return false;
    }
  }
  return true;
}

DiagramStateErrors EstimateDiagramStates(const SceneSetup& setup, const PlateModel& model,
                                         const BifurcationDiagram& diagram, const InterruptPoll& interrupt_requested) {
  DiagramStateErrors errors;
  for (const Branch& branch : diagram.branches) {
    const bool trivial = IsTrivialBranch(branch);
    if (!trivial && !LeavesPrimaryPitchfork(diagram, branch)) continue;
    const BranchStateErrors* source = branch.mirrored ? errors.ForBranch(branch.mirror_of) : nullptr;
    if (trivial) {
      errors.branches.push_back(EstimateTrivialBranch(setup, branch, interrupt_requested));
    } else if (source != nullptr && source->points.size() == branch.points.size()) {
      BranchStateErrors mirror = *source;
      mirror.branch = branch.id;
      mirror.label = branch.label;
      errors.branches.push_back(mirror);
    } else {
      errors.branches.push_back(EstimateBranch(setup, model, diagram, branch, interrupt_requested));
    }
    const int index = static_cast<int>(errors.branches.size()) - 1;
    for (size_t i = 0; i < branch.points.size(); ++i) {
      const std::pair<double, double> key{branch.points[i].parameter,
                                          std::abs(model.TipDeflection(branch.points[i].state))};
      errors.by_state.emplace(key, std::pair<int, int>{index, static_cast<int>(i)});
    }
  }
  return errors;
}

}  // namespace platebif
