#pragma once
// Hand-built crack geometries on structured meshes for the fracture tests: an
// n x n grid of the square [-1, 1]^2 whose centre vertex stands in for the
// wellbore wall (radius 0), with straight perforations of `length` cells
// along +x, +y, -x, -y.
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::fracture::grid {

struct GridCracks {
  mesh::Mesh mesh;
  int n = 0;
  int id(int i, int j) const { return j * (n + 1) + i; }
  int centre() const { return id(n / 2, n / 2); }
  /// Mesh edge between grid vertices (i0, j0) and (i1, j1).
  int edge(int i0, int j0, int i1, int j1) const {
    const int a = id(i0, j0), b = id(i1, j1);
    for (int k = mesh.vertex_edge_offset[a]; k < mesh.vertex_edge_offset[a + 1]; ++k) {
      const auto& v = mesh.edges[mesh.vertex_edges[k]].vertices;
      if ((v[0] == a && v[1] == b) || (v[0] == b && v[1] == a)) return mesh.vertex_edges[k];
    }
    throw std::invalid_argument("no such edge");
  }
  /// Edges of the straight grid path from (i, j), `steps` cells in direction (di, dj).
  std::vector<int> path(int i, int j, int di, int dj, int steps) const {
    std::vector<int> edges;
    for (int k = 0; k < steps; ++k) edges.push_back(edge(i + k * di, j + k * dj, i + (k + 1) * di, j + (k + 1) * dj));
    return edges;
  }
};

/// n even; perforations of `length` cells (0 to 4 of them, in the order +x, +y, -x, -y).
inline GridCracks make_grid_cracks(int n, int perforations, int length) {
  GridCracks g;
  g.n = n;
  g.mesh = mesh::structured_rectangle(-1, -1, 2, 2, n, n);
  const int c = n / 2;
  const int dirs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  std::vector<mesh::TaggedEdge> tagged;
  for (int p = 0; p < perforations; ++p)
    for (int k = 0; k < length; ++k)
      tagged.push_back({g.id(c + k * dirs[p][0], c + k * dirs[p][1]),
                        g.id(c + (k + 1) * dirs[p][0], c + (k + 1) * dirs[p][1]), mesh::EdgeTag::perforation, p});
  mesh::build_topology(g.mesh, tagged);
  g.mesh.vertex_tags[g.centre()] |= mesh::vertex_wellbore_wall;
  for (int p = 0; p < perforations; ++p) {
    const int tip = g.id(c + length * dirs[p][0], c + length * dirs[p][1]);
    g.mesh.perforation_tips.push_back(tip);
    g.mesh.perforation_roots.push_back(g.centre());
    g.mesh.vertex_tags[tip] |= mesh::vertex_perforation_tip;
  }
  return g;
}

}  // namespace sdgfrac::fracture::grid
