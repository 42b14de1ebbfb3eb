// The fine region of an h-adaptive run (adaptive_mesh.hpp): the default
// mesh's triangles near the nucleation zone and near the cracks grown so far.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "sdgfrac/mesh/adaptive_mesh.hpp"

namespace sdgfrac::mesh {

std::vector<char> fine_region(const Mesh& default_mesh, double nucleation_radius,
                              const std::vector<int>& crack_vertices, double band, int rings) {
  if (!(band >= 0) || !(nucleation_radius >= 0) || rings < 0)
    throw std::invalid_argument("fine_region: band, rings and nucleation radius must be >= 0");
  const std::size_t nv = default_mesh.vertex_count();
  std::vector<Point> grown;
  grown.reserve(crack_vertices.size());
  for (int v : crack_vertices) {
    if (v < 0 || static_cast<std::size_t>(v) >= nv) throw std::invalid_argument("fine_region: no such crack vertex");
    grown.push_back(default_mesh.vertices[static_cast<std::size_t>(v)]);
  }
  // A vertex is near when it lies within `band` of the disc or of a grown vertex.
  std::vector<char> near(nv, 0);
  for (std::size_t v = 0; v < nv; ++v) {
    const Point& x = default_mesh.vertices[v];
    bool close = x.norm() <= nucleation_radius + band;
    for (std::size_t i = 0; band > 0 && i < grown.size() && !close; ++i) close = (x - grown[i]).norm() <= band;
    near[v] = close ? 1 : 0;
  }
  for (int v : crack_vertices) near[static_cast<std::size_t>(v)] = 1;  // distance 0
  // Rings: a vertex of ring k's triangles makes its star ring k + 1.
  std::vector<char> reached(nv, 0);
  for (int v : crack_vertices) reached[static_cast<std::size_t>(v)] = 1;
  for (int k = 0; k < rings; ++k) {
    std::vector<char> next = reached;
    for (std::size_t v = 0; v < nv; ++v) {
      if (!reached[v]) continue;
      near[v] = 1;  // its star is fine
      if (k + 1 == rings) continue;
      for (int i = default_mesh.vertex_neighbour_offset[v]; i < default_mesh.vertex_neighbour_offset[v + 1]; ++i)
        next[static_cast<std::size_t>(default_mesh.vertex_neighbours[static_cast<std::size_t>(i)])] = 1;
    }
    reached = std::move(next);
  }
  std::vector<char> fine(default_mesh.triangle_count(), 0);
  std::vector<char> covered(nv, 0);  // vertices of fine triangles
  for (std::size_t t = 0; t < fine.size(); ++t) {
    const auto& tri = default_mesh.triangles[t];
    if (std::none_of(tri.begin(), tri.end(), [&near](int v) { return near[static_cast<std::size_t>(v)] != 0; }))
      continue;
    fine[t] = 1;
    for (int v : tri) covered[static_cast<std::size_t>(v)] = 1;
  }
  // Closing: a triangle whose three vertices are all on fine triangles is fine too.
  for (std::size_t t = 0; t < fine.size(); ++t) {
    const auto& tri = default_mesh.triangles[t];
    if (std::all_of(tri.begin(), tri.end(), [&covered](int v) { return covered[static_cast<std::size_t>(v)] != 0; }))
      fine[t] = 1;
  }
  return fine;
}

}  // namespace sdgfrac::mesh
