#include "studies/campbell_crossing.h"

#include <cmath>

#include <gtest/gtest.h>

#include "problems/plate_basis.h"

namespace platebif {
namespace {

PlateModel PaperModel(double r) {
  const PlateModelParameters plate{SceneKind::kRotation, 0.5, 0.3, r};
  return PlateModel(plate, MakePlateBasis(MakeRitzSettings(RitzBasisKind::kPaper, 1, 1, ParitySubspace::kAll), plate));
}

// The one-mode model's varpi_1^2 = 162/13 + (9/52)(1 + 9 r) gamma^2 (docs/model.md 4)
// meets varpi = n gamma at gamma^2 = (162/13) / (n^2 - (9/52)(1 + 9 r)).
double ClosedFormGamma(double r, int n) { return std::sqrt((162.0 / 13.0) / (n * n - (9.0 / 52.0) * (1.0 + 9.0 * r))); }

// The bracket of a grid of 50 steps to gamma = 8 around the closed form (what
// platebif plot hands over): a linear interpolation there is off by ~1e-3.
CampbellBracket GridBracket(double exact, int n) {
  const double step = 8.0 / 50.0;
  CampbellBracket bracket;
  bracket.mode = 1;
  bracket.order = n;
  bracket.gamma_low = std::floor(exact / step) * step;
  bracket.gamma_high = bracket.gamma_low + step;
  return bracket;
}

TEST(CampbellCrossing, OneModeCrossingsAgreeWithTheClosedForm) {
  // r = 0 (hub at the axis), r = 1 (outside, stiffening), r = -2 (inside, softening).
  for (const double r : {0.0, 1.0, -2.0}) {
    const PlateModel model = PaperModel(r);
    for (const int n : {1, 2}) {
      const double radicand = n * n - (9.0 / 52.0) * (1.0 + 9.0 * r);
      if (radicand <= 0.0) continue;  // r = 1, n = 1: varpi_1 grows faster than gamma, no crossing
      const double exact = ClosedFormGamma(r, n);
      const LocatedCampbellCrossing located = LocateCampbellCrossing(model, GridBracket(exact, n));
      ASSERT_EQ(located.status, LocatedCampbellCrossing::Status::kLocated) << located.message;
      // Asked for 1e-10 relative; the one-mode eigenvalue is exact to rounding
      // (~1e-15 relative), so 2e-10 bounds the located gamma's error.
      EXPECT_NEAR(located.gamma, exact, 2e-10 * exact) << "r = " << r << ", n = " << n;
      EXPECT_NEAR(located.varpi, n * exact, 2e-10 * n * exact);
      EXPECT_LE(located.evaluations, 30) << "the Illinois iteration converges superlinearly";
    }
  }
}

// On the buckled state of a one-mode energy 1/2 k Z^2 + 3/2 Q Z^4 (docs/model.md
// 4), Z^2 = -k / (6 Q) and K_T = k + 18 Q Z^2 = -2 k: varpi^2 = -2 (162/13 + (9/52)(1 +
// 9 r) gamma^2), which meets varpi = n gamma at gamma^2 = -(324/13) / (n^2 + (18/52)(1 + 9 r)).
// r = -2 buckles at gamma_c^2 = 72/17 = 4.24; n = 1 meets the buckled branch at 5.10.
// The state is solved to a residual of 1e-12 (relative to the load terms), so
// varpi is good to ~1e-11 and the located gamma to 1e-9 with a wide margin.
TEST(CampbellCrossing, OneModeBuckledCrossingAgreesWithTheClosedForm) {
  const double r = -2.0;
  const PlateModel model = PaperModel(r);
  const double exact = std::sqrt(-(324.0 / 13.0) / (1.0 + (18.0 / 52.0) * (1.0 + 9.0 * r)));
  CampbellBracket bracket;
  bracket.buckled = true;
  bracket.gamma_low = std::sqrt(4.5);
  bracket.gamma_high = std::sqrt(6.0);
  ASSERT_LT(bracket.gamma_low, exact);
  ASSERT_GT(bracket.gamma_high, exact);
  const LocatedCampbellCrossing located = LocateCampbellCrossing(model, bracket);
  ASSERT_EQ(located.status, LocatedCampbellCrossing::Status::kLocated) << located.message;
  EXPECT_NEAR(located.gamma, exact, 1e-9 * exact);
}

TEST(CampbellCrossing, ABracketWithoutASignChangeIsReported) {
  const PlateModel model = PaperModel(0.0);
  const double exact = ClosedFormGamma(0.0, 1);  // 3.88...
  CampbellBracket bracket;
  bracket.gamma_low = exact + 0.5;
  bracket.gamma_high = exact + 1.0;
  const LocatedCampbellCrossing located = LocateCampbellCrossing(model, bracket);
  EXPECT_EQ(located.status, LocatedCampbellCrossing::Status::kNoSignChange) << located.message;
}

}  // namespace
}  // namespace platebif
