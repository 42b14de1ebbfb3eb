#pragma once
// The crack-network options of a realisation (docs/fracture.md, "Activation"):
// built in one place, so that the final metrics and the stop rule that waits
// for the breakdown count the same perforation activations.
#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/fracture/crack_metrics.hpp"

namespace sdgfrac {

inline fracture::NetworkOptions network_options(const RealisationSpec& spec) {
  fracture::NetworkOptions options;
  options.activation_length = spec.activation_length;
  options.wellbore_radius = spec.geometry.wellbore_radius;
  options.process_zone_length = spec.near_tip_process_zone();
  return options;
}

}  // namespace sdgfrac
