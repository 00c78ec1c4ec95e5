#include "studies/refinement_error.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace platebif {
namespace {

// Q = 2 + 3 N^-alpha: the true error of the finest run is known exactly.
std::vector<double> Algebraic(const std::vector<double>& sizes, double alpha) {
  std::vector<double> values;
  for (const double n : sizes) values.push_back(2.0 + 3.0 * std::pow(n, -alpha));
  return values;
}

TEST(RefinementError, AlgebraicSequenceIsBoundedWithinAFactorTwo) {
  const std::vector<double> sizes = {8, 10, 12, 14};
  for (const double alpha : {2.0, 4.3, 8.0}) {
    const std::vector<double> values = Algebraic(sizes, alpha);
    const RefinementError error = EstimateRefinementError(sizes, values, true);
    ASSERT_TRUE(error.Certified()) << error.Describe();
    const double truth = 3.0 * std::pow(14.0, -alpha) / values.back();
    EXPECT_GE(2.0 * error.relative_error, truth) << "alpha " << alpha << ": " << error.method;
    EXPECT_LE(error.relative_error, 3.0 * truth) << "alpha " << alpha << ": not wildly pessimistic";
  }
}

TEST(RefinementError, RateAboveTheFamilysSingularRateIsCapped) {
  // A pre-asymptotic rate of 12 over a family whose corner singularity allows
  // 4.3 at most: the estimate assumes 4.3, so it bounds the slower tail.
  const std::vector<double> sizes = {8, 10, 12, 14};
  const std::vector<double> values = Algebraic(sizes, 12.0);
  const RefinementError capped = EstimateRefinementError(sizes, values, true, 4.3);
  const RefinementError free = EstimateRefinementError(sizes, values, true);
  ASSERT_TRUE(capped.Certified() && free.Certified());
  EXPECT_GT(capped.relative_error, 2.0 * free.relative_error);
  EXPECT_NEAR(capped.rate, 4.3, 1e-12);
}

TEST(RefinementError, GeometricSequenceUsesItsRatio) {
  const std::vector<double> sizes = {10, 12, 14, 16};
  const std::vector<double> values = {2.0 + 1e-3, 2.0 + 1e-5, 2.0 + 1e-7, 2.0 + 1e-9};
  const RefinementError error = EstimateRefinementError(sizes, values, true);
  ASSERT_TRUE(error.Certified()) << error.Describe();
  EXPECT_GE(2.0 * error.relative_error, 1e-9 / values.back());
}

TEST(RefinementError, FallingRateIsNoRegime) {
  // The observed rate halves between the two triples: not certified.
  const std::vector<double> sizes = {8, 10, 12, 14};
  const std::vector<double> values = {2.0 + 1e-2, 2.0 + 1e-4, 2.0 + 6e-5, 2.0 + 4e-5};
  const RefinementError error = EstimateRefinementError(sizes, values, true);
  EXPECT_FALSE(error.Certified());
  EXPECT_NE(error.reason.find("no asymptotic regime"), std::string::npos) << error.reason;
}

TEST(RefinementError, NonMonotoneRefinementsAreNotCertified) {
  const std::vector<double> sizes = {8, 10, 12, 14};
  // |d_3| > |d_2|: the changes do not shrink.
  const RefinementError error = EstimateRefinementError(sizes, {2.1, 2.01, 2.02, 2.001}, false);
  EXPECT_FALSE(error.Certified());
  EXPECT_EQ(error.Describe().rfind("not certified (", 0), 0u) << error.Describe();
}

TEST(RefinementError, OscillatingValueIsBoundedByItsShrinkingEnvelope) {
  // Q = 2 + 1e-3 (-0.4)^k: alternating, ratio 0.4; the error of the last run
  // is 1e-3 0.4^3 = 6.4e-5 (the envelope's tail bound: 0.4 / 0.6 |d_3| = 6.0e-5
  // of the true change to the limit... plus the last term itself).
  const std::vector<double> sizes = {8, 10, 12, 14};
  std::vector<double> values;
  for (int k = 0; k < 4; ++k) values.push_back(2.0 + 1e-3 * std::pow(-0.4, k));
  const RefinementError error = EstimateRefinementError(sizes, values, false);
  ASSERT_TRUE(error.Certified()) << error.Describe();
  const double truth = 1e-3 * std::pow(0.4, 3) / values.back();
  EXPECT_GE(2.0 * error.relative_error, truth) << error.method;
  // The same sequence as upper bounds of a nested family is a rise: refused.
  EXPECT_FALSE(EstimateRefinementError(sizes, values, true).Certified());
}

TEST(RefinementError, RisingUpperBoundIsIllConditioning) {
  const std::vector<double> sizes = {8, 10, 12, 14};
  const RefinementError error = EstimateRefinementError(sizes, {2.1, 2.01, 2.001, 2.01}, true);
  EXPECT_FALSE(error.Certified());
  EXPECT_NE(error.reason.find("an upper bound rose"), std::string::npos) << error.reason;
}

TEST(RefinementError, RoundingLevelRiseSetsTheNoiseFloor) {
  // A rise of 3e-13 relative is the eigensolver's rounding: certified at the
  // noise level it shows, not better.
  const std::vector<double> sizes = {20, 22, 24, 26};
  const RefinementError error = EstimateRefinementError(sizes, {5.0, 5.0 - 1e-13, 5.0 + 5e-13, 5.0 + 4e-13}, true);
  ASSERT_TRUE(error.Certified()) << error.Describe();
  EXPECT_GE(error.relative_error, 2.0 * 6e-13 / 5.0 - 1e-16);
}

TEST(RefinementError, FewerThanFourRunsIsAProgrammerError) {
  EXPECT_THROW(EstimateRefinementError({1, 2, 3}, {1, 2, 3}, true), std::invalid_argument);
}

}  // namespace
}  // namespace platebif

namespace platebif {
namespace {

// The finest run's check against the reported values: the tolerance is
// relative to the largest reported value, and the first value outside it is
// named with both numbers.
TEST(FrequencyMismatch, NamesTheFirstValueOutsideTheToleranceOfTheLargest) {
  Eigen::VectorXd reported(3);
  reported << 1.0, 100.0, 1000.0;
  Eigen::VectorXd finest = reported;
  finest(0) += 0.9e-6 * 1000.0;  // inside 1e-6 of the largest, though 9e-4 of itself
  EXPECT_EQ(FrequencyMismatch(finest, reported, 1e-6), "");
  finest(1) += 1.1e-6 * 1000.0;
  EXPECT_EQ(FrequencyMismatch(finest, reported, 1e-6, " at its buckled state"),
            "the family's frequencies at its buckled state differ from the branch's (varpi_2^2 100.0011 against 100)");
}

}  // namespace
}  // namespace platebif
