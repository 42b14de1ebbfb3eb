// Throughput of the spacetime DG tent solve (docs/performance.md, "## SDG
// tent solve"): the tents of the first microseconds of the default wellbore
// problem (Kirsch state, absorbing far field, pressurised wall) are recorded
// once, then solved again and again on a copy of the initial front; and the
// wall time of whole runs with 1 and 2 threads.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/kirsch.hpp"
#include "sdgfrac/sdg/small_lu.hpp"
#include "sdgfrac/sdg/tent_scheduler.hpp"
#include "sdgfrac/sdg/tent_solver.hpp"

namespace {

using namespace sdgfrac;

struct Problem {
  RealisationSpec spec;
  mesh::Mesh mesh;
  sdg::BoundaryConditions bc;
  std::vector<sdg::Tent> tents;
  std::int64_t tetrahedra = 0;
};

sdg::BoundaryConditions default_bc(const RealisationSpec& spec) {
  sdg::BoundaryConditions bc;
  const InSituStress in_situ = spec.in_situ;
  const double a = spec.geometry.wellbore_radius;
  bc.outer = sdg::BoundaryCondition::absorbing(
      [in_situ, a](const mesh::Point& x, double) { return sdg::kirsch_state(in_situ, a, x); });
  const Loading load = spec.loading;
  bc.wellbore = sdg::BoundaryCondition::pressure([load](double t) { return load.pressure(t); });
  return bc;
}

class Recorder : public sdg::TentSolveCallback {
 public:
  explicit Recorder(Problem& p) : p_(p) {}
  void solve(const sdg::Tent& tent) override {
    p_.tents.push_back(tent);
    p_.tetrahedra += static_cast<std::int64_t>(tent.triangles.size());
  }
  Problem& p_;
};

const Problem& problem() {
  static const Problem p = [] {
    Problem built;
    built.spec.geometry.perforation_count = 0;
    built.mesh = mesh::make_wellbore_mesh(built.spec.geometry, built.spec.mesh);
    built.bc = default_bc(built.spec);
    Recorder rec(built);
    sdg::PitchOptions options{.wave_speed = built.spec.material.dilatational_speed(),
                              .safety = 0.9,
                              .end_time = 5e-6,
                              .flat_times = {},
                              .threads = 1};
    sdg::advance_front(built.mesh, options, rec);
    return built;
  }();
  return p;
}

void BM_TentSolve(benchmark::State& state) {
  const Problem& p = problem();
  const int order = static_cast<int>(state.range(0));
  sdg::TentSolverSetup setup;
  setup.mesh = &p.mesh;
  setup.medium = sdg::ElasticMedium::from(p.spec.material);
  setup.boundary = &p.bc;
  const auto solver = sdg::make_tent_solver(order, setup);
  sdg::FrontSolution initial(order, p.mesh.triangle_count());
  const InSituStress in_situ = p.spec.in_situ;
  const double a = p.spec.geometry.wellbore_radius;
  initial.project(p.mesh, [&](const mesh::Point& x) { return sdg::kirsch_state(in_situ, a, x); });
  sdg::FrontSolution front = initial;
  sdg::EdgeLedger ledger(p.mesh.edge_count());
  std::int64_t tets = 0;
  for (auto _ : state) {
    front = initial;
    for (const sdg::Tent& tent : p.tents) solver->solve(tent, front, &ledger);
    tets += p.tetrahedra;
    benchmark::DoNotOptimize(front.data().data());
  }
  state.counters["tets/s"] = benchmark::Counter(static_cast<double>(tets), benchmark::Counter::kIsRate);
  state.counters["tets/iter"] = static_cast<double>(p.tetrahedra);
  state.counters["tents/iter"] = static_cast<double>(p.tents.size());
  state.counters["triangles"] = static_cast<double>(p.mesh.triangle_count());
}
BENCHMARK(BM_TentSolve)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The dense kernel of a p = 1 tetrahedron alone: SmallLU<20> of D_k
/// (range 0 = 0: factor only) and the solve of its 13 right-hand sides
/// [r_k, U_k0, U_k1] (range 0 = 1: factor and solve), on random matrices
/// made diagonally heavy as D_k is (its time-matrix part), 64 of them in turn.
void BM_SmallLU20(benchmark::State& state) {
  constexpr int n = 20, columns = 13, count = 64;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<sdg::SmallLU<n>::Matrix> matrices(count);
  for (auto& a : matrices) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = uniform(rng) + (i == j ? 4.0 : 0.0);
  }
  std::vector<double> rhs(n * columns), x(n * columns);
  for (double& v : rhs) v = uniform(rng);
  const bool solve = state.range(0) == 1;
  sdg::SmallLU<n> lu;
  std::int64_t done = 0;
  for (auto _ : state) {
    for (const auto& a : matrices) {
      lu.compute(a);
      if (solve) {
        x = rhs;
        lu.solve_in_place<columns>(x.data());
        benchmark::DoNotOptimize(x.data());
      }
      benchmark::DoNotOptimize(lu.factors().data());
    }
    done += count;
  }
  state.counters["per_s"] = benchmark::Counter(static_cast<double>(done), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SmallLU20)->Arg(0)->Arg(1);

/// A whole run of the default problem (no fracture) for state.range(1) us of
/// simulated time with state.range(0) threads.
void BM_WellboreRun(benchmark::State& state) {
  const Problem& p = problem();
  const double end_time = static_cast<double>(state.range(1)) * 1e-6;
  std::int64_t tets = 0;
  for (auto _ : state) {
    sdg::RunSetup setup;
    setup.mesh = &p.mesh;
    setup.material = p.spec.material;
    setup.order = 1;
    setup.threads = static_cast<int>(state.range(0));
    setup.boundary = p.bc;
    const InSituStress in_situ = p.spec.in_situ;
    const double a = p.spec.geometry.wellbore_radius;
    setup.initial = [in_situ, a](const mesh::Point& x) { return sdg::kirsch_state(in_situ, a, x); };
    sdg::ElastodynamicsRun run(setup);
    tets += run.run(end_time).tetrahedra;
  }
  state.counters["tets/s"] = benchmark::Counter(static_cast<double>(tets), benchmark::Counter::kIsRate);
  state.counters["simulated_us"] = static_cast<double>(state.range(1));
}
BENCHMARK(BM_WellboreRun)
    ->Args({1, 20})
    ->Args({2, 20})
    ->Args({1, 100})
    ->Args({2, 100})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
