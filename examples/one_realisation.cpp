// One realisation of the wellbore problem written out with the engine's
// public API: what run_realisation (engine/engine/run_realisation.cpp) does,
// without its bookkeeping (energy history, quasi-static start, stop rules,
// field snapshots, wall-time limit). docs/engine.md quotes the part between
// the [page] markers; the test `example.one_realisation` runs this program
// on a small problem and `lint.engine_page` checks the quote.
//
// Usage: one_realisation [--set key=value ...]   (the keys of `sdgfrac simulate`)
// Prints the metrics, then checks them against run_realisation of the same
// spec: exit status 0 when every metric is the same bit for bit, 1 otherwise,
// 2 for bad input.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/engine/wellbore_boundary.hpp"
#include "sdgfrac/fracture/crack_edge_model.hpp"
#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/fracture/crack_metrics.hpp"
#include "sdgfrac/fracture/strength.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/kirsch.hpp"
#include "sdgfrac/spec/realisation_spec_io.hpp"

using namespace sdgfrac;

namespace {

Metrics written_out(const RealisationSpec& spec) {
  // [page]
  // The space mesh of Fig. 3 (CGAL; docs/mesh.md) and one Weibull strength per vertex patch, eq. (12).
  mesh::MeshOptions mesh_options = spec.mesh;
  mesh_options.perturbation_seed = spec.seeds.mesh;  // 0: the unperturbed mesh
  const mesh::Mesh mesh = mesh::make_wellbore_mesh(spec.geometry, mesh_options);
  const std::vector<double> s_bar = fracture::sample_strength_field(mesh, spec.nucleation, spec.seeds.strength);

  // Crack interfaces: the perforations are cracks with D = 1 whose faces carry p(t);
  // the model gives the kernel their Riemann targets (5) and advances their points.
  fracture::CrackInterface cracks(mesh, spec.damage, spec.loading, s_bar);
  fracture::CrackEdgeModel targets(cracks.state());

  // Nucleation and propagation at every pitched vertex (Fig. 2): a crack takes the
  // mesh edge within 30 deg of the requested line; tips advance at most at c_R.
  fracture::GrowthOptions rules;
  rules.max_misalignment = spec.nucleation.max_misalignment;
  rules.max_tip_speed =
      spec.nucleation.max_tip_speed > 0 ? spec.nucleation.max_tip_speed : fracture::rayleigh_speed(spec.material);
  rules.requests_on_outer_boundary = false;  // the outer boundary stands for the far field
  fracture::CrackGrowth growth(cracks, rules);

  // The elastodynamic run: Kirsch state at t = 0, p(t) on the wall (loaded as
  // the circle it stands for), the far field absorbing against Kirsch or
  // carrying its traction, tents solved on `threads` threads (same numbers).
  auto kirsch = [&spec](const mesh::Point& x) {
    return sdg::kirsch_state(spec.in_situ, spec.geometry.wellbore_radius, x);
  };
  sdg::RunSetup setup;
  setup.mesh = &mesh;
  setup.material = spec.material;
  setup.order = spec.numerics.order;              // p = 1
  setup.safety = spec.numerics.causality_safety;  // |grad tau| <= 0.9 / c_d
  setup.threads = spec.numerics.threads;
  setup.initial = kirsch;
  setup.boundary.wellbore = sdg::BoundaryCondition::pressure([&spec](double t) { return spec.loading.pressure(t); });
  if (spec.numerics.curved_wall) setup.boundary.wellbore.true_normal = wellbore_wall_normal;
  auto far_field = [&kirsch](const mesh::Point& x, double) { return kirsch(x); };
  setup.boundary.outer = spec.numerics.outer_boundary == OuterBoundary::absorbing
                             ? sdg::BoundaryCondition::absorbing(far_field)
                             : sdg::BoundaryCondition::traction_of(far_field);
  setup.edge_model = &targets;                                  // crack edges, perforations included
  setup.predictor_corrector = spec.damage.predictor_corrector;  // solve tents with crack edges twice
  setup.after_tent = [&growth](const sdg::Tent& tent, const sdg::FrontSolution& front) {
    growth.check_tent(tent, front);
  };

  // Flat fronts every end_time / 40 (run_realisation's energy history lands there).
  const double interval = spec.numerics.end_time / 40;
  std::vector<double> flat_times;
  for (int k = 1; k * interval < spec.numerics.end_time * (1 - 1e-12); ++k) flat_times.push_back(k * interval);
  sdg::ElastodynamicsRun run(setup);
  const sdg::FrontEnergy initial = run.energy();
  const sdg::PitchStatistics stats = run.run(spec.numerics.end_time, flat_times);

  // The crack network and its metrics (docs/fracture.md, "Crack-network metrics"): each
  // crack edge is assigned to the perforation whose network it joins; a perforation is
  // active once its network grew by L_act; activation times come from the edges' damage times.
  Metrics m;
  m.perforations.resize(static_cast<std::size_t>(spec.geometry.perforation_count));
  for (std::size_t k = 0; k < m.perforations.size(); ++k) m.perforations[k].index = static_cast<int>(k);
  fracture::NetworkOptions network;
  network.activation_length = spec.activation_length;  // L_act = 0.05 m
  network.wellbore_radius = spec.geometry.wellbore_radius;
  network.process_zone_length = spec.near_tip_process_zone();
  fracture::CrackNetwork cracks_at_end = cracks.network();
  fracture::assign_perforations(mesh, cracks_at_end, network);
  fracture::network_metrics(mesh, cracks_at_end, network, m);
  fracture::activation_from_damage_times(
      mesh, cracks_at_end, network, [&spec](double t) { return spec.loading.pressure(t); }, m);
  m.tents = stats.tents;
  m.input_work = run.boundary_work() + cracks.state().fluid_work();
  m.kinetic_energy = run.energy().kinetic;
  m.strain_energy = run.energy().strain - initial.strain;
  m.dissipated_energy = cracks.state().dissipated_energy();
  // [page end]
  return m;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

int main(int argc, char** argv) {
  RealisationSpec spec;
  try {
    for (int k = 1; k < argc; ++k) {
      if (std::strcmp(argv[k], "--set") != 0 || k + 1 >= argc) {
        std::fprintf(stderr, "usage: one_realisation [--set key=value ...]\n");
        return 2;
      }
      spec::apply_override(spec, argv[++k]);
    }
    spec::validate(spec, "--set");
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (spec.numerics.quasi_static_start == QuasiStaticStart::on || spec.numerics.stop_after_breakdown > 0 ||
      spec.numerics.stop_when_quiet > 0 || !spec.output.snapshot_times.empty() || spec.output.energy_interval > 0) {
    std::fprintf(stderr, "one_realisation: the page leaves out the quasi-static start, stop rules and output times\n");
    return 2;
  }
  spec.numerics.quasi_static_start = QuasiStaticStart::off;  // (automatic would switch it on for slow ramps)

  const Metrics page = written_out(spec);
  const Metrics engine = run_realisation(spec).metrics;
  const std::vector<std::pair<const char*, std::pair<double, double>>> rows = {
      {"active_perforations", {page.active_perforations, engine.active_perforations}},
      {"crack_count", {page.crack_count, engine.crack_count}},
      {"microcracks", {page.microcracks, engine.microcracks}},
      {"branching_events", {page.branching_events, engine.branching_events}},
      {"fracture_length", {page.fracture_length, engine.fracture_length}},
      {"damage_weighted_length", {page.damage_weighted_length, engine.damage_weighted_length}},
      {"radial_reach", {page.radial_reach, engine.radial_reach}},
      {"breakdown_pressure", {page.breakdown_pressure, engine.breakdown_pressure}},
      {"input_work", {page.input_work, engine.input_work}},
      {"kinetic_energy", {page.kinetic_energy, engine.kinetic_energy}},
      {"strain_energy", {page.strain_energy, engine.strain_energy}},
      {"dissipated_energy", {page.dissipated_energy, engine.dissipated_energy}},
      {"tents", {static_cast<double>(page.tents), static_cast<double>(engine.tents)}},
  };
  int differ = 0;
  for (const auto& [name, v] : rows) {
    const bool ok = same(v.first, v.second);
    differ += ok ? 0 : 1;
    std::printf("%-24s %-24.17g %s\n", name, v.first, ok ? "= run_realisation" : "differs from run_realisation");
    if (!ok) std::printf("%-24s %-24.17g (run_realisation)\n", "", v.second);
  }
  for (const PerforationMetrics& p : page.perforations)
    std::printf("perforation %d: %s, fracture length %.4f m, activation at %.6g s\n", p.index,
                p.active ? "active" : "inactive", p.fracture_length, p.activation_time);
  return differ == 0 ? 0 : 1;
}
