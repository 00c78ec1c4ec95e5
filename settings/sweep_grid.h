#ifndef PLATEBIF_SETTINGS_SWEEP_GRID_H_
#define PLATEBIF_SETTINGS_SWEEP_GRID_H_

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace platebif {

// One varied option of a sweep, from `--vary KEY=SPEC`: the section.key
// option (as a scene file and the command line name it) and its values, each
// as the text the case passes on its command line.
//   list        0,0.3,0.45      the values as written (words too: translation,rotation)
//   linear      0.25:4:16       first:last:count, count >= 2 values evenly spaced, both ends included
//   logarithmic log:0.25:4:16   the same evenly spaced in log, first and last > 0
// A range's values are written in the shortest form that reads back to the
// same double; its ends are exactly first and last.
struct SweepAxis {
  std::string key;
  std::string spec;                 // SPEC as given
  std::vector<std::string> values;  // at least one
};

// The cases of a sweep: crossed (every combination, the first axis varying
// slowest, as nested loops in the order the --vary options were given) or
// zipped (the k-th value of every axis together; equal lengths).
struct SweepGrid {
  std::vector<SweepAxis> axes;
  bool zip = false;

  std::size_t CaseCount() const;
  // The (key, value text) of every axis in case `index` (< CaseCount()).
  std::vector<std::pair<std::string, std::string>> Case(std::size_t index) const;
};

// The most cases a sweep holds: more than any machine here finishes, few
// enough that the table fits in memory.
inline constexpr std::size_t kMaxSweepCases = 1000000;
// The most values one range holds.
inline constexpr int kMaxRangeCount = 100000;

// Parses "KEY=SPEC". Throws UsageError naming --vary, the text and what is allowed:
//   --vary plate.c: expected KEY=SPEC (e.g. plate.c=0.25:4:16)
//   --vary plate.c=0.25:4: a range is first:last:count (e.g. 0.25:4:16) or log:first:last:count
//   --vary plate.c=log:0:4:16: a logarithmic range needs first > 0 and last > 0
SweepAxis ParseSweepAxis(const std::string& text);

// The grid of `axes` (at least one). Throws UsageError for a key varied twice,
// zipped axes of different lengths, or more than kMaxSweepCases cases.
SweepGrid MakeSweepGrid(std::vector<SweepAxis> axes, bool zip);

// The case's options as command-line arguments: "--plate.c", "0.25", ...
std::vector<std::string> SweepCaseArguments(const SweepGrid& grid, std::size_t index);

// "plate.c = 0.25, plate.nu = 0.3": a case in a message.
std::string DescribeSweepCase(const SweepGrid& grid, std::size_t index);

}  // namespace platebif

#endif  // PLATEBIF_SETTINGS_SWEEP_GRID_H_
