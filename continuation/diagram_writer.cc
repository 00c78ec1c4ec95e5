#include "continuation/diagram_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <utility>

#include "continuation/branch_file_name.h"
#include "core/linalg/generalized_eigen.h"
#include "io/atomic_file.h"

namespace platebif {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// AUTO-07p's UZ (user output point).
constexpr int kUserPointType = -4;

std::string Number(double value) {
  if (!std::isfinite(value)) return "nan";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

}  // namespace

// Every field is wide enough for any value of its type, so a row always
// splits into 7 fields: BR %5d, PT %12d (any int with its sign), TY %4d,
// LAB %9d, and the numbers %16.7E (any finite double: "-1.0000000E+300" is
// 15 characters); a non-finite number is written as 0.
std::string AutoTableHeader() {
  char header[128];
  std::snprintf(header, sizeof(header), "%5d%12s%4s%9s%16s%16s%16s\n", 0, "PT", "TY", "LAB", "PAR(1)", "L2-NORM",
                "U(1)");
  return header;
}

std::string AutoTableRow(int branch, int point, int type, int label, double parameter, double norm, double observable) {
  const auto number = [](double value) { return std::isfinite(value) ? value : 0.0; };
  char line[160];
  std::snprintf(line, sizeof(line), "%5d%12d%4d%9d%16.7E%16.7E%16.7E\n", branch, point, type, label, number(parameter),
                number(norm), number(observable));
  return line;
}

double SignedSquareRoot(double squared) { return squared >= 0.0 ? std::sqrt(squared) : -std::sqrt(-squared); }

DiagramWriter::DiagramWriter(const ParameterizedSystem& system, DiagramPresentation presentation)
    : system_(system), presentation_(std::move(presentation)) {}

double DiagramWriter::Physical(double lambda) const {
  return presentation_.physical_parameter ? presentation_.physical_parameter(lambda) : kNaN;
}

DiagramFileNames DiagramWriter::FileNames(const BifurcationDiagram& diagram) {
  DiagramFileNames names;
  for (const Branch& branch : diagram.branches) {
    // A branch file carries its label as written everywhere else ("bif1+", "bif1+.2-").
    names.branch_files.push_back(BranchFileName(branch.id, branch.label));
  }
  return names;
}

// The squared frequencies and the residual at a located special point, for its
// row of the branch CSV: the lowest `count` eigenvalues of the pencil (J, M)
// there (NaN for a non-symmetric J, whose pencil the writer does not solve).
Eigen::VectorXd DiagramWriter::SpecialPointEigenvalues(const SpecialPoint& point, int count) const {
  const int n = system_.Dimension();
  Eigen::VectorXd values = Eigen::VectorXd::Constant(count, kNaN);
  if (!system_.IsJacobianSymmetric() || point.state.size() != n) return values;
  Eigen::MatrixXd jacobian(n, n);
  system_.Jacobian(point.state, point.parameter, jacobian);
  const Eigen::MatrixXd* mass = system_.MassMatrix();
  const SymmetricEigenResult eigen =
      SolveGeneralizedSymmetric(jacobian, mass ? *mass : Eigen::MatrixXd::Identity(n, n), false);
  if (!eigen.success) return values;
  for (int i = 0; i < count && i < eigen.eigenvalues.size(); ++i) values(i) = eigen.eigenvalues(i);
  return values;
}

std::string DiagramWriter::BranchCsv(const Branch& branch, const std::vector<UserPoint>& user_points,
                                     const std::vector<SpecialPoint>& special_points,
                                     const InterruptPoll& interrupt_requested) const {
  std::ostringstream out;
  const int k = presentation_.frequency_count;
  out << "point,arclength,lambda,physical," << presentation_.observable_column << ","
      << presentation_.physical_observable_column << ",norm,morse_index,stable";
  for (int i = 1; i <= k; ++i) out << ",varpi_" << i;
  for (int i = 1; i <= k; ++i) out << ",hz_" << i;
  for (const ExtraColumn& column : presentation_.extra_columns) out << "," << column.name;
  out << ",iterations,ds,residual,at,type\n";
  auto row = [&](int index, double arclength, double parameter, const Eigen::VectorXd& state, int morse_index,
                 const Eigen::VectorXd& eigenvalues, int iterations, double step, double residual, int at, int type) {
    const double observable = system_.Observable(state);
    out << index << "," << Number(arclength) << "," << Number(parameter) << "," << Number(Physical(parameter)) << ","
        << Number(observable) << ","
        << Number(presentation_.physical_observable ? presentation_.physical_observable(observable) : kNaN) << ","
        << Number(state.norm()) << "," << morse_index << "," << (morse_index == 0 ? 1 : 0);
    for (int i = 0; i < k; ++i) {
      out << "," << Number(i < eigenvalues.size() ? SignedSquareRoot(eigenvalues(i)) : kNaN);
    }
    for (int i = 0; i < k; ++i) {
      const double varpi = i < eigenvalues.size() ? SignedSquareRoot(eigenvalues(i)) : kNaN;
      out << ","
          << Number(presentation_.frequency_hz && std::isfinite(varpi) ? presentation_.frequency_hz(varpi) : kNaN);
    }
    for (const ExtraColumn& column : presentation_.extra_columns) out << "," << Number(column.value(state, parameter));
    out << "," << iterations << "," << Number(step) << "," << Number(residual) << "," << at << "," << type << "\n";
  };
  const int n = system_.Dimension();
  Eigen::VectorXd residual(n);
  for (size_t p = 0; p < branch.points.size() && !StopRequested(interrupt_requested); ++p) {
    const BranchPoint& point = branch.points[p];
    const bool end = p == 0 || p + 1 == branch.points.size();
    row(static_cast<int>(p), point.arclength, point.parameter, point.state, point.morse_index, point.eigenvalues,
        point.iterations, point.step, point.residual_norm, 0, end ? 9 : 0);
    // Special and user points between this point and the next, in the order
    // the branch passes them (by the fraction of the step's load change).
    const double next = p + 1 < branch.points.size() ? branch.points[p + 1].parameter : point.parameter;
    const auto fraction = [&](double lambda) {
      return next != point.parameter ? (lambda - point.parameter) / (next - point.parameter) : 0.5;
    };
    std::vector<std::pair<double, std::function<void()>>> between;
    for (const SpecialPoint& special : special_points) {
      if (special.branch != branch.id || special.point_before != static_cast<int>(p)) continue;
      between.emplace_back(fraction(special.parameter), [&, index = static_cast<int>(p), s = &special] {
        // The row carries the stability of the run it starts (morse_after), so
        // a plot's style switches exactly at the special point; its residual
        // is ||F||_inf at the located state (docs/outputs.md).
        double norm = kNaN;
        if (s->state.size() == n) {
          system_.Residual(s->state, s->parameter, residual);
          norm = residual.lpNorm<Eigen::Infinity>();
        }
        row(index, kNaN, s->parameter, s->state, s->morse_after, SpecialPointEigenvalues(*s, k), s->evaluations, 0.0,
            norm, 0, AutoTypeCode(s->type));
      });
    }
    for (const UserPoint& user : user_points) {
      if (user.branch != branch.id || user.point_before != static_cast<int>(p) || !user.converged) continue;
      between.emplace_back(fraction(user.parameter), [&, index = static_cast<int>(p), u = &user] {
        row(index, u->arclength, u->parameter, u->state, u->morse_index, u->eigenvalues, u->iterations, 0.0,
            u->residual_norm, u->target_index, kUserPointType);
      });
    }
    std::stable_sort(between.begin(), between.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : between) entry.second();
  }
  return out.str();
}

std::string DiagramWriter::AutoTable(const BifurcationDiagram& diagram) const {
  std::ostringstream out;
  int label = 0;
  for (const Branch& branch : diagram.branches) {
    out << AutoTableHeader();
    // Special points on this branch, by the point they follow.
    std::vector<const SpecialPoint*> specials;
    for (const SpecialPoint& point : diagram.special_points) {
      if (point.branch == branch.id) specials.push_back(&point);
    }
    int number = 0;
    auto row = [&](int type, const Eigen::VectorXd& state, double lambda, bool stable, bool labelled) {
      ++number;
      out << AutoTableRow(branch.id + 1, stable ? -number : number, type, labelled ? ++label : 0, lambda, state.norm(),
                          system_.Observable(state));
    };
    for (size_t p = 0; p < branch.points.size(); ++p) {
      const BranchPoint& point = branch.points[p];
      const bool end = p == 0 || p + 1 == branch.points.size();
      row(end ? 9 : 0, point.state, point.parameter, point.IsStable(), end);
      for (const SpecialPoint* special : specials) {
        if (special->point_before == static_cast<int>(p)) {
          row(AutoTypeCode(special->type), special->state, special->parameter, false, true);
        }
      }
      for (const UserPoint& user : diagram.user_points) {
        if (user.branch == branch.id && user.point_before == static_cast<int>(p) && user.converged) {
          row(kUserPointType, user.state, user.parameter, user.IsStable(), true);
        }
      }
    }
  }
  return out.str();
}

void DiagramWriter::WriteSpecialPointJson(const SpecialPoint& point, JsonWriter* json_writer) const {
  JsonWriter& json = *json_writer;
  json.BeginObject();
  json.Field("type", platebif::ToString(point.type));
  json.Field("branch", point.branch);
  const SpecialPointEstimate estimate =
      presentation_.special_point_estimate ? presentation_.special_point_estimate(point) : SpecialPointEstimate();
  const bool certified = estimate.kind == SpecialPointEstimate::Kind::kCertified;
  const bool withheld = estimate.kind == SpecialPointEstimate::Kind::kNotCertified;
  const std::optional<double> located = point.parameter;
  json.Field("lambda", withheld ? std::nullopt : located);
  json.Field("physical", withheld ? std::numeric_limits<double>::quiet_NaN() : Physical(point.parameter));
  json.Field("uncertified_value", withheld ? located : std::nullopt);
  json.Key("bracket");
  json.BeginArray();
  json.Number(point.bracket_low);
  json.Number(point.bracket_high);
  json.EndArray();
  json.Key("bracket_physical");
  json.BeginArray();
  json.Number(Physical(point.bracket_low));
  json.Number(Physical(point.bracket_high));
  json.EndArray();
  json.Field("precision", point.precision);
  json.Field("error_estimate", certified ? std::optional<double>(estimate.relative_error) : std::nullopt);
  json.Field(certified ? "error_method" : "error_reason", estimate.note);
  json.Field("converged", point.converged);
  json.Field("status", ToString(point.status));
  json.Field("message", point.message);
  json.Field("evaluations", point.evaluations);
  json.Field("morse_before", point.morse_before);
  json.Field("morse_after", point.morse_after);
  json.Field("crossing_eigenvalue", point.crossing_eigenvalue);
  json.Field("parameter_derivative_projection", point.parameter_derivative_projection);
  json.Field("broken_symmetry", point.broken_symmetry);
  json.Field("null_vector_parity", point.null_vector_parity);
  json.Field("kappa", point.kappa);
  json.Field("kappa_normalization", ToString(point.kappa_normalization));
  json.Field("criticality", ToString(point.criticality));
  json.Field("same_as", point.same_as);
  json.Field(presentation_.observable_column, system_.Observable(point.state));
  for (const ExtraColumn& column : presentation_.extra_columns) {
    json.Field(column.name, column.value(point.state, point.parameter));
  }
  if (!presentation_.reference_name.empty()) {
    json.Field(presentation_.reference_name, presentation_.reference_critical_value);
  }
  json.Key("child_branches");
  json.BeginArray();
  for (const int child : point.child_branches) json.Integer(child);
  json.EndArray();
  json.Key("null_vector");
  json.BeginArray();
  for (int i = 0; i < point.null_vector.size(); ++i) json.Number(point.null_vector(i));
  json.EndArray();
  json.EndObject();
}

void DiagramWriter::WriteUserPointJson(const UserPoint& user, JsonWriter* json_writer) const {
  JsonWriter& json = *json_writer;
  json.BeginObject();
  json.Field("type", "user");
  json.Field("branch", user.branch);
  json.Field("lambda", user.parameter);
  json.Field("physical", Physical(user.parameter));
  json.Field("at", user.target_index);
  json.Field("precision", 0.0);  // solved at the value itself
  json.Field("converged", user.converged);
  json.Field("status", ToString(user.status));
  json.Field("message", user.message);
  json.Field("arclength", user.arclength);
  json.Field("morse_index", user.morse_index);
  json.Field("stable", user.IsStable());
  json.Field("residual", user.residual_norm);
  json.Field("iterations", user.iterations);
  json.Field(presentation_.observable_column, system_.Observable(user.state));
  for (const ExtraColumn& column : presentation_.extra_columns) {
    json.Field(column.name, column.value(user.state, user.parameter));
  }
  json.Key("eigenvalues");
  json.BeginArray();
  for (int i = 0; i < user.eigenvalues.size(); ++i) json.Number(user.eigenvalues(i));
  json.EndArray();
  json.Key("state");
  json.BeginArray();
  for (int i = 0; i < user.state.size(); ++i) json.Number(user.state(i));
  json.EndArray();
  json.EndObject();
}

void DiagramWriter::WriteBranchesJson(const BifurcationDiagram& diagram, JsonWriter* json_writer) const {
  JsonWriter& json = *json_writer;
  const DiagramFileNames names = FileNames(diagram);
  json.Key("branches");
  json.BeginArray();
  for (size_t b = 0; b < diagram.branches.size(); ++b) {
    const Branch& branch = diagram.branches[b];
    json.BeginObject();
    json.Field("id", branch.id);
    json.Field("label", branch.label);
    json.Field("file", names.branch_files[b]);
    json.Field("points", static_cast<int>(branch.points.size()));
    json.Field("parent_branch", branch.parent_branch);
    json.Field("origin_special_point", branch.origin_special_point);
    json.Field("depth", branch.depth);
    json.Field("mirrored", branch.mirrored);
    if (branch.mirrored) {
      json.Field("mirror_of", branch.mirror_of);
      json.Field("mirror_symmetry", branch.mirror_symmetry);
      json.Field("mirror_max_residual", branch.mirror_max_residual);
    }
    json.Field("end_forward", platebif::ToString(branch.end_forward));
    json.Field("end_backward", platebif::ToString(branch.end_backward));
    json.Field("end_message", branch.end_message);
    json.Field("connects_to", branch.connects_to);
    json.EndObject();
  }
  json.EndArray();
  json.Field("auto_table", names.auto_table);
}

// Where the run's time went: wall-clock figures, not results (the expected-output test skips them).
void DiagramWriter::WriteTimingsJson(const BifurcationDiagramBuilder::Summary& summary, JsonWriter* json_writer) {
  JsonWriter& json = *json_writer;
  json.Key("timings");
  json.BeginObject();
  json.Field("total_s", summary.seconds_total);
  json.Field("continuation_s", summary.seconds_continuation);
  json.Field("location_s", summary.seconds_location);
  json.Field("switching_s", summary.seconds_switching);
  json.Field("corrector_iterations", summary.corrector_iterations);
  json.Field("rejected_steps", summary.rejected_steps);
  json.Field("location_eigensolves", summary.location_eigensolves);
  json.Field("points", summary.points);
  json.EndObject();
}

std::string DiagramWriter::SummaryJson(const BifurcationDiagram& diagram,
                                       const BifurcationDiagramBuilder::Summary& summary,
                                       const std::function<void(JsonWriter*)>& header) const {
  std::ostringstream out;
  JsonWriter json(&out);
  json.BeginObject();
  json.Field("schema", kJsonSchema);
  if (header) header(&json);
  json.Field("parameter", presentation_.parameter_name);
  json.Field("physical_parameter", presentation_.physical_parameter_name);
  json.Field("physical_parameter_unit", presentation_.physical_parameter_unit);
  json.Field("observable", presentation_.diagram_observable.empty() ? presentation_.observable_column
                                                                    : presentation_.diagram_observable);
  json.Key("status");
  json.BeginObject();
  json.Field("status", BifurcationDiagramBuilder::ToString(summary.status));
  json.Field("message", summary.message);
  json.Field("complete", summary.status == BifurcationDiagramBuilder::Summary::Status::kCompleted);
  json.EndObject();

  json.Key("special_points");
  json.BeginArray();
  for (const SpecialPoint& point : diagram.special_points) WriteSpecialPointJson(point, &json);
  for (const UserPoint& user : diagram.user_points) WriteUserPointJson(user, &json);
  json.EndArray();

  WriteBranchesJson(diagram, &json);

  WriteTimingsJson(summary, &json);
  json.EndObject();
  out << "\n";
  return out.str();
}

bool DiagramWriter::Write(const std::string& directory, const BifurcationDiagram& diagram,
                          const BifurcationDiagramBuilder::Summary& summary,
                          const std::function<void(JsonWriter*)>& header, std::string* error,
                          const InterruptPoll& interrupt_requested) const {
  const DiagramFileNames names = FileNames(diagram);
  const auto stopped = [&] {
    if (!StopRequested(interrupt_requested)) return false;
    if (error != nullptr) *error = kInterruptedMessage;
    return true;
  };
  for (size_t b = 0; b < diagram.branches.size(); ++b) {
    if (stopped()) return false;
    const std::string csv =
        BranchCsv(diagram.branches[b], diagram.user_points, diagram.special_points, interrupt_requested);
    if (stopped() || !WriteFileAtomically(directory + "/" + names.branch_files[b], csv, error)) return false;
  }
  if (stopped()) return false;
  return WriteFileAtomically(directory + "/" + names.auto_table, AutoTable(diagram), error) &&
         WriteFileAtomically(directory + "/" + names.summary, SummaryJson(diagram, summary, header), error);
}

}  // namespace platebif
