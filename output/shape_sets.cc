#include "output/shape_sets.h"

#include <algorithm>
#include <cstdio>

#include "core/linalg/generalized_eigen.h"

namespace platebif {
namespace {

std::string TwoDigits(int k) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "%02d", k);
  return buffer;
}

std::string BranchStem(const Branch& branch) { return "b" + std::to_string(branch.id) + "_" + branch.label; }

ShapeRecord StateRecord(const Branch& branch, const std::string& label, double lambda, const Eigen::VectorXd& state,
                        const std::string& stem) {
  ShapeRecord record;
  record.kind = ShapeRecord::Kind::kState;
  record.name = MakeShapeName({stem, "state"});
  record.branch_id = branch.id;
  record.branch_label = branch.label;
  record.label = label;
  record.lambda = lambda;
  record.coefficients = state;
  return record;
}

void AddStateAndModes(const PlateModel& model, const Branch& branch, const std::string& label, double lambda,
                      const Eigen::VectorXd& state, const std::string& stem, int mode_count,
                      const InterruptPoll& interrupt_requested, std::vector<ShapeRecord>* records) {
  records->push_back(StateRecord(branch, label, lambda, state, stem));
  const std::vector<ShapeRecord> modes =
      VibrationModeShapes(model, state, lambda, mode_count, records->back(), stem, interrupt_requested);
  records->insert(records->end(), modes.begin(), modes.end());
}

}  // namespace

std::vector<ShapeRecord> VibrationModeShapes(const PlateModel& model, const Eigen::VectorXd& state, double lambda,
                                             int count, const ShapeRecord& like, const std::string& stem,
                                             const InterruptPoll& interrupt_requested) {
  std::vector<ShapeRecord> records;
  if (count <= 0) return records;
  Eigen::MatrixXd hessian(model.Size(), model.Size());
  PlateModel::Workspace workspace;
  if (!model.Hessian(state, lambda, hessian, &workspace, interrupt_requested)) return records;
  const SymmetricEigenResult eigen = SolveGeneralizedSymmetric(hessian, model.MassMatrix(), true);
  if (!eigen.success) return records;
  const int available = std::min<int>(count, static_cast<int>(eigen.eigenvalues.size()));
  for (int j = 0; j < available; ++j) {
    ShapeRecord record = like;
    record.kind = ShapeRecord::Kind::kVibrationMode;
    record.name = MakeShapeName({stem, "vib" + TwoDigits(j + 1)});
    record.label = like.label + ", mode " + std::to_string(j + 1);
    record.varpi_squared = eigen.eigenvalues(j);
    record.coefficients = eigen.eigenvectors.col(j);
    records.push_back(std::move(record));
  }
  return records;
}

std::vector<ShapeRecord> StraightPlateShapes(const TrivialStateModes& modes, double load) {
  std::vector<ShapeRecord> records;
  for (size_t j = 0; j < modes.frequencies.size(); ++j) {
    ShapeRecord record;
    record.kind = ShapeRecord::Kind::kVibrationMode;
    record.name = "vibration_" + TwoDigits(static_cast<int>(j) + 1);
    record.label = "mode " + std::to_string(j + 1);
    record.lambda = load;
    record.varpi_squared = modes.frequencies[j].varpi_squared;
    record.coefficients = modes.frequencies[j].shape;
    records.push_back(std::move(record));
  }
  for (size_t j = 0; j < modes.critical_loads.size(); ++j) {
    ShapeRecord record;
    record.kind = ShapeRecord::Kind::kCriticalMode;
    record.name = "critical_" + TwoDigits(static_cast<int>(j) + 1);
    record.label = "critical load " + std::to_string(j + 1);
    record.lambda = modes.critical_loads[j].load;
    record.critical_load = modes.critical_loads[j].load;
    record.coefficients = modes.critical_loads[j].shape;
    records.push_back(std::move(record));
  }
  return records;
}

std::vector<ShapeRecord> DiagramShapes(const PlateModel& model, const BifurcationDiagram& diagram, int mode_count,
                                       const InterruptPoll& interrupt_requested) {
  std::vector<ShapeRecord> records;
  for (size_t s = 0; s < diagram.special_points.size(); ++s) {
    const SpecialPoint& point = diagram.special_points[s];
    if (point.null_vector.size() != model.Size()) continue;
    ShapeRecord record;
    record.kind = ShapeRecord::Kind::kCriticalMode;
    record.name = MakeShapeName({"sp" + TwoDigits(static_cast<int>(s) + 1), ToString(point.type), "mode"});
    record.branch_id = point.branch;
    for (const Branch& branch : diagram.branches) {
      if (branch.id == point.branch) record.branch_label = branch.label;
    }
    record.label = ToString(point.type) + " " + std::to_string(s + 1);
    record.lambda = point.parameter;
    record.critical_load = point.parameter;
    record.coefficients = point.null_vector;
    records.push_back(std::move(record));
  }
  for (const UserPoint& point : diagram.user_points) {
    if (!point.converged) continue;
    for (const Branch& branch : diagram.branches) {
      if (branch.id != point.branch) continue;
      const std::string stem = MakeShapeName({"user" + TwoDigits(point.target_index), BranchStem(branch)});
      AddStateAndModes(model, branch, "user point " + std::to_string(point.target_index), point.parameter, point.state,
                       stem, mode_count, interrupt_requested, &records);
    }
  }
  for (size_t b = 0; b < diagram.branches.size(); ++b) {
    const Branch& branch = diagram.branches[b];
    if (branch.points.empty()) continue;
    if (b == 0) {
      const BranchPoint& first = branch.points.front();
      AddStateAndModes(model, branch, "start", first.parameter, first.state,
                       MakeShapeName({"start", BranchStem(branch)}), mode_count, interrupt_requested, &records);
    }
    const BranchPoint& last = branch.points.back();
    AddStateAndModes(model, branch, "end", last.parameter, last.state, MakeShapeName({"end", BranchStem(branch)}),
                     mode_count, interrupt_requested, &records);
  }
  return records;
}

}  // namespace platebif
