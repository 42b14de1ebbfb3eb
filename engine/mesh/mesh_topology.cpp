// Edges, adjacency and patch areas of a triangle mesh.
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::mesh {

double triangle_area(const Mesh& mesh, int t) {
  const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
  const Point& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
  const Point& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
  const Point& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

double triangle_min_angle(const Mesh& mesh, int t) {
  const auto& tri = mesh.triangles[static_cast<std::size_t>(t)];
  double smallest = M_PI;
  for (int i = 0; i < 3; ++i) {
    const Point& p = mesh.vertices[static_cast<std::size_t>(tri[i])];
    const Point& q = mesh.vertices[static_cast<std::size_t>(tri[(i + 1) % 3])];
    const Point& r = mesh.vertices[static_cast<std::size_t>(tri[(i + 2) % 3])];
    Point u = q - p, w = r - p;
    double angle = std::atan2(std::abs(u.x() * w.y() - u.y() * w.x()), u.dot(w));
    smallest = std::min(smallest, angle);
  }
  return smallest;
}

std::vector<double> vertex_patch_areas(const Mesh& mesh) {
  std::vector<double> area(mesh.vertex_count(), 0.0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    double third = triangle_area(mesh, static_cast<int>(t)) / 3.0;
    for (int v : mesh.triangles[t]) area[static_cast<std::size_t>(v)] += third;
  }
  return area;
}

namespace {

/// Compressed rows from (row, value) pairs, values sorted within each row.
void compress(std::size_t rows, std::vector<std::pair<int, int>>& pairs, std::vector<int>& offset,
              std::vector<int>& values) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  offset.assign(rows + 1, 0);
  for (const auto& [row, value] : pairs) ++offset[static_cast<std::size_t>(row) + 1];
  for (std::size_t r = 0; r < rows; ++r) offset[r + 1] += offset[r];
  values.resize(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) values[k] = pairs[k].second;
}

}  // namespace

void build_topology(Mesh& mesh, const std::vector<TaggedEdge>& tagged) {
  const std::size_t nv = mesh.vertex_count();
  const std::size_t nt = mesh.triangle_count();
  for (std::size_t t = 0; t < nt; ++t) {
    for (int v : mesh.triangles[t])
      if (v < 0 || static_cast<std::size_t>(v) >= nv)
        throw std::invalid_argument("triangle " + std::to_string(t) + " has an invalid vertex");
    if (!(triangle_area(mesh, static_cast<int>(t)) > 0.0))
      throw std::invalid_argument("triangle " + std::to_string(t) + " is not counter-clockwise");
  }

  // Edges keyed by sorted vertex pair; the triangle that traverses the edge
  // as (v0 -> v1) has it on its left.
  std::map<std::pair<int, int>, int> index;
  mesh.edges.clear();
  mesh.triangle_edges.assign(nt, {-1, -1, -1});
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    for (int i = 0; i < 3; ++i) {
      int a = tri[(i + 1) % 3], b = tri[(i + 2) % 3];  // edge opposite vertex i, CCW direction a -> b
      auto key = std::minmax(a, b);
      auto [it, inserted] = index.try_emplace({key.first, key.second}, static_cast<int>(mesh.edges.size()));
      if (inserted) {
        mesh.edges.push_back(Edge{{a, b}, {static_cast<int>(t), -1}, EdgeTag::interior, -1});
      } else {
        Edge& e = mesh.edges[static_cast<std::size_t>(it->second)];
        if (e.triangles[1] != -1 || e.vertices[0] != b)
          throw std::invalid_argument("edge (" + std::to_string(a) + ", " + std::to_string(b) +
                                      ") is not conforming or has inconsistent orientation");
        e.triangles[1] = static_cast<int>(t);
      }
      mesh.triangle_edges[t][static_cast<std::size_t>(i)] = it->second;
    }
  }
  for (Edge& e : mesh.edges)
    if (e.triangles[1] == -1) e.tag = EdgeTag::outer_boundary;
  for (const TaggedEdge& te : tagged) {
    auto key = std::minmax(te.a, te.b);
    auto it = index.find({key.first, key.second});
    if (it == index.end())
      throw std::invalid_argument("tagged edge (" + std::to_string(te.a) + ", " + std::to_string(te.b) +
                                  ") is not an edge of the mesh");
    Edge& e = mesh.edges[static_cast<std::size_t>(it->second)];
    e.tag = te.tag;
    e.perforation = te.perforation;
  }

  // Vertex tags from edge tags (tips are set by the mesher, which knows them).
  mesh.vertex_tags.resize(nv, vertex_interior);
  for (const Edge& e : mesh.edges) {
    std::uint32_t flag = e.tag == EdgeTag::outer_boundary  ? vertex_outer_boundary
                         : e.tag == EdgeTag::wellbore_wall ? vertex_wellbore_wall
                         : e.tag == EdgeTag::perforation   ? vertex_perforation
                                                           : vertex_interior;
    for (int v : e.vertices) mesh.vertex_tags[static_cast<std::size_t>(v)] |= flag;
  }

  std::vector<std::pair<int, int>> vt, vv, ve;
  for (std::size_t t = 0; t < nt; ++t)
    for (int v : mesh.triangles[t]) vt.emplace_back(v, static_cast<int>(t));
  for (std::size_t e = 0; e < mesh.edges.size(); ++e) {
    auto [a, b] = mesh.edges[e].vertices;
    vv.emplace_back(a, b);
    vv.emplace_back(b, a);
    ve.emplace_back(a, static_cast<int>(e));
    ve.emplace_back(b, static_cast<int>(e));
  }
  compress(nv, vt, mesh.vertex_triangle_offset, mesh.vertex_triangles);
  compress(nv, vv, mesh.vertex_neighbour_offset, mesh.vertex_neighbours);
  compress(nv, ve, mesh.vertex_edge_offset, mesh.vertex_edges);
  mesh.patch_area = vertex_patch_areas(mesh);
}

}  // namespace sdgfrac::mesh
