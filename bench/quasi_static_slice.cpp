// Cost of a slowly loaded realisation with and without the quasi-static
// start, by measured slices (issue 13, "Performance"; docs/performance.md,
// "## Quasi-static start"): the static setup (two P2 solves per branch and
// the p_1 search), then SLICE of simulated time from t_0 (quasi-static start)
// and from t = 0 (full run), each timed on the same machine one after the
// other; the per-millisecond costs extrapolate the full spans. Times are
// process CPU seconds (1 thread), so that a loaded machine does not inflate them.
//
//   quasi_static_slice SLICE_US [KEY=VALUE ...]
// e.g. quasi_static_slice 500 loading.ramp_time=100ms
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "sdgfrac/engine/quasi_static_start.hpp"
#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/fracture/strength.hpp"
#include "sdgfrac/spec/realisation_spec_io.hpp"

using namespace sdgfrac;

namespace {
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SLICE_US [KEY=VALUE ...]\n", argv[0]);
    return 2;
  }
  const double slice = std::atof(argv[1]) * 1e-6;
  RealisationSpec spec;
  spec.numerics.threads = 1;
  try {
    for (int k = 2; k < argc; ++k) spec::apply_override(spec, argv[k]);
    spec::validate(spec, "command line");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  spec.numerics.end_time = std::max(spec.numerics.end_time, 2 * spec.loading.ramp_time);  // t_0 before the end
  const double t_setup = cpu_seconds();
  const mesh::Mesh mesh = mesh::make_wellbore_mesh(spec.geometry, spec.mesh);
  const double t_mesh = cpu_seconds();
  const QuasiStaticField field(spec, mesh);
  const auto strength = fracture::sample_strength_field(mesh, spec.nucleation, spec.seeds.strength);
  const NucleationPrediction first = predict_first_nucleation(field, strength, spec);
  const QuasiStaticRecord plan = plan_quasi_static_start(spec, field, first);
  const double t_plan = cpu_seconds();
  auto seconds = [](double a, double b) { return b - a; };
  std::printf(
      "mesh: %zu triangles (%.2f CPU s); static setup + p_1: %.2f CPU s; p_1 = %.4g MPa at vertex %d; t_0 = %.4g ms "
      "(%s)\n",
      mesh.triangle_count(), seconds(t_setup, t_mesh), seconds(t_mesh, t_plan), first.pressure / 1e6, first.vertex,
      plan.start_time * 1e3, plan.note.c_str());
  for (int quasi = 1; quasi >= 0; --quasi) {
    RealisationSpec s = spec;
    s.numerics.quasi_static_start = quasi ? QuasiStaticStart::on : QuasiStaticStart::off;
    s.numerics.end_time = (quasi ? plan.start_time : 0.0) + slice;
    const double cpu0 = cpu_seconds();
    const RealisationResult r = run_realisation(s);
    const double cpu = cpu_seconds() - cpu0;
    std::printf(
        "%s: %.4g ms simulated from %.4g ms in %.1f CPU s (%.1f CPU s per simulated ms; wall %.1f s), %lld tents\n",
        quasi ? "quasi-static start" : "full run from 0", slice * 1e3, r.metrics.start_time * 1e3, cpu,
        cpu / (slice * 1e3), r.metrics.wall_time, static_cast<long long>(r.metrics.tents));
    std::fflush(stdout);
  }
  return 0;
}
