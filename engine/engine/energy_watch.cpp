// What a realisation records on its flat fronts (energy_watch.hpp).
#include "sdgfrac/engine/energy_watch.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sdgfrac/engine/quiet_jump.hpp"
#include "sdgfrac/fracture/crack_interface_state.hpp"

namespace sdgfrac {

void EnergyWatch::record(const sdg::ElastodynamicsRun& run, double t) {
  sdg::FrontEnergy e = run.energy();
  if (!std::isfinite(e.kinetic) || !std::isfinite(e.strain))
    throw std::runtime_error("non-finite energy at t = " + std::to_string(t) + " s (solution blew up)");
  history.push_back({t, work_offset + run.boundary_work() + cracks->fluid_work(), e.kinetic, e.strain - initial_strain,
                     cracks->dissipated_energy()});
}

void EnergyWatch::flat_front(const sdg::ElastodynamicsRun& run, double t) {
  record(run, t);
  if (next) next->flat_front(run, t);
  if (jump) jump->on_flat_front(run, t);
}

sdg::FrontEnergy EnergyWatch::finish(const sdg::ElastodynamicsRun& run, Metrics& m) const {
  const sdg::FrontEnergy final_energy = run.energy();
  m.kinetic_energy = final_energy.kinetic;
  m.strain_energy = final_energy.strain - initial_strain;
  m.input_work = work_offset + run.boundary_work() + cracks->fluid_work();
  m.dissipated_energy = cracks->dissipated_energy();
  const double balance = m.input_work - (m.kinetic_energy + m.strain_energy + m.dissipated_energy) + m.remesh_energy;
  m.energy_balance_error = std::abs(m.input_work) > 0 ? std::abs(balance) / std::abs(m.input_work) : not_computed;
  return final_energy;
}

std::vector<double> recording_times(const RealisationSpec& spec, double start_time, const StopRules& stop_rules) {
  std::vector<double> flat_times = spec.output.snapshot_times;
  const double interval = spec.output.energy_interval > 0 ? spec.output.energy_interval : spec.numerics.end_time / 40;
  for (int k = 1; k * interval < spec.numerics.end_time * (1 - 1e-12); ++k) flat_times.push_back(k * interval);
  for (double t : stop_rules.check_times(start_time, spec.numerics.end_time)) flat_times.push_back(t);
  std::erase_if(flat_times, [start_time](double t) { return t <= start_time; });  // before a quasi-static start
  std::sort(flat_times.begin(), flat_times.end());
  flat_times.erase(std::unique(flat_times.begin(), flat_times.end()), flat_times.end());
  return flat_times;
}

}  // namespace sdgfrac
