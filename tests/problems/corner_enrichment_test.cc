#include "problems/corner_enrichment.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/trivial_state_modes.h"
#include "tests/problems/converged_plate_reference.h"

namespace platebif {
namespace {

// First critical load p_c of the c = 1, nu = 0.3 plate in translation,
// 7.62158561908 +- 2e-11 (docs/graded_basis.md, "Reference value": graded
// splines with n = 1734..3082 agreeing to 2.5e-11, checked against the
// Legendre sequence to 64 x 64).
constexpr double kPlateCriticalLoad = 7.62158561908;
constexpr double kReferenceUncertainty = 2e-11;
// (9/4) j^2, j the first zero of J_{-1/3} (docs/model.md 7).
constexpr double kGreenhill = 7.837347438943;

PlateModelParameters Plate(SceneKind kind, double nu, double c = 1.0) {
  PlateModelParameters parameters;
  parameters.kind = kind;
  parameters.poisson_ratio = nu;
  parameters.aspect_ratio = c;
  return parameters;
}

RitzSettings Enriched(int nx, int ny, ParitySubspace symmetry) {
  return MakeRitzSettings(RitzBasisKind::kEnriched, nx, ny, symmetry);
}

TrivialStateModes Modes(const RitzSettings& ritz, const PlateModelParameters& plate) {
  const PlateModel model(plate, MakePlateBasis(ritz, plate));
  return ComputeTrivialStateModes(model, 0.0, 5);
}

double CriticalLoad(const RitzSettings& ritz, const PlateModelParameters& plate) {
  const TrivialStateModes modes = Modes(ritz, plate);
  EXPECT_TRUE(modes.success) << ritz.Describe() << ": " << modes.message;
  return modes.success && !modes.critical_loads.empty() ? modes.critical_loads[0].load : std::nan("");
}

TEST(CornerEnrichment, PlateCriticalLoadWithinOneInHundredMillionAtFiftyTwoFunctions) {
  // The target: 1e-8 at 10 x 10 + 2 corner functions (symmetric,
  // n = 52); measured 7.9e-9. 12 x 12 (n = 74): measured 1.23e-9.
  const PlateModelParameters plate = Plate(SceneKind::kTranslation, 0.3);
  const TrivialStateModes modes = Modes(Enriched(10, 10, ParitySubspace::kSymmetric), plate);
  ASSERT_TRUE(modes.success) << modes.message;
  const double p_c = modes.critical_loads.at(0).load;
  EXPECT_LT(std::abs(p_c - kPlateCriticalLoad) / kPlateCriticalLoad, 1e-8) << "p_c = " << p_c;
  EXPECT_GT(p_c, kPlateCriticalLoad - kReferenceUncertainty) << "a Ritz critical load is an upper bound";
  EXPECT_EQ(modes.critical_loads[0].symmetry, ModeSymmetry::kSymmetric);
  const double finer = CriticalLoad(Enriched(12, 12, ParitySubspace::kSymmetric), plate);
  EXPECT_LT(std::abs(finer - kPlateCriticalLoad) / kPlateCriticalLoad, 2e-9) << "p_c = " << finer;
}

TEST(CornerEnrichment, CriticalLoadDecreasesTowardsTheReference) {
  // Nested spaces (the same corner functions, growing polynomial degree):
  // Ritz values decrease and stay above the reference.
  const PlateModelParameters plate = Plate(SceneKind::kTranslation, 0.3);
  double previous = 1e300;
  for (const int n : {6, 8, 10, 12, 14}) {
    const double p_c = CriticalLoad(Enriched(n, n, ParitySubspace::kSymmetric), plate);
    EXPECT_LT(p_c, previous) << n << " x " << n;
    EXPECT_GT(p_c, kPlateCriticalLoad - kReferenceUncertainty) << n << " x " << n;
    previous = p_c;
  }
  // 14 x 14: measured 3.3e-10.
  EXPECT_LT((previous - kPlateCriticalLoad) / kPlateCriticalLoad, 5e-10);
}

TEST(CornerEnrichment, CornerFunctionsBeatThePolynomialsTheyAreAddedTo) {
  // The same 10 x 10 Legendre basis without the corner functions is 1e-5
  // off (measured 1.3e-4 at 10 x 10; docs/graded_basis.md: 1.3e-5 at 16 x 16).
  const PlateModelParameters plate = Plate(SceneKind::kTranslation, 0.3);
  RitzSettings legendre = Enriched(10, 10, ParitySubspace::kSymmetric);
  legendre.basis = RitzBasisKind::kLegendre;
  const double polynomial = CriticalLoad(legendre, plate);
  const double enriched = CriticalLoad(Enriched(10, 10, ParitySubspace::kSymmetric), plate);
  EXPECT_GT((polynomial - kPlateCriticalLoad) / kPlateCriticalLoad, 1e-5);
  EXPECT_LT(enriched, polynomial) << "a larger space has a lower Ritz value";
}

TEST(CornerEnrichment, SymmetricSubspaceHoldsTheFirstCriticalMode) {
  // The corner functions come in symmetric/antisymmetric pairs, so the full
  // basis is the direct sum of the two subspaces: the same p_c to rounding.
  const PlateModelParameters plate = Plate(SceneKind::kTranslation, 0.3);
  const PlateModel full(plate, MakePlateBasis(Enriched(10, 10, ParitySubspace::kAll), plate));
  const PlateModel symmetric(plate, MakePlateBasis(Enriched(10, 10, ParitySubspace::kSymmetric), plate));
  const PlateModel antisymmetric(plate, MakePlateBasis(Enriched(10, 10, ParitySubspace::kAntisymmetric), plate));
  EXPECT_EQ(full.Size(), symmetric.Size() + antisymmetric.Size());
  EXPECT_EQ(symmetric.Size(), 52) << "50 polynomials and Re, Im of m = 2.07 + 0.44 i";
  const TrivialStateModes all = ComputeTrivialStateModes(full, 0.0, 5);
  const TrivialStateModes even = ComputeTrivialStateModes(symmetric, 0.0, 5);
  ASSERT_TRUE(all.success && even.success) << all.message << " / " << even.message;
  EXPECT_NEAR(all.critical_loads.at(0).load, even.critical_loads.at(0).load, 1e-12 * kPlateCriticalLoad);
  EXPECT_EQ(all.critical_loads[0].symmetry, ModeSymmetry::kSymmetric);
  // Every Gram matrix is symmetric (assembled from the tensor block and the
  // enrichment columns) and K_b, M are positive definite.
  for (const Eigen::MatrixXd* matrix : {&full.BendingMatrix(), &full.MassMatrix(), &full.LoadMatrix()}) {
    EXPECT_EQ((*matrix - matrix->transpose()).cwiseAbs().maxCoeff(), 0.0);
  }
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(full.BendingMatrix()).info(), Eigen::Success);
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(full.MassMatrix()).info(), Eigen::Success);
  // Opposite parities decouple: exactly for the corner columns (the
  // lower-half rule gives them zero), to rounding in the polynomial block
  // (1D Gauss sums of odd integrands: measured 1.7e-15 of the largest entry; 1e-14).
  const Eigen::VectorXd signs = full.EtaReflectionSigns();
  const double largest = full.BendingMatrix().cwiseAbs().maxCoeff();
  const int tensor = full.basis().TensorSize();
  for (int i = 0; i < full.Size(); ++i) {
    for (int j = 0; j < full.Size(); ++j) {
      if (signs(i) == signs(j)) continue;
      if (i >= tensor || j >= tensor) {
        ASSERT_EQ(full.BendingMatrix()(i, j), 0.0) << i << ", " << j;
      } else {
        ASSERT_LT(std::abs(full.BendingMatrix()(i, j)), 1e-14 * largest) << i << ", " << j;
      }
    }
  }
}

TEST(CornerEnrichment, FrequenciesAtRestMatchTheConvergedPlate) {
  // docs/model.md 7: converged varpi = 3.4710, 8.5062, 21.284, 27.199, 30.954 (c = 1, nu = 0.3),
  // to the digits shown. Enriched 10 x 10 (all, n = 104).
  const TrivialStateModes modes = Modes(Enriched(10, 10, ParitySubspace::kAll), Plate(SceneKind::kRest, 0.3));
  testing_plate::ExpectConvergedSquarePlateFrequencies(modes);
}

TEST(CornerEnrichment, UncoupledPlateBucklesAtGreenhillsLoad) {
  // nu = 0 (docs/model.md 7): the plate buckles as the strip for every c; the
  // strip mode is in the polynomial part, and the corner functions
  // (nu = 0: the one real exponent m = 2.35) must not disturb it.
  for (const double c : {0.5, 1.0, 2.0}) {
    const double p_c =
        CriticalLoad(Enriched(10, 10, ParitySubspace::kSymmetric), Plate(SceneKind::kTranslation, 0.0, c));
    EXPECT_NEAR(p_c, kGreenhill, 1e-10 * kGreenhill) << "c = " << c;
  }
}

TEST(CornerEnrichment, QuadratureIsConvergedAtTheDefaultRule) {
  // The default corner rule (10 rings of ratio 0.35, 8 points) against a rule
  // with twice the rings, 14 points per ring and 30 in the outer blocks: the
  // same p_c to 1e-12 relative (measured 8e-13), far below the 1e-8 claimed.
  const PlateModelParameters plate = Plate(SceneKind::kTranslation, 0.3);
  const RitzSettings ritz = Enriched(10, 10, ParitySubspace::kSymmetric);
  CornerEnrichment::Options fine = EnrichedCornerOptions(ritz, plate);
  fine.layers = 20;
  fine.inner_points = 14;
  fine.outer_points = 30;
  const TensorProductBasis refined(std::make_shared<PolynomialFamily>(ClampedFreeLegendreFamily(10)),
                                   std::make_shared<PolynomialFamily>(FreeFreeLegendreFamily(10)),
                                   ParitySubspace::kSymmetric, std::make_shared<CornerEnrichment>(fine));
  const TrivialStateModes reference = ComputeTrivialStateModes(PlateModel(plate, refined), 0.0, 1);
  ASSERT_TRUE(reference.success) << reference.message;
  const double p_c = CriticalLoad(ritz, plate);
  EXPECT_NEAR(p_c, reference.critical_loads.at(0).load, 1e-12 * kPlateCriticalLoad);
}

TEST(CornerEnrichment, PlatesAcrossPoissonAndAspectRatiosSolve) {
  // Without the projection of the polynomials out of the corner functions
  // (core/ritz/projected_enrichment.h) 16 x 16 failed the frequency solve for 12 of
  // 160 such plates; 20 x 20 now solves for all of these.
  for (const double nu : {-0.9, -0.5, 0.0, 0.3, 0.49}) {
    for (const double c : {0.25, 1.0, 4.0}) {
      const TrivialStateModes modes =
          Modes(Enriched(20, 20, ParitySubspace::kAll), Plate(SceneKind::kTranslation, nu, c));
      EXPECT_TRUE(modes.success) << "nu = " << nu << ", c = " << c << ": " << modes.message;
    }
  }
}

TEST(CornerEnrichment, SettingsValidateAndDescribe) {
  RitzSettings ritz = Enriched(10, 1, ParitySubspace::kAll);
  std::string error;
  EXPECT_FALSE(ritz.IsValid(&error));
  EXPECT_EQ(
      error,
      "ritz.ny = 1: the enriched basis is for plates (its corner functions vary along eta); it needs ritz.ny >= 2");
  ritz = Enriched(65, 10, ParitySubspace::kAll);
  EXPECT_FALSE(ritz.IsValid(&error));
  EXPECT_EQ(error, "ritz.nx = 65: the enriched basis needs ritz.nx <= 64 (beyond, its dense eigensolves cost seconds)");
  ritz = Enriched(10, 81, ParitySubspace::kAll);
  EXPECT_FALSE(ritz.IsValid(&error));
  EXPECT_EQ(error, "ritz.ny = 81: the enriched basis needs ritz.ny <= 80 (beyond, its dense eigensolves cost seconds)");
  ritz = Enriched(10, 10, ParitySubspace::kSymmetric);
  ASSERT_TRUE(ritz.IsValid(&error)) << error;
  EXPECT_EQ(ritz.Describe(), "enriched 10x10 symmetric (n = 50 + corners)");
  EXPECT_THROW(MakePlateBasis(ritz), std::invalid_argument) << "the corner functions need the plate's nu and c";
  RitzBasisKind kind = RitzBasisKind::kLegendre;
  ASSERT_TRUE(FromString("enriched", &kind));
  EXPECT_EQ(kind, RitzBasisKind::kEnriched);
  CornerEnrichment::Options options;
  options.max_real_part = 1.0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "CornerEnrichment::Options::max_real_part = 1. Violated: 1 < max_real_part <= 12");
}

}  // namespace
}  // namespace platebif
