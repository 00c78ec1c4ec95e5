// No false instability (docs/exit_codes.md, "Numerical consistency"): a
// discretization that has lost definiteness in floating point is refused by
// ComputeTrivialStateModes, never reported as an unstable plate at rest; one
// that is accepted gives varpi_1^2 between the closed-form bounds of the
// clamped-free plate at rest (docs/model.md 7: the clamped-free beam's
// varpi_1 = 3.51602, and the narrow-strip limit of beam rigidity
// E h^3 / 12 = D (1 - nu^2)):
//   12.3624 (1 - nu^2) <= varpi_1^2 <= 12.3624 = (1.87510407^2)^2,
// the narrow-plate limit (the beam of stiffness D (1 - nu^2) b) and the strip
// (cylindrical bending, which the plate's Ritz space contains).

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/trivial_state_modes.h"

namespace platebif {
namespace {

constexpr double kStripVarpi1Squared = 12.362363870;  // (1.8751040687^2)^2, Euler-Bernoulli clamped-free
constexpr double kNu = 0.3;

TrivialStateModes AtRest(double c, const RitzSettings& ritz) {
  PlateModelParameters parameters;
  parameters.kind = SceneKind::kRest;
  parameters.aspect_ratio = c;
  parameters.poisson_ratio = kNu;
  const PlateModel model(parameters, MakePlateBasis(ritz, parameters));
  return ComputeTrivialStateModes(model, 0.0, 3);
}

RitzSettings Settings(RitzBasisKind basis, int nx, int ny, ParitySubspace symmetry, int degree = 0,
                      double grading = 0.0) {
  RitzSettings ritz = MakeRitzSettings(basis, nx, ny, symmetry);
  ritz.degree = degree;
  ritz.grading = grading;
  return ritz;
}

// Refused, or within the closed-form bounds: never unstable at rest.
void ExpectRefusedOrBounded(const TrivialStateModes& modes, const std::string& what) {
  if (!modes.success) {
    EXPECT_TRUE(modes.message.rfind("internal consistency failure", 0) == 0 || modes.message.rfind("refused", 0) == 0)
        << what << ": " << modes.message;
    return;
  }
  ASSERT_FALSE(modes.frequencies.empty()) << what;
  const double first = modes.frequencies.front().varpi_squared;
  EXPECT_GE(first, kStripVarpi1Squared * (1.0 - kNu * kNu) * (1.0 - 1e-3)) << what;
  EXPECT_LE(first, kStripVarpi1Squared * (1.0 + 1e-9)) << what;
}

// Whether this mesh's mass matrix survives the Cholesky factorization depends
// on the arithmetic of the build (the native build's vector kernels lose it
// and find varpi_1^2 = -7.1e5; the portable one keeps it): refused as an
// internal consistency failure, or, accepted, the converged plate's varpi_1
// = 3.4710023 (tests/problems/plate_reference_values.h, two families) to 1e-6.
TEST(FalseInstability, TheGraded36By60DegreeFourteenBasisIsRefusedOrRight) {
  const TrivialStateModes modes =
      AtRest(1.0, Settings(RitzBasisKind::kGraded, 36, 60, ParitySubspace::kSymmetric, 14, 0.7));
  if (!modes.success) {
    EXPECT_EQ(modes.message.rfind("internal consistency failure: varpi_1^2 = ", 0), 0u) << modes.message;
    EXPECT_NE(modes.message.find("< 0 at zero load, where the straight plate is provably stable"), std::string::npos);
    return;
  }
  const double varpi = std::sqrt(modes.frequencies.front().varpi_squared);
  EXPECT_NEAR(varpi, 3.4710023, 1e-6 * 3.4710023) << "accepted, so it must be right";
}

TEST(FalseInstability, NarrowPlatesAtRestAreRefusedOrBounded) {
  for (const double c : {1e-8, 1e-4, 3e-4}) {
    ExpectRefusedOrBounded(AtRest(c, Settings(RitzBasisKind::kLegendre, 12, 8, ParitySubspace::kAll)),
                           "legendre 12 x 8, c = " + std::to_string(c));
  }
}

// A narrow plate refused for lost definiteness is named with the option the
// user set and its value (K_b's width terms grow as c^-4, docs/model.md 3):
// c = 1e-4 on legendre 12 x 8 finds varpi_1^2 ~ -6e5 at rest.
TEST(FalseInstability, ARefusedNarrowPlateIsNamedByPlateCAndItsValue) {
  const TrivialStateModes modes = AtRest(1e-4, Settings(RitzBasisKind::kLegendre, 12, 8, ParitySubspace::kAll));
  ASSERT_FALSE(modes.success);
  EXPECT_EQ(modes.message.rfind("internal consistency failure", 0), 0u) << modes.message;
  EXPECT_NE(modes.message.find("plate.c = 0.0001 is narrow"), std::string::npos) << modes.message;
  // A plate of c >= 0.01 is not called narrow.
  const TrivialStateModes square = AtRest(1.0, Settings(RitzBasisKind::kLegendre, 12, 8, ParitySubspace::kAll));
  EXPECT_EQ(square.message.find("narrow"), std::string::npos) << square.message;
}

TEST(FalseInstability, TheGradedBasisAtCEqualsOneTwentiethIsRefusedOrBounded) {
  ExpectRefusedOrBounded(AtRest(0.05, Settings(RitzBasisKind::kGraded, 20, 28, ParitySubspace::kSymmetric)),
                         "graded 20 x 28 symmetric, c = 0.05");
}

TEST(FalseInstability, AWellConditionedPlateIsAcceptedWithinTheBounds) {
  // The control: the checks do not refuse what is sound.
  const TrivialStateModes graded = AtRest(1.0, Settings(RitzBasisKind::kGraded, 20, 28, ParitySubspace::kSymmetric));
  ASSERT_TRUE(graded.success) << graded.message;
  ExpectRefusedOrBounded(graded, "graded 20 x 28 symmetric, c = 1");
  const TrivialStateModes legendre = AtRest(1.0, Settings(RitzBasisKind::kLegendre, 16, 16, ParitySubspace::kAll));
  ASSERT_TRUE(legendre.success) << legendre.message;
  ExpectRefusedOrBounded(legendre, "legendre 16 x 16, c = 1");
}

// The sweep near the narrow-plate limit, where a basis may keep its
// definiteness and still lose the lowest eigenvalue to the c^-4 width terms
// (measured before the strip-bound check: 21.6, 13.7 and 4.9 with exit 0):
// every accepted plate lies inside the bounds of the header to 1e-6 (the
// check's slack), every refused one names plate.c and its value.
TEST(FalseInstability, TheSweepNearTheNarrowLimitIsRefusedByPlateCOrBounded) {
  struct Family {
    RitzBasisKind kind;
    std::vector<int> sizes;
  };
  std::map<int, int> refused;  // per basis kind: the advice is checked in every family
  for (const Family& family :
       {Family{RitzBasisKind::kLegendre, {8, 16, 24}}, Family{RitzBasisKind::kEnriched, {8, 16, 24}},
        Family{RitzBasisKind::kGraded, {12, 16, 24}}}) {
    for (const int n : family.sizes) {
      for (const double c : {2e-3, 3e-3, 5e-3, 7e-3, 1e-2}) {
        const std::string what = ToString(family.kind) + " " + std::to_string(n) + ", c = " + std::to_string(c);
        const TrivialStateModes modes = AtRest(c, Settings(family.kind, n, n, ParitySubspace::kAll));
        if (!modes.success) {
          EXPECT_EQ(modes.message.rfind("internal consistency failure", 0), 0u) << what << ": " << modes.message;
          EXPECT_NE(modes.message.find("cannot represent this plate with this basis (plate.c = 0.0"), std::string::npos)
              << what << ": " << modes.message;
          // The advice names only what applies: no Legendre basis for a
          // Legendre basis, ritz.degree only for the graded one.
          EXPECT_EQ(modes.message.find("or ritz.basis legendre") != std::string::npos,
                    family.kind != RitzBasisKind::kLegendre)
              << what << ": " << modes.message;
          EXPECT_EQ(modes.message.find("ritz.degree") != std::string::npos, family.kind == RitzBasisKind::kGraded)
              << what << ": " << modes.message;
          ++refused[static_cast<int>(family.kind)];
          continue;
        }
        const double first = modes.frequencies.front().varpi_squared;
        EXPECT_GE(first, kStripVarpi1Squared * (1.0 - kNu * kNu) * (1.0 - 1e-6)) << what;
        EXPECT_LE(first, kStripVarpi1Squared * (1.0 + 1e-6)) << what;
      }
    }
    EXPECT_GT(refused[static_cast<int>(family.kind)], 0) << ToString(family.kind) << ": no refusal to check";
  }
}

// The bound's message names every option that chose the basis: 24 x 24
// legendre at c = 0.005 lost its lowest eigenvalue to rounding. What rounding
// leaves depends on the code path: Eigen's AVX-512 kernels (the release
// build) found varpi_1^2 = 4.9, inside definiteness but outside the strip
// bounds; its SSE2 kernels (the portable, instrumented build) found -909,
// caught by the sign check first. Either way it is refused as an internal
// consistency failure that names the plate and the basis.
TEST(FalseInstability, AnOutOfBoundsFrequencyNamesThePlateAndTheBasis) {
  const TrivialStateModes modes = AtRest(5e-3, Settings(RitzBasisKind::kLegendre, 24, 24, ParitySubspace::kAll));
  ASSERT_FALSE(modes.success);
  const bool out_of_bounds = modes.message.rfind("internal consistency failure: varpi_1^2 at zero load = ", 0) == 0 &&
                             modes.message.find("lies outside [11.2498, 12.3624]") != std::string::npos;
  const bool negative = modes.message.rfind("internal consistency failure: varpi_1^2 = -", 0) == 0 &&
                        modes.message.find("< 0 at zero load") != std::string::npos;
  EXPECT_TRUE(out_of_bounds || negative) << "expected the strip-bounds or the sign consistency failure, got: "
                                         << modes.message;
  EXPECT_NE(modes.message.find("double precision cannot represent this plate with this basis (plate.c = 0.005, "
                               "ritz.basis legendre, ritz.nx = 24, ritz.ny = 24)"),
            std::string::npos)
      << modes.message;
  // It is the Legendre basis already: the advice is fewer functions only.
  EXPECT_NE(modes.message.find("); use fewer functions (ritz.nx, ritz.ny); plate.c = 0.005 is narrow"),
            std::string::npos)
      << modes.message;
}

// A translation's first critical load lies between the strip's bounds too
// (docs/model.md 7: Greenhill's 7.837347 (1 - nu^2) and the strip's Ritz
// value, 7.837347 at 12 functions): a sound plate is accepted inside them.
TEST(FalseInstability, ATranslationsCriticalLoadIsAcceptedInsideTheStripBounds) {
  PlateModelParameters parameters;
  parameters.kind = SceneKind::kTranslation;
  parameters.aspect_ratio = 0.05;
  parameters.poisson_ratio = kNu;
  const PlateModel model(parameters,
                         MakePlateBasis(Settings(RitzBasisKind::kLegendre, 12, 8, ParitySubspace::kAll), parameters));
  const TrivialStateModes modes = ComputeTrivialStateModes(model, 0.0, 1);
  ASSERT_TRUE(modes.success) << modes.message;
  ASSERT_FALSE(modes.critical_loads.empty());
  EXPECT_GE(modes.critical_loads.front().load, 7.837347438943 * (1.0 - kNu * kNu));
  EXPECT_LE(modes.critical_loads.front().load, 7.837347438943 * (1.0 + 1e-6));
}

}  // namespace
}  // namespace platebif
