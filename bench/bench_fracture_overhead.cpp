// What the fracture physics adds to a run of the default problem (issue 4,
// "Performance"; docs/performance.md, "## Fracture overhead"): the paper's
// problem (t_r = 100 us, Weibull nucleation, default mesh) simulated for
// state.range(1) us on state.range(0) threads,
//  - BM_DefaultProblemWithFracture: run_realisation, i.e. crack interfaces on
//    the perforations and on every new crack (targets (5), damage (6)-(11)
//    over each swept facet), nucleation / propagation checks after every
//    tent, activation checks on the flat fronts;
//  - BM_DefaultProblemWithoutFracture: the same mesh, loading, initial state
//    and flat fronts, with the perforation faces pressurised by the kernel
//    and no crack model.
// Tent pitching depends only on the mesh and the wave speed, so both runs
// solve exactly the same tents (the "tetrahedra" counters agree); the
// difference in time is the fracture layer's.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <ctime>
#include <vector>

#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/engine/wellbore_boundary.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"

namespace {

using namespace sdgfrac;

/// The default realisation spec (t_r = 100 us, Weibull, default mesh) run
/// for `microseconds` on `threads` threads.
RealisationSpec default_problem(std::int64_t microseconds, std::int64_t threads) {
  RealisationSpec spec;
  spec.numerics.end_time = static_cast<double>(microseconds) * 1e-6;
  spec.numerics.threads = static_cast<int>(threads);
  return spec;
}

/// Process CPU seconds (all threads).
double process_cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

/// Flat fronts as run_realisation places them when no energy interval is given.
std::vector<double> flat_front_times(double end_time) {
  std::vector<double> out;
  const double interval = end_time / 40;
  for (int k = 1; k * interval < end_time * (1 - 1e-12); ++k) out.push_back(k * interval);
  return out;
}

/// Energy on each flat front, as run_realisation's observer computes it.
struct EnergyOnFlatFronts : sdg::FlatFrontObserver {
  double sum = 0;
  void flat_front(const sdg::ElastodynamicsRun& run, double) override { sum += run.energy().total(); }
};

void report(benchmark::State& state, std::int64_t tetrahedra, double cpu, std::int64_t crack_edges) {
  state.counters["tetrahedra"] = static_cast<double>(tetrahedra);
  state.counters["tets/s"] = benchmark::Counter(static_cast<double>(tetrahedra), benchmark::Counter::kIsRate);
  state.counters["process_cpu_s"] = cpu;
  state.counters["crack_edges"] = static_cast<double>(crack_edges);
}

void BM_DefaultProblemWithFracture(benchmark::State& state) {
  const RealisationSpec spec = default_problem(state.range(1), state.range(0));
  std::int64_t tets = 0, cracks = 0;
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = process_cpu_seconds();
    const RealisationResult r = run_realisation(spec);
    cpu += process_cpu_seconds() - c0;
    tets += r.metrics.tetrahedra;
    cracks = static_cast<std::int64_t>(r.cracks.edges.size());
  }
  report(state, tets, cpu, cracks);
}

void BM_DefaultProblemWithoutFracture(benchmark::State& state) {
  const RealisationSpec spec = default_problem(state.range(1), state.range(0));
  mesh::MeshOptions mesh_options = spec.mesh;
  mesh_options.perturbation_seed = spec.seeds.mesh;
  const mesh::Mesh mesh = mesh::make_wellbore_mesh(spec.geometry, mesh_options);
  std::int64_t tets = 0;
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = process_cpu_seconds();
    sdg::ElastodynamicsRun run(wellbore_run_setup(spec, mesh));
    EnergyOnFlatFronts energy;
    tets += run.run(spec.numerics.end_time, flat_front_times(spec.numerics.end_time), &energy).tetrahedra;
    benchmark::DoNotOptimize(energy.sum);
    cpu += process_cpu_seconds() - c0;
  }
  report(state, tets, cpu, 0);
}

// Arguments: threads, simulated microseconds (1700: the paper's Figs. 4-5 end
// time; 1000: issue 3's "1 ms of the default problem").
BENCHMARK(BM_DefaultProblemWithoutFracture)
    ->Args({1, 1000})
    ->Args({2, 1000})
    ->Args({1, 1700})
    ->Args({2, 1700})
    ->Args({1, 200})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK(BM_DefaultProblemWithFracture)
    ->Args({1, 1700})
    ->Args({2, 1700})
    ->Args({1, 200})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
