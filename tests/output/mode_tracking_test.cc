#include "output/mode_tracking.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace platebif {
namespace {

// A synthetic branch of five rows with three modes: the 1st bending
// varpi = 3 + 0.1 lambda (symmetric), the 1st torsion varpi = 9 + lambda
// (antisymmetric) and the 2nd bending varpi = 14 - lambda (symmetric). The
// torsion and the 2nd bending cross at lambda = 2.5. The rows list the
// frequencies in ascending order with their parity and counts, as a branch
// CSV does (varpi_k the k-th lowest), so varpi_2 and varpi_3 swap modes
// between lambda = 2 and 3.
DiagramFiles::BranchFile CrossingBranch() {
  DiagramFiles::BranchFile branch;
  branch.file = "branch_0_primary.csv";
  branch.columns = {"lambda",   "varpi_1",  "varpi_2", "varpi_3",  "parity_1", "across_1", "along_1",
                    "parity_2", "across_2", "along_2", "parity_3", "across_3", "along_3"};
  struct Mode {
    double varpi;
    double parity, across, along;
  };
  for (int row = 0; row < 5; ++row) {
    const double lambda = row;
    std::vector<Mode> modes = {{3 + 0.1 * lambda, 1, 0, 0}, {9 + lambda, -1, 0, 1}, {14 - lambda, 1, 1, 0}};
    if (modes[2].varpi < modes[1].varpi) std::swap(modes[1], modes[2]);
    std::vector<double> cells = {lambda};
    for (const Mode& mode : modes) cells.push_back(mode.varpi);
    for (const Mode& mode : modes) {
      cells.push_back(mode.parity);
      cells.push_back(mode.across);
      cells.push_back(mode.along);
    }
    branch.rows.push_back(cells);
  }
  return branch;
}

TEST(TrackModes, OppositeParitiesKeepTheirTracksThroughACrossing) {
  const DiagramFiles::BranchFile branch = CrossingBranch();
  const std::vector<ModeTrack> tracks = TrackModes(branch, 3);
  ASSERT_EQ(tracks.size(), 3u);
  EXPECT_EQ(tracks[0].Label(), "1st bending (sym)");
  EXPECT_EQ(tracks[1].Label(), "1st torsion (anti)");
  EXPECT_EQ(tracks[2].Label(), "2nd bending (sym)");
  // The frequency each track takes at each row must be its own mode's line
  // (the closed forms above), on both sides of the crossing at lambda = 2.5.
  const auto line = [](int track, double lambda) {
    return track == 0 ? 3 + 0.1 * lambda : track == 1 ? 9 + lambda : 14 - lambda;
  };
  for (int t = 0; t < 3; ++t) {
    ASSERT_EQ(tracks[t].Rows(), 5) << tracks[t].Label();
    for (int row = 0; row < 5; ++row) {
      const int k = tracks[t].index[row];
      ASSERT_GE(k, 1);
      EXPECT_EQ(branch.Value(row, "varpi_" + std::to_string(k)), line(t, row)) << tracks[t].Label() << ", row " << row;
      EXPECT_EQ(branch.Value(row, "parity_" + std::to_string(k)), tracks[t].parity) << tracks[t].Label();
    }
  }
  // The k-th lowest curve would have swapped: the torsion is varpi_2 before
  // the crossing and varpi_3 after it.
  EXPECT_EQ(tracks[1].index, (std::vector<int>{2, 2, 2, 3, 3}));
  EXPECT_EQ(tracks[2].index, (std::vector<int>{3, 3, 3, 2, 2}));
}

// Without parity columns (or on a symmetry-broken state, all mixed) modes
// are tracked by order: track k is varpi_k at every row.
TEST(TrackModes, WithoutParityModesAreTrackedByOrder) {
  DiagramFiles::BranchFile branch;
  branch.columns = {"lambda", "varpi_1", "varpi_2"};
  branch.rows = {{0, 1, 2}, {1, 1.5, 2.5}, {2, 2, 3}};
  const std::vector<ModeTrack> tracks = TrackModes(branch, 2);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].index, (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(tracks[1].index, (std::vector<int>{2, 2, 2}));
  EXPECT_EQ(tracks[0].Label(), "mode 1");
  EXPECT_EQ(tracks[1].Label(), "mode 2");
}

// A mode classified mixed at one row only, between rows where every mode has
// a parity, takes the parity that continues it: varpi_1 = 1 at row 0 is the
// lowest mode of both neighbours' symmetric family (the antisymmetric family
// has no mode there), so the track starts at row 0.
TEST(TrackModes, AOnePointMixedModeJoinsTheTrackItContinues) {
  DiagramFiles::BranchFile branch;
  branch.columns = {"lambda", "varpi_1", "parity_1", "across_1", "along_1"};
  branch.rows = {{0, 1, 0, 0, 0}, {1, 1.5, 1, 0, 0}, {2, 2, 1, 0, 0}};
  const std::vector<ModeTrack> tracks = TrackModes(branch, 1);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].parity, 1);
  EXPECT_EQ(tracks[0].first_row, 0);
  EXPECT_EQ(tracks[0].index, (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(tracks[0].Label(), "1st bending (sym)");
}

// Two modes of opposite parity, with varpi_2 mixed at the middle row only:
// its neighbours say varpi_2 there continues the antisymmetric mode (5 -> 5.2
// -> 5.4), not a second symmetric one (the symmetric family has one mode at
// those rows), so each mode stays one track over all three rows.
TEST(TrackModes, AMixedCellBetweenDefiniteRowsKeepsBothCurvesWhole) {
  DiagramFiles::BranchFile branch;
  branch.columns = {"lambda",  "varpi_1",  "varpi_2",  "parity_1", "across_1",
                    "along_1", "parity_2", "across_2", "along_2"};
  branch.rows = {{0, 1.0, 5.0, 1, 0, 0, -1, 0, 1}, {1, 0.8, 5.2, 1, 0, 0, 0, 0, 1}, {2, 0.6, 5.4, 1, 0, 0, -1, 0, 1}};
  const std::vector<ModeTrack> tracks = TrackModes(branch, 2);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].index, (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(tracks[1].index, (std::vector<int>{2, 2, 2}));
  EXPECT_EQ(tracks[1].Label(), "1st torsion (anti)");
}

// A symmetry-broken stretch (mixed at two neighbouring rows) keeps its mixed
// cells: the rule above needs neighbours of definite parity.
TEST(TrackModes, AMixedStretchStaysMixed) {
  DiagramFiles::BranchFile branch;
  branch.columns = {"lambda", "varpi_1", "parity_1", "across_1", "along_1"};
  branch.rows = {{0, 1, 1, 0, 0}, {1, 1.5, 0, 0, 0}, {2, 2, 0, 0, 0}};
  const std::vector<ModeTrack> tracks = TrackModes(branch, 1);
  ASSERT_EQ(tracks.size(), 1u) << "the one symmetric row draws no line";
  EXPECT_EQ(tracks[0].parity, 0);
  EXPECT_EQ(tracks[0].index, (std::vector<int>{0, 1, 1}));
}

// Counts that are not whole numbers 0..1000 give no name (the label is built
// from numbers and fixed text only, never from a file's text).
TEST(TrackModes, MalformedCountsGiveNoName) {
  DiagramFiles::BranchFile branch;
  branch.columns = {"lambda", "varpi_1", "parity_1", "across_1", "along_1"};
  branch.rows = {{0, 1, -1, 0.5, 1}, {1, 1.5, -1, 0, 1}};
  const std::vector<ModeTrack> tracks = TrackModes(branch, 1);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].Label(), "mode 1 (anti)");
}

}  // namespace
}  // namespace platebif
