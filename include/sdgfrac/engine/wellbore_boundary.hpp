#pragma once
// Boundary conditions of the paper's wellbore problem (docs/design.md, "Problem and defaults", issue 3):
// pressure p(t) = p_max min(t / t_r, 1) on the wall and on the perforation
// faces; the far field absorbing against the Kirsch state (or carrying its
// traction). Shared by run_realisation and the benchmarks, so that the runs
// with and without fracture see the same loading.
#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/sdg/boundary_conditions.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"

namespace sdgfrac {

/// Outward unit normal of the body on the wellbore's circle |x| = a about the
/// origin (into the hole), at the point of the circle that x stands for: the
/// true normal of the wall polygon's chords (docs/formulation.md, "Curved wall").
inline Eigen::Vector2d wellbore_wall_normal(const mesh::Point& x) { return -x.normalized(); }

/// The boundary conditions of `spec`'s wellbore problem. Perforation faces
/// are pressurised by the kernel; a crack-interface model overrides them.
sdg::BoundaryConditions wellbore_boundary(const RealisationSpec& spec);

/// The Kirsch in-situ state (zero velocity) of `spec` at x: the initial state.
sdg::State wellbore_initial_state(const RealisationSpec& spec, const mesh::Point& x);

/// The elastodynamic run of `spec`'s wellbore problem on `mesh`: material,
/// order, causality safety, threads, wellbore_boundary and the Kirsch
/// initial state; no crack model (the caller adds it). `spec` must outlive
/// the run (the initial state reads it).
sdg::RunSetup wellbore_run_setup(const RealisationSpec& spec, const mesh::Mesh& mesh);

}  // namespace sdgfrac
