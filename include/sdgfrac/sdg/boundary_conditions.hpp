#pragma once
// Boundary conditions of the tent solve, all through boundary Riemann
// solutions (paper §2.1.1, docs/design.md, "Problem and defaults", "Formulation"), chosen per edge tag:
//  - traction: prescribed traction S (eq. (4) for one side): the wellbore
//    wall under p(t) (S = -p n), a traction-free boundary (S = 0), or the
//    in-situ traction on the outer boundary (OuterBoundary::traction);
//  - absorbing: bonded contact (eq. (3)) with a given exterior state (the
//    initial Kirsch state for the far field; an exact solution in tests).
// Perforation edges are interior edges: bonded (closed, in contact, the
// initial state) or pressurised faces (separation, eq. (4), S = -p n on
// both faces) unless an EdgeTargetModel overrides them.
#include <functional>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/elastic_state.hpp"

namespace sdgfrac::sdg {

enum class BoundaryKind { traction, absorbing };

struct BoundaryCondition {
  BoundaryKind kind = BoundaryKind::traction;
  /// traction: sigma n acting on the body at (x, t), n the outward unit normal.
  /// Empty: traction-free.
  std::function<Eigen::Vector2d(const mesh::Point& x, double t, const Eigen::Vector2d& n)> traction;
  /// absorbing: the exterior state at (x, t). Empty: at rest and stress-free.
  std::function<State(const mesh::Point& x, double t)> exterior;
  /// traction on a straight-sided boundary that stands in for a curved one
  /// (the wellbore's inscribed polygon for its circle): the outward unit
  /// normal c(x) of the true boundary at a facet point. The load traction(x,
  /// t, c) then acts on c, and the facet's target is sigma* n with sigma* the
  /// interior stress whose traction on c is replaced by the load
  /// (riemann.hpp's curved_boundary_traction). Empty: the facet is the boundary.
  std::function<Eigen::Vector2d(const mesh::Point& x)> true_normal;

  static BoundaryCondition traction_free() { return {}; }
  /// Pressure p(t) on the face: S = -p(t) n.
  static BoundaryCondition pressure(std::function<double(double)> p);
  static BoundaryCondition absorbing(std::function<State(const mesh::Point&, double)> exterior);
  /// Traction of a given stress field: S = sigma(x, t) n.
  static BoundaryCondition traction_of(std::function<State(const mesh::Point&, double)> field);
};

enum class PerforationFaces { bonded, pressurised };

struct BoundaryConditions {
  BoundaryCondition outer;     ///< EdgeTag::outer_boundary
  BoundaryCondition wellbore;  ///< EdgeTag::wellbore_wall
  PerforationFaces perforation = PerforationFaces::bonded;
  std::function<double(double)> perforation_pressure;  ///< p(t) for pressurised perforation faces

  const BoundaryCondition& on(mesh::EdgeTag tag) const {
    return tag == mesh::EdgeTag::wellbore_wall ? wellbore : outer;
  }
};

}  // namespace sdgfrac::sdg
