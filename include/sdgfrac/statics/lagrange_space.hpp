#pragma once
// Continuous P1 / P2 Lagrange triangles on the engine's wellbore mesh for the
// static elasticity solve (docs/statics.md), with slits: the perforation
// edges (and any other edge marked as a slit) are cut, so that their two
// faces move independently and each carries its own traction.
//
// Nodes. A vertex of the mesh gives one node per "side": the triangles of its
// star are grouped into the connected pieces left when the star is cut along
// the slit edges incident to the vertex. An ordinary vertex has one piece; a
// vertex inside a perforation two; a perforation tip one (the slit closes
// there); the root of a perforation on the wall two (the wall already opens
// the star). For p = 2 every edge also has a mid-edge node, one per face on a
// slit edge (one per triangle).
//
// Shape functions in barycentric coordinates L = (L_0, L_1, L_2) of triangle t
// (local node i = vertex i, local node 3 + i = mid-point of the edge opposite
// vertex i, between vertices j = i+1 and k = i+2):
//   p = 1:  N_i = L_i
//   p = 2:  N_i = L_i (2 L_i - 1),   N_{3+i} = 4 L_j L_k
#include <Eigen/Core>
#include <array>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::statics {

class LagrangeSpace {
 public:
  static constexpr int max_local_nodes = 6;

  /// Space of order 1 or 2 on `mesh`; `slit[e]` marks the cut edges (empty:
  /// the perforation edges). Throws std::invalid_argument for another order,
  /// a slit list of the wrong size or a slit edge on the domain boundary.
  LagrangeSpace(const mesh::Mesh& mesh, int order, std::vector<bool> slit = {});

  const mesh::Mesh& mesh() const { return mesh_; }
  int order() const { return order_; }
  int local_nodes() const { return order_ == 1 ? 3 : 6; }
  int node_count() const { return static_cast<int>(node_position_.size()); }
  bool is_slit(int edge) const { return slit_[edge]; }

  /// Global node of local node i (0..local_nodes()-1) of triangle t.
  int node(int t, int i) const { return triangle_nodes_[t][i]; }
  /// Position of a node (its vertex, or the mid-point of its edge).
  const mesh::Point& node_position(int n) const { return node_position_[n]; }
  /// Mesh vertex a vertex node belongs to (-1 for a mid-edge node).
  int node_vertex(int n) const { return node_vertex_[n]; }
  /// The vertex nodes of vertex v, one per side (1 or 2 for the wellbore mesh).
  std::vector<int> vertex_nodes(int v) const;

  /// Shape function values at barycentric point L.
  Eigen::Matrix<double, max_local_nodes, 1> shape(const Eigen::Vector3d& L) const;
  /// Cartesian gradients (rows: local nodes; columns: d/dx, d/dy) in triangle t at L.
  Eigen::Matrix<double, max_local_nodes, 2> shape_gradients(int t, const Eigen::Vector3d& L) const;
  /// Cartesian gradients of the barycentric coordinates of t (rows: L_0, L_1, L_2).
  Eigen::Matrix<double, 3, 2> barycentric_gradients(int t) const;

  /// Local nodes of triangle t on its side opposite vertex i, in the order of
  /// the 1D shape functions of edge_shape: vertex j = i+1, vertex k = i+2
  /// [, mid-edge node]. p + 1 entries.
  std::array<int, 3> side_local_nodes(int i) const;
  /// 1D shape functions along a side at s in [0, 1] from vertex j to vertex k:
  /// p = 1: (1 - s, s);  p = 2: ((1 - s)(1 - 2 s), s (2 s - 1), 4 s (1 - s)).
  Eigen::Vector3d edge_shape(double s) const;

 private:
  const mesh::Mesh& mesh_;
  int order_;
  std::vector<bool> slit_;
  std::vector<std::array<int, max_local_nodes>> triangle_nodes_;
  std::vector<mesh::Point> node_position_;
  std::vector<int> node_vertex_;
  std::vector<int> vertex_node_offset_, vertex_node_list_;
};

}  // namespace sdgfrac::statics
