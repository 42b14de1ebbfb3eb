// Time to mesh the wellbore domain at about 10k and 100k triangles
// (issue 2). Figures go to docs/performance.md.
#include <benchmark/benchmark.h>

#include <cmath>

#include "sdgfrac/mesh/wellbore_mesh.hpp"

using namespace sdgfrac::mesh;

static void BM_WellboreMesh(benchmark::State& state) {
  // The default options give ~8.7k triangles; sizes scale as 1/h^2.
  const double target = static_cast<double>(state.range(0));
  const double scale = std::sqrt(8742.0 / target);
  MeshOptions options;
  options.h_min *= scale;
  options.h_max *= scale;
  std::size_t triangles = 0;
  for (auto _ : state) {
    Mesh mesh = make_wellbore_mesh(WellboreGeometry{}, options);
    triangles = mesh.triangle_count();
    benchmark::DoNotOptimize(mesh.vertices.data());
  }
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["triangles_per_s"] =
      benchmark::Counter(static_cast<double>(triangles), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_WellboreMesh)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
