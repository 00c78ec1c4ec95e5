#include "studies/trivial_branch_estimate.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/linalg/generalized_eigen.h"
#include "problems/plate_model.h"
#include "tests/studies/translation_setup.h"

namespace platebif {
namespace {

// The lowest `count` varpi^2 of the trivial state of `setup` at each load,
// as the trace reports them along its trivial branch.
std::vector<Eigen::VectorXd> Frequencies(const SceneSetup& setup, const std::vector<double>& loads, int count) {
  const PlateModel model(setup.scene.model, MakePlateBasis(setup.ritz, setup.scene.model));
  std::vector<Eigen::VectorXd> values;
  for (const double load : loads) {
    const SymmetricEigenResult spectrum =
        SolveGeneralizedSymmetric(model.BendingMatrix() + load * model.LoadMatrix(), model.MassMatrix(), false);
    values.push_back(spectrum.eigenvalues.head(count));
  }
  return values;
}

// Every certified estimate at least half the true error against `reference`;
// returns how many were compared.
int Check(const std::vector<double>& loads, const std::vector<Eigen::VectorXd>& values,
          const std::vector<StateErrorEstimate>& estimates, const std::vector<Eigen::VectorXd>& reference) {
  int compared = 0;
  for (size_t i = 0; i < loads.size(); ++i) {
    EXPECT_EQ(estimates[i].tip.relative_error, 0.0) << "the trivial state's tip is zero exactly";
    for (Eigen::Index k = 0; k < values[i].size(); ++k) {
      const RefinementError& error = estimates[i].varpi2[k];
      if (!error.Certified()) continue;
      const double truth = std::abs(values[i](k) - reference[i](k)) / std::abs(reference[i](k));
      EXPECT_LE(truth, 2.0 * error.relative_error + 1e-15)
          << "varpi_" << k + 1 << "^2 at p = " << loads[i] << ": true error " << truth << " against the estimate "
          << error.relative_error << " (" << error.method << ")";
      ++compared;
    }
  }
  return compared;
}

// The strip at nx = 12 (runs 6 .. 12) along the trivial branch from rest to
// twice Greenhill's load, against nx = 40, converged to rounding
// (geometric convergence, docs/accuracy.md).
TEST(TrivialBranchEstimate, StripFrequencyEstimatesBoundTheirErrorAlongTheBranch) {
  const std::vector<double> loads = {0.0, 3.0, 7.0, 9.0, 15.0};
  const SceneSetup coarse = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 12, 1);
  const std::vector<Eigen::VectorXd> values = Frequencies(coarse, loads, 5);
  const std::vector<Eigen::VectorXd> reference =
      Frequencies(TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 40, 1), loads, 5);
  const std::vector<StateErrorEstimate> estimates = EstimateTrivialStates(coarse, loads, values);
  EXPECT_GE(Check(loads, values, estimates, reference), 22);
}

// A Legendre plate at 12 x 12 (errors 1e-4 .. 1e-7: the corner singularity)
// against the corner-enriched basis at 14 x 14, about 1e-9 from the exact
// values at c = 1 (docs/accuracy.md): a different family, far more accurate.
TEST(TrivialBranchEstimate, LegendrePlateEstimatesBoundTheirErrorAgainstTheEnrichedBasis) {
  const std::vector<double> loads = {0.0, 4.0, 10.0};
  const SceneSetup coarse = TranslationSetup(PlateModelKind::kPlate, 1.0, 0.3, RitzBasisKind::kLegendre, 12, 12);
  const std::vector<Eigen::VectorXd> values = Frequencies(coarse, loads, 4);
  const std::vector<Eigen::VectorXd> reference =
      Frequencies(TranslationSetup(PlateModelKind::kPlate, 1.0, 0.3, RitzBasisKind::kEnriched, 14, 14), loads, 4);
  const std::vector<StateErrorEstimate> estimates = EstimateTrivialStates(coarse, loads, values);
  EXPECT_GE(Check(loads, values, estimates, reference), 8);
}

// Values that the finest run does not reproduce (another pencil) are not
// certified, with the reason.
TEST(TrivialBranchEstimate, FrequenciesOfAnotherPencilAreNotCertified) {
  const SceneSetup coarse = TranslationSetup(PlateModelKind::kStrip, 1.0, 0.3, RitzBasisKind::kLegendre, 12, 1);
  std::vector<Eigen::VectorXd> values = Frequencies(coarse, {2.0}, 2);
  values[0] *= 1.001;
  const std::vector<StateErrorEstimate> estimates = EstimateTrivialStates(coarse, {2.0}, values);
  ASSERT_EQ(estimates.size(), 1u);
  EXPECT_FALSE(estimates[0].varpi2[0].Certified());
  EXPECT_NE(estimates[0].varpi2[0].reason.find("differ from the branch's"), std::string::npos)
      << estimates[0].varpi2[0].reason;
}

}  // namespace
}  // namespace platebif
