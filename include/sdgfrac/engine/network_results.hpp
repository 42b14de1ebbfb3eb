#pragma once
// The network metrics of a finished realisation (docs/design.md, "Metrics"):
// perforation of every crack edge, network metrics and the activation times
// from the edges' damaged_at, with the options of network_options().
#include "sdgfrac/engine/realisation.hpp"

namespace sdgfrac {

/// Fills result.metrics' network part from result.cracks on `mesh`
/// (result.cracks' perforation indices too).
void finish_network_metrics(const RealisationSpec& spec, const mesh::Mesh& mesh, RealisationResult& result);

}  // namespace sdgfrac
