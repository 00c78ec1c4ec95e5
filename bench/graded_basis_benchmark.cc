// Speed against accuracy of the plate's first critical load (issue 5): the
// pure-polynomial Legendre 16 x 16 basis against the cheapest graded-spline
// discretization measured to reach 1e-8 relative (docs/graded_basis.md).
// Timed: ComputeTrivialStateModes at load 0 (frequencies and critical loads,
// two dense generalized eigensolves); the model's assembly is set-up.
// Counters: n (Ritz functions), p_c, rel_error (against the reference
// 7.62158561908 of docs/graded_basis.md).

#include <cmath>
#include <string>

#include <benchmark/benchmark.h>

#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/trivial_state_modes.h"

namespace platebif {
namespace {

constexpr double kPlateCriticalLoad = 7.62158561908;  // c = 1, nu = 0.3, translation

PlateModel MakeModel(RitzBasisKind kind, int nx, int ny, ParitySubspace symmetry) {
  PlateModelParameters parameters;
  parameters.kind = SceneKind::kTranslation;
  parameters.aspect_ratio = 1.0;
  parameters.poisson_ratio = 0.3;
  RitzSettings ritz;
  ritz.basis = kind;
  ritz.nx = nx;
  ritz.ny = ny;
  ritz.symmetry = symmetry;
  return PlateModel(parameters, MakePlateBasis(ritz));
}

void RunModes(benchmark::State& state, const PlateModel& model) {
  double p_c = 0.0;
  for (auto _ : state) {
    const TrivialStateModes modes = ComputeTrivialStateModes(model, 0.0, 5);
    if (!modes.success || modes.critical_loads.empty()) {
      state.SkipWithError(modes.message.c_str());
      return;
    }
    benchmark::DoNotOptimize(modes.critical_loads.data());
    p_c = modes.critical_loads[0].load;
  }
  state.counters["n"] = model.Size();
  state.counters["p_c"] = p_c;
  state.counters["rel_error"] = std::abs(p_c - kPlateCriticalLoad) / kPlateCriticalLoad;
}

// Arguments: nx = ny.
void BM_LegendrePlateModes(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ParitySubspace symmetry = state.range(1) ? ParitySubspace::kSymmetric : ParitySubspace::kAll;
  RunModes(state, MakeModel(RitzBasisKind::kLegendre, n, n, symmetry));
}
// (16, symmetric) is issue 5's yardstick; (16, all) the same basis without the symmetry.
BENCHMARK(BM_LegendrePlateModes)->Args({16, 1})->Args({16, 0})->Args({24, 1})->Args({32, 1})
    ->Unit(benchmark::kMillisecond);

// Arguments: nx, ny (graded, p 8, sigma 0.6, symmetric).
void BM_GradedPlateModes(benchmark::State& state) {
  RunModes(state, MakeModel(RitzBasisKind::kGraded, static_cast<int>(state.range(0)),
                            static_cast<int>(state.range(1)), ParitySubspace::kSymmetric));
}
// 14 x 20 (n = 140): legendre 16 x 16's cost class, ~1e-7; 20 x 28 (n = 280):
// the cheapest measured discretization within 1e-8.
BENCHMARK(BM_GradedPlateModes)->Args({12, 16})->Args({14, 20})->Args({16, 24})->Args({20, 28})
    ->Args({20, 32})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace platebif
