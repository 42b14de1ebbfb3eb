// Node numbering with slits, and the P1 / P2 shape functions (lagrange_space.hpp).
#include "sdgfrac/statics/lagrange_space.hpp"

#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

namespace sdgfrac::statics {
namespace {

int local_index(const mesh::Mesh& m, int t, int v) {
  for (int i = 0; i < 3; ++i)
    if (m.triangles[t][i] == v) return i;
  throw std::logic_error("statics: vertex not in its star triangle");
}

int find_root(std::map<int, int>& parent, int t) {
  while (parent[t] != t) t = parent[t] = parent[parent[t]];
  return t;
}

}  // namespace

LagrangeSpace::LagrangeSpace(const mesh::Mesh& m, int order, std::vector<bool> slit)
    : mesh_(m), order_(order), slit_(std::move(slit)) {
  if (order != 1 && order != 2)
    throw std::invalid_argument("statics: order " + std::to_string(order) + " (only 1 and 2)");
  if (slit_.empty()) {
    slit_.assign(m.edge_count(), false);
    for (std::size_t e = 0; e < m.edge_count(); ++e) slit_[e] = m.edges[e].tag == mesh::EdgeTag::perforation;
  }
  if (slit_.size() != m.edge_count()) throw std::invalid_argument("statics: slit list size differs from edge count");
  for (std::size_t e = 0; e < m.edge_count(); ++e)
    if (slit_[e] && m.edges[e].triangles[1] < 0)
      throw std::invalid_argument("statics: boundary edge " + std::to_string(e) + " marked as a slit");

  triangle_nodes_.assign(m.triangle_count(), {-1, -1, -1, -1, -1, -1});
  vertex_node_offset_.assign(m.vertex_count() + 1, 0);
  // Vertex nodes: one per piece of the star cut along the slit edges at v.
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    std::map<int, int> parent;
    for (int k = m.vertex_triangle_offset[v]; k < m.vertex_triangle_offset[v + 1]; ++k)
      parent[m.vertex_triangles[k]] = m.vertex_triangles[k];
    for (int k = m.vertex_edge_offset[v]; k < m.vertex_edge_offset[v + 1]; ++k) {
      const mesh::Edge& e = m.edges[m.vertex_edges[k]];
      if (slit_[m.vertex_edges[k]] || e.triangles[1] < 0) continue;
      parent[find_root(parent, e.triangles[0])] = find_root(parent, e.triangles[1]);
    }
    std::map<int, int> piece_node;
    for (auto& [t, p] : parent) {
      const int root = find_root(parent, t);
      auto [it, fresh] = piece_node.try_emplace(root, node_count());
      if (fresh) {
        node_position_.push_back(m.vertices[v]);
        node_vertex_.push_back(static_cast<int>(v));
        vertex_node_list_.push_back(it->second);
      }
      triangle_nodes_[t][local_index(m, t, static_cast<int>(v))] = it->second;
    }
    vertex_node_offset_[v + 1] = static_cast<int>(vertex_node_list_.size());
  }
  if (order_ == 1) return;
  // Mid-edge nodes: one per edge, one per face on a slit.
  for (std::size_t e = 0; e < m.edge_count(); ++e) {
    const mesh::Edge& edge = m.edges[e];
    const mesh::Point mid = 0.5 * (m.vertices[edge.vertices[0]] + m.vertices[edge.vertices[1]]);
    int shared = -1;
    for (int side = 0; side < 2; ++side) {
      const int t = edge.triangles[side];
      if (t < 0) continue;
      int n = shared;
      if (n < 0 || slit_[e]) {
        n = node_count();
        node_position_.push_back(mid);
        node_vertex_.push_back(-1);
        shared = n;
      }
      for (int i = 0; i < 3; ++i)
        if (m.triangle_edges[t][i] == static_cast<int>(e)) triangle_nodes_[t][3 + i] = n;
    }
  }
}

std::vector<int> LagrangeSpace::vertex_nodes(int v) const {
  return {vertex_node_list_.begin() + vertex_node_offset_[v], vertex_node_list_.begin() + vertex_node_offset_[v + 1]};
}

Eigen::Matrix<double, LagrangeSpace::max_local_nodes, 1> LagrangeSpace::shape(const Eigen::Vector3d& L) const {
  Eigen::Matrix<double, max_local_nodes, 1> N = Eigen::Matrix<double, max_local_nodes, 1>::Zero();
  if (order_ == 1) {
    N.head<3>() = L;
    return N;
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    N[i] = L[i] * (2 * L[i] - 1);
    N[3 + i] = 4 * L[j] * L[k];
  }
  return N;
}

Eigen::Matrix<double, 3, 2> LagrangeSpace::barycentric_gradients(int t) const {
  // grad L_i = rot90(x_k - x_j) / (2 A), with (j, k) = (i+1, i+2), A the signed area.
  const auto& tri = mesh_.triangles[t];
  const double twice_area = 2 * mesh::triangle_area(mesh_, t);
  Eigen::Matrix<double, 3, 2> G;
  for (int i = 0; i < 3; ++i) {
    const mesh::Point d = mesh_.vertices[tri[(i + 2) % 3]] - mesh_.vertices[tri[(i + 1) % 3]];
    G.row(i) << -d.y() / twice_area, d.x() / twice_area;
  }
  return G;
}

Eigen::Matrix<double, LagrangeSpace::max_local_nodes, 2> LagrangeSpace::shape_gradients(
    int t, const Eigen::Vector3d& L) const {
  const Eigen::Matrix<double, 3, 2> G = barycentric_gradients(t);
  Eigen::Matrix<double, max_local_nodes, 2> dN = Eigen::Matrix<double, max_local_nodes, 2>::Zero();
  if (order_ == 1) {
    dN.topRows<3>() = G;
    return dN;
  }
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    dN.row(i) = (4 * L[i] - 1) * G.row(i);
    dN.row(3 + i) = 4 * (L[j] * G.row(k) + L[k] * G.row(j));
  }
  return dN;
}

std::array<int, 3> LagrangeSpace::side_local_nodes(int i) const {
  return {(i + 1) % 3, (i + 2) % 3, order_ == 2 ? 3 + i : -1};
}

Eigen::Vector3d LagrangeSpace::edge_shape(double s) const {
  if (order_ == 1) return {1 - s, s, 0.0};
  return {(1 - s) * (1 - 2 * s), s * (2 * s - 1), 4 * s * (1 - s)};
}

}  // namespace sdgfrac::statics
