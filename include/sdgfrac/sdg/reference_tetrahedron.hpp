#pragma once
// Geometry-independent data of the degree-p Bernstein basis on the reference
// spacetime tetrahedron, computed once by quadrature (exact: every integrand
// is a polynomial of degree <= 2p).
//
// Vertex numbering of a tent's tetrahedron over the front triangle (V, A, B)
// (counter-clockwise, V the pitched vertex):
//   P0 = V@t_bottom, P1 = A@tau(A), P2 = B@tau(B), P3 = V@t_top.
// Face k is the face opposite P_k: face 3 = (P0, P1, P2) the inflow facet
// (old front), face 0 = (P1, P2, P3) the outflow facet (new front), face 2 =
// (P0, P1, P3) the vertical facet over edge VA, face 1 = (P0, P2, P3) the
// vertical facet over edge VB. The neighbour across VA is (V, C, A), where
// VA is its face 1: the l-th face function of face 2 here and of face 1
// there are the same polynomial on the shared facet.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "sdgfrac/sdg/bernstein_basis.hpp"

namespace sdgfrac::sdg {

template <int P>
struct ReferenceTetrahedron {
  static constexpr int nb = tet_basis_size(P);       ///< basis functions per tetrahedron
  static constexpr int nf = triangle_basis_size(P);  ///< basis functions per face
  using BasisMatrix = Eigen::Matrix<double, nb, nb>;
  using FaceMatrix = Eigen::Matrix<double, nf, nf>;

  /// derivative[m](i, j) = (1/|K_ref|) int phi_i d(phi_j)/d(xi_{m+1}), m = 0..2.
  std::array<BasisMatrix, 3> derivative;
  /// (1/|f|) int_f psi_l psi_m for the face basis psi (any face, any triangle).
  FaceMatrix face_mass;
  /// face_functions[k][l]: the tet basis function that restricts to face
  /// function l of face k (face multi-index over the face's vertices in
  /// ascending order); all other tet functions vanish on face k.
  std::array<std::array<int, nf>, 4> face_functions;
  /// Position in the mesh triangle's trace basis (over v0, v1, v2) of face
  /// function l of the bottom (face 3) and top (face 0) face, for V = v_r.
  std::array<std::array<int, nf>, 3> bottom_to_mesh, top_to_mesh;

  /// Quadrature on each face (exact to degree 2p + 2): tet barycentric
  /// points, weights summing to 1, and face basis values (nf x points).
  struct FaceRule {
    std::vector<Eigen::Vector4d> points;
    std::vector<double> weights;
    Eigen::Matrix<double, nf, Eigen::Dynamic> face_basis;
  };
  std::array<FaceRule, 4> face_rules;

  ReferenceTetrahedron();
  /// The one instance per degree (immutable after construction; thread-safe).
  static const ReferenceTetrahedron& get() {
    static const ReferenceTetrahedron instance;
    return instance;
  }
};

extern template struct ReferenceTetrahedron<1>;
extern template struct ReferenceTetrahedron<2>;
extern template struct ReferenceTetrahedron<3>;

}  // namespace sdgfrac::sdg
