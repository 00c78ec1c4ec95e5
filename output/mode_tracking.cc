#include "output/mode_tracking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace platebif {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A parity_k cell as a family: +1, -1, or 0 (mixed, NaN, absent, anything else).
int Family(double parity) { return parity == 1.0 ? 1 : parity == -1.0 ? -1 : 0; }

// A nodal-line count read back: a whole number 0..1000 (the edges are sampled
// at 801 points, problems/shape_field.h), or -1.
int Count(double value) {
  if (!std::isfinite(value) || value < 0.0 || value > 1000.0 || value != std::floor(value)) return -1;
  return static_cast<int>(value);
}

ModeSymmetry SymmetryOf(int parity) {
  return parity == 1 ? ModeSymmetry::kSymmetric : parity == -1 ? ModeSymmetry::kAntisymmetric : ModeSymmetry::kMixed;
}

// The family of every varpi_1..count cell of every row (0 where the value is
// NaN too: such a cell is skipped).
std::vector<std::vector<int>> Families(const DiagramFiles::BranchFile& branch, int count) {
  std::vector<std::vector<int>> families(branch.rows.size(), std::vector<int>(count + 1, 0));
  for (int row = 0; row < static_cast<int>(branch.rows.size()); ++row) {
    for (int k = 1; k <= count; ++k) families[row][k] = Family(branch.Value(row, "parity_" + std::to_string(k)));
  }
  return families;
}

// Whether every finite cell of `row` has a parity (+1 or -1).
bool AllDefinite(const DiagramFiles::BranchFile& branch, const std::vector<int>& families, int row, int count) {
  for (int k = 1; k <= count; ++k) {
    if (std::isfinite(branch.Value(row, "varpi_" + std::to_string(k))) && families[k] == 0) return false;
  }
  return true;
}

// varpi of the cell that is the order-th mode of `parity` in `row`, NaN if none.
double ValueOf(const DiagramFiles::BranchFile& branch, const std::vector<int>& families, int row, int count, int parity,
               int order) {
  int seen = 0;
  for (int k = 1; k <= count; ++k) {
    const double value = branch.Value(row, "varpi_" + std::to_string(k));
    if (std::isfinite(value) && families[k] == parity && ++seen == order) return value;
  }
  return kNaN;
}

// A mixed cell in a row whose neighbours have a parity at every cell is a
// classification that failed there (a near-degenerate pair, or K_T singular at
// a special point) on a state that keeps its symmetry (docs/model.md 3): it
// takes the parity whose mode of the same order continues best, i.e. whose
// varpi at the neighbouring rows is nearest. Rows of a symmetry-broken stretch
// (a neighbour mixed too) keep their mixed cells.
void ResolveIsolatedMixedCells(const DiagramFiles::BranchFile& branch, int count,
                               std::vector<std::vector<int>>* families) {
  const std::vector<std::vector<int>> raw = *families;
  const int rows = static_cast<int>(raw.size());
  for (int row = 0; row < rows; ++row) {
    if (AllDefinite(branch, raw[row], row, count)) continue;
    std::vector<int> neighbours;
    for (const int other : {row - 1, row + 1}) {
      if (other >= 0 && other < rows) neighbours.push_back(other);
    }
    bool isolated = !neighbours.empty();
    for (const int other : neighbours) isolated = isolated && AllDefinite(branch, raw[other], other, count);
    if (!isolated) continue;
    std::vector<int>& cells = (*families)[row];
    std::map<int, int> seen;  // parity -> modes of it below k in this row
    for (int k = 1; k <= count; ++k) {
      const double value = branch.Value(row, "varpi_" + std::to_string(k));
      if (!std::isfinite(value)) continue;
      if (cells[k] == 0) {
        double best = HUGE_VAL;
        for (const int parity : {1, -1}) {
          double distance = 0.0;
          for (const int other : neighbours) {
            distance += std::abs(ValueOf(branch, raw[other], other, count, parity, seen[parity] + 1) - value);
          }
          if (distance < best) {  // false for NaN: a parity without such a mode is never chosen
            best = distance;
            cells[k] = parity;
          }
        }
      }
      ++seen[cells[k]];
    }
  }
}

}  // namespace

int ModeTrack::Rows() const {
  return static_cast<int>(std::count_if(index.begin(), index.end(), [](int k) { return k > 0; }));
}

std::string ModeTrack::Label() const {
  const char* const parity_text = parity == 1 ? "sym" : parity == -1 ? "anti" : "mixed";
  if (!characterized) {
    return "mode " + std::to_string(order) + (parity == 0 ? "" : std::string(" (") + parity_text + ")");
  }
  return character.Name() + " (" + parity_text + ")";
}

std::vector<ModeTrack> TrackModes(const DiagramFiles::BranchFile& branch, int count) {
  const int rows = static_cast<int>(branch.rows.size());
  std::vector<std::vector<int>> families = Families(branch, count);
  ResolveIsolatedMixedCells(branch, count, &families);
  std::map<std::pair<int, int>, ModeTrack> tracks;  // (parity, order)
  for (int row = 0; row < rows; ++row) {
    std::map<int, int> seen;  // parity -> modes of it so far in this row
    for (int k = 1; k <= count; ++k) {
      const std::string index = std::to_string(k);
      if (!std::isfinite(branch.Value(row, "varpi_" + index))) continue;
      const int parity = families[row][k];
      const int order = ++seen[parity];
      ModeTrack& track = tracks[{parity, order}];
      if (track.first_row < 0) {
        track.parity = parity;
        track.order = order;
        track.first_row = row;
        track.index.assign(rows, 0);
        const int across = Count(branch.Value(row, "across_" + index));
        const int along = Count(branch.Value(row, "along_" + index));
        track.characterized = across >= 0 && along >= 0 && branch.Column("parity_" + index) >= 0;
        track.character.symmetry = SymmetryOf(parity);
        track.character.nodal_across = std::max(across, 0);
        track.character.nodal_along = std::max(along, 0);
      }
      track.index[row] = k;
    }
  }
  std::vector<ModeTrack> result;
  for (auto& entry : tracks) {
    if (entry.second.Rows() >= 2) result.push_back(std::move(entry.second));
  }
  std::sort(result.begin(), result.end(), [](const ModeTrack& a, const ModeTrack& b) {
    if (a.first_row != b.first_row) return a.first_row < b.first_row;
    return a.index[a.first_row] < b.index[b.first_row];
  });
  return result;
}

}  // namespace platebif
