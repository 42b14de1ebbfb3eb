// run_realisation (docs/design.md, "Entry point"): one realisation of the wellbore problem, from
// the spec to the metrics. Mesh -> strength field (12) -> crack interfaces
// (perforations: pressurised, debonded, with contact) -> causal SDG run from
// the Kirsch state -> crack-network metrics and energies.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "sdgfrac/engine/adaptive_realisation.hpp"
#include "sdgfrac/engine/energy_watch.hpp"
#include "sdgfrac/engine/field_recorder.hpp"
#include "sdgfrac/engine/network_results.hpp"
#include "sdgfrac/engine/quasi_static_start.hpp"
#include "sdgfrac/engine/quiet_jump.hpp"
#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/engine/realisation_stage.hpp"
#include "sdgfrac/engine/stop_rules.hpp"
#include "sdgfrac/engine/wellbore_boundary.hpp"
#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/fracture/strength.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"

namespace sdgfrac {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

RealisationResult run_realisation(const RealisationSpec& spec, Observer* observer) {
  const Clock::time_point start = Clock::now();
  RealisationResult result;

  mesh::MeshOptions mesh_options = spec.mesh;
  mesh_options.perturbation_seed = spec.seeds.mesh;  // the one mesh seed, seeds.mesh (0: not perturbed)
  const double limit = spec.numerics.wall_time_limit;
  bool over_time = false;
  // The wall-time limit and the caller's stop cover meshing as well as the solve.
  auto keep_going = [observer, limit, start, &over_time] {
    if (limit > 0 && seconds_since(start) > limit) {
      over_time = true;
      return false;
    }
    return observer ? observer->keep_going() : true;
  };
  try {
    result.mesh = mesh::make_wellbore_mesh(spec.geometry, mesh_options, keep_going);
  } catch (const mesh::MeshingStopped&) {
    if (over_time) throw RunAborted("wall-time limit of " + std::to_string(limit) + " s reached while meshing");
    throw RunAborted("stopped by the caller while meshing");
  }
  const mesh::Mesh& mesh = result.mesh;

  result.vertex_strength = fracture::sample_strength_field(mesh, spec.nucleation, spec.seeds.strength);
  result.metrics.weakest_strength = *std::min_element(result.vertex_strength.begin(), result.vertex_strength.end());
  result.metrics.triangles = static_cast<std::int64_t>(mesh.triangle_count());

  if (spec.numerics.adaptive_mesh) {  // adaptive_realisation.hpp
    if (!run_adaptive_realisation(spec, result, keep_going)) {
      if (over_time) throw RunAborted("wall-time limit of " + std::to_string(limit) + " s reached");
      throw RunAborted("stopped by the caller");
    }
    result.metrics.wall_time = seconds_since(start);
    if (observer) observer->progress(result.metrics.simulated_time, result.metrics.tents);
    return result;
  }
  RealisationStage stage(spec, mesh, result.vertex_strength, keep_going);
  fracture::CrackInterface& cracks = stage.cracks;
  fracture::CrackGrowth& growth = stage.growth;
  sdg::RunSetup& setup = stage.setup;

  // Quasi-static start (docs/quasi-static-start.md): the run begins at t_0,
  // where p = gamma p_1, from the static state.
  std::unique_ptr<QuasiStaticField> quasi_static;
  if (quasi_static_start_requested(spec)) {
    quasi_static = std::make_unique<QuasiStaticField>(spec, mesh);
    const QuasiStaticRecord plan = plan_quasi_static_start(
        spec, *quasi_static, predict_first_nucleation(*quasi_static, result.vertex_strength, spec));
    apply_quasi_static_start(plan, *quasi_static, spec, setup, cracks.state());
    record_quasi_static_start(plan, result);
  }
  const double start_time = setup.start_time;
  // Stop rules (stop_rules.hpp), checked on flat fronts.
  StopRules stop_rules(spec, mesh, cracks, growth);
  // Quiet-stretch jump (quiet_jump.hpp): the run goes on in segments, each
  // from the flat front a jump lands on.
  QuietJumpPlanner jump(spec, mesh, cracks, growth, stop_rules, start_time);
  // The fronts only the jump asks for do not check the stop rules: a jumped
  // run stops on the fronts the run without jumps would stop on.
  std::vector<double> planner_only;
  setup.stop_at_flat = [&stop_rules, &jump, &planner_only](double t) {
    if (stop_rules.active() && !std::binary_search(planner_only.begin(), planner_only.end(), t) &&
        stop_rules.should_stop(t)) {
      jump.disarm();
      return true;
    }
    return jump.armed();
  };

  auto run = std::make_unique<sdg::ElastodynamicsRun>(setup);
  const sdg::FrontEnergy initial = run->energy();
  EnergyWatch watch;
  watch.cracks = &cracks.state();
  watch.initial_strain = initial.strain;
  watch.history.push_back({start_time, 0.0, initial.kinetic, 0.0, 0.0});
  if (jump.enabled()) watch.jump = &jump;
  std::vector<double> flat_times = recording_times(spec, start_time, stop_rules);
  for (double t : jump.flat_times(start_time, spec.numerics.end_time))
    if (!std::binary_search(flat_times.begin(), flat_times.end(), t)) planner_only.push_back(t);
  std::sort(planner_only.begin(), planner_only.end());
  flat_times.insert(flat_times.end(), planner_only.begin(), planner_only.end());
  std::sort(flat_times.begin(), flat_times.end());
  std::vector<double> snapshot_times = spec.output.snapshot_times;
  snapshot_times.push_back(spec.numerics.end_time);
  FieldRecorder fields(cracks, snapshot_times);  // output.fields (field_recorder.hpp)
  if (spec.output.fields) {
    fields.record(*run, 0.0);
    watch.next = &fields;
  }
  sdg::PitchStatistics stats{};
  for (;;) {
    const sdg::PitchStatistics segment = run->run(spec.numerics.end_time, flat_times, &watch);
    stats.tents += segment.tents;
    stats.tetrahedra += segment.tetrahedra;
    if (run->stopped() || !jump.armed()) break;
    const QuietJumpPlanner::Landing landing = jump.land(*run);
    watch.work_offset += run->boundary_work() + landing.boundary_work;
    setup.start_time = landing.to;
    setup.initial_coefficients = landing.front;
    std::erase_if(flat_times, [&landing](double t) { return t <= landing.to; });
    run = std::make_unique<sdg::ElastodynamicsRun>(setup);
    watch.record(*run, landing.to);
  }
  if (run->stopped()) {
    if (over_time) throw RunAborted("wall-time limit of " + std::to_string(limit) + " s reached");
    throw RunAborted("stopped by the caller");
  }

  Metrics& m = result.metrics;
  m.tents = stats.tents;
  m.tetrahedra = stats.tetrahedra;
  m.simulated_time = run->final_time();
  m.stop_reason = static_cast<int>(run->ended_by_stop_rule() ? stop_rules.record().reason : StopReason::end_time);
  m.quiet_jumps = jump.jumps();
  m.jumped_time = jump.jumped_time();
  result.jump_decisions = jump.decisions();
  const sdg::FrontEnergy final_energy = watch.finish(*run, m);
  if (spec.numerics.energy_audit) {
    EnergyAudit& a = result.energy_audit;
    a.computed = true;
    a.numerical_dissipation = run->numerical_dissipation();
    a.interface_work = run->interface_work();
    for (double d : run->ledger().inflow_dissipation) a.inflow_dissipation += d;
    for (int e : cracks.crack_set().crack_edges()) a.crack_facet_dissipation += run->ledger().facet_dissipation[e];
    // Wall work = Delta(K + U) + numerical dissipation + interface work (the interface's s*.w holds the fluid work).
    a.closure =
        run->boundary_work() - (final_energy.total() - initial.total()) - a.numerical_dissipation - a.interface_work;
    a.interface_bookkeeping = (m.dissipated_energy - cracks.state().fluid_work()) - a.interface_work;
  }

  result.energy_history = std::move(watch.history);
  result.field_snapshots = fields.take();

  result.growth_events = growth.events();
  result.deferred_growth = growth.deferred();
  result.cracks = cracks.network();
  finish_network_metrics(spec, mesh, result);
  m.wall_time = seconds_since(start);
  if (observer) observer->progress(m.simulated_time, m.tents);
  return result;
}

}  // namespace sdgfrac
