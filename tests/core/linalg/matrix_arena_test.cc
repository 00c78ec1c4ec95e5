#include "core/linalg/matrix_arena.h"

#include <gtest/gtest.h>

namespace platebif {
namespace {

// A request within a slot's capacity reuses its storage (the same address):
// the point of the arena. The capacities are MatrixArena's growth rule
// (max(asked, kGrowthFactor x held)), counted by hand.
TEST(MatrixArena, ReusesASlotWithinItsCapacityAndGrowsByTheFactor) {
  MatrixArena arena;
  const double* first = arena.Matrix(0, 10, 10).data();
  EXPECT_EQ(arena.Capacity(), 100u);
  EXPECT_EQ(arena.Matrix(0, 5, 20).data(), first) << "same size: no new block";
  EXPECT_EQ(arena.Matrix(0, 3, 3).data(), first) << "smaller: no new block";
  Eigen::Map<Eigen::MatrixXd> grown = arena.Matrix(0, 11, 11);  // 121 > 100: 4 x 100 = 400
  EXPECT_EQ(arena.Capacity(), 400u);
  EXPECT_EQ(grown.rows(), 11);
  EXPECT_EQ(grown.cols(), 11);
  const double* second = grown.data();
  EXPECT_EQ(arena.Matrix(0, 20, 20).data(), second) << "400 entries fit";
  arena.Matrix(0, 30, 30);  // 900 > 400: 4 x 400 = 1600
  EXPECT_EQ(arena.Capacity(), 1600u);
  arena.Matrix(0, 100, 100);  // 10000 > 4 x 1600 = 6400: what is asked
  EXPECT_EQ(arena.Capacity(), 10000u);
}

TEST(MatrixArena, SlotsAreIndependent) {
  MatrixArena arena;
  Eigen::Map<Eigen::MatrixXd> a = arena.Matrix(0, 4, 4);
  Eigen::Map<Eigen::MatrixXd> b = arena.Matrix(2, 3, 2);
  a.setConstant(1.0);
  b.setConstant(2.0);
  EXPECT_EQ(a.sum(), 16.0);
  EXPECT_EQ(b.sum(), 12.0);
  EXPECT_EQ(arena.Capacity(), 16u + 6u);
  EXPECT_THROW(arena.Matrix(-1, 2, 2), std::invalid_argument);
}

}  // namespace
}  // namespace platebif
