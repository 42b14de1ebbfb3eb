// Boundary conditions and initial state of the wellbore problem.
#include "sdgfrac/engine/wellbore_boundary.hpp"

#include "sdgfrac/sdg/kirsch.hpp"

namespace sdgfrac {

sdg::BoundaryConditions wellbore_boundary(const RealisationSpec& spec) {
  const InSituStress in_situ = spec.in_situ;
  const double a = spec.geometry.wellbore_radius;
  auto kirsch = [in_situ, a](const mesh::Point& x, double) { return sdg::kirsch_state(in_situ, a, x); };
  const Loading loading = spec.loading;
  sdg::BoundaryConditions bc;
  bc.outer = spec.numerics.outer_boundary == OuterBoundary::absorbing ? sdg::BoundaryCondition::absorbing(kirsch)
                                                                      : sdg::BoundaryCondition::traction_of(kirsch);
  bc.wellbore = sdg::BoundaryCondition::pressure([loading](double t) { return loading.pressure(t); });
  if (spec.numerics.curved_wall) bc.wellbore.true_normal = wellbore_wall_normal;
  bc.perforation = sdg::PerforationFaces::pressurised;
  bc.perforation_pressure = [loading](double t) { return loading.pressure(t); };
  return bc;
}

sdg::State wellbore_initial_state(const RealisationSpec& spec, const mesh::Point& x) {
  return sdg::kirsch_state(spec.in_situ, spec.geometry.wellbore_radius, x);
}

sdg::RunSetup wellbore_run_setup(const RealisationSpec& spec, const mesh::Mesh& mesh) {
  sdg::RunSetup setup;
  setup.mesh = &mesh;
  setup.material = spec.material;
  setup.order = spec.numerics.order;
  setup.safety = spec.numerics.causality_safety;
  setup.threads = spec.numerics.threads;
  setup.energy_audit = spec.numerics.energy_audit;
  setup.boundary = wellbore_boundary(spec);
  setup.initial = [&spec](const mesh::Point& x) { return wellbore_initial_state(spec, x); };
  return setup;
}

}  // namespace sdgfrac
