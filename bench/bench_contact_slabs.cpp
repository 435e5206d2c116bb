// Contact cost per slave node per cycle, search included: two elastic slabs of N x N x 2 hex8
// pressed together through a surface-to-surface interface (every exterior node of both slabs
// is a slave): the lower slab's base is held, the upper slab's top driven down at a constant
// speed, so the faces stay pressed over the measured cycles (active_pairs counts the pairs in
// contact at the end). One or two threads. Reports ns of the contact phase per slave node per
// cycle (wall time) and the contact share of the cycle time.
//
//   ./build/release/bench/bench_contact_slabs --benchmark_counters_tabular=true
#include "model/structured_block.hpp"
#include "solver/explicit_solver.hpp"

#include <benchmark/benchmark.h>

using namespace crumple;

namespace {

void add_slab(model::Model& m, int n, double z0, model::Id pid, double vz) {
  const std::size_t first = m.nodes.size();
  const auto b = model::add_structured_block(m, pid, n, n, 2, [z0](int i, int j, int k) {
    return std::array<double, 3>{1.0 * i, 1.0 * j, z0 + k};
  });
  if (pid == 1) { // the lower slab's base is held
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.nodes.tc[first + (b.node(i, j, 0) - b.first_node)] = 7;
  } else { // the upper slab's top moves down at vz
    model::NodeSet top;
    top.id = 10 + pid;
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) top.nodes.push_back(b.node(i, j, 2));
    m.node_sets[top.id] = top;
    m.curves[1] = {1, "constant", {0.0, 1.0}, {1.0, 1.0}, {}};
    model::PrescribedMotion pm;
    pm.target = top.id;
    pm.is_set = true;
    pm.dof = 3;
    pm.lcid = 1;
    pm.sf = vz;
    m.prescribed.push_back(pm);
  }
  m.parts[pid] = {pid, "slab", 1, 1, 0, 0, {}};
  model::NodeSet set;
  set.id = pid;
  for (model::Id id = b.first_node; id <= b.node(n, n, 2); ++id) set.nodes.push_back(id);
  m.node_sets[pid] = set;
  model::InitialVelocity iv;
  iv.target = model::InitialVelocity::Target::NodeSet;
  iv.id = pid;
  iv.v = {0, 0, vz};
  m.initial_velocities.push_back(iv);
}

void BM_ContactSlabs(benchmark::State& bs) {
  const int n = static_cast<int>(bs.range(0));
  solver::RunOptions options;
  options.threads = static_cast<int>(bs.range(1));
  model::Model m;
  m.deck_file = "bench";
  add_slab(m, n, 0.0, 1, 0.0);
  add_slab(m, n, 2.001, 2, -1000.0);
  m.sections[1] = {1, 1, {}};
  m.materials[1] = model::elastic_material(1, 7.85e-9, 2.0e5, 0.3);
  m.control_hourglass.ihq = 4;
  m.control_hourglass.qh = 0.05;
  m.termination.endtim = 1.0;
  m.termination.given = true;
  model::ContactInterface ci;
  ci.id = 1;
  ci.ssid = 2;
  ci.sstyp = 3;
  ci.msid = 1;
  ci.mstyp = 3;
  m.contacts.push_back(ci);
  solver::Solver s(m, options);
  s.initialize();
  // Into contact first (the 0.001 gap closes in about 7 cycles), then measure.
  for (int k = 0; k < 20; ++k) {
    s.step();
  }
  const double contact0 = s.phase_times().seconds[solver::kContact];
  const auto cycle0 = s.state().cycle;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : bs) {
    s.step();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cycles = static_cast<double>(s.state().cycle - cycle0);
  std::size_t slaves = 0, active = 0;
  for (const auto& c : s.contacts()) {
    slaves += c.slave_count();
    active += c.active_count();
  }
  const double contact = s.phase_times().seconds[solver::kContact] - contact0;
  bs.counters["slave_nodes"] = static_cast<double>(slaves);
  bs.counters["active_pairs"] = static_cast<double>(active);
  bs.counters["ns_per_slave_cycle"] = 1e9 * contact / (cycles * static_cast<double>(slaves));
  bs.counters["contact_share"] = contact / wall;
}

} // namespace

// Arguments: N, threads. The ratio of the two N = 100 rows is the contact's parallel speed-up.
BENCHMARK(BM_ContactSlabs)->Args({30, 1})->Iterations(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactSlabs)->Args({100, 1})->Iterations(20)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactSlabs)->Args({100, 2})->Iterations(20)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
