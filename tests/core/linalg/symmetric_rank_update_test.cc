#include "core/linalg/symmetric_rank_update.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <utility>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace platebif {
namespace {

Eigen::MatrixXd Seeded(int rows, int cols, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = uniform(generator);
  }
  return m;
}

// Against the defining sum (X^T X)_ij = sum_k X_ki X_kj, accumulated in long
// double: a floating-point inner product of d terms in any order (blocked,
// FMA or not) is off by at most gamma_d sum_k |X_ki X_kj| (Higham, Accuracy and
// Stability of Numerical Algorithms, 2nd ed., 3.1), gamma_d <= (d + 1) eps
// here with the start entry as one more term; the strict upper triangle is
// left as it was. Sizes on both sides of Eigen's 128 KiB stack
// limit for the packing buffers (depth 570 x 32 columns is the n = 32 plate).
TEST(SymmetricRankUpdate, AddsTheGramMatrixToTheLowerTriangleOnly) {
  SymmetricRankUpdate update;
  for (const auto& [depth, size] : {std::pair{7, 5}, std::pair{570, 32}, std::pair{1200, 96}, std::pair{570, 32}}) {
    const Eigen::MatrixXd x = Seeded(depth, size, 11u + depth);
    const Eigen::MatrixXd start = Seeded(size, size, 3u);
    Eigen::MatrixXd lower = start;
    update.Apply(x, lower);
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        if (i < j) {
          EXPECT_EQ(lower(i, j), start(i, j));
          continue;
        }
        long double sum = start(i, j), magnitude = std::abs(start(i, j));
        for (int k = 0; k < depth; ++k) {
          sum += static_cast<long double>(x(k, i)) * x(k, j);
          magnitude += std::abs(static_cast<long double>(x(k, i)) * x(k, j));
        }
        EXPECT_NEAR(lower(i, j), static_cast<double>(sum),
                    (depth + 2) * 2.220446049250313e-16 * static_cast<double>(magnitude))
            << "depth " << depth << ", (" << i << ", " << j << ")";
      }
    }
  }
}

// The header's promise: the same numbers as Eigen's rankUpdate, bit for bit
// (the same kernel and blocking), so the plate's Jacobian did not change.
TEST(SymmetricRankUpdate, MatchesEigensRankUpdateBitForBit) {
  SymmetricRankUpdate update;
  for (const auto& [depth, size] : {std::pair{285, 32}, std::pair{1506, 72}, std::pair{33, 200}}) {
    const Eigen::MatrixXd x = Seeded(depth, size, 5u + size);
    Eigen::MatrixXd ours = Seeded(size, size, 9u);
    Eigen::MatrixXd eigen = ours;
    update.Apply(x, ours);
    eigen.selfadjointView<Eigen::Lower>().rankUpdate(x.transpose());
    EXPECT_TRUE((ours.array() == eigen.array()).all()) << "depth " << depth << ", size " << size;
  }
}

TEST(SymmetricRankUpdate, RefusesATargetOfTheWrongShape) {
  SymmetricRankUpdate update;
  Eigen::MatrixXd lower(4, 4);
  EXPECT_THROW(update.Apply(Eigen::MatrixXd::Ones(6, 5), lower), std::invalid_argument);
}

// With an interrupt poll the kernel runs one depth block per call: the same
// additions in the same order, so Eigen's rankUpdate bit for bit again, with
// one poll per block of kc rows (polls never saying stop).
TEST(SymmetricRankUpdate, APollThatNeverStopsChangesNoBitAndComesOncePerDepthBlock) {
  SymmetricRankUpdate update;
  for (const auto& [depth, size] : {std::pair{1506, 72}, std::pair{4000, 48}, std::pair{33, 200}}) {
    const Eigen::MatrixXd x = Seeded(depth, size, 7u + size);
    Eigen::MatrixXd ours = Seeded(size, size, 9u);
    Eigen::MatrixXd eigen = ours;
    int polls = 0;
    EXPECT_TRUE(update.Apply(x, ours, [&polls] { return ++polls < 0; }));
    eigen.selfadjointView<Eigen::Lower>().rankUpdate(x.transpose());
    EXPECT_TRUE((ours.array() == eigen.array()).all()) << "depth " << depth << ", size " << size;
    // One poll per depth block: several once the depth exceeds Eigen's block
    // (a few hundred rows for doubles, from the cache sizes), one below it.
    EXPECT_EQ(polls > 1, depth > 1000) << "depth " << depth << ": " << polls << " polls";
  }
}

// A poll that says stop at its second call: false after one depth block, and
// the first block's sum is there (block rows of the defining sum, as above).
TEST(SymmetricRankUpdate, StopsBetweenDepthBlocksWhenThePollSaysSo) {
  SymmetricRankUpdate update;
  const int depth = 4000, size = 48;
  const Eigen::MatrixXd x = Seeded(depth, size, 21u);
  Eigen::MatrixXd lower = Eigen::MatrixXd::Zero(size, size);
  int polls = 0;
  EXPECT_FALSE(update.Apply(x, lower, [&polls] { return ++polls >= 2; }));
  EXPECT_EQ(polls, 2);
  const Eigen::MatrixXd whole = x.transpose() * x;
  // Not the whole sum: a diagonal entry holds only some rows' squares.
  EXPECT_LT(lower(0, 0), 0.9 * whole(0, 0));
  EXPECT_GT(lower(0, 0), 0.0);
}

}  // namespace
}  // namespace platebif
