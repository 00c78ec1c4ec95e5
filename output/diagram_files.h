#ifndef PLATEBIF_OUTPUT_DIAGRAM_FILES_H_
#define PLATEBIF_OUTPUT_DIAGRAM_FILES_H_

#include <limits>
#include <string>
#include <vector>

#include "continuation/branch_file_name.h"

namespace platebif {

// A `platebif trace` output directory read back: summary.json and every
// branch CSV it lists (formats: continuation/diagram_writer.h). What
// `platebif plot` draws from; it never reruns the engine.
struct DiagramFiles {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  // One branch_<id>_<label>.csv.
  struct BranchFile {
    int id = 0;
    std::string label;      // "primary", "bif1+", ...
    std::string file;       // name relative to the directory
    bool mirrored = false;  // the verified mirror image of branch mirror_of
    int mirror_of = -1;
    std::vector<std::string> columns;       // the CSV header, in order
    std::vector<std::vector<double>> rows;  // one per point; "nan" reads as NaN
    // Index of a column in `columns`, -1 if absent.
    int Column(const std::string& name) const;
    // Value of column `name` in row `row`; NaN if either is absent.
    double Value(int row, const std::string& name) const;
    int StableRows() const;  // rows with stable = 1
  };

  // One entry of summary.json's special_points.
  struct SpecialPointEntry {
    std::string type;  // "pitchfork", "fold", ...
    int branch = -1;
    double lambda = kNaN;      // dimensionless load
    double physical = kNaN;    // physical load; NaN (null) without a physical plate
    double observable = kNaN;  // tip deflection W/h at the point
    std::string criticality;   // "supercritical", ... or ""
    bool converged = false;
  };

  std::string directory;           // as given
  std::string scene_kind;          // summary.json scene.kind: "translation", "rotation", "rest"
  bool physical_plate = false;     // scene.physical_plate: the *_physical, tip_m and hz_* columns hold numbers
  double aspect_ratio = kNaN;      // scene.c
  double poisson_ratio = kNaN;     // scene.nu
  double hub_radius_ratio = kNaN;  // scene.r
  std::string basis;               // discretization.basis
  std::string symmetry;            // discretization.symmetry: "all", "symmetric", ...
  int nx = 0;                      // discretization.nx, ny
  int ny = 0;
  std::string parameter;                // "p" / "gamma2"
  std::string physical_parameter;       // "A" / "Omega"
  std::string physical_parameter_unit;  // "m/s^2" / "rad/s"
  std::string observable_column = "tip";
  bool complete = false;             // status.complete
  std::vector<BranchFile> branches;  // in summary.json order
  std::vector<SpecialPointEntry> special_points;
  // varpi_1..varpi_k columns present in every branch file.
  int frequency_count = 0;

  // The branch with this id, or nullptr.
  const BranchFile* FindBranch(int id) const;
};

// The grammar of the strings summary.json may hand to `platebif plot` (what
// platebif trace writes: continuation/diagram_writer.h, bifurcation_diagram.cc).
// A string outside it is refused, so no text of a received file reaches a
// gnuplot script as anything but a label or a plain file name (a gnuplot file
// name "< cmd" runs cmd; a newline ends a command).
//   branch label, branch file: continuation/branch_file_name.h, the writer's
//                 own definition (before platebif/3 the label's + and - were written p and m)
//   name          1 to 32 of [A-Za-z0-9_]              scene.kind, discretization.basis,
//                                                      parameter, physical_parameter,
//                                                      special_points[].type, criticality
//   unit          0 to 32 of [A-Za-z0-9/^*_.]          "m/s^2", "rad/s"
bool IsPlainName(const std::string& text);
bool IsUnitName(const std::string& text);

// A string from a file as a message may show it: at most 40 characters, control
// characters and bytes outside ASCII as \xHH, so a hostile value cannot garble the terminal.
std::string Printable(const std::string& text);

// Reads `directory`. Throws UsageError (io/usage_error.h) with one
// line naming what is missing or malformed and how to get it, e.g.
//   runs/x: no such directory; give the output directory of platebif trace
//   runs/x has no summary.json: it is not a platebif trace output directory (make one with platebif trace --scene FILE
//   --out runs/x) runs/x/summary.json: line 3, column 7: expected ':' after the key runs/x/branch_1_bif1+.csv: listed
//   in summary.json but missing runs/x/branch_0_primary.csv: no column 'stable' in its header runs/x/summary.json:
//   branches[].label '\x0aload x' is not a branch label (1 to 64 of A-Z a-z 0-9 _ . + -)
DiagramFiles ReadDiagramFiles(const std::string& directory);

}  // namespace platebif

#endif  // PLATEBIF_OUTPUT_DIAGRAM_FILES_H_
