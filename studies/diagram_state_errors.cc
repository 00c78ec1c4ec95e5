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

// Where a user point's estimate goes: its index in diagram.user_points.
struct UserPointSlot {
  int index = -1;
  StateErrorEstimate estimate;
};

std::vector<int> UserPointsOn(const BifurcationDiagram& diagram, const Branch& branch) {
  std::vector<int> indices;
  for (size_t k = 0; k < diagram.user_points.size(); ++k) {
    const UserPoint& user = diagram.user_points[k];
    if (user.branch == branch.id && user.converged) indices.push_back(static_cast<int>(k));
  }
  return indices;
}

BuckledStateTarget TargetAt(const PlateModel& model, double critical_load, double load, const Eigen::VectorXd& state,
                            const Eigen::VectorXd& eigenvalues) {
  BuckledStateTarget target;
  target.critical_load = critical_load;
  target.load = load;
  target.tip = model.TipDeflection(state);
  target.state_norm = state.norm();
  target.varpi2 = eigenvalues;
  return target;
}

StateErrorEstimate NotEstimated(double load, int count, const std::string& reason) {
  StateErrorEstimate estimate;
  estimate.load = load;
  estimate.tip = NotCertified(kNaN, reason);
  estimate.varpi2.assign(count, estimate.tip);
  return estimate;
}

BranchStateErrors EstimateBranch(const SceneSetup& setup, const PlateModel& model, const BifurcationDiagram& diagram,
                                 const Branch& branch, const InterruptPoll& interrupt_requested, double tolerance,
                                 std::vector<UserPointSlot>* user_slots) {
  BranchStateErrors errors;
  errors.branch = branch.id;
  errors.label = branch.label;
  errors.critical_load = diagram.special_points[branch.origin_special_point].parameter;
  // The branch's points above the pitchfork in their order, each user point
  // after the accepted point before it (a walk along the branch's arclength).
  std::vector<BuckledStateTarget> targets;
  std::vector<int> target_point;  // >= 0: branch point; < 0: user slot -1 - k
  const std::vector<int> users = UserPointsOn(diagram, branch);
  const auto add_users_after = [&](int point_index) {
    for (const int k : users) {
      const UserPoint& user = diagram.user_points[k];
      if (user.point_before != point_index) continue;
      if (!(user.parameter > errors.critical_load)) continue;  // the trivial state: not estimated here
      targets.push_back(TargetAt(model, errors.critical_load, user.parameter, user.state, user.eigenvalues));
      target_point.push_back(-1 - static_cast<int>(user_slots->size()));
      user_slots->push_back({k, StateErrorEstimate()});
    }
  };
  add_users_after(-1);
  for (size_t i = 0; i < branch.points.size(); ++i) {
    const BranchPoint& point = branch.points[i];
    if (point.parameter > errors.critical_load) {
      targets.push_back(TargetAt(model, errors.critical_load, point.parameter, point.state, point.eigenvalues));
      target_point.push_back(static_cast<int>(i));
    }
    add_users_after(static_cast<int>(i));
  }
  errors.points.resize(branch.points.size());
  for (size_t i = 0; i < branch.points.size(); ++i) {
    errors.points[i] = NotEstimated(branch.points[i].parameter, static_cast<int>(branch.points[i].eigenvalues.size()),
                                    "at or below the pitchfork (the trivial state: see its critical load's estimate)");
  }
  const std::vector<StateErrorEstimate> estimates =
      EstimateBuckledBranch(setup, targets, interrupt_requested, tolerance);
  for (size_t k = 0; k < estimates.size(); ++k) {
    if (target_point[k] >= 0) {
      errors.points[target_point[k]] = estimates[k];
    } else {
      (*user_slots)[-1 - target_point[k]].estimate = estimates[k];
    }
  }
  return errors;
}

bool IsTrivialBranch(const Branch& branch) {
  if (branch.depth != 0 || branch.points.empty()) return false;
  return std::all_of(branch.points.begin(), branch.points.end(),
                     [](const BranchPoint& point) { return point.state.lpNorm<Eigen::Infinity>() == 0.0; });
}

BranchStateErrors EstimateTrivialBranch(const SceneSetup& setup, const BifurcationDiagram& diagram,
                                        const Branch& branch, const InterruptPoll& interrupt_requested,
                                        std::vector<UserPointSlot>* user_slots) {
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
  const std::vector<int> users = UserPointsOn(diagram, branch);
  for (const int k : users) {
    loads.push_back(diagram.user_points[k].parameter);
    varpi2.push_back(diagram.user_points[k].eigenvalues);
  }
  std::vector<StateErrorEstimate> estimates = EstimateTrivialStates(setup, loads, varpi2, interrupt_requested);
  for (size_t j = 0; j < users.size(); ++j) user_slots->push_back({users[j], estimates[branch.points.size() + j]});
  estimates.resize(branch.points.size());
  errors.points = std::move(estimates);
  return errors;
}

// A verified mirror's user points: its source's estimate at the same load.
void MirrorUserPoints(const BifurcationDiagram& diagram, const Branch& mirror, const Branch& source,
                      std::vector<UserPointSlot>* user_slots) {
  const size_t known = user_slots->size();
  for (const int k : UserPointsOn(diagram, mirror)) {
    const UserPoint& user = diagram.user_points[k];
    UserPointSlot slot{k, NotEstimated(user.parameter, static_cast<int>(user.eigenvalues.size()),
                                       "no user point of the mirrored branch at this load")};
    for (size_t j = 0; j < known; ++j) {
      const UserPoint& other = diagram.user_points[(*user_slots)[j].index];
      if (other.branch == source.id && other.parameter == user.parameter) slot.estimate = (*user_slots)[j].estimate;
    }
    user_slots->push_back(slot);
  }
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
  if (found != by_state.end()) return &branches[found->second.first].points[found->second.second];
  const auto user = user_by_state.find({lambda, abs_tip});
  return user == user_by_state.end() ? nullptr : ForUserPoint(user->second);
}

const StateErrorEstimate* DiagramStateErrors::ForUserPoint(int index) const {
  const auto found = user_points.find(index);
  return found == user_points.end() ? nullptr : &found->second;
}

double DiagramStateErrors::WorstError() const {
  double worst = kNaN;
  for (const BranchStateErrors& errors : branches) {
    for (const double error : {errors.WorstTipError(), errors.WorstVarpi2Error()}) {
      if (std::isfinite(error)) worst = std::isnan(worst) ? error : std::max(worst, error);
    }
  }
  for (const auto& [index, user] : user_points) {
    const double error = user.WorstError();
    if (std::isfinite(error)) worst = std::isnan(worst) ? error : std::max(worst, error);
  }
  return worst;
}

bool DiagramStateErrors::AllCertified() const {
  for (const BranchStateErrors& errors : branches) {
    for (const StateErrorEstimate& point : errors.points) {
      if (point.load > errors.critical_load && !PointCertified(point)) return false;
    }
  }
  return std::all_of(user_points.begin(), user_points.end(),
                     [](const auto& entry) { return PointCertified(entry.second); });
}

DiagramStateErrors EstimateDiagramStates(const SceneSetup& setup, const PlateModel& model,
                                         const BifurcationDiagram& diagram, const InterruptPoll& interrupt_requested,
                                         double tolerance) {
  DiagramStateErrors errors;
  std::vector<UserPointSlot> user_slots;
  for (const Branch& branch : diagram.branches) {
    const bool trivial = IsTrivialBranch(branch);
    if (!trivial && !LeavesPrimaryPitchfork(diagram, branch)) continue;
    const BranchStateErrors* source = branch.mirrored ? errors.ForBranch(branch.mirror_of) : nullptr;
    if (trivial) {
      errors.branches.push_back(EstimateTrivialBranch(setup, diagram, branch, interrupt_requested, &user_slots));
    } else if (source != nullptr && source->points.size() == branch.points.size()) {
      BranchStateErrors mirror = *source;
      mirror.branch = branch.id;
      mirror.label = branch.label;
      errors.branches.push_back(mirror);
      MirrorUserPoints(diagram, branch, diagram.branches[branch.mirror_of], &user_slots);
    } else {
      errors.branches.push_back(
          EstimateBranch(setup, model, diagram, branch, interrupt_requested, tolerance, &user_slots));
    }
    const int index = static_cast<int>(errors.branches.size()) - 1;
    for (size_t i = 0; i < branch.points.size(); ++i) {
      const std::pair<double, double> key{branch.points[i].parameter,
                                          std::abs(model.TipDeflection(branch.points[i].state))};
      errors.by_state.emplace(key, std::pair<int, int>{index, static_cast<int>(i)});
    }
  }
  for (const UserPointSlot& slot : user_slots) {
    errors.user_points[slot.index] = slot.estimate;
    const UserPoint& user = diagram.user_points[slot.index];
    errors.user_by_state.emplace(std::pair<double, double>{user.parameter, std::abs(model.TipDeflection(user.state))},
                                 slot.index);
  }
  return errors;
}

}  // namespace platebif
