#pragma once
// Static plane-strain linear elasticity on the wellbore mesh (docs/statics.md):
// continuous P1 / P2 Lagrange triangles (lagrange_space.hpp) with the
// perforations as free slits, traction loads (static_load.hpp), a sparse
// direct solve (Eigen's SimplicialLDLT).
//
//   div sigma = 0 in the body,  sigma = C eps(u),  sigma n = t on every face,
//   Galerkin:  K u = f,  K = sum_T int_T B^T D B dA,  f = sum_faces int N^T t ds,
//   D = [[lambda + 2 mu, lambda, 0], [lambda, lambda + 2 mu, 0], [0, 0, mu]]
// (plane strain, engineering shear strain gamma_xy = du_x/dy + du_y/dx).
//
// A pure traction problem fixes u only up to a rigid motion. The load is made
// self-equilibrated in the discrete sense (its rigid-motion components
// R^T f removed; their size before removal is reported as load_imbalance), the
// minimal pin set (both components of one vertex, one component of a
// second) makes K definite with zero reactions, and the rigid motion of the
// answer is then chosen by a gauge:
//  - outer_impedance: the rigid motion that leaves no net force or moment in
//    the outer boundary's dashpots, int_outer r_i . W u ds = 0 for the three
//    rigid motions r_i, W = Z_d n n^T + Z_s t t^T (eq. (2)). This is the slow
//    loading limit of the absorbing boundary: its traction on the response is
//    -W v, and with self-equilibrated loads and no inertia it must have no
//    resultant, so v = dp/dt u is free of rigid motion in this sense (and
//    the traction -W v itself, a load of the quasi-static start's steady
//    ramp, is then self-equilibrated; docs/quasi-static-start.md).
//  - zero_momentum: int rho r_i . u dA = 0 (a free body loaded from rest keeps
//    zero linear and angular momentum: the traction outer boundary).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sdgfrac/sdg/material.hpp"
#include "sdgfrac/statics/lagrange_space.hpp"
#include "sdgfrac/statics/static_load.hpp"
#include "sdgfrac/statics/triangle_locator.hpp"

namespace sdgfrac::statics {

enum class RigidBodyGauge { outer_impedance, zero_momentum };

/// A solved static field: displacement and stress anywhere in the mesh.
class StaticField {
 public:
  StaticField(std::shared_ptr<const LagrangeSpace> space, std::shared_ptr<const TriangleLocator> locator,
              const sdg::Material& material, Eigen::VectorXd nodal_displacement, double load_imbalance);

  const LagrangeSpace& space() const { return *space_; }
  /// Nodal displacements (u_x, u_y) of node n at entries 2 n, 2 n + 1 [m].
  const Eigen::VectorXd& nodal_displacement() const { return u_; }
  /// |R^T f| / (sum of |f| entries) before the load was made self-equilibrated.
  double load_imbalance() const { return load_imbalance_; }

  /// u at barycentric point L of triangle t [m].
  Eigen::Vector2d displacement(int t, const Eigen::Vector3d& L) const;
  /// (sigma_xx, sigma_yy, sigma_xy) = D B(L) u_t at barycentric point L of triangle t [Pa].
  Eigen::Vector3d stress(int t, const Eigen::Vector3d& L) const;
  /// Triangle t's stress at its vertex v (a vertex of t).
  Eigen::Vector3d vertex_stress(int v, int t) const;
  /// Stress at vertex v averaged over its star, weighted by triangle area.
  /// On a slit vertex this mixes both faces' values: use the per-triangle
  /// value or side_stress for a face.
  Eigen::Vector3d vertex_stress(int v) const;
  /// Area-weighted average at vertex v over the triangles of v's star that
  /// share node `node` (one face of a slit).
  Eigen::Vector3d side_stress(int v, int node) const;
  /// Displacement at vertex v averaged over its nodes (both faces of a slit).
  Eigen::Vector2d vertex_displacement(int v) const;
  /// Stress / displacement at any point of the mesh (located by TriangleLocator);
  /// throws std::out_of_range for a point outside the mesh.
  Eigen::Vector3d stress_at(const mesh::Point& x) const;
  Eigen::Vector2d displacement_at(const mesh::Point& x) const;

 private:
  std::shared_ptr<const LagrangeSpace> space_;
  std::shared_ptr<const TriangleLocator> locator_;
  Eigen::Matrix3d D_;
  Eigen::VectorXd u_;
  double load_imbalance_ = 0;
  MeshLocation located(const mesh::Point& x) const;
};

/// The stiffness of one mesh and material, assembled and factorised once;
/// solve() for any number of loads.
class StaticProblem {
 public:
  /// `slit`: the cut edges (empty: the perforation edges), see LagrangeSpace.
  StaticProblem(const mesh::Mesh& mesh, const sdg::Material& material, int order, std::vector<bool> slit = {});
  ~StaticProblem();
  StaticProblem(const StaticProblem&) = delete;
  StaticProblem& operator=(const StaticProblem&) = delete;

  StaticField solve(const StaticLoad& load, RigidBodyGauge gauge = RigidBodyGauge::outer_impedance) const;

  const LagrangeSpace& space() const { return *space_; }
  int dof_count() const { return 2 * space_->node_count(); }

 private:
  struct Factorisation;
  std::shared_ptr<const LagrangeSpace> space_;
  std::shared_ptr<const TriangleLocator> locator_;
  sdg::Material material_;
  std::vector<int> free_index_;  ///< dof -> row of the reduced system, -1 for a pinned dof
  std::unique_ptr<Factorisation> factorisation_;
};

/// Plane-strain elasticity matrix D (Voigt, engineering shear).
Eigen::Matrix3d plane_strain_elasticity(const sdg::Material& material);

/// Element stiffness int_T B^T D B dA of triangle t (2 local_nodes square,
/// dofs ordered u_x, u_y per local node), by the degree-2 three-point rule.
Eigen::MatrixXd element_stiffness(const LagrangeSpace& space, int t, const Eigen::Matrix3d& D);

/// The load vector f = sum over loaded faces of int N^T t ds (3-point
/// Gauss-Legendre per face; both faces of a slit edge, each with its own
/// outward normal and nodes).
Eigen::VectorXd load_vector(const LagrangeSpace& space, const StaticLoad& load);

}  // namespace sdgfrac::statics
