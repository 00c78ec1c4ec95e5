#ifndef PLATEBIF_CONTINUATION_DIAGRAM_WRITER_H_
#define PLATEBIF_CONTINUATION_DIAGRAM_WRITER_H_

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "continuation/bifurcation_diagram.h"
#include "continuation/parameterized_system.h"
#include "core/run_status.h"
#include "io/json_writer.h"

namespace platebif {

// A further column of every branch CSV (and field of user points in
// summary.json): a scalar of the state, e.g. another observable.
struct ExtraColumn {
  std::string name;  // [a-z0-9_]+
  std::function<double(const Eigen::VectorXd& state, double parameter)> value;
};

// The discretization's error estimate of a special point's load
// (docs/accuracy.md), beside its location precision: a located load whose
// estimate is not certified carries no digits in its own fields (summary.json
// `lambda` and `physical` null, the number under `uncertified_value`), as
// `modes --json` does.
struct SpecialPointEstimate {
  enum class Kind { kNotEstimated, kCertified, kNotCertified };
  Kind kind = Kind::kNotEstimated;
  double relative_error = std::numeric_limits<double>::quiet_NaN();  // kCertified only
  std::string note = "discretization error not estimated";           // how it was made (kCertified), why not
};

// How the problem layer wants its diagram presented: names and conversions
// to physical units. Empty conversions mean "no physical data" (null / nan).
struct DiagramPresentation {
  std::string parameter_name = "lambda";             // the dimensionless parameter's symbol ("p", "gamma2")
  std::string physical_parameter_name;               // "A", "Omega"
  std::string physical_parameter_unit;               // "m/s^2", "rad/s"
  std::function<double(double)> physical_parameter;  // lambda -> physical
  std::string observable_column = "observable";      // "tip"
  std::string physical_observable_column = "observable_physical";  // "tip_m"
  std::function<double(double)> physical_observable;               // observable -> physical
  std::function<double(double)> frequency_hz;                      // sqrt(eigenvalue) -> Hz
  int frequency_count = 5;                                         // varpi_1..k columns
  // The estimate a reader compares a special point with (e.g. the paper's one-mode value).
  std::optional<double> reference_critical_value;
  std::string reference_name;  // "one_mode_estimate"
  // Columns after hz_k, in order (names must differ from the fixed ones);
  // also fields of every special point in summary.json.
  std::vector<ExtraColumn> extra_columns;
  // The column a diagram plots against the load (summary.json "observable");
  // empty: observable_column.
  std::string diagram_observable;
  // Each special point's estimate; empty: none is estimated.
  std::function<SpecialPointEstimate(const SpecialPoint&)> special_point_estimate;
};

// The files of one diagram, relative to the output directory.
struct DiagramFileNames {
  std::vector<std::string> branch_files;  // one CSV per branch, in branch order
  std::string summary = "summary.json";
  std::string auto_table = "b.platebif";
};

// Writes a diagram into an existing directory: branch_<id>_<label>.csv per
// branch, summary.json and an AUTO-07p style branch table. Each file is
// written atomically (io/atomic_file.h). `header` adds the caller's
// top-level fields (scene, discretization, options) to summary.json.
class DiagramWriter {
 public:
  DiagramWriter(const ParameterizedSystem& system, DiagramPresentation presentation);

  static DiagramFileNames FileNames(const BifurcationDiagram& diagram);

  // interrupt_requested is polled before every file and every row (a row's
  // extra columns may cost an eigensolve): when it says stop, Write returns
  // false with *error = kInterruptedMessage, leaving the files written so far
  // (the caller discards its staging directory; summary.json comes last).
  bool Write(const std::string& directory, const BifurcationDiagram& diagram,
             const BifurcationDiagramBuilder::Summary& summary, const std::function<void(JsonWriter*)>& header,
             std::string* error, const InterruptPoll& interrupt_requested = {}) const;

  // The text of one branch CSV (documented in docs/outputs.md):
  // the branch's points, and after point p each special point and each
  // converged user point with point_before = p, in the order the branch
  // passes them (same point number; column `at` = a user point's 1-based
  // target index, else 0; column `type` = the AUTO type code of the row, as
  // TY in the b.-file: 0 regular, 9 end, 1 branch point, 2 fold, -4 user).
  // interrupt_requested as for Write: when it says stop, the text ends there.
  std::string BranchCsv(const Branch& branch, const std::vector<UserPoint>& user_points = {},
                        const std::vector<SpecialPoint>& special_points = {},
                        const InterruptPoll& interrupt_requested = {}) const;
  // The AUTO b.-file text: BR PT TY LAB PAR L2-NORM <observable>; PT < 0 is a
  // stable point (AUTO's convention); TY 1 BP, 2 LP, 9 EP, 0 regular.
  std::string AutoTable(const BifurcationDiagram& diagram) const;
  std::string SummaryJson(const BifurcationDiagram& diagram, const BifurcationDiagramBuilder::Summary& summary,
                          const std::function<void(JsonWriter*)>& header) const;

 private:
  double Physical(double lambda) const;
  // The parts of SummaryJson, in the order they appear in summary.json.
  void WriteSpecialPointJson(const SpecialPoint& point, JsonWriter* json) const;
  void WriteUserPointJson(const UserPoint& user, JsonWriter* json) const;
  // "branches" and "auto_table": the files of the diagram.
  void WriteBranchesJson(const BifurcationDiagram& diagram, JsonWriter* json) const;
  static void WriteTimingsJson(const BifurcationDiagramBuilder::Summary& summary, JsonWriter* json);
  Eigen::VectorXd SpecialPointEigenvalues(const SpecialPoint& point, int count) const;
  const ParameterizedSystem& system_;
  DiagramPresentation presentation_;
};

// One header line and one row of the AUTO-style table (DiagramWriter::AutoTable):
// fixed-width fields wide enough for any int and any finite double, so every
// line splits into 7 whitespace-separated fields.
std::string AutoTableHeader();
std::string AutoTableRow(int branch, int point, int type, int label, double parameter, double norm, double observable);

// sign(mu) sqrt(|mu|): a frequency from a squared one, negative for an
// unstable direction (mu < 0) instead of NaN.
double SignedSquareRoot(double squared);

}  // namespace platebif

#endif  // PLATEBIF_CONTINUATION_DIAGRAM_WRITER_H_
