// The benchmarks' main: Google Benchmark's, with the heap kept as the services and the trainer keep
// it (runtime/resident_heap.h), so a figure is the cost of the work as served, not of the pages glibc
// handed back after the benchmark before.
#include <benchmark/benchmark.h>

#include "runtime/resident_heap.h"

int main(int argc, char** argv) {
  roadcast::runtime::keep_heap_resident();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
