// How the cost of one continuation step grows with n on the plate, against
// the O(n^3) of dense factorization (bench/SPEED_ACCURACY.md).
//
// The speed-accuracy study's sizes: the c = 1, nu = 0.3 translation plate in
// the eta-symmetric subspace, nx = ny = 8 .. 28 (n = 32 .. 392), at its
// buckled state at 1.5 p_c (PostBuckledSolver). Per size:
//
//   BM_PlateStep      one accepted pseudo-arclength step (ds = 0.1) from that
//                     state (PseudoArclength::Trace with max_points = 2:
//                     tangent predictor, KINSOL corrector, tangent, point
//                     analysis by inertia: eigenvalue_count = 0);
//   BM_PlateStepWithFrequencies  the same with eigenvalue_count = 5 (the CLI's
//                     default: the lowest frequencies at every point).
//   BM_PlateJacobian  one K_T = PlateModel::Hessian at the state: O(n^2 nq),
//                     and nq = (2 nx + 3)(2 ny - 1) ~ 8 n here, so ~ n^3 too.
//   BM_GradedPlateStep  BM_PlateStep in the graded basis, nx x ny = 10 x 18 ..
//                     16 x 26 (platebif converge's graded series).
//   BM_DenseLU        one LU with partial pivoting of an (n + 1)^2 matrix
//                     (Eigen's blocked PartialPivLU): the n^3 reference.
//
// Each reports n and nq as counters; Complexity(oNCubed) fits time = k n^3
// over the sizes and prints the RMS of the fit.

#include <cmath>
#include <map>
#include <memory>
#include <tuple>

#include <benchmark/benchmark.h>
#include <Eigen/Dense>

#include "bench/plate_bench_support.h"
#include "continuation/pseudo_arclength.h"
#include "problems/plate_basis.h"
#include "problems/plate_model.h"
#include "problems/plate_system.h"
#include "problems/post_buckled_state.h"

namespace platebif {
namespace {

struct StepCase {
  std::unique_ptr<PlateModel> model;
  std::unique_ptr<PlateSystem> system;
  BranchPoint start;  // the buckled state at 1.5 p_c with its tangent (towards larger p)
  bool ok = false;
};

// Legendre nx = ny = n, or (graded) nx x ny.
const StepCase& Case(RitzBasisKind basis, int nx, int ny) {
  static std::map<std::tuple<RitzBasisKind, int, int>, std::unique_ptr<StepCase>> cache;
  std::unique_ptr<StepCase>& entry = cache[{basis, nx, ny}];
  if (entry) return *entry;
  entry = std::make_unique<StepCase>();
  PlateModelParameters parameters;
  parameters.kind = SceneKind::kTranslation;
  entry->model = std::make_unique<PlateModel>(
      parameters, MakePlateBasis(MakeRitzSettings(basis, nx, ny, ParitySubspace::kSymmetric)));
  entry->system = std::make_unique<PlateSystem>(*entry->model);
  // 1.5 x the converged p_c = 7.6215858 (bench/SPEED_ACCURACY.md), as `platebif converge`.
  const PostBuckledSolver::Summary buckled = PostBuckledSolver({}).Solve(*entry->model, 1.5 * 7.6215858);
  if (!buckled.IsUsable()) return *entry;
  PseudoArclength continuation(*entry->system, PseudoArclength::Options());
  std::string message;
  entry->ok = continuation.MakeStartPoint(buckled.state, buckled.load, +1.0, &entry->start, &message);
  return *entry;
}

const StepCase& CaseOf(const benchmark::State& state, RitzBasisKind basis) {
  const int nx = static_cast<int>(state.range(0));
  return Case(basis, nx, basis == RitzBasisKind::kGraded ? static_cast<int>(state.range(1)) : nx);
}

void RunStep(benchmark::State& state, int eigenvalue_count, RitzBasisKind basis = RitzBasisKind::kLegendre) {
  const StepCase& step = CaseOf(state, basis);
  if (!step.ok) {
    state.SkipWithError("no buckled state to step from");
    return;
  }
  PseudoArclength::Options options;
  options.max_points = 2;
  options.ds_initial = 0.1;
  options.ds_max = 0.1;
  options.eigenvalue_count = eigenvalue_count;
  const bench::CountingSystem counting(*step.system);
  PseudoArclength continuation(counting, options);
  double iterations = 0.0, rejected = 0.0;
  long steps = 0;
  counting.Reset();
  for (auto _ : state) {
    std::vector<BranchPoint> points;
    const PseudoArclength::Summary result = continuation.Trace(step.start, &points);
    benchmark::DoNotOptimize(points.data());
    iterations += result.corrector_iterations;
    rejected += result.rejected_steps;
    ++steps;
    if (points.size() != 2) {
      state.SkipWithError("the step was not accepted");
      break;
    }
  }
  bench::SetSizeCounters(state, *step.model);
  if (steps > 0) {
    state.counters["corrector_iterations"] = iterations / steps;
    state.counters["rejected_steps"] = rejected / steps;
    state.counters["jacobians"] = static_cast<double>(counting.jacobian_calls()) / steps;
    state.counters["s_jacobian"] = counting.jacobian_seconds() / steps;
  }
  state.SetComplexityN(step.model->Size());
}

void PlateSizes(benchmark::internal::Benchmark* b) {
  b->ArgName("nx");
  for (const int n : {8, 12, 16, 20, 24, 28}) b->Arg(n);
}

// eigs = 0: the Morse index by Bunch-Kaufman inertia only.
void BM_PlateStep(benchmark::State& state) { RunStep(state, 0); }
BENCHMARK(BM_PlateStep)->Apply(PlateSizes)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNCubed);

// eigs = 5 (the CLI's default): also the lowest frequencies at the new point.
void BM_PlateStepWithFrequencies(benchmark::State& state) { RunStep(state, 5); }
BENCHMARK(BM_PlateStepWithFrequencies)
    ->Apply(PlateSizes)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNCubed);

// The graded basis (RitzBasisKind::kGraded) at the sizes of `platebif converge`'s
// graded series: as accurate as much larger Legendre runs (14 x 24 ~ Legendre
// 28 x 28 in p_c), but its composite quadrature has many more points nq.
void GradedSizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"nx", "ny"});
  b->Args({10, 18})->Args({12, 20})->Args({14, 24})->Args({16, 26});
}
void BM_GradedPlateStep(benchmark::State& state) { RunStep(state, 0, RitzBasisKind::kGraded); }
BENCHMARK(BM_GradedPlateStep)->Apply(GradedSizes)->Unit(benchmark::kMillisecond);

void BM_PlateJacobian(benchmark::State& state) {
  const StepCase& step =
      Case(RitzBasisKind::kLegendre, static_cast<int>(state.range(0)), static_cast<int>(state.range(0)));
  if (!step.ok) {
    state.SkipWithError("no buckled state");
    return;
  }
  const int n = step.model->Size();
  Eigen::MatrixXd jacobian(n, n);
  for (auto _ : state) {
    step.system->Jacobian(step.start.state, step.start.parameter, jacobian);
    benchmark::DoNotOptimize(jacobian.data());
  }
  bench::SetSizeCounters(state, *step.model);
  state.SetComplexityN(n);
}
BENCHMARK(BM_PlateJacobian)->Apply(PlateSizes)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNCubed);

void BM_DenseLU(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::VectorXd seed = bench::SeededState((n + 1) * (n + 1));
  Eigen::MatrixXd matrix = Eigen::Map<const Eigen::MatrixXd>(seed.data(), n + 1, n + 1);
  matrix.diagonal().array() += n;
  for (auto _ : state) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(matrix);
    benchmark::DoNotOptimize(lu.matrixLU().data());
  }
  state.counters["n"] = n;
  state.SetComplexityN(n);
}
// n of the plate sizes above: nx ny / 2 for even ny.
BENCHMARK(BM_DenseLU)
    ->ArgName("n")
    ->Arg(32)
    ->Arg(72)
    ->Arg(128)
    ->Arg(200)
    ->Arg(288)
    ->Arg(392)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oNCubed);

}  // namespace
}  // namespace platebif
