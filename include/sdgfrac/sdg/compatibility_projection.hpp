#pragma once
// Compatibility projection on a flat front (docs/formulation.md,
// "Compatibility projection").
//
// In velocity-stress form every self-equilibrated stress with v = 0 is a
// stationary state of the discrete scheme, compatible or not. Such a field
// tau (piecewise P_p, div tau = 0 in every triangle, tau n continuous across
// bonded edges, tau n = 0 on the boundary and on free faces) exerts no force:
// adding it to the front leaves every later velocity unchanged. In the
// continuum no such field is part of a solution: a compatible stress
// C eps(u) is orthogonal to every one of them in the compliance inner product
// (int tau : S C eps(u) = int tau : eps(u) = boundary terms = 0), so the
// exact solution has no component in that space T. The discrete scheme does:
// consistency errors at the wall accumulate there, and under a held load
// the front settles on "static state + a member of T" (docs/verification-sdg.md).
//
// The projection removes that component: sigma <- sigma - Pi_T sigma, the
// S-orthogonal projection onto T. With B the constraint operator whose
// kernel is T (weak divergence per triangle, weak traction jumps per bonded
// edge, weak tractions on boundaries and free faces) and G the compliance
// mass matrix,
//     sigma_new = G^-1 B^T lambda,   (B G^-1 B^T) lambda = B sigma,
// i.e. the stress of a hybrid displacement lambda (element and edge
// displacements), the complementary-energy minimiser with the same forces.
// It removes the strain energy (1/2) |Pi_T sigma|_G^2 and never adds any.
//
// The same minimiser with the forces of the loads instead of a front's gives
// the scheme's own stationary states (nearest_stationary): with v = 0 the upwind
// fluxes are the traces themselves exactly when sigma n is continuous across
// bonded edges and equals the load on the boundary and on free faces, and the
// volume terms vanish when div sigma = 0 in every triangle; B sigma = f is
// that set of stationary states (docs/formulation.md, "Stationary state of
// the scheme").
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/boundary_conditions.hpp"
#include "sdgfrac/sdg/elastic_state.hpp"
#include "sdgfrac/sdg/front_solution.hpp"

namespace sdgfrac::sdg {

class CompatibilityProjection {
 public:
  /// `free_faces[e]` (interior edges; size edge_count()): the edge's two faces
  /// carry their own traction (pressurised perforation faces, crack edges
  /// whose targets an edge model supplies), so T asks tau n = 0 on each face
  /// instead of continuity. Boundary edges: tau n = 0, or M tau c = 0 on the
  /// true normal where the boundary condition has one (the curved wall), as
  /// the scheme's target there departs from the facet's traction. Factorises
  /// B G^-1 B^T once (sparse LDL^T).
  /// `mesh` must outlive the projection.
  CompatibilityProjection(const mesh::Mesh& mesh, const ElasticMedium& medium, int order,
                          const BoundaryConditions& boundary, std::vector<char> free_faces);
  ~CompatibilityProjection();
  CompatibilityProjection(const CompatibilityProjection&) = delete;
  CompatibilityProjection& operator=(const CompatibilityProjection&) = delete;

  const std::vector<char>& free_faces() const { return free_faces_; }
  std::size_t constraint_count() const;

  /// sigma <- sigma - Pi_T sigma on every triangle of a flat front (velocities
  /// untouched). Returns the strain energy removed, (1/2) |Pi_T sigma|_G^2 >= 0 [J/m].
  double apply(FrontSolution& front) const;

  /// B sigma for the stresses on `front`: the weak divergences and traction
  /// (jumps) of its constraints (tests: unchanged by apply()).
  Eigen::VectorXd constraints(const FrontSolution& front) const;

  /// f: the constraint values of the stationary states under `boundary` at
  /// time t. Divergences and bonded jumps 0; boundary edges the load (traction
  /// condition: traction(x, t, c) on the row's normal c, the true normal where
  /// there is one) or the exterior state's traction (absorbing condition: at
  /// v = 0 its flux is the mean of the two tractions, stationary when they
  /// agree); free faces -p(t) n for pressurised perforations, 0 otherwise.
  Eigen::VectorXd stationary_forces(const BoundaryConditions& boundary, double t) const;

  /// Moves the stress on `front` to the nearest (in the energy norm |.|_G)
  /// stress with B sigma = f, sigma + G^-1 B^T (B G^-1 B^T)^-1 (f - B sigma),
  /// and sets v = 0. With f = stationary_forces(...): the scheme's stationary
  /// state under those loads nearest to the front's stress; from a zero front,
  /// the complementary-energy minimiser among them.
  void nearest_stationary(const Eigen::VectorXd& forces, FrontSolution& front) const;

 private:
  struct Impl;
  std::vector<char> free_faces_;
  std::unique_ptr<Impl> impl_;
};

/// The free-face flags of the wellbore problem's edges for a projection:
/// pressurised perforation faces, and every edge `overridden` says an edge
/// model supplies (may be empty: no model).
std::vector<char> free_face_flags(const mesh::Mesh& mesh, const BoundaryConditions& boundary,
                                  const std::function<bool(int)>& overridden);

}  // namespace sdgfrac::sdg
