// The per-mesh objects of a realisation (realisation_stage.hpp).
#include "sdgfrac/engine/realisation_stage.hpp"

#include <utility>

#include "sdgfrac/engine/wellbore_boundary.hpp"

namespace sdgfrac {

fracture::GrowthOptions growth_options(const RealisationSpec& spec) {
  fracture::GrowthOptions options;
  options.max_misalignment = spec.nucleation.max_misalignment;
  options.max_tip_speed =
      spec.nucleation.max_tip_speed > 0 ? spec.nucleation.max_tip_speed : fracture::rayleigh_speed(spec.material);
  options.requests_on_outer_boundary = false;
  return options;
}

RealisationStage::RealisationStage(const RealisationSpec& spec, const mesh::Mesh& mesh,
                                   std::vector<double> vertex_strength, std::function<bool()> keep_going)
    : cracks(mesh, spec.damage, spec.loading, std::move(vertex_strength)),
      crack_model(cracks.state()),
      growth(cracks, growth_options(spec)),
      setup(wellbore_run_setup(spec, mesh)) {  // perforation faces: overridden by the crack model
  setup.after_tent = [this](const sdg::Tent& tent, const sdg::FrontSolution& front) { growth.check_tent(tent, front); };
  setup.edge_model = &crack_model;
  setup.predictor_corrector =
      spec.damage.predictor_corrector;  // re-solve tents with crack edges (docs/predictor-corrector.md)
  setup.keep_going = std::move(keep_going);
}

}  // namespace sdgfrac
