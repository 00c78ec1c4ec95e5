// A ValueRule is the one statement of a bound: its check at the boundary and
// the words every message and --help take from it (io/value_rule.h).

#include "io/value_rule.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace platebif {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The boundary of each kind holds or fails exactly as its operator says;
// nextafter gives the nearest doubles on either side.
TEST(ValueRule, HoldsExactlyUpToItsBounds) {
  const ValueRule at_least = AtLeast(2.0);
  EXPECT_TRUE(at_least.Holds(2.0));
  EXPECT_FALSE(at_least.Holds(std::nextafter(2.0, 0.0)));
  EXPECT_FALSE(at_least.Holds(std::nan("")));
  EXPECT_TRUE(at_least.Holds(kInfinity));  // not a finite rule

  const ValueRule positive = FiniteAbove(0.0);
  EXPECT_FALSE(positive.Holds(0.0));
  EXPECT_TRUE(positive.Holds(std::numeric_limits<double>::denorm_min()));
  EXPECT_FALSE(positive.Holds(kInfinity));

  const ValueRule half_open = AboveUpTo(0.0, 1.0);
  EXPECT_FALSE(half_open.Holds(0.0));
  EXPECT_TRUE(half_open.Holds(1.0));
  EXPECT_FALSE(half_open.Holds(std::nextafter(1.0, 2.0)));

  const ValueRule other_field = AtLeastField("ds_min", true);
  EXPECT_TRUE(other_field.Holds(0.5, 0.5));
  EXPECT_FALSE(other_field.Holds(std::nextafter(0.5, 0.0), 0.5));
  EXPECT_FALSE(other_field.Holds(kInfinity, 0.5));

  // Both bounds other fields' values (ds_min <= ds_initial <= ds_max).
  const ValueRule between_fields = BetweenFields("ds_min", "ds_max");
  EXPECT_TRUE(between_fields.Holds(0.5, 0.5, 0.5));
  EXPECT_FALSE(between_fields.Holds(std::nextafter(0.5, 1.0), 0.1, 0.5));
  EXPECT_FALSE(between_fields.Holds(std::nextafter(0.1, 0.0), 0.1, 0.5));

  EXPECT_TRUE(Exactly(1.0).Holds(1.0));
  EXPECT_FALSE(Exactly(1.0).Holds(2.0));
  EXPECT_FALSE(Exactly(1.0).Holds(0.0));

  const ValueRule zero_or = ZeroOrStrictlyBetween(0.0, 1.0);
  EXPECT_TRUE(zero_or.Holds(0.0));
  EXPECT_FALSE(zero_or.Holds(1.0));
  EXPECT_FALSE(zero_or.Holds(-0.5));
  EXPECT_TRUE(ZeroOrBetween(2.0, 20.0).Holds(20.0));
  EXPECT_FALSE(ZeroOrBetween(2.0, 20.0).Holds(1.0));
}

// The words: the operators above, the bounds in their shortest text, a
// field bound by the name the caller gives it.
TEST(ValueRule, StatesItsBoundsInWords) {
  EXPECT_EQ(AtLeast(2.0).Rule("value"), "must be >= 2");
  EXPECT_EQ(AtLeast(2.0).Range("value"), ">= 2");
  EXPECT_EQ(AtLeast(2.0).Statement("max_points"), "max_points >= 2");
  EXPECT_EQ(FiniteAbove(0.0).Rule("value"), "must be finite and > 0");
  EXPECT_EQ(FiniteAbove(0.0).Range("value"), "finite, > 0");
  EXPECT_EQ(AboveUpTo(0.0, 1.0).Rule("value"), "must satisfy 0 < value <= 1");
  EXPECT_EQ(AboveUpTo(0.0, 1.0).Statement("eps"), "0 < eps <= 1");
  EXPECT_EQ(AtLeastField("ds_min", true).Rule("value", "continuation.ds_min"),
            "must be finite and >= continuation.ds_min");
  EXPECT_EQ(AtLeastField("max_points").Statement("max_steps"), "max_steps >= max_points");
  EXPECT_EQ(ZeroOrBetween(2.0, 20.0).Rule("degree"), "must be 0 (default) or 2 <= degree <= 20");
  EXPECT_EQ(ZeroOrStrictlyBetween(0.0, 1.0).Range("grading"), "0 (default) or 0 < grading < 1");
  EXPECT_EQ(BetweenFields("ds_min", "ds_max").Statement("ds_initial"), "ds_min <= ds_initial <= ds_max");
  EXPECT_EQ(BetweenFields("ds_min", "ds_max").Rule("value", "continuation.ds_min", "continuation.ds_max"),
            "must satisfy continuation.ds_min <= value <= continuation.ds_max");
  EXPECT_EQ(Exactly(1.0).Statement("ritz.nx"), "ritz.nx = 1");
  EXPECT_EQ(Exactly(1.0).Rule("ritz.nx"), "must be 1");
  EXPECT_EQ(Exactly(1.0).Range("ritz.nx"), "ritz.nx = 1");
  const ValueRule finite_only = {ValueRule::Bound::kNone, 0.0, ValueRule::Bound::kNone, 0.0, true};
  EXPECT_EQ(finite_only.Rule("value"), "must be finite");
  EXPECT_EQ(finite_only.Range("value"), "finite");
}

}  // namespace
}  // namespace platebif
