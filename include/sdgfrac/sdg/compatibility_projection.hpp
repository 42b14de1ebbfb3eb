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
  /// instead of continuity. Boundary edges: tau n = 0, on the true normal
  /// where the boundary condition has one (the curved wall). Factorises
  /// B G^-1 B^T once (sparse LDL^T).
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
