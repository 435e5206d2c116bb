// A structured block of N^3 hex8 whose node and element ids are shuffled, as real meshers number
// them (elastic, spinning and moving, no contact), on 1 and 2 threads: element-cycles per
// second and, between the two rows of one run, the speed-up of the second thread. The element
// pass and the corner sums run in fixed chunks on any thread, so the result is the same on both.
//
//   ./build/release/bench/bench_shuffled_block --benchmark_counters_tabular=true
#include "model/structured_block.hpp"
#include "solver/explicit_solver.hpp"

#include <benchmark/benchmark.h>

using namespace crumple;

namespace {

void BM_ShuffledBlock(benchmark::State& bs) {
  const model::Model m = model::shuffled_spinning_block(static_cast<int>(bs.range(0)));
  solver::RunOptions o;
  o.threads = static_cast<int>(bs.range(1));
  solver::Solver s(m, o);
  s.initialize();
  const double elements = static_cast<double>(s.mesh().num_elements);
  for (auto _ : bs) s.step();
  bs.counters["elements"] = elements;
  bs.counters["threads"] = static_cast<double>(o.threads);
  bs.counters["elem_cycles_per_s"] = benchmark::Counter(
      elements * static_cast<double>(bs.iterations()), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(BM_ShuffledBlock)
    ->Args({60, 1})
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_ShuffledBlock)
    ->Args({60, 2})
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
