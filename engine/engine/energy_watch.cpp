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
