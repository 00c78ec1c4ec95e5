// Cost of one evaluation of the plate model (problems/plate_model.h) and of
// the direct eigen route of `platebif modes` (problems/trivial_state_modes.h).
//
// The reference sizes: a 16-function strip (nx = 16, ny = 1), a 10 x 6 and a
// 20 x 10 plate, translation, c = 1, nu = 0.3. Arguments are {nx, ny}.
//
// The *Sweep families grow the discretization and report, besides the time,
//   n     Ritz functions,
//   nq    points of the Gauss grid the quartic term is evaluated on,
//   work  the operation count the model promises: n nq for a residual,
//         n^2 nq for a Jacobian, n^3 for the eigen solve,
// and set Complexity(oN) with N = work, so Google Benchmark fits time = k work
// and prints the fit's relative RMS: a small RMS (and a flat time / work in
// bench/speed_table.sh) is the O(n nq) / O(n^2 nq) claim holding.

#include <cstdint>

#include <benchmark/benchmark.h>
#include <Eigen/Dense>

#include "bench/plate_bench_support.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/plate_system.h"
#include "problems/trivial_state_modes.h"

namespace platebif {
namespace {

using bench::Discretization;

Discretization FromArgs(const benchmark::State& state) {
  Discretization discretization;
  discretization.nx = static_cast<int>(state.range(0));
  discretization.ny = static_cast<int>(state.range(1));
  return discretization;
}

// The strip and the two plates.
void ReferenceSizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"nx", "ny"});
  b->Args({16, 1})->Args({10, 6})->Args({20, 10});
}

// Strips nx = 8..128 (128: the size of the full-trace benchmark), then plates with
// n = nx ny growing (roughly nx = 2 ny).
void SweepSizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"nx", "ny"});
  for (const int nx : {8, 16, 32, 64, 128}) b->Args({nx, 1});
  b->Args({4, 2})->Args({6, 3})->Args({8, 4})->Args({10, 6})->Args({14, 7})->Args({20, 10})->Args({28, 14});
}

// The eigen solves are O(n^3): stop the sweep at the 20 x 10 plate.
void EigenSweepSizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"nx", "ny"});
  for (const int nx : {8, 16, 32, 64}) b->Args({nx, 1});
  b->Args({4, 2})->Args({6, 3})->Args({8, 4})->Args({10, 6})->Args({14, 7})->Args({20, 10});
}

// work = n^n_power, times nq when the cost runs over the quadrature grid.
void SetWork(benchmark::State& state, const PlateModel& model, int n_power, bool over_grid) {
  bench::SetSizeCounters(state, model);
  double work = over_grid ? static_cast<double>(bench::QuadraturePointCount(model)) : 1.0;
  for (int k = 0; k < n_power; ++k) work *= model.Size();
  state.counters["work"] = work;
  state.SetComplexityN(static_cast<std::int64_t>(work));
}

// F(q, p) = dPiBar/dq at a seeded random q != 0 (the cubic term is active).
void RunResidual(benchmark::State& state) {
  const PlateModel model = bench::MakeTranslationModel(FromArgs(state));
  const PlateSystem system(model);
  const Eigen::VectorXd q = bench::SeededState(model.Size());
  Eigen::VectorXd residual(model.Size());
  for (auto _ : state) {
    system.Residual(q, 4.0, residual);
    benchmark::DoNotOptimize(residual.data());
    benchmark::ClobberMemory();
  }
  SetWork(state, model, 1, true);
}

// K_T(q, p) at a seeded random q != 0 (at q = 0 the model skips the quartic).
void RunJacobian(benchmark::State& state) {
  const PlateModel model = bench::MakeTranslationModel(FromArgs(state));
  const PlateSystem system(model);
  const Eigen::VectorXd q = bench::SeededState(model.Size());
  Eigen::MatrixXd jacobian(model.Size(), model.Size());
  for (auto _ : state) {
    system.Jacobian(q, 4.0, jacobian);
    benchmark::DoNotOptimize(jacobian.data());
    benchmark::ClobberMemory();
  }
  SetWork(state, model, 2, true);
}

// `platebif modes` at p = 0: the 5 lowest frequencies (K_T(0, p), M) and the
// 5 lowest critical loads (K_b, G), both with eigenvectors (for the symmetry labels).
void RunTrivialModes(benchmark::State& state) {
  const PlateModel model = bench::MakeTranslationModel(FromArgs(state));
  bool success = true;
  for (auto _ : state) {
    const TrivialStateModes modes = ComputeTrivialStateModes(model, 0.0, 5);
    success = success && modes.success;
    benchmark::DoNotOptimize(modes.critical_loads.data());
  }
  if (!success) state.SkipWithError("ComputeTrivialStateModes failed");
  SetWork(state, model, 3, false);
}

void BM_Residual(benchmark::State& state) { RunResidual(state); }
void BM_Jacobian(benchmark::State& state) { RunJacobian(state); }
void BM_TrivialModes(benchmark::State& state) { RunTrivialModes(state); }
BENCHMARK(BM_Residual)->Apply(ReferenceSizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Jacobian)->Apply(ReferenceSizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_TrivialModes)->Apply(ReferenceSizes)->Unit(benchmark::kMicrosecond);

void BM_ResidualSweep(benchmark::State& state) { RunResidual(state); }
void BM_JacobianSweep(benchmark::State& state) { RunJacobian(state); }
void BM_TrivialModesSweep(benchmark::State& state) { RunTrivialModes(state); }
BENCHMARK(BM_ResidualSweep)->Apply(SweepSizes)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_JacobianSweep)->Apply(SweepSizes)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);
BENCHMARK(BM_TrivialModesSweep)->Apply(EigenSweepSizes)->Unit(benchmark::kMicrosecond)->Complexity(benchmark::oN);

// The quartic Hessian alone, A/B in one run: the rank update over every grid
// point (kDirect, the assembly before sum factorization) against the sum
// factorization over the xi groups (kAuto), on the shipped panel (c = 0.5,
// nu = 0.3, all parities) at n = 144, 400, 784 tensor functions, legendre
// (basis 0; Gauss grid) and enriched (basis 1; + 4 corner functions on the
// corner-graded block rule). Arguments {nx = ny, basis, assembly (0 direct, 1 sum-factorized)}.
void BM_QuarticHessianAssembly(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  PlateModelParameters parameters;
  parameters.aspect_ratio = 0.5;
  parameters.poisson_ratio = 0.3;
  const RitzBasisKind kind = state.range(1) == 0 ? RitzBasisKind::kLegendre : RitzBasisKind::kEnriched;
  const PlateModel model(parameters,
                         MakePlateBasis(MakeRitzSettings(kind, size, size, ParitySubspace::kAll), parameters));
  const auto assembly = state.range(2) == 0 ? PlateModel::QuarticAssembly::kDirect : PlateModel::QuarticAssembly::kAuto;
  const Eigen::VectorXd q = bench::SeededState(model.Size());
  Eigen::MatrixXd hessian(model.Size(), model.Size());
  PlateModel::Workspace workspace;
  model.Hessian(q, 4.0, hessian, &workspace, {}, assembly);  // tables and workspace built outside the timing
  for (auto _ : state) {
    model.Hessian(q, 4.0, hessian, &workspace, {}, assembly);
    benchmark::DoNotOptimize(hessian.data());
    benchmark::ClobberMemory();
  }
  state.counters["n"] = model.Size();
}
BENCHMARK(BM_QuarticHessianAssembly)
    ->ArgNames({"nx", "basis", "assembly"})
    ->ArgsProduct({{12, 20, 28}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace platebif
