// The network metrics of a finished realisation (network_results.hpp).
#include "sdgfrac/engine/network_results.hpp"

#include "sdgfrac/engine/network_options.hpp"

namespace sdgfrac {

void finish_network_metrics(const RealisationSpec& spec, const mesh::Mesh& mesh, RealisationResult& result) {
  const fracture::NetworkOptions network = network_options(spec);
  Metrics& m = result.metrics;
  m.perforations.resize(static_cast<std::size_t>(spec.geometry.perforation_count));
  for (std::size_t k = 0; k < m.perforations.size(); ++k) m.perforations[k].index = static_cast<int>(k);
  fracture::assign_perforations(mesh, result.cracks, network);
  fracture::network_metrics(mesh, result.cracks, network, m);
  fracture::activation_from_damage_times(
      mesh, result.cracks, network, [&spec](double t) { return spec.loading.pressure(t); }, m);
}

}  // namespace sdgfrac
