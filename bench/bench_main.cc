// The benchmarks' entry point: Google Benchmark's own main, after the same
// heap setting the CLI makes (core/heap_tuning.h), so that the benchmarks
// time what `platebif` runs.
#include <benchmark/benchmark.h>

#include "core/heap_tuning.h"

int main(int argc, char** argv) {
  platebif::KeepLargeBlocksOnHeap();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
