// The graded splines graded towards the free-free tip corners too
// (GradedClampedFreeOptions' tip layers): a basis family independent of the
// corner-enriched Legendre basis, for the c = 1, nu = 0.3 plate's
// antisymmetric critical load and frequencies at rest.

#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/trivial_state_modes.h"

namespace platebif {
namespace {

struct TipGraded {
  int degree;
  double grading;
  int nx, ny;
  int tip_layers;
  int uniform_spans;
};

PlateModelParameters Plate(SceneKind kind) {
  PlateModelParameters parameters;
  parameters.kind = kind;
  parameters.poisson_ratio = 0.3;
  parameters.aspect_ratio = 1.0;
  return parameters;
}

TensorProductBasis TipGradedBasis(const TipGraded& mesh, ParitySubspace symmetry) {
  const auto x = std::make_shared<BSplineFamily>(
      GradedClampedFreeOptions(mesh.nx, mesh.degree, mesh.grading, mesh.tip_layers, mesh.uniform_spans));
  const auto y = std::make_shared<BSplineFamily>(GradedFreeFreeOptions(mesh.ny, mesh.degree, mesh.grading));
  return TensorProductBasis(x, y, symmetry, nullptr);
}

TrivialStateModes TipGradedModes(const TipGraded& mesh, SceneKind kind, ParitySubspace symmetry, int count) {
  return ComputeTrivialStateModes(PlateModel(Plate(kind), TipGradedBasis(mesh, symmetry)), 0.0, count);
}

// Prints the tip-graded values (minutes):
//   build/tests/platebif_problems_tests --gtest_also_run_disabled_tests
//     --gtest_filter='TipGradedReference.DISABLED_Generator'   (one line)
TEST(TipGradedReference, DISABLED_Generator) {
  for (const TipGraded& mesh : {TipGraded{10, 0.6, 30, 40, 8, 3}, TipGraded{10, 0.6, 32, 44, 10, 3},
                                TipGraded{12, 0.6, 32, 44, 10, 3}, TipGraded{12, 0.65, 34, 44, 10, 3}}) {
    for (const ParitySubspace symmetry : {ParitySubspace::kSymmetric, ParitySubspace::kAntisymmetric}) {
      const TrivialStateModes load = TipGradedModes(mesh, SceneKind::kTranslation, symmetry, 1);
      const TrivialStateModes rest = TipGradedModes(mesh, SceneKind::kRest, symmetry, 3);
      std::printf("p %d sigma %g %dx%d tip %d spans %d %s:", mesh.degree, mesh.grading, mesh.nx, mesh.ny,
                  mesh.tip_layers, mesh.uniform_spans, ToString(symmetry).c_str());
      if (load.success && !load.critical_loads.empty()) std::printf(" p_c %.15g", load.critical_loads[0].load);
      if (rest.success) {
        for (const NaturalFrequency& frequency : rest.frequencies) std::printf(" varpi %.15g", *frequency.Varpi());
      } else {
        std::printf(" rest failed: %s", rest.message.c_str());
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
}

}  // namespace
}  // namespace platebif
