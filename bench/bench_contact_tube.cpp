// Contact cost per slave node per cycle in a crush with self contact: the square tube of
// tests/verification/decks/tube_crush.k (tools/deck_tube.py; a quarter tube of 576 hex8 folded
// by a rigid plate, single-surface contact on the tube and the tube on the plate), advanced a
// given number of cycles into the crush (argument), then measured over the benchmark's cycles.
// Reports ns of the contact phase (search included) per slave node per cycle, counted over
// the slave nodes of all interfaces, and the contact share of the cycle time; one thread.
//
//   ./build/release/bench/bench_contact_tube --benchmark_counters_tabular=true
#include "io/keyword/reader.hpp"
#include "solver/explicit_solver.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <string>

using namespace crumple;

namespace {

const model::Model& tube_model() {
  static const model::Model m =
      io::read_deck(std::string(CRUMPLE_SOURCE_DIR) + "/tests/verification/decks/tube_crush.k");
  return m;
}

void BM_ContactTube(benchmark::State& bs) {
  const model::Model& m = tube_model();
  solver::Solver s(m, {});
  // One cycle as Solver::run takes it.
  auto cycle = [&] { s.step(); };
  s.initialize();
  const std::int64_t warmup = bs.range(0);
  while (s.state().cycle < warmup) cycle();

  const auto& plate = s.mesh().blocks;
  std::size_t plate_block = 0;
  for (std::size_t b = 0; b < plate.size(); ++b)
    if (plate[b].rigid) plate_block = b;
  const int plate_node = plate[plate_block].conn.front();
  const double crush = s.mesh().z0[plate_node] - s.state().nodes.z[plate_node];

  const auto times0 = s.phase_times().seconds;
  const auto cycle0 = s.state().cycle;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : bs) cycle();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& times = s.phase_times().seconds;
  const double cycles = static_cast<double>(s.state().cycle - cycle0);
  std::size_t slaves = 0, active = 0;
  for (const auto& c : s.contacts()) {
    slaves += c.slave_count();
    active += c.active_count();
  }
  const double contact = times[solver::kContact] - times0[solver::kContact];
  const double elements = times[solver::kElements] - times0[solver::kElements];
  bs.counters["slave_nodes"] = static_cast<double>(slaves);
  bs.counters["active_pairs"] = static_cast<double>(active);
  bs.counters["crush_mm"] = crush; // at the start of the measured cycles
  bs.counters["ns_per_slave_cycle"] = 1e9 * contact / (cycles * static_cast<double>(slaves));
  bs.counters["contact_share"] = contact / wall;
  bs.counters["element_share"] = elements / wall;
}

} // namespace

// Early (1.4 mm: the plate on the tube's end, the first fold forming) and in the crush (about
// 24 mm: the first fold closed on itself, the second forming).
BENCHMARK(BM_ContactTube)->Arg(1000)->Iterations(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactTube)->Arg(15000)->Iterations(2000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
