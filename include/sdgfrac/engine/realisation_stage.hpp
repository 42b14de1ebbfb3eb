#pragma once
// The objects of a realisation that live on one space mesh: the crack
// interfaces (perforations pressurised, debonded, with contact), their model
// in the tent kernel, crack growth (nucleation and propagation at every
// pitched vertex, Fig. 2) and the SDG run's setup with those wired in.
// run_realisation has one; an h-adaptive run (adaptive_realisation.hpp) one
// per working mesh.
#include <functional>
#include <vector>

#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/fracture/crack_edge_model.hpp"
#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"

namespace sdgfrac {

/// Growth options of `spec`: its misalignment bound and tip-speed limit (by
/// default the Rayleigh speed, docs/fracture.md); no requests on the outer
/// boundary, which stands for the far field.
fracture::GrowthOptions growth_options(const RealisationSpec& spec);

class RealisationStage {
 public:
  /// `spec` and `mesh` must outlive the stage. `vertex_strength`: s_bar per
  /// vertex of `mesh` (strength.hpp).
  RealisationStage(const RealisationSpec& spec, const mesh::Mesh& mesh, std::vector<double> vertex_strength,
                   std::function<bool()> keep_going);
  RealisationStage(const RealisationStage&) = delete;
  RealisationStage& operator=(const RealisationStage&) = delete;

  fracture::CrackInterface cracks;
  fracture::CrackEdgeModel crack_model;
  fracture::CrackGrowth growth;
  sdg::RunSetup setup;  ///< wellbore_run_setup with the crack model, growth check and keep_going
};

}  // namespace sdgfrac
