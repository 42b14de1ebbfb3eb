// Tent pitching throughput (geometry only, trivial solve callback) on the
// default wellbore mesh, 1 and 2 threads; and the effect of the progress
// factor gamma on the number of tents. Figures: docs/performance.md,
// "## Tent pitching".
#include <benchmark/benchmark.h>

#include <atomic>
#include <ctime>

#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/tent_pitcher.hpp"
#include "sdgfrac/sdg/tent_scheduler.hpp"

namespace {

using namespace sdgfrac;

constexpr double c_d = 2981.0;      // m/s, docs/design.md, "Problem and defaults"
constexpr double end_time = 50e-6;  // s of simulated time per iteration

const mesh::Mesh& default_mesh() {
  static const mesh::Mesh m = mesh::make_wellbore_mesh({}, {});
  return m;
}

/// Process CPU time of all threads [s]: on a shared machine the rate per
/// CPU second is the meaningful figure; wall-time rates depend on the load.
double process_cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// The cheapest possible solve: touch the tent so nothing is optimised away.
class TrivialSolve : public sdg::TentSolveCallback {
 public:
  void solve(const sdg::Tent& tent) override { checksum.fetch_add(tent.vertex, std::memory_order_relaxed); }
  std::atomic<std::int64_t> checksum{0};
};

/// Pitching + scheduling through advance_front, state.range(0) threads.
void BM_AdvanceFront(benchmark::State& state) {
  const mesh::Mesh& m = default_mesh();
  const sdg::PitchOptions options{.wave_speed = c_d,
                                  .safety = 0.9,
                                  .end_time = end_time,
                                  .flat_times = {},
                                  .threads = static_cast<int>(state.range(0))};
  std::int64_t tents = 0, tetrahedra = 0;
  const double cpu_start = process_cpu_seconds();
  for (auto _ : state) {
    TrivialSolve solve;
    const sdg::PitchStatistics stats = sdg::advance_front(m, options, solve);
    tents += stats.tents;
    tetrahedra += stats.tetrahedra;
    benchmark::DoNotOptimize(solve.checksum.load());
  }
  const double cpu = process_cpu_seconds() - cpu_start;
  state.counters["tents/s"] = benchmark::Counter(static_cast<double>(tents), benchmark::Counter::kIsRate);
  state.counters["tets/s"] = benchmark::Counter(static_cast<double>(tetrahedra), benchmark::Counter::kIsRate);
  state.counters["tents/cpu_s"] = static_cast<double>(tents) / cpu;
  state.counters["triangles"] = static_cast<double>(m.triangle_count());
  state.counters["tents/iter"] = static_cast<double>(tents) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_AdvanceFront)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

/// A solve with a fixed amount of arithmetic per tetrahedron (a dependent
/// chain of 2000 multiply-adds, a few microseconds: the order of the p = 1
/// target of 4 us per tetrahedron). With it the rate per CPU second shows
/// the scheduler's overhead, and the wall-time rate the use of the second
/// thread (when the machine is otherwise idle).
class BusySolve : public sdg::TentSolveCallback {
 public:
  void solve(const sdg::Tent& tent) override {
    double x = 1.0 + 1e-9 * tent.vertex;
    const int n = 2000 * static_cast<int>(tent.triangles.size());
    for (int i = 0; i < n; ++i) x = x * 0.999999 + 1e-7;
    benchmark::DoNotOptimize(x);
  }
};

void BM_AdvanceFrontBusySolve(benchmark::State& state) {
  const mesh::Mesh& m = default_mesh();
  const sdg::PitchOptions options{.wave_speed = c_d,
                                  .safety = 0.9,
                                  .end_time = 5e-6,
                                  .flat_times = {},
                                  .threads = static_cast<int>(state.range(0))};
  std::int64_t tetrahedra = 0;
  const double cpu_start = process_cpu_seconds();
  for (auto _ : state) {
    BusySolve solve;
    tetrahedra += sdg::advance_front(m, options, solve).tetrahedra;
  }
  const double cpu = process_cpu_seconds() - cpu_start;
  state.counters["tets/s"] = benchmark::Counter(static_cast<double>(tetrahedra), benchmark::Counter::kIsRate);
  state.counters["tets/cpu_s"] = static_cast<double>(tetrahedra) / cpu;
}
BENCHMARK(BM_AdvanceFrontBusySolve)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The pitcher alone (no scheduler), for gamma = state.range(0) / 100.
void BM_PitchOnly(benchmark::State& state) {
  const mesh::Mesh& m = default_mesh();
  const sdg::PitchOptions options{
      .wave_speed = c_d, .safety = 0.9, .end_time = end_time, .flat_times = {}, .threads = 1};
  const double gamma = static_cast<double>(state.range(0)) / 100.0;
  std::int64_t tents = 0;
  const double cpu_start = process_cpu_seconds();
  for (auto _ : state) {
    sdg::TentPitcher pitcher(m, options, gamma);
    sdg::Tent tent;
    while (pitcher.next(tent) != sdg::TentPitcher::Step::finished) {
    }
    tents += pitcher.tents_pitched();
  }
  state.counters["tents/s"] = benchmark::Counter(static_cast<double>(tents), benchmark::Counter::kIsRate);
  state.counters["tents/cpu_s"] = static_cast<double>(tents) / (process_cpu_seconds() - cpu_start);
  // Tents per vertex per simulated microsecond: the cost of the front's
  // progress at this gamma.
  state.counters["tents/vertex/us"] = static_cast<double>(tents) / static_cast<double>(state.iterations()) /
                                      static_cast<double>(m.vertex_count()) / (end_time * 1e6);
}
BENCHMARK(BM_PitchOnly)->Arg(25)->Arg(50)->Arg(75)->Arg(90)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
