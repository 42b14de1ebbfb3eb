// Quasi-static start against the full dynamic run from t = 0, side by side
// (issue 13, "Verification"; docs/quasi-static-start.md): for each seed, the
// same realisation with numerics.quasi_static_start = off and = on, one after
// the other on the same machine; prints per seed the predicted first
// nucleation (pressure p_1, vertex) and the full run's first growth event
// (vertex, p(t)), breakdown pressures, active perforations, fracture lengths
// and wall times, then the means. The prediction is made three times on the
// full run's mesh and strength field: numerics.quasi_static_stress =
// stationary with numerics.quasi_static_lag = steady_ramp (the defaults) and
// = none, and stress = fe without the lag; each is checked against the full
// run's first growth vertex. --full-only: the full runs and the predictions only (no
// quasi-static runs).
//
//   compare_quasi_static_start [--first-seed N] [--full-only] SEEDS [KEY=VALUE ...]
// e.g.
//   compare_quasi_static_start 10 mesh.h_min=25mm mesh.h_max=0.2m loading.ramp_time=10ms
//       numerics.end_time=12ms numerics.stop_after_breakdown=200us   (one line)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "sdgfrac/engine/quasi_static_start.hpp"
#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/spec/realisation_spec_io.hpp"

using namespace sdgfrac;

namespace {

struct Row {
  double breakdown, length, wall, first_p, start_time, simulated;
  int active, first_vertex;
};

Row summarise(const RealisationSpec& spec, const RealisationResult& r) {
  Row row{r.metrics.breakdown_pressure, r.metrics.fracture_length, r.metrics.wall_time,           std::nan(""),
          r.metrics.start_time,         r.metrics.simulated_time,  r.metrics.active_perforations, -1};
  if (!r.growth_events.empty()) {
    row.first_vertex = r.growth_events.front().vertex;
    row.first_p = spec.loading.pressure(r.growth_events.front().time);
  }
  return row;
}

/// The first-nucleation prediction on the full run's own mesh and strengths,
/// with the quasi-static stress `stress`.
NucleationPrediction predict(RealisationSpec spec, const RealisationResult& full, QuasiStaticStress stress,
                             QuasiStaticLag lag) {
  spec.numerics.quasi_static_stress = stress;
  spec.numerics.quasi_static_lag = lag;
  const QuasiStaticField field(spec, full.mesh);
  return predict_first_nucleation(field, full.vertex_strength, spec);
}

}  // namespace

int main(int argc, char** argv) {
  int arg = 1, first_seed = 1;
  bool full_only = false;
  for (;;) {
    if (argc > arg + 1 && std::string(argv[arg]) == "--first-seed") {
      first_seed = std::atoi(argv[arg + 1]), arg += 2;
    } else if (argc > arg && std::string(argv[arg]) == "--full-only") {
      full_only = true, ++arg;
    } else {
      break;
    }
  }
  if (argc <= arg) {
    std::fprintf(stderr, "usage: %s [--first-seed N] [--full-only] SEEDS [KEY=VALUE ...]\n", argv[0]);
    return 2;
  }
  const int seeds = std::atoi(argv[arg]);
  RealisationSpec base;
  base.numerics.threads = 1;
  try {
    for (int k = arg + 1; k < argc; ++k) spec::apply_override(base, argv[k]);
    spec::validate(base, "command line");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::printf(
      "seed | p_1 [MPa] vertex: stationary steady ramp / stationary no lag / fe | first growth full / qs: p [MPa] "
      "vertex | breakdown full / qs [MPa] | "
      "active full / qs "
      "| "
      "length full / qs [m] | t_0 [ms] | wall full / qs [s]\n");
  double sum_len[2] = {0, 0}, sum_len2[2] = {0, 0}, wall[2] = {0, 0};
  int same_active = 0, within = 0, compared = 0, named[3] = {0, 0, 0};
  for (int s = first_seed; s < first_seed + seeds; ++s) {
    RealisationSpec full = base, quasi = base;
    full.seeds.strength = quasi.seeds.strength = static_cast<std::uint64_t>(s);
    full.numerics.quasi_static_start = QuasiStaticStart::off;
    quasi.numerics.quasi_static_start = QuasiStaticStart::on;
    const RealisationResult fr = run_realisation(full);
    const Row f = summarise(full, fr);
    const NucleationPrediction by[3] = {predict(full, fr, QuasiStaticStress::stationary, QuasiStaticLag::steady_ramp),
                                        predict(full, fr, QuasiStaticStress::stationary, QuasiStaticLag::none),
                                        predict(full, fr, QuasiStaticStress::fe, QuasiStaticLag::none)};
    for (int k = 0; k < 3; ++k) named[k] += by[k].vertex == f.first_vertex;
    if (full_only) {
      std::printf("%4d | %7.3f %6d / %7.3f %6d / %7.3f %6d | %7.3f %6d | %7.3f | %d | %.4f | %.1f\n", s,
                  by[0].pressure / 1e6, by[0].vertex, by[1].pressure / 1e6, by[1].vertex, by[2].pressure / 1e6,
                  by[2].vertex, f.first_p / 1e6, f.first_vertex, f.breakdown / 1e6, f.active, f.length, f.wall);
      std::fflush(stdout);
      continue;
    }
    const RealisationResult qr = run_realisation(quasi);
    const Row q = summarise(quasi, qr);
    std::printf(
        "%4d | %7.3f %6d / %7.3f %6d / %7.3f %6d | %7.3f %6d / %7.3f %6d | %7.3f / %7.3f | %d / %d | %.4f / %.4f | "
        "%.3f | %.1f / %.1f\n",
        s, by[0].pressure / 1e6, by[0].vertex, by[1].pressure / 1e6, by[1].vertex, by[2].pressure / 1e6, by[2].vertex,
        f.first_p / 1e6, f.first_vertex, q.first_p / 1e6, q.first_vertex, f.breakdown / 1e6, q.breakdown / 1e6,
        f.active, q.active, f.length, q.length, q.start_time * 1e3, f.wall, q.wall);
    std::fflush(stdout);
    const Row* rows[2] = {&f, &q};
    for (int k = 0; k < 2; ++k) {
      sum_len[k] += rows[k]->length, sum_len2[k] += rows[k]->length * rows[k]->length, wall[k] += rows[k]->wall;
    }
    same_active += f.active == q.active;
    if (std::isfinite(f.breakdown) && std::isfinite(q.breakdown)) {
      ++compared;
      within += std::abs(q.breakdown - f.breakdown) <= 0.02 * f.breakdown;
    }
  }
  std::printf(
      "prediction names the full run's first growth vertex: stationary steady ramp %d, stationary no lag %d, fe %d of "
      "%d seeds\n",
      named[0], named[1], named[2], seeds);
  if (full_only) return 0;
  for (int k = 0; k < 2; ++k) {
    const double mean = sum_len[k] / seeds;
    const double sd = seeds > 1 ? std::sqrt(std::max(0.0, (sum_len2[k] - seeds * mean * mean) / (seeds - 1))) : 0.0;
    std::printf("%s: fracture length mean %.4f m, standard error %.4f m, wall %.1f s\n",
                k == 0 ? "full" : "quasi-static", mean, sd / std::sqrt(static_cast<double>(seeds)), wall[k]);
  }
  std::printf("breakdown within 2 %%: %d of %d seeds with breakdown in both; active perforations equal: %d of %d\n",
              within, compared, same_active, seeds);
  return 0;
}
