#ifndef PLATEBIF_OUTPUT_MODE_TRACKING_H_
#define PLATEBIF_OUTPUT_MODE_TRACKING_H_

#include <string>
#include <vector>

#include "output/diagram_files.h"
#include "problems/shape_field.h"

namespace platebif {

// One vibration mode followed along a branch. The parity blocks of K_T and M
// decouple on a symmetric state (docs/model.md 3), so modes of opposite
// parity cross freely while modes of one parity repel (they do not cross
// generically): the j-th lowest mode of a parity stays the same mode. A track
// is therefore (parity, order within the parity).
struct ModeTrack {
  // +1 symmetric, -1 antisymmetric, 0 mixed or without a parity_k column (a
  // symmetry-broken state: its modes are tracked by order alone).
  int parity = 0;
  int order = 0;               // 1: the lowest mode of its parity
  int first_row = -1;          // the first row where it is among varpi_1..count
  bool characterized = false;  // character holds the counts of first_row
  ModeCharacter character;     // at first_row
  // Per row of the branch: k of the varpi_k column it is there, 0 where it
  // is not among varpi_1..count (or the row's frequency is NaN).
  std::vector<int> index;
  int Rows() const;  // rows with index > 0
  // "1st bending (sym)", "1st torsion (anti)", "symmetric (0, 2) (sym)";
  // "mixed (0, 1) (mixed)"; without counts "mode 3 (anti)", or "mode 3"
  // without a parity either. Fixed text and numbers only.
  std::string Label() const;
};

// Assigns varpi_1..varpi_count of every row to tracks by the columns
// parity_k (first) and the order within the parity (then); across_k, along_k
// give the character at the track's first row. A mixed cell in a row whose
// neighbouring rows have a parity at every cell (a classification that failed
// at one point of a symmetric state: two modes of opposite parity closer than
// its tolerance, or K_T singular at a special point) takes the parity whose
// mode of the same order there is nearest in varpi at those neighbours, so
// the mode's curve does not break at that row. A track that is among
// varpi_1..count at fewer than two rows draws no line and is dropped. Sorted
// by first row, then by frequency there. count <= the branch's varpi columns.
std::vector<ModeTrack> TrackModes(const DiagramFiles::BranchFile& branch, int count);

}  // namespace platebif

#endif  // PLATEBIF_OUTPUT_MODE_TRACKING_H_
