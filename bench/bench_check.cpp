// What `crumple check` costs on a large deck: a block of N^3 hex8 (N = 50: 125,000 elements
// and 132,651 nodes, 17 MB of keyword text; N = 100: 10^6 elements, 140 MB), written to a file
// and then read from it (split into cards, parsed, validated) and set up as `crumple check`
// does (the problem built, the model's mesh dropped, the solver's state at t = 0 and the first
// forces). Reported per card of the deck, with the peak resident memory of a process that does
// only that (each measurement runs once more in a child process of its own). The file lies in
// a folder with a name of 200 characters: the cost does not grow with the path's length.
//
//   ./build/release/bench/bench_check --benchmark_counters_tabular=true
#include "io/keyword/reader.hpp"
#include "solver/explicit_solver.hpp"

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

using namespace crumple;

std::string block_deck(int n) {
  std::string d = "*KEYWORD\n*CONTROL_TERMINATION\n1e-5,\n*PART\ncube\n1,1,1\n*SECTION_SOLID\n"
                  "1,1\n*MAT_ELASTIC\n1,7.8e-9,210000.0,0.3\n*NODE\n";
  const int m = n + 1;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i)
        d += fmt::format("{:8d}{:16.6f}{:16.6f}{:16.6f}\n", 1 + i + m * (j + m * k), 1.0 * i,
                         1.0 * j, 1.0 * k);
  d += "*ELEMENT_SOLID\n";
  int e = 1;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int a = 1 + i + m * (j + m * k);
        d += fmt::format("{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}{:8d}\n", e++, 1, a, a + 1,
                         a + 1 + m, a + m, a + m * m, a + 1 + m * m, a + 1 + m + m * m,
                         a + m + m * m);
      }
  return d + "*END\n";
}

/// The benchmark's folder, with a name of about 200 characters.
std::filesystem::path bench_dir() {
  return std::filesystem::temp_directory_path() /
         ("crumple_bench_check_" + std::string(180, 'x') + std::to_string(getpid()));
}

/// The deck file of block_deck(n), written once per n.
std::string deck_file(int n) {
  std::filesystem::create_directories(bench_dir());
  const auto path = bench_dir() / ("block" + std::to_string(n) + ".k");
  if (!std::filesystem::exists(path)) {
    std::ofstream out(path, std::ios::binary);
    out << block_deck(n);
  }
  return path.string();
}

/// What `crumple check` does with the deck, but the summary.
void check(const std::string& path) {
  model::Model m = io::read_deck(path);
  solver::Setup problem = solver::build_setup(m);
  m.nodes = {};
  m.solids = {};
  m.shells = {};
  m.discretes = {};
  solver::Solver s(std::move(problem), {});
  s.initialize();
  benchmark::DoNotOptimize(s.initial_dt());
}

/// CPU time of this process so far (user and system), in seconds.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// The peak resident memory, in MB, of a child process that runs `work` once.
template <class Work>
double child_peak_rss_mb(Work work) {
  const pid_t pid = fork();
  if (pid == 0) {
    work();
    _exit(0);
  }
  int status = 0;
  rusage u{};
  wait4(pid, &status, 0, &u);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? static_cast<double>(u.ru_maxrss) / 1024.0
                                                       : -1.0;
}

void report(benchmark::State& state, int n, const std::string& path, double seconds,
            double peak_mb) {
  const double cards = 2.0 * n * n * n + 3.0 * n * n + 3.0 * n + 1.0; // nodes + elements
  state.counters["cards_per_s"] =
      benchmark::Counter(cards, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns_per_card"] = 1e9 * seconds / static_cast<double>(state.iterations()) / cards;
  state.counters["elements"] = static_cast<double>(n) * n * n;
  state.counters["deck_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  state.counters["peak_rss_MB"] = peak_mb;
}

void BM_ReadDeck(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string path = deck_file(n);
  const double t0 = cpu_seconds();
  for (auto _ : state) {
    const model::Model m = io::read_deck(path);
    benchmark::DoNotOptimize(m.nodes.x.data());
  }
  report(state, n, path, cpu_seconds() - t0,
         child_peak_rss_mb([&] { benchmark::DoNotOptimize(io::read_deck(path)); }));
}
BENCHMARK(BM_ReadDeck)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

void BM_Check(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::string path = deck_file(n);
  const double t0 = cpu_seconds();
  for (auto _ : state) check(path);
  report(state, n, path, cpu_seconds() - t0, child_peak_rss_mb([&] { check(path); }));
}
BENCHMARK(BM_Check)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  std::filesystem::remove_all(bench_dir(), ec);
  return 0;
}
