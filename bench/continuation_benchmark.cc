// Cost of the continuation engine on the plate:
//
//   BM_DirectSolve            `platebif modes` at p = 0 (ComputeTrivialStateModes, 5 modes):
//                             the reference the trace is timed against.
//   BM_TraceTrivialAndLocate  the trivial branch from p = 0 to 1.5 p_c (p_c from the direct
//                             solve), its first pitchfork located to 1e-12, no switching
//                             (max_depth = 0). Counter ratio_to_direct = this time over a
//                             direct solve timed after every trace, in the same iterations. `steps` = range /
//                             ds_max: 20 as the CLI, 5 a coarser-step what-if.
//   BM_FullTrace              the strip, p from 0 to 16: trivial branch, first pitchfork, both
//                             buckled halves (max_depth = 1; the second half mirrored and
//                             verified, as `platebif trace` does by default).
//   BM_ContinuationStep       one accepted step on the buckled branch: predictor, KINSOL
//                             corrector, tangent, per-point spectral analysis.
//   BM_CorrectorStep          one ArclengthCorrector::Correct from the tangent predictor.
//   BM_PointAnalysis          PseudoArclength::Analyze at a buckled point: the Morse index and
//                             the lowest eigenvalues of (K_T, M) that every accepted point pays.
//
// Discretization arguments are {nx, ny}; `eigs` is
// PseudoArclength::Options::eigenvalue_count: 5 (the CLI's default, modes.count)
// stores frequencies per point (certified shift-invert subspace iteration,
// core/linalg/lowest_eigenpairs.h, for n >= 48; the dense generalized eigensolve
// below); 0 keeps only the Morse index, by Bunch-Kaufman inertia. Builder options mimic `platebif trace`
// (bench/plate_bench_support.h: TraceDefaults). The trace counters (points,
// corrector_iterations, location_eigensolves, s_continuation, s_location,
// s_switching, ...) are per-build averages from BifurcationDiagramBuilder::Summary;
// s_residual / s_jacobian are the time spent inside the model's evaluations.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Dense>

#include "bench/plate_bench_support.h"
#include "continuation/arclength_corrector.h"
#include "continuation/bifurcation_diagram.h"
#include "continuation/pseudo_arclength.h"
#include "problems/plate_model.h"
#include "problems/plate_system.h"
#include "problems/trivial_state_modes.h"

namespace platebif {
namespace {

using bench::Discretization;
using Clock = std::chrono::steady_clock;

Discretization FromArgs(const benchmark::State& state) {
  Discretization discretization;
  discretization.nx = static_cast<int>(state.range(0));
  discretization.ny = static_cast<int>(state.range(1));
  return discretization;
}

// The direct route's critical load: the first positive lambda of (K_b, G).
double FirstCriticalLoad(const PlateModel& model) {
  const TrivialStateModes modes = ComputeTrivialStateModes(model, 0.0, 5);
  if (!modes.success || modes.critical_loads.empty()) return std::nan("");
  return modes.critical_loads.front().load;
}

// A model, its system and a point in the middle of the first buckled branch,
// from one depth-1 trace over [0, 1.5 p_c]; built once per discretization.
struct BuckledCase {
  std::unique_ptr<PlateModel> model;
  std::unique_ptr<PlateSystem> system;
  double critical_load = 0.0;
  BranchPoint point;  // on branch bif1+, with its tangent and the step that reached it
  bool ok = false;
};

const BuckledCase& Buckled(const Discretization& discretization) {
  static std::map<std::pair<int, int>, std::unique_ptr<BuckledCase>> cache;
  std::unique_ptr<BuckledCase>& entry = cache[{discretization.nx, discretization.ny}];
  if (entry) return *entry;
  entry = std::make_unique<BuckledCase>();
  entry->model = std::make_unique<PlateModel>(bench::MakeTranslationModel(discretization));
  entry->system = std::make_unique<PlateSystem>(*entry->model);
  entry->critical_load = FirstCriticalLoad(*entry->model);
  if (!std::isfinite(entry->critical_load)) return *entry;
  BifurcationDiagramBuilder builder(*entry->system,
                                    bench::TraceDefaults(0.0, 1.5 * entry->critical_load, /*max_depth=*/1));
  BifurcationDiagram diagram;
  const BifurcationDiagramBuilder::Summary summary =
      builder.Build(Eigen::VectorXd::Zero(entry->model->Size()), 0.0, &diagram);
  for (const Branch& branch : diagram.branches) {
    if (branch.depth != 1 || branch.mirrored || branch.points.size() < 3) continue;
    entry->point = branch.points[branch.points.size() / 2];
    entry->ok = summary.IsUsable();
    break;
  }
  return *entry;
}

void BM_DirectSolve(benchmark::State& state) {
  const PlateModel model = bench::MakeTranslationModel(FromArgs(state));
  bool success = true;
  double critical_load = 0.0;
  for (auto _ : state) {
    const TrivialStateModes modes = ComputeTrivialStateModes(model, 0.0, 5);
    success = success && modes.success && !modes.critical_loads.empty();
    if (success) critical_load = modes.critical_loads.front().load;
    benchmark::DoNotOptimize(modes.critical_loads.data());
  }
  if (!success) state.SkipWithError("ComputeTrivialStateModes failed");
  bench::SetSizeCounters(state, model);
  state.counters["p_c"] = critical_load;
}
BENCHMARK(BM_DirectSolve)->ArgNames({"nx", "ny"})->Args({16, 1})->Args({12, 6})->Unit(benchmark::kMillisecond);

// Builds a diagram from W = 0 at lambda = 0 in every iteration (builder
// construction included: it is part of what `platebif trace` pays). `paired`,
// if given, runs after every build with the benchmark's clock paused: the
// reference a ratio divides by, interleaved with the builds so that both see
// the same machine state (this VM's speed drifts by 30% over minutes).
void RunBuild(benchmark::State& state, const PlateModel& model, const BifurcationDiagramBuilder::Options& options,
              BifurcationDiagram* last, const std::function<void()>& paired = nullptr) {
  const PlateSystem system(model);
  const bench::CountingSystem counting(system);
  bench::TraceCounters counters;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.Size());
  for (auto _ : state) {
    counting.Reset();
    BifurcationDiagramBuilder builder(counting, options);
    const BifurcationDiagramBuilder::Summary summary = builder.Build(zero, 0.0, last);
    benchmark::DoNotOptimize(last->branches.data());
    counters.Add(summary, counting);
    if (paired) {
      state.PauseTiming();
      paired();
      state.ResumeTiming();
    }
  }
  counters.Report(state);
  bench::SetSizeCounters(state, model);
}

// Args {nx, ny, eigs, steps}: steps = range / ds_max, 20 as `platebif trace`
// chooses it; 5 is the what-if of a coarser step on the (exactly known,
// corrector-free) trivial branch.
void BM_TraceTrivialAndLocate(benchmark::State& state) {
  const PlateModel model = bench::MakeTranslationModel(FromArgs(state));
  const double critical_load = FirstCriticalLoad(model);
  if (!std::isfinite(critical_load)) {
    state.SkipWithError("no critical load from the direct solve");
    return;
  }
  const int eigenvalue_count = static_cast<int>(state.range(2));
  const BifurcationDiagramBuilder::Options options = bench::TraceDefaults(
      0.0, 1.5 * critical_load, /*max_depth=*/0, eigenvalue_count, static_cast<int>(state.range(3)));
  // The direct solve timed after every trace, in the same iterations.
  double direct_total = 0.0;
  int direct_runs = 0;
  const auto direct_solve = [&]() {
    const Clock::time_point start = Clock::now();
    const TrivialStateModes modes = ComputeTrivialStateModes(model, 0.0, 5);
    benchmark::DoNotOptimize(modes.critical_loads.data());
    direct_total += std::chrono::duration<double>(Clock::now() - start).count();
    ++direct_runs;
  };
  BifurcationDiagram diagram;
  RunBuild(state, model, options, &diagram, direct_solve);
  const double direct_seconds = direct_runs > 0 ? direct_total / direct_runs : std::nan("");
  // The first located event must be the direct route's p_c.
  double error = std::nan("");
  bool converged = false;
  for (const SpecialPoint& point : diagram.special_points) {
    if (point.branch != 0) continue;
    error = std::abs(point.parameter - critical_load) / critical_load;
    converged = point.converged;
    break;
  }
  state.counters["p_c"] = critical_load;
  state.counters["p_c_rel_error"] = error;
  state.counters["located"] = converged ? 1.0 : 0.0;
  state.counters["direct_s"] = direct_seconds;
  state.counters["ratio_to_direct"] = state.counters["s_total"] / direct_seconds;
  if (!converged || !(error < 1e-9)) state.SkipWithError("first pitchfork not located to the direct value");
}
void TraceSizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"nx", "ny", "eigs", "steps"});
  for (const int steps : {20, 5}) {
    for (const int eigs : {5, 0}) b->Args({16, 1, eigs, steps})->Args({12, 6, eigs, steps});
  }
}
BENCHMARK(BM_TraceTrivialAndLocate)->Apply(TraceSizes)->Unit(benchmark::kMillisecond);

// Args {nx, eigs}: the strip over p in [0, 16] with both buckled halves.
void BM_FullTrace(benchmark::State& state) {
  Discretization strip;
  strip.nx = static_cast<int>(state.range(0));
  strip.ny = 1;
  const PlateModel model = bench::MakeTranslationModel(strip);
  const BifurcationDiagramBuilder::Options options =
      bench::TraceDefaults(0.0, 16.0, /*max_depth=*/1, static_cast<int>(state.range(1)));
  BifurcationDiagram diagram;
  RunBuild(state, model, options, &diagram);
  if (state.counters["completed"] == 0.0 || diagram.branches.size() < 3) {
    state.SkipWithError("full trace incomplete (expected trivial + two buckled halves)");
  }
}
BENCHMARK(BM_FullTrace)
    ->ArgNames({"nx", "eigs"})
    ->Args({32, 5})
    ->Args({128, 5})
    ->Args({32, 0})
    ->Args({128, 0})
    ->Unit(benchmark::kMillisecond);

// Sizes for the per-step benchmarks: strips n = 16..128 and the 12 x 6 plate.
void StepSizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"nx", "ny", "eigs"});
  for (const int eigs : {5, 0}) {
    for (const int nx : {16, 32, 64, 128}) b->Args({nx, 1, eigs});
    b->Args({12, 6, eigs});
  }
}

// One accepted continuation step from the buckled point: PseudoArclength::Trace
// with max_points = 2 does exactly one predictor-corrector-tangent-analysis step.
void BM_ContinuationStep(benchmark::State& state) {
  const BuckledCase& buckled = Buckled(FromArgs(state));
  if (!buckled.ok) {
    state.SkipWithError("no buckled branch to step on");
    return;
  }
  BifurcationDiagramBuilder::Options builder_options =
      bench::TraceDefaults(0.0, 1.5 * buckled.critical_load, 1, static_cast<int>(state.range(2)));
  PseudoArclength::Options options = builder_options.continuation;
  options.max_points = 2;
  options.ds_initial = std::clamp(buckled.point.step, options.ds_min, options.ds_max);
  options.parameter_max = PseudoArclength::Options::kInfinity;
  PseudoArclength continuation(*buckled.system, options);
  double iterations = 0.0;
  long steps = 0;
  for (auto _ : state) {
    std::vector<BranchPoint> points;
    const PseudoArclength::Summary result = continuation.Trace(buckled.point, &points);
    benchmark::DoNotOptimize(points.data());
    iterations += result.corrector_iterations;
    ++steps;
    if (points.size() != 2) {
      state.SkipWithError("the step was not accepted");
      break;
    }
  }
  bench::SetSizeCounters(state, *buckled.model);
  state.counters["corrector_iterations"] = steps > 0 ? iterations / steps : 0.0;
}
BENCHMARK(BM_ContinuationStep)->Apply(StepSizes)->Unit(benchmark::kMicrosecond);

// One corrector solve from the tangent predictor at the buckled point.
void BM_CorrectorStep(benchmark::State& state) {
  const BuckledCase& buckled = Buckled(FromArgs(state));
  if (!buckled.ok) {
    state.SkipWithError("no buckled branch to step on");
    return;
  }
  ArclengthCorrector corrector(*buckled.system, KinsolNewton::Options());
  const Eigen::VectorXd& tangent = buckled.point.tangent;
  const Eigen::VectorXd predicted = StackedState(buckled.point) + buckled.point.step * tangent;
  double iterations = 0.0;
  long solves = 0;
  for (auto _ : state) {
    Eigen::VectorXd y = predicted;
    const KinsolNewton::Summary summary = corrector.Correct(tangent, predicted, &y);
    benchmark::DoNotOptimize(y.data());
    iterations += summary.iterations;
    ++solves;
    if (!summary.IsUsable()) {
      state.SkipWithError("corrector did not converge");
      break;
    }
  }
  bench::SetSizeCounters(state, *buckled.model);
  state.counters["corrector_iterations"] = solves > 0 ? iterations / solves : 0.0;
  state.counters["ds"] = buckled.point.step;
}
BENCHMARK(BM_CorrectorStep)
    ->ArgNames({"nx", "ny"})
    ->Args({16, 1})
    ->Args({32, 1})
    ->Args({64, 1})
    ->Args({128, 1})
    ->Args({12, 6})
    ->Unit(benchmark::kMicrosecond);

// The per-point analysis of every accepted point at the (stable) buckled
// point: eigs = 5 computes the lowest eigenvalues of (K_T, M) (n >= 48: two
// Bunch-Kaufman factorizations and a few block iterations; smaller n: the
// dense reversed-pencil eigensolve, its shift hinted by the previous point);
// eigs = 0 counts negative pivots of one Bunch-Kaufman factorization.
void BM_PointAnalysis(benchmark::State& state) {
  const BuckledCase& buckled = Buckled(FromArgs(state));
  if (!buckled.ok) {
    state.SkipWithError("no buckled branch");
    return;
  }
  PseudoArclength::Options options;
  options.eigenvalue_count = static_cast<int>(state.range(2));
  PseudoArclength continuation(*buckled.system, options);
  const Eigen::VectorXd y = StackedState(buckled.point);
  BranchPoint point;
  for (auto _ : state) {
    continuation.Analyze(y, &point);
    benchmark::DoNotOptimize(point.eigenvalues.data());
  }
  bench::SetSizeCounters(state, *buckled.model);
  state.counters["morse_index"] = point.morse_index;
}
BENCHMARK(BM_PointAnalysis)->Apply(StepSizes)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace platebif
