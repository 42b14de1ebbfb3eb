// The scalar metrics of docs/design.md, "Metrics" by name, in a fixed order (stores, JSON).
#include "sdgfrac/engine/realisation.hpp"

namespace sdgfrac {

std::vector<std::pair<std::string, double>> named_metrics(const Metrics& m) {
  return {
      {"active_perforations", m.active_perforations},
      {"crack_count", m.crack_count},
      {"microcracks", m.microcracks},
      {"branching_events", m.branching_events},
      {"fracture_length", m.fracture_length},
      {"damage_weighted_length", m.damage_weighted_length},
      {"radial_reach", m.radial_reach},
      {"breakdown_pressure", m.breakdown_pressure},
      {"input_work", m.input_work},
      {"kinetic_energy", m.kinetic_energy},
      {"strain_energy", m.strain_energy},
      {"dissipated_energy", m.dissipated_energy},
      {"energy_balance_error", m.energy_balance_error},
      {"weakest_strength", m.weakest_strength},
      {"tents", static_cast<double>(m.tents)},
      {"tetrahedra", static_cast<double>(m.tetrahedra)},
      {"triangles", static_cast<double>(m.triangles)},
      {"simulated_time", m.simulated_time},
      {"wall_time", m.wall_time},
      {"quasi_static_start", m.quasi_static_start},
      {"start_time", m.start_time},
      {"start_pressure", m.start_pressure},
      {"predicted_nucleation_pressure", m.predicted_nucleation_pressure},
      {"predicted_nucleation_vertex", m.predicted_nucleation_vertex},
      {"stop_reason", m.stop_reason},
      {"quiet_jumps", m.quiet_jumps},
      {"jumped_time", m.jumped_time},
      {"remeshes", m.remeshes},
      {"redone_segments", m.redone_segments},
      {"remesh_energy", m.remesh_energy},
  };
}

}  // namespace sdgfrac
